#include "drft/common/work_bounds.hpp"

#include <cmath>
#include <cstdio>

#include "drft/common/error.hpp"

namespace drft {

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string bound_message(const DerivedCount& d) {
  std::string m = d.key + " = " + short_number(d.value) + ": " + short_number(d.count) + " " + d.what + "; at most " + short_number(d.limit);
  if (!d.remedy.empty()) m += " (" + d.remedy + ")";
  return m;
}

void check_bound(const DerivedCount& d) {
  if (std::isfinite(d.count) && d.count <= d.limit) return;
  throw ConfigError(d.key, bound_message(d));
}

}  // namespace drft
