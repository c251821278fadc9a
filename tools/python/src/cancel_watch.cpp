#include "cancel_watch.hpp"

#include <chrono>
#include <csignal>
#include <exception>
#include <future>
#include <optional>
#include <thread>

namespace drft::python {

void run_cancellable(const std::function<void(const CancelToken*)>& work, const std::function<void()>& poll) {
  CancelToken token;
  std::exception_ptr failure;
  std::promise<void> done;
  std::future<void> finished = done.get_future();
  std::thread worker([&] {
    try {
      work(&token);
    } catch (...) {
      failure = std::current_exception();
    }
    done.set_value();
  });
  std::optional<py::error_already_set> python_error;
  for (;;) {
    bool ready = false;
    {
      py::gil_scoped_release release;
      ready = finished.wait_for(std::chrono::milliseconds(100)) == std::future_status::ready;
    }
    if (ready) break;
    if (python_error) continue;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (poll) poll();
    } catch (py::error_already_set& e) {
      python_error = std::move(e);
      token.request(SIGINT);
    }
  }
  worker.join();
  if (python_error) throw *python_error;
  if (failure) std::rethrow_exception(failure);
  if (poll) poll();  // the final state once more: the job may have finished between two polls
}

}  // namespace drft::python
