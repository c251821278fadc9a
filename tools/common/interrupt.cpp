#include "drft/common/interrupt.hpp"

#include <signal.h>

#include <atomic>
#include <mutex>

namespace drft {
namespace {

// Lock-free atomics are async-signal-safe; the handler touches nothing else.
std::atomic<int> g_flag{0};    // 0: not interrupted; else the signal number (or -1)
static_assert(std::atomic<int>::is_always_lock_free, "interrupt flag must be lock-free");

extern "C" void on_signal(int sig) { g_flag.store(sig, std::memory_order_relaxed); }

std::mutex g_mutex;
int g_depth = 0;
struct sigaction g_old_int, g_old_term;

}  // namespace

InterruptScope::InterruptScope() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_depth++ > 0) return;
  g_flag.store(0, std::memory_order_relaxed);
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

bool interrupted() { return g_flag.load(std::memory_order_relaxed) != 0; }

int interrupt_signal() {
  const int s = g_flag.load(std::memory_order_relaxed);
  return s > 0 ? s : 0;
}

void throw_if_interrupted(const std::string& what) {
  if (!interrupted()) return;
  const int s = interrupt_signal();
  const char* name = s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : "cancelled";
  throw InterruptedError(std::string("interrupted by ") + name + (what.empty() ? "" : " (" + what + ")"));
}

void request_interrupt() { g_flag.store(-1, std::memory_order_relaxed); }
void clear_interrupt() { g_flag.store(0, std::memory_order_relaxed); }

}  // namespace drft
