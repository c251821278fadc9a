#include "drft/dem/contact_law.hpp"

#include <cmath>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft::dem {

namespace {

const std::vector<std::string> kNormalNames = {"hertz_material", "hooke"};
const std::vector<std::string> kDampingNames = {"tsuji", "tsuji_legacy", "coeff_restitution",
                                                "viscoelastic", "none"};
const std::vector<std::string> kTangentialNames = {"mindlin", "linear_history", "none"};
const std::vector<std::string> kRollingNames = {"none", "sds"};

NormalModel parse_normal(const std::string& s) {
  return s == "hooke" ? NormalModel::Hooke : NormalModel::HertzMaterial;
}
DampingModel parse_damping(const std::string& s) {
  if (s == "tsuji") return DampingModel::Tsuji;
  if (s == "tsuji_legacy") return DampingModel::TsujiLegacy;
  if (s == "coeff_restitution") return DampingModel::CoeffRestitution;
  if (s == "viscoelastic") return DampingModel::Viscoelastic;
  return DampingModel::None;
}
TangentialModel parse_tangential(const std::string& s) {
  if (s == "mindlin") return TangentialModel::Mindlin;
  if (s == "linear_history") return TangentialModel::LinearHistory;
  return TangentialModel::None;
}
RollingModel parse_rolling(const std::string& s) {
  return s == "sds" ? RollingModel::Sds : RollingModel::None;
}

bool uses_restitution(DampingModel d) {
  return d == DampingModel::Tsuji || d == DampingModel::TsujiLegacy ||
         d == DampingModel::CoeffRestitution;
}

}  // namespace

std::string to_string(NormalModel m) { return m == NormalModel::Hooke ? "hooke" : "hertz_material"; }
std::string to_string(DampingModel m) {
  switch (m) {
    case DampingModel::None: return "none";
    case DampingModel::Viscoelastic: return "viscoelastic";
    case DampingModel::Tsuji: return "tsuji";
    case DampingModel::TsujiLegacy: return "tsuji_legacy";
    case DampingModel::CoeffRestitution: return "coeff_restitution";
  }
  return "none";
}
std::string to_string(TangentialModel m) {
  switch (m) {
    case TangentialModel::None: return "none";
    case TangentialModel::LinearHistory: return "linear_history";
    case TangentialModel::Mindlin: return "mindlin";
  }
  return "none";
}
std::string to_string(RollingModel m) { return m == RollingModel::Sds ? "sds" : "none"; }

double tsuji_alpha(double e) {
  const double e2 = e * e, e3 = e2 * e, e4 = e3 * e, e5 = e4 * e, e6 = e5 * e;
  return 1.2728 - 4.2783 * e + 11.087 * e2 - 22.348 * e3 + 27.467 * e4 - 18.022 * e5 + 4.8218 * e6;
}

ContactParams read_contact_params(ConfigReader& r) {
  ContactParams p;
  p.normal = parse_normal(r.choice("normal", "hertz_material", kNormalNames));
  p.damping = parse_damping(r.choice("damping", "tsuji", kDampingNames));
  p.tangential = parse_tangential(r.choice("tangential", "mindlin", kTangentialNames));
  p.rolling = parse_rolling(r.choice("rolling", "none", kRollingNames));
  p.youngs_modulus_pa = r.number("youngs_modulus_pa", p.youngs_modulus_pa, Range::positive("Pa"));
  p.poisson_ratio = r.number("poisson_ratio", p.poisson_ratio, {0.0, 0.5, false, true, ""});
  if (p.normal == NormalModel::Hooke) {
    p.hooke_stiffness_npm = r.require_number("hooke_stiffness_npm", Range::positive("N/m"));
  } else if (r.has("hooke_stiffness_npm")) {
    r.fail("hooke_stiffness_npm", "only used with normal = \"hooke\"");
  }
  if (uses_restitution(p.damping)) {
    p.restitution = r.number("restitution", p.restitution, Range::open_closed(0.0, 1.0));
  } else if (r.has("restitution")) {
    r.fail("restitution", "only used with damping tsuji, tsuji_legacy or coeff_restitution");
  }
  if (p.damping == DampingModel::Viscoelastic) {
    p.viscoelastic_damping = r.require_number("viscoelastic_damping", Range::non_negative("1/(m s)"));
  } else if (r.has("viscoelastic_damping")) {
    r.fail("viscoelastic_damping", "only used with damping = \"viscoelastic\"");
  }
  const Json* kt = r.raw("tangential_stiffness");
  if (kt != nullptr && !kt->is_null()) {
    p.tangential_stiffness = ConfigReader::check_number(
        *kt, r.path_of("tangential_stiffness"),
        Range::positive(p.tangential == TangentialModel::Mindlin ? "Pa" : "N/m"));
  }
  if (p.tangential == TangentialModel::LinearHistory && p.tangential_stiffness < 0.0) {
    r.fail("tangential_stiffness", "required for tangential = \"linear_history\" [N/m]");
  }
  p.tangential_damping_ratio =
      r.number("tangential_damping_ratio", p.tangential_damping_ratio, Range::non_negative());
  p.friction = r.number("friction", p.friction, Range::non_negative());
  if (p.rolling == RollingModel::Sds) {
    p.rolling_stiffness_npm = r.require_number("rolling_stiffness_npm", Range::non_negative("N/m"));
    p.rolling_damping_nspm = r.number("rolling_damping_nspm", 0.0, Range::non_negative("N s/m"));
    p.rolling_friction = r.require_number("rolling_friction", Range::non_negative());
  } else {
    for (const char* k : {"rolling_stiffness_npm", "rolling_damping_nspm", "rolling_friction"}) {
      if (r.has(k)) r.fail(k, "only used with rolling = \"sds\"");
    }
  }
  p.limit_damping = r.boolean("limit_damping", false);
  r.finish();
  return p;
}

