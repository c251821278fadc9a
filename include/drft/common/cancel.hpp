// Cancellation of long jobs (maps, DEM runs, calibrations), passed in each job's options.
//
// A CancelToken is owned by whoever may want to stop the job: the CLI (its SIGINT / SIGTERM
// handlers request it: tools/cli_interrupt.hpp) or the Python module (Ctrl-C seen by the
// interpreter). The library never installs a signal handler and keeps no process-wide flag: a
// job checks the token it was given between units of work (a map case, a batch of DEM steps)
// and throws InterruptedError, which unwinds normally, so unfinished outputs are dropped and a
// map's checkpoint keeps every finished case. A null token never cancels.
#pragma once

#include <atomic>
#include <string>

#include "drft/common/error.hpp"

namespace drft {

inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, the shell convention

class InterruptedError : public Error {
 public:
  using Error::Error;
};

class CancelToken {
 public:
  // Ask the job to stop; `signal` names the cause in the message (SIGINT, SIGTERM; 0: "cancelled").
  // Async-signal-safe (a lock-free atomic store).
  void request(int signal = 0) noexcept { state_.store(signal > 0 ? signal : -1, std::memory_order_relaxed); }
  bool requested() const noexcept { return state_.load(std::memory_order_relaxed) != 0; }
  // The signal given to request() (0 when none was, or when not requested).
  int signal() const noexcept {
    const int s = state_.load(std::memory_order_relaxed);
    return s > 0 ? s : 0;
  }
  void clear() noexcept { state_.store(0, std::memory_order_relaxed); }

 private:
  std::atomic<int> state_{0};  // 0: not requested; -1: requested; else the signal number
  static_assert(std::atomic<int>::is_always_lock_free, "a cancel token must be lock-free");
};

// True when `token` is set and requested.
inline bool cancelled(const CancelToken* token) noexcept { return token != nullptr && token->requested(); }

// Throws InterruptedError("interrupted by SIGINT (<what>)") when cancelled(token).
void throw_if_cancelled(const CancelToken* token, const std::string& what);

}  // namespace drft
