// Running build/drft as a child process without a shell (fork + execv), so that its pid is drft's
// own (tests send it signals) and a death by signal is seen as such.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace drft::test {

struct SpawnOptions {
  std::string out_log = "/dev/null";  // the child's stdout
  std::string err_log = "/dev/null";  // the child's stderr (may equal out_log)
  std::string work_dir;               // chdir here first when not empty
};

// Starts `build/drft ARGS...`; returns the child's pid (-1 when fork fails).
inline pid_t spawn_drft(const std::vector<std::string>& args, const SpawnOptions& o) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  if (!o.work_dir.empty() && ::chdir(o.work_dir.c_str()) != 0) ::_exit(126);
  const int fo = ::open(o.out_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int fe = o.err_log == o.out_log ? fo : ::open(o.err_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fo < 0 || fe < 0) ::_exit(126);
  ::dup2(fo, 1);
  ::dup2(fe, 2);
  std::string bin = DRFT_BINARY;
  std::vector<std::string> copy = args;
  std::vector<char*> argv{bin.data()};
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(bin.c_str(), argv.data());
  ::_exit(127);
}

// Polls `done()` every 10 ms until it holds or `timeout_s` passes; returns whether it held.
template <class Pred>
bool wait_until(Pred done, int timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

struct ChildExit {
  bool exited = false;     // normal exit (then `code` is its status)
  int code = -1;
  int signal = 0;          // the terminating signal, when killed by one
  bool timed_out = false;  // the deadline passed and the child was SIGKILLed
};

// waitpid with a deadline: past `timeout_s` the child is killed with SIGKILL.
inline ChildExit wait_child(pid_t pid, int timeout_s) {
  ChildExit e;
  if (pid < 0) return e;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      e.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  e.exited = WIFEXITED(status);
  e.code = e.exited ? WEXITSTATUS(status) : -1;
  e.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return e;
}

}  // namespace drft::test
