#include "cli_interrupt.hpp"

#include <signal.h>

#include <mutex>

namespace drft::cli {
namespace {

CancelToken g_token;  // the CLI process's cancellation state; the handler touches nothing else

extern "C" void on_signal(int sig) { g_token.request(sig); }

std::mutex g_mutex;
int g_depth = 0;
struct sigaction g_old_int, g_old_term;

}  // namespace

CancelToken& cli_cancel_token() { return g_token; }

InterruptScope::InterruptScope() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_depth++ > 0) return;
  g_token.clear();
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_RESTART;  // one-shot: a second Ctrl-C terminates at once
  ::sigaction(SIGINT, &sa, &g_old_int);
  ::sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptScope::~InterruptScope() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (--g_depth > 0) return;
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGTERM, &g_old_term, nullptr);
}

}  // namespace drft::cli
