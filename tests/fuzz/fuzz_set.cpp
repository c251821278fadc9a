// libFuzzer target: `--set KEY=VALUE` overrides. Each input line is one assignment applied to the
// shipped paper_example.json, then the config is read as `drft run` would. The only exception either
// step may throw is ConfigError with a message; a crash, another exception or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/solver/impact_config.hpp"

namespace {

const std::string kConfigDir = DRFT_FUZZ_CONFIG_DIR;

const drft::Json& base_config() {
  static const drft::Json j = drft::load_json_file(kConfigDir + "/paper_example.json");
  return j;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  drft::Json root = base_config();
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  try {
    int n = 0;
    for (std::string line; std::getline(lines, line) && n < 16; ++n) drft::apply_override(root, line);
    (void)drft::read_impact_config(root, kConfigDir);
  } catch (const drft::ConfigError& e) {
    if (std::string(e.what()).empty()) __builtin_trap();
  }
  return 0;
}
