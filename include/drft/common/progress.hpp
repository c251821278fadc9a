// Progress line on stderr: "label  done/total (pct)  rate/s  ETA m:ss".
// Thread-safe; silent when disabled. On a terminal the line is redrawn in place at most 5 times a
// second; otherwise (a file or a pipe, with --progress) a plain line is written every 10 s.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace drft {

// True when stderr is a terminal.
bool stderr_is_terminal();

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled);
  ~Progress();
  // Report the absolute number of finished items.
  void update(std::size_t done);
  // Add to the count of finished items.
  void advance(std::size_t n = 1);
  const std::string& label() const { return label_; }
  // Final line with the elapsed time (only when enabled).
  void finish();

 private:
  void draw(bool final_line);
  std::string label_;
  std::size_t total_;
  bool enabled_;
  bool terminal_;
  std::size_t done_ = 0;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::mutex mutex_;
};

}  // namespace drft
