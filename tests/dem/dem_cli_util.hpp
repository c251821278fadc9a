// Running build/drft from the DEM and calibration CLI tests.
#pragma once

#include <unistd.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace drft_cli_test {

struct CliRun {
  int status;       // exit status (-1 when killed by a signal)
  std::string err;  // everything written to stderr
};

// Run `drft ARGS` with stdout discarded; stderr goes to a per-process file, since
// ctest runs the tests of one executable as parallel processes.
inline CliRun drft(const std::string& args) {
  const std::filesystem::path err =
      std::filesystem::temp_directory_path() / ("drft_cli_test_stderr_" + std::to_string(::getpid()) + ".txt");
  const std::string cmd = std::string(DRFT_BINARY) + " " + args + " > /dev/null 2> " + err.string();
  const int raw = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ss.str()};
}

// Path of a shipped example config.
inline std::string cfg(const char* name) { return std::string(DRFT_SOURCE_DIR) + "/data/configs/" + name; }

}  // namespace drft_cli_test
