// Clean interruption (SIGINT / SIGTERM) of long jobs: `drft map` and the DEM commands.
//
// The handler only sets a flag (async-signal-safe); nothing exits from a signal
// handler. Long loops call interrupted() or throw_if_interrupted() between units
// of work (a map case, a batch of DEM steps); the InterruptedError unwinds the
// command normally, so AtomicFile destructors drop unfinished outputs, the map
// checkpoint keeps every finished case, and the CLI exits with kExitInterrupted.
// The handler is one-shot (SA_RESETHAND): a second Ctrl-C kills the process.
#pragma once

#include <string>

#include "drft/common/error.hpp"

namespace drft {

inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, the shell convention

class InterruptedError : public Error {
 public:
  using Error::Error;
};

// Installs the SIGINT / SIGTERM handlers for its lifetime and restores the previous
// ones on destruction. Nested scopes are allowed (only the outermost installs).
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

// True once SIGINT or SIGTERM arrived (or request_interrupt() was called).
bool interrupted();
// The signal that set the flag (0 when none, or set by request_interrupt()).
int interrupt_signal();
// Throws InterruptedError("interrupted (<what>)") when interrupted() is true.
void throw_if_interrupted(const std::string& what);
// For tests and programmatic cancellation.
void request_interrupt();
void clear_interrupt();

}  // namespace drft
