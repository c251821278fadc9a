#include "drft/common/config_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <sstream>

#include "drft/common/units.hpp"

namespace drft {
namespace {

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

// Levenshtein distance, for "did you mean" hints.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string join(const std::set<std::string>& items) {
  std::string out;
  for (const auto& s : items) {
    if (!out.empty()) out += ", ";
    out += s;
  }
  return out;
}

// "a string", "an array", "an object", "null", ... for "must be a number, not ..." messages.
std::string type_name(const Json& v) {
  const std::string t = v.type_name();
  if (v.is_null()) return t;
  return (t == "array" || t == "object" ? "an " : "a ") + t;
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::describe() const {
  std::string rule;
  const bool lo_inf = std::isinf(lo);
  const bool hi_inf = std::isinf(hi);
  if (lo_inf && hi_inf) {
    rule = "must be a finite number";
  } else if (hi_inf) {
    rule = std::string("must be ") + (lo_open ? "> " : ">= ") + format_number(lo);
  } else if (lo_inf) {
    rule = std::string("must be ") + (hi_open ? "< " : "<= ") + format_number(hi);
  } else {
    rule = std::string("must be in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
           format_number(hi) + (hi_open ? ")" : "]");
  }
  if (!unit.empty()) rule += " [" + unit + "]";
  return rule;
}

std::string json_brief(const Json& value) {
  std::string s;
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    s = std::isnan(value.get<double>()) ? "nan" : (value.get<double>() > 0 ? "inf" : "-inf");
  } else {
    s = value.dump(-1, ' ', false, Json::error_handler_t::replace);  // never throws on bad UTF-8
  }
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

ConfigReader::ConfigReader(const Json& object, std::string path)
    : json_(&object), path_(std::move(path)) {
  if (!object.is_object()) {
    throw ConfigError(path_, (path_.empty() ? std::string("(top level)") : path_) + " = " +
                                 json_brief(object) + ": must be a JSON object");
  }
}

std::string ConfigReader::path_of(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool ConfigReader::has(const std::string& key) const { return json_->contains(key); }

void ConfigReader::fail(const std::string& key, const std::string& rule) const {
  const std::string p = path_of(key);
  if (json_->contains(key)) {
    throw ConfigError(p, p + " = " + json_brief(json_->at(key)) + ": " + rule);
  }
  throw ConfigError(p, p + ": " + rule);
}

double ConfigReader::check_number(const Json& value, const std::string& path, const Range& range) {
  if (!value.is_number()) {
    throw ConfigError(path, path + " = " + json_brief(value) + ": must be a number, not " +
                                type_name(value) + (range.unit.empty() ? "" : " [" + range.unit + "]"));
  }
  const double v = value.get<double>();
  if (!std::isfinite(v)) {
    throw ConfigError(path, path + " = " + json_brief(value) + ": must be a finite number");
  }
  if (!range.contains(v)) {
    throw ConfigError(path, path + " = " + json_brief(value) + ": " + range.describe());
  }
  return v;
}

std::optional<double> ConfigReader::optional_number(const std::string& key, const Range& range) {
  known_.insert(key);
  if (!json_->contains(key)) return std::nullopt;
  return check_number(json_->at(key), path_of(key), range);
}

double ConfigReader::number(const std::string& key, double fallback, const Range& range) {
  return optional_number(key, range).value_or(fallback);
}

double ConfigReader::require_number(const std::string& key, const Range& range) {
  known_.insert(key);
  if (!json_->contains(key)) fail(key, "required number is missing" + (range.unit.empty() ? "" : " [" + range.unit + "]"));
  return check_number(json_->at(key), path_of(key), range);
}

long long ConfigReader::integer(const std::string& key, long long fallback, long long min, long long max) {
  known_.insert(key);
  if (!json_->contains(key)) return fallback;
  const Json& v = json_->at(key);
  const std::string rule = "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (v.is_number_integer()) {
    const long long i = v.get<long long>();
    if (i < min || i > max) fail(key, rule);
    return i;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && d >= static_cast<double>(min) && d <= static_cast<double>(max)) {
      return static_cast<long long>(d);
    }
  }
  fail(key, rule);
}

bool ConfigReader::boolean(const std::string& key, bool fallback) {
  known_.insert(key);
  if (!json_->contains(key)) return fallback;
  const Json& v = json_->at(key);
  if (!v.is_boolean()) fail(key, "must be true or false, not " + type_name(v));
  return v.get<bool>();
}

std::string ConfigReader::string(const std::string& key, const std::string& fallback) {
  known_.insert(key);
  if (!json_->contains(key)) return fallback;
  const Json& v = json_->at(key);
  if (!v.is_string()) fail(key, "must be a string, not " + type_name(v));
  return v.get<std::string>();
}

std::string ConfigReader::require_string(const std::string& key) {
  known_.insert(key);
  if (!json_->contains(key)) fail(key, "required string is missing");
  return string(key, "");
}

std::string ConfigReader::choice(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& valid) {
  const std::string s = string(key, fallback);
  if (std::find(valid.begin(), valid.end(), s) != valid.end()) return s;
  std::string names;
  for (const auto& v : valid) names += (names.empty() ? "" : ", ") + v;
  fail(key, "unknown choice; valid: " + names);
}

ConfigReader ConfigReader::object(const std::string& key) {
  known_.insert(key);
  if (!json_->contains(key)) fail(key, "required object is missing");
  return ConfigReader(json_->at(key), path_of(key));
}

std::optional<ConfigReader> ConfigReader::optional_object(const std::string& key) {
  known_.insert(key);
  if (!json_->contains(key)) return std::nullopt;
  return ConfigReader(json_->at(key), path_of(key));
}

const Json* ConfigReader::raw(const std::string& key) {
  known_.insert(key);
  return json_->contains(key) ? &json_->at(key) : nullptr;
}

void ConfigReader::finish() const {
  for (auto it = json_->begin(); it != json_->end(); ++it) {
    if (known_.count(it.key())) continue;
    std::string hint;
    std::size_t best = 3;  // suggest only close matches
    for (const auto& k : known_) {
      const std::size_t d = edit_distance(it.key(), k);
      if (d < best) {
        best = d;
        hint = "; did you mean \"" + k + "\"?";
      }
    }
    const std::string p = path_of(it.key());
    throw ConfigError(p, p + ": unknown key" + hint + " (valid keys: " + join(known_) + ")");
  }
}

Json parse_json_text(const std::string& text, const std::string& origin) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range 406 for a number overflow (1e400)
    // e.what() is "[json.exception.parse_error.101] parse error at line L, column C: ..."
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    throw ConfigError(origin, origin + ": JSON " + what);
  }
}

