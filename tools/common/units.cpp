#include "drft/common/units.hpp"

namespace drft {

std::optional<double> gravity_preset(const std::string& name) {
  for (const auto& p : kGravityPresets) {
    if (name == p.name) return p.g_mps2;
  }
  return std::nullopt;
}

std::string gravity_name(double g_mps2) {
  for (const auto& p : kGravityPresets) {
    if (g_mps2 == p.g_mps2) return p.name;
  }
  return "";
}

std::string gravity_preset_names() {
  std::string out;
  for (const auto& p : kGravityPresets) {
    if (!out.empty()) out += ", ";
    out += p.name;
  }
  return out;
}

}  // namespace drft
