// Progress line on stderr: "label  done/total (pct)  rate/s  ETA m:ss" for a count of items, or
// "label  sim time 0.0123 s (limit 0.28 s)  elapsed m:ss" for a physical quantity whose total may be
// only a limit (a DEM run that ends when its outcome is known, long before its time limit).
// Thread-safe; silent when disabled. On a terminal the line is redrawn in place at most 5 times a
// second; otherwise (a file or a pipe, with --progress) a plain line, with no carriage return or
// terminal escape, is written every 10 s.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace drft {

// True when stderr is a terminal.
bool stderr_is_terminal();

// What a quantity progress measures.
struct ProgressQuantity {
  std::string name;             // "sim time", "travel"
  std::string unit;             // "s", "m"
  bool total_is_limit = false;  // the work may end before the total: no percentage or ETA is shown
};

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled);
  // A progress over a physical quantity; its value and total come with update_quantity().
  Progress(std::string label, ProgressQuantity quantity, bool enabled);
  ~Progress();
  // Report the absolute number of finished items.
  void update(std::size_t done);
  // Add to the count of finished items.
  void advance(std::size_t n = 1);
  // Report the quantity reached so far and its total (or limit).
  void update_quantity(double value, double total);
  const std::string& label() const { return label_; }
  // Final line with the elapsed time (only when enabled).
  void finish();

 private:
  void draw(bool final_line);
  void draw_quantity(bool final_line, double elapsed);
  bool due();  // a redraw is due (the caller holds mutex_)
  std::string label_;
  bool is_quantity_ = false;
  ProgressQuantity quantity_;
  double value_ = 0.0, value_total_ = 0.0;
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