Json load_json_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file, file + ": cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(file, file + ": read error");
  return parse_json_text(ss.str(), file);
}

namespace {

// True when `s` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF),
// which the JSON reader guarantees for file input and the JSON writer requires.
bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;             // continuation bytes
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the first continuation byte
    if (c < 0x80) {
      n = 0;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return false;
    }
    if (s.size() - i < n + 1) return false;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return false;
    }
    i += n + 1;
  }
  return true;
}

// Bytes outside printable ASCII as \xNN, for a message about input that is not text.
std::string escaped(const std::string& s) {
  std::string o;
  char buf[8];
  for (unsigned char c : s) {
    if (c >= 32 && c < 127) {
      o += static_cast<char>(c);
    } else {
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      o += buf;
    }
  }
  return o;
}

}  // namespace

void apply_override(Json& root, const std::string& assignment) {
  if (!valid_utf8(assignment)) {
    throw ConfigError("--set", "--set " + escaped(assignment) + ": not valid UTF-8 text");
  }
  if (std::any_of(assignment.begin(), assignment.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; })) {
    throw ConfigError("--set", "--set " + escaped(assignment) + ": contains a control character (NUL, newline, tab, ...)");
  }
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set", "--set " + assignment + ": expected KEY=VALUE, e.g. --set launch.angle_deg=30");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  Json value;
  try {
    value = Json::parse(text);
  } catch (const Json::parse_error&) {
    value = text;  // plain string, e.g. --set gravity=moon
  } catch (const Json::out_of_range&) {  // 1e999
    throw ConfigError(key, "--set " + assignment + ": number out of range (must be a finite number)");
  }
  Json* node = &root;
  std::string walked;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string seg = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (seg.empty()) {
      throw ConfigError("--set", "--set " + assignment + ": empty path segment in \"" + key + "\"");
    }
    const std::string parent = walked.empty() ? std::string("(top level)") : walked;
    walked += (walked.empty() ? "" : ".") + seg;
    if (!node->is_object()) {
      throw ConfigError(walked, "--set " + key + ": \"" + parent + "\" is not an object, cannot set \"" +
                                    seg + "\"");
    }
    if (dot == std::string::npos) {
      (*node)[seg] = value;
      return;
    }
    node = &(*node)[seg];
    if (node->is_null()) *node = Json::object();
    start = dot + 1;
  }
}

void apply_unset(Json& root, const std::string& key) {
  if (!valid_utf8(key) ||
      std::any_of(key.begin(), key.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; })) {
    throw ConfigError("--unset", "--unset " + escaped(key) + ": not a key (control character or invalid UTF-8)");
  }
  if (key.empty() || key.find('=') != std::string::npos) {
    throw ConfigError("--unset", "--unset " + key + ": expected a KEY without a value, e.g. --unset launch.froude");
  }
  Json* node = &root;
  std::string walked;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string seg = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const std::string parent = walked.empty() ? std::string("the top level") : "\"" + walked + "\"";
    walked += (walked.empty() ? "" : ".") + seg;
    if (seg.empty()) throw ConfigError("--unset", "--unset " + key + ": empty path segment");
    if (!node->is_object() || !node->contains(seg)) {
      std::set<std::string> there;
      if (node->is_object()) {
        for (auto it = node->begin(); it != node->end(); ++it) there.insert(it.key());
      }
      throw ConfigError(walked, "--unset " + key + ": " + parent + " has no key \"" + seg + "\"" +
                                    (there.empty() ? std::string() : " (keys there: " + join(there) + ")"));
    }
    if (dot == std::string::npos) {
      node->erase(seg);
      return;
    }
    node = &(*node)[seg];
    start = dot + 1;
  }
}

double read_gravity(const Json& value, const std::string& path) {
  if (value.is_string()) {
    if (const auto g = gravity_preset(value.get<std::string>())) return *g;
    throw ConfigError(path, path + " = " + json_brief(value) + ": unknown gravity preset; valid: " +
                                gravity_preset_names() + ", or a number [m/s^2]");
  }
  return ConfigReader::check_number(value, path, Range::open(0.0, 1e3, "m/s^2"));
}

}  // namespace drft
