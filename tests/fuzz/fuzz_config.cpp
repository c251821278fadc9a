// libFuzzer target: JSON config text -> every config reader (drft run, drft map, drft dem
// bed|impact|intrude). The only exception a reader may throw is ConfigError; anything else
// (another exception, a crash, a sanitizer report, a hang) is a finding.
//
// Input: an optional first line "--set KEY=VALUE" applied as an override, then the JSON text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/dem/dem_config.hpp"
#include "drft/solver/impact_config.hpp"
#include "drft/solver/map_spec.hpp"

namespace {

template <class F>
void expect_config_error_only(F&& f) {
  try {
    f();
  } catch (const drft::ConfigError& e) {
    // A config error must say what is wrong: never an empty message.
    if (std::string(e.what()).empty()) __builtin_trap();
  }
}

const std::string kConfigDir = DRFT_FUZZ_CONFIG_DIR;  // data/configs: relative medium / bed paths resolve

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::string override_line;
  if (text.rfind("--set ", 0) == 0) {
    const std::size_t nl = text.find('\n');
    override_line = text.substr(6, nl == std::string::npos ? std::string::npos : nl - 6);
    text = nl == std::string::npos ? std::string() : text.substr(nl + 1);
  }
  drft::Json root;
  try {
    root = drft::parse_json_text(text, "fuzz.json");
    if (!override_line.empty()) drft::apply_override(root, override_line);
  } catch (const drft::ConfigError&) {
    return 0;
  }
  expect_config_error_only([&] { (void)drft::read_impact_config(root, kConfigDir); });
  expect_config_error_only([&] { (void)drft::read_map_config(root, kConfigDir, false); });
  expect_config_error_only([&] { (void)drft::dem::read_bed_job(root, kConfigDir); });
  expect_config_error_only([&] { (void)drft::dem::read_impact_job(root, kConfigDir); });
  expect_config_error_only([&] { (void)drft::dem::read_intrude_job(root, kConfigDir); });
  return 0;
}
