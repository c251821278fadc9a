// CPU time of the calling thread, the clock of the benchmarks: robust against other processes
// sharing the cores (docs/benchmarks.md).
#pragma once

#include <ctime>

namespace drft::bench {

inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace drft::bench
