// The latest progress of a long job (phase, done, total), handed from the worker thread to the
// thread that waits for it (cancel_watch.hpp) and reports it to a Python callable.
#pragma once

#include <functional>
#include <mutex>
#include <string>

namespace drft::python {

using PhaseCallback = std::function<void(const std::string&, double, double)>;

// The latest progress of a DEM job, handed from the worker to the watching thread.
class PhaseProgress {
 public:
  void update(const char* phase, double done, double total) {
    std::lock_guard<std::mutex> lock(mutex_);
    phase_ = phase;
    done_ = done;
    total_ = total;
  }
  void report(const PhaseCallback& callback) {
    if (!callback) return;
    std::string phase;
    double done = 0, total = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (phase_.empty()) return;
      phase = phase_;
      done = done_;
      total = total_;
    }
    callback(phase, done, total);
  }

 private:
  std::mutex mutex_;
  std::string phase_;
  double done_ = 0, total_ = 0;
};

}  // namespace drft::python
