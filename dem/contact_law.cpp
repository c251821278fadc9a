#include "drft/dem/contact_law.hpp"

#include <cmath>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/contact_models.hpp"

namespace drft::dem {

namespace {

bool uses_restitution(DampingModel d) {
  return d == DampingModel::Tsuji || d == DampingModel::TsujiLegacy ||
         d == DampingModel::CoeffRestitution;
}

}  // namespace

std::string to_string(NormalModel m) { return model_of(normal_models(), m).name; }
std::string to_string(DampingModel m) { return model_of(damping_models(), m).name; }
std::string to_string(TangentialModel m) { return model_of(tangential_models(), m).name; }
std::string to_string(RollingModel m) { return model_of(rolling_models(), m).name; }

double tsuji_alpha(double e) {
  const double e2 = e * e, e3 = e2 * e, e4 = e3 * e, e5 = e4 * e, e6 = e5 * e;
  return 1.2728 - 4.2783 * e + 11.087 * e2 - 22.348 * e3 + 27.467 * e4 - 18.022 * e5 + 4.8218 * e6;
}

ContactParams read_contact_params(ConfigReader& r) {
  ContactParams p;
  p.normal = read_model(r, "normal", "hertz_material", normal_models(), p).id;
  p.damping = read_model(r, "damping", "tsuji", damping_models(), p).id;
  p.tangential = read_model(r, "tangential", "mindlin", tangential_models(), p).id;
  p.rolling = read_model(r, "rolling", "none", rolling_models(), p).id;
  p.youngs_modulus_pa = r.number("youngs_modulus_pa", p.youngs_modulus_pa, Range::positive("Pa"));
  p.poisson_ratio = r.number("poisson_ratio", p.poisson_ratio, {0.0, 0.5, false, true, ""});
  p.tangential_damping_ratio =
      r.number("tangential_damping_ratio", p.tangential_damping_ratio, Range::non_negative());
  p.friction = r.number("friction", p.friction, Range::non_negative());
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
  auto coef = [&](auto coefficient) { return coefficient != nullptr ? coefficient(p, law) : 0.0; };
  law.normal_coef = coef(model_of(normal_models(), p.normal).coefficient);
  law.damp_coef = coef(model_of(damping_models(), p.damping).coefficient);
  law.tangential_coef = coef(model_of(tangential_models(), p.tangential).coefficient);
  return law;
}

}  // namespace drft::dem
