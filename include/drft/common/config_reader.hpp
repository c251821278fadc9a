// Path-aware reading of user JSON: the only code that interprets raw config JSON.
//
// Every accessor marks its key as known; finish() rejects any key that no
// accessor asked for (typos), listing the valid keys and the closest match.
// Messages have the form   "<path> = <value>: <rule>"   e.g.
//   launch.angle_deg = 95: must be in (0, 90] [deg]
#pragma once

#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/common/error.hpp"

namespace drft {

using Json = nlohmann::json;

// An allowed interval for a number; open or closed at either end.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  std::string unit;  // printed after the rule, e.g. "m"

  static Range any(std::string unit = "") { return {-kInf, kInf, false, false, std::move(unit)}; }
  static Range positive(std::string unit = "") { return {0.0, kInf, true, false, std::move(unit)}; }
  static Range non_negative(std::string unit = "") { return {0.0, kInf, false, false, std::move(unit)}; }
  static Range closed(double lo, double hi, std::string unit = "") { return {lo, hi, false, false, std::move(unit)}; }
  static Range open_closed(double lo, double hi, std::string unit = "") { return {lo, hi, true, false, std::move(unit)}; }
  static Range open(double lo, double hi, std::string unit = "") { return {lo, hi, true, true, std::move(unit)}; }
  static Range at_least(double lo, std::string unit = "") { return {lo, kInf, false, false, std::move(unit)}; }

  bool contains(double v) const;
  std::string describe() const;  // "must be > 0 [m]", "must be in (0, 90] [deg]"

  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

// Short printable form of a JSON value for messages (truncated).
std::string json_brief(const Json& value);

class ConfigReader {
 public:
  // `object` must outlive the reader. Throws ConfigError when it is not an object.
  ConfigReader(const Json& object, std::string path);

  const std::string& path() const { return path_; }
  std::string path_of(const std::string& key) const;
  bool has(const std::string& key) const;

  double number(const std::string& key, double fallback, const Range& range = Range::any());
  double require_number(const std::string& key, const Range& range = Range::any());
  std::optional<double> optional_number(const std::string& key, const Range& range = Range::any());
  long long integer(const std::string& key, long long fallback, long long min, long long max);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string require_string(const std::string& key);
  // A name out of a fixed list; the message lists the valid names.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& valid);
  // Nested object (required / optional). Empty JSON object when absent and optional.
  ConfigReader object(const std::string& key);
  std::optional<ConfigReader> optional_object(const std::string& key);
  // The raw value, marked as known (nullptr when absent).
  const Json* raw(const std::string& key);

  // Throws for every key that was not read.
  void finish() const;

  // Throw a ConfigError for `key` with the value and the rule.
  [[noreturn]] void fail(const std::string& key, const std::string& rule) const;

  // Validate a number found elsewhere (array element etc.) under `path`.
  static double check_number(const Json& value, const std::string& path, const Range& range);

 private:
  const Json* json_;
  std::string path_;
  std::set<std::string> known_;
};

// A gravity: "earth" | "moon" | "mars" | "bennu" | "ceres" | a number in (0, 1000) [m/s^2]
// (ConfigError naming `path` otherwise).
double read_gravity(const Json& value, const std::string& path);

// Read a JSON file. Errors: "FILE: cannot open ..." or "FILE: JSON parse error at line L, column C: ...".
Json load_json_file(const std::string& file);
// Parse JSON text; `origin` names it in messages.
Json parse_json_text(const std::string& text, const std::string& origin);

// Apply one "--set a.b.c=VALUE" override. VALUE is parsed as JSON, else taken
// as a string. Intermediate objects are created when absent; unknown final keys
// are rejected later by the reader like any other typo.
void apply_override(Json& root, const std::string& assignment);

// Apply one "--unset a.b.c": remove that key (so that, e.g., launch.froude can give way to
// launch.speed_mps). A key that is not in the config is an error naming the keys that are there.
void apply_unset(Json& root, const std::string& key);

}  // namespace drft
