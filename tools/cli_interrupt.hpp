// SIGINT / SIGTERM for the command line only: while an InterruptScope lives, the handlers request
// the CLI's cancel token (cli_cancel_token), which the commands pass to the library's jobs
// (drft/common/cancel.hpp). Nothing exits from a signal handler; the job throws InterruptedError
// and the CLI exits with kExitInterrupted. The handler is one-shot (SA_RESETHAND): a second
// Ctrl-C kills the process. The library itself never installs a handler.
#pragma once

#include <string>

#include "drft/common/cancel.hpp"

namespace drft::cli {

// Installs the SIGINT / SIGTERM handlers for its lifetime and restores the previous ones on
// destruction. Nested scopes are allowed (only the outermost installs).
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

// The token the CLI's handlers request: the one cancellation state of the drft process.
CancelToken& cli_cancel_token();

// Short forms on cli_cancel_token().
inline bool interrupted() { return cli_cancel_token().requested(); }
inline int interrupt_signal() { return cli_cancel_token().signal(); }
inline void throw_if_interrupted(const std::string& what) { throw_if_cancelled(&cli_cancel_token(), what); }

}  // namespace drft::cli