nlohmann::json to_json(const ContactParams& p) {
  nlohmann::json j = {{"normal", to_string(p.normal)},
                      {"damping", to_string(p.damping)},
                      {"tangential", to_string(p.tangential)},
                      {"rolling", to_string(p.rolling)},
                      {"youngs_modulus_pa", p.youngs_modulus_pa},
                      {"poisson_ratio", p.poisson_ratio},
                      {"friction", p.friction},
                      {"tangential_damping_ratio", p.tangential_damping_ratio},
                      {"limit_damping", p.limit_damping}};
  if (p.normal == NormalModel::Hooke) j["hooke_stiffness_npm"] = p.hooke_stiffness_npm;
  if (uses_restitution(p.damping)) j["restitution"] = p.restitution;
  if (p.damping == DampingModel::Viscoelastic) j["viscoelastic_damping"] = p.viscoelastic_damping;
  j["tangential_stiffness"] = p.tangential_stiffness < 0.0 ? nlohmann::json(nullptr)
                                                           : nlohmann::json(p.tangential_stiffness);
  if (p.rolling == RollingModel::Sds) {
    j["rolling_stiffness_npm"] = p.rolling_stiffness_npm;
    j["rolling_damping_nspm"] = p.rolling_damping_nspm;
    j["rolling_friction"] = p.rolling_friction;
  }
  return j;
}

ContactLaw make_contact_law(const ContactParams& p) {
  auto bad = [](const std::string& what) { throw ConfigError("contact", "contact: " + what); };
  if (!(p.youngs_modulus_pa > 0.0)) bad("youngs_modulus_pa must be > 0 [Pa]");
  if (!(p.poisson_ratio >= 0.0 && p.poisson_ratio < 0.5)) bad("poisson_ratio must be in [0, 0.5)");
  if (!(p.friction >= 0.0)) bad("friction must be >= 0");
  if (uses_restitution(p.damping) && !(p.restitution > 0.0 && p.restitution <= 1.0)) {
    bad("restitution must be in (0, 1]");
  }
  if (p.normal == NormalModel::Hooke && !(p.hooke_stiffness_npm > 0.0)) {
    bad("hooke_stiffness_npm must be > 0 [N/m]");
  }
  if (p.tangential == TangentialModel::LinearHistory && !(p.tangential_stiffness > 0.0)) {
    bad("tangential_stiffness must be > 0 [N/m] for linear_history");
  }
  ContactLaw law;
  law.params = p;
  const double E = p.youngs_modulus_pa, nu = p.poisson_ratio;
  law.e_eff_pa = E / (2.0 * (1.0 - nu * nu));
  law.g_eff_pa = E / (4.0 * (2.0 - nu) * (1.0 + nu));
  law.normal_coef = p.normal == NormalModel::Hooke ? p.hooke_stiffness_npm : 4.0 / 3.0 * law.e_eff_pa;
  switch (p.damping) {
    case DampingModel::None: law.damp_coef = 0.0; break;
    case DampingModel::Viscoelastic: law.damp_coef = p.viscoelastic_damping; break;
    case DampingModel::TsujiLegacy: law.damp_coef = tsuji_alpha(p.restitution); break;
    case DampingModel::Tsuji: law.damp_coef = std::sqrt(2.0) * tsuji_alpha(p.restitution); break;
    case DampingModel::CoeffRestitution: {
      const double l = std::log(p.restitution);
      const double base = -l / std::sqrt(kPi * kPi + l * l);
      law.damp_coef = p.normal == NormalModel::Hooke ? 2.0 * base : std::sqrt(5.0) * base;
      break;
    }
  }
  if (p.tangential == TangentialModel::Mindlin) {
    law.tangential_coef = p.tangential_stiffness > 0.0 ? p.tangential_stiffness : 8.0 * law.g_eff_pa;
  } else if (p.tangential == TangentialModel::LinearHistory) {
    law.tangential_coef = p.tangential_stiffness;
  }
  return law;
}

}  // namespace drft::dem
