// Error types shared by every part of drft.
//
// ConfigError  bad user input (JSON path, value, rule)         -> exit status 2
// SolverError  a single run failed at run time (CVODE flag...)  -> exit status 3
// NumericsError a numerical routine failed (GSL, fit, ...)      -> exit status 3
#pragma once

#include <stdexcept>
#include <string>

namespace drft {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 2;    // bad usage or bad configuration
inline constexpr int kExitRuntime = 3;  // runtime failure of a single run

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A configuration problem. `path` is the JSON path ("launch.angle_deg") or a
// file name; what() is the full one-line message "path = value: rule".
class ConfigError : public Error {
 public:
  ConfigError(std::string path, const std::string& message)
      : Error(message), path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

class SolverError : public Error {
 public:
  using Error::Error;
};

class NumericsError : public Error {
 public:
  using Error::Error;
};

}  // namespace drft
