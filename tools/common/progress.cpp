#include "drft/common/progress.hpp"

#include <algorithm>
#include <cstdio>

#include <unistd.h>

namespace drft {
namespace {
std::string clock_text(double seconds) {
  if (!(seconds >= 0) || seconds > 359999) return "--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}
}  // namespace

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled), terminal_(enabled && stderr_is_terminal()),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

Progress::Progress(std::string label, ProgressQuantity quantity, bool enabled) : Progress(std::move(label), 0, enabled) {
  is_quantity_ = true;
  quantity_ = std::move(quantity);
}

Progress::~Progress() { finish(); }

bool Progress::due() {
  const auto now = std::chrono::steady_clock::now();
  // A terminal line is redrawn in place 5 times a second; to a file or pipe a plain line every 10 s.
  const auto every = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
  if (now - last_draw_ < every) return false;
  last_draw_ = now;
  return true;
}

void Progress::update_quantity(double value, double total) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  value_ = value;
  value_total_ = total;
  if (due()) draw(false);
}

void Progress::update(std::size_t done) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = done;
  if (!due() && done_ < total_) return;
  draw(false);
}

void Progress::advance(std::size_t n) {
  if (!enabled_) return;
  std::size_t d;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    d = done_ + n;
  }
  update(d);
}

void Progress::finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  draw(true);
}

void Progress::draw_quantity(bool final_line, double elapsed) {
  const char* start = terminal_ ? "\r" : "";
  const char* end = terminal_ ? "\033[K" : "";
  const ProgressQuantity& q = quantity_;
  char head[160];
  if (q.total_is_limit) {
    std::snprintf(head, sizeof head, "%s  %s %.4g %s (limit %.4g %s)", label_.c_str(), q.name.c_str(), value_,
                  q.unit.c_str(), value_total_, q.unit.c_str());
  } else {
    const double pct = value_total_ > 0 ? 100.0 * std::min(1.0, value_ / value_total_) : 100.0;
    std::snprintf(head, sizeof head, "%s  %s %.4g/%.4g %s (%.1f%%)", label_.c_str(), q.name.c_str(), value_,
                  value_total_, q.unit.c_str(), pct);
  }
  const double frac = value_total_ > 0 ? value_ / value_total_ : 0.0;
  const double eta = !q.total_is_limit && frac > 0 ? elapsed * (1.0 - std::min(1.0, frac)) / frac : -1.0;
  if (final_line) {
    std::fprintf(stderr, "%s%s  done, elapsed %s%s\n", start, head, clock_text(elapsed).c_str(), end);
  } else if (eta >= 0) {
    std::fprintf(stderr, "%s%s  ETA %s%s%s", start, head, clock_text(eta).c_str(), end, terminal_ ? "" : "\n");
  } else {
    std::fprintf(stderr, "%s%s  elapsed %s%s%s", start, head, clock_text(elapsed).c_str(), end, terminal_ ? "" : "\n");
  }
  std::fflush(stderr);
}

void Progress::draw(bool final_line) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (is_quantity_) {
    draw_quantity(final_line, elapsed);
    return;
  }
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double pct = total_ > 0 ? 100.0 * static_cast<double>(done_) / static_cast<double>(total_) : 100.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - std::min(done_, total_)) / rate : -1.0;
  const char* start = terminal_ ? "\r" : "";
  const char* end = terminal_ ? "\033[K" : "";
  if (final_line) {
    std::fprintf(stderr, "%s%s  %zu/%zu (%.1f%%)  %.3g/s  elapsed %s%s\n", start, label_.c_str(), done_, total_, pct,
                 rate, clock_text(elapsed).c_str(), end);
  } else {
    std::fprintf(stderr, "%s%s  %zu/%zu (%.1f%%)  %.3g/s  ETA %s%s%s", start, label_.c_str(), done_, total_, pct, rate,
                 clock_text(eta).c_str(), end, terminal_ ? "" : "\n");
  }
  std::fflush(stderr);
}

}  // namespace drft
