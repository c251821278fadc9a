#include "drft/common/cancel.hpp"

#include <csignal>

namespace drft {

void throw_if_cancelled(const CancelToken* token, const std::string& what) {
  if (!cancelled(token)) return;
  const int s = token->signal();
  const char* name = s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : "cancelled";
  throw InterruptedError(std::string("interrupted by ") + name + (what.empty() ? "" : " (" + what + ")"));
}

}  // namespace drft
