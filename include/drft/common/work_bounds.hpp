// Bounds on the work a config asks for through a ratio of its values (rows = t_max / spacing,
// steps = duration / dt, ...), checked before any work starts. docs/errors.md ("Bounds on
// derived work") lists every bound and its reason.
#pragma once

#include <string>

namespace drft {

// One derived quantity: `key` = `value` makes `count` `what` (e.g. "trajectory rows over t_max 100");
// the limit and how to lift it (e.g. "raise output.max_rows or sample less often").
struct DerivedCount {
  std::string key;
  double value = 0;
  double count = 0;
  std::string what;
  double limit = 0;
  std::string remedy;
};

// A number as bound messages print it (%.3g: 100, 1e+11, 2.5e-06).
std::string short_number(double v);

// The message "key = value: count what; at most limit (remedy)".
std::string bound_message(const DerivedCount& d);

// Throws ConfigError (path = key) when count exceeds the limit or is not a finite number.
void check_bound(const DerivedCount& d);

}  // namespace drft
