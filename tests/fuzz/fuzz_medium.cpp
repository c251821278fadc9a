// libFuzzer target: medium JSON text -> read_medium (inline object and file path forms),
// then the alpha model is evaluated over the angle range. Only ConfigError may escape the
// reader; an accepted medium must evaluate without crashing.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/solver/medium.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  drft::Json j;
  try {
    j = drft::parse_json_text(text, "medium.json");
  } catch (const drft::ConfigError&) {
    return 0;
  }
  try {
    const drft::Medium m = drft::resolve_medium(j, "medium", "");
    volatile double sink = 0;
    for (int b = -6; b <= 6; ++b) {
      for (int g = -6; g <= 6; ++g) {
        const auto a = m.alpha.eval(b * 0.2617993877991494, g * 0.2617993877991494);
        sink = sink + a.x + a.z;
      }
    }
    (void)m.zeta0();
    (void)drft::medium_to_json(m);
  } catch (const drft::ConfigError&) {
  }
  return 0;
}
