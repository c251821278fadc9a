#include "drft/dem/contact_models.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft::dem {

namespace {

// --- normal ------------------------------------------------------------------
void read_hooke(ConfigReader& r, ContactParams& p) {
  p.hooke_stiffness_npm = r.require_number("hooke_stiffness_npm", Range::positive("N/m"));
}
double hertz_coef(const ContactParams&, const ContactLaw& law) { return 4.0 / 3.0 * law.e_eff_pa; }
double hooke_coef(const ContactParams& p, const ContactLaw&) { return p.hooke_stiffness_npm; }

// --- damping -----------------------------------------------------------------
void read_restitution(ConfigReader& r, ContactParams& p) {
  p.restitution = r.number("restitution", p.restitution, Range::open_closed(0.0, 1.0));
}
void read_viscoelastic(ConfigReader& r, ContactParams& p) {
  p.viscoelastic_damping = r.require_number("viscoelastic_damping", Range::non_negative("1/(m s)"));
}
double viscoelastic_coef(const ContactParams& p, const ContactLaw&) { return p.viscoelastic_damping; }
double tsuji_legacy_coef(const ContactParams& p, const ContactLaw&) { return tsuji_alpha(p.restitution); }
double tsuji_coef(const ContactParams& p, const ContactLaw&) { return std::sqrt(2.0) * tsuji_alpha(p.restitution); }
double coeff_restitution_coef(const ContactParams& p, const ContactLaw&) {
  const double l = std::log(p.restitution);
  const double base = -l / std::sqrt(kPi * kPi + l * l);
  return p.normal == NormalModel::Hooke ? 2.0 * base : std::sqrt(5.0) * base;
}

// --- tangential --------------------------------------------------------------
void read_kt(ConfigReader& r, ContactParams& p, const char* unit) {
  const Json* kt = r.raw("tangential_stiffness");
  if (kt != nullptr && !kt->is_null()) {
    p.tangential_stiffness = ConfigReader::check_number(*kt, r.path_of("tangential_stiffness"), Range::positive(unit));
  }
}
void read_mindlin(ConfigReader& r, ContactParams& p) { read_kt(r, p, "Pa"); }
void read_linear_history(ConfigReader& r, ContactParams& p) {
  read_kt(r, p, "N/m");
  if (!(p.tangential_stiffness > 0.0)) r.fail("tangential_stiffness", "required for tangential = \"linear_history\" [N/m]");
}
double mindlin_coef(const ContactParams& p, const ContactLaw& law) {
  return p.tangential_stiffness > 0.0 ? p.tangential_stiffness : 8.0 * law.g_eff_pa;
}
double linear_history_coef(const ContactParams& p, const ContactLaw&) { return p.tangential_stiffness; }

// --- rolling -----------------------------------------------------------------
void read_sds(ConfigReader& r, ContactParams& p) {
  p.rolling_stiffness_npm = r.require_number("rolling_stiffness_npm", Range::non_negative("N/m"));
  p.rolling_damping_nspm = r.number("rolling_damping_nspm", 0.0, Range::non_negative("N s/m"));
  p.rolling_friction = r.require_number("rolling_friction", Range::non_negative());
}

bool owns(const std::vector<const char*>& keys, const char* key) {
  return std::any_of(keys.begin(), keys.end(), [&](const char* k) { return std::strcmp(k, key) == 0; });
}

template <class Id>
std::string users_of(const std::vector<SubModel<Id>>& table, const char* key) {
  std::vector<std::string> names;
  for (const auto& m : table) {
    if (owns(m.keys, key)) names.emplace_back(m.name);
  }
  std::string s;
  for (std::size_t k = 0; k < names.size(); ++k) {
    s += (k == 0 ? "" : (k + 1 == names.size() ? " or " : ", ")) + names[k];
  }
  return s;
}

}  // namespace

const std::vector<SubModel<NormalModel>>& normal_models() {
  static const std::vector<SubModel<NormalModel>> t = {
      {"hertz_material", NormalModel::HertzMaterial, {}, nullptr, &hertz_coef},
      {"hooke", NormalModel::Hooke, {"hooke_stiffness_npm"}, &read_hooke, &hooke_coef},
  };
  return t;
}

const std::vector<SubModel<DampingModel>>& damping_models() {
  static const std::vector<SubModel<DampingModel>> t = {
      {"tsuji", DampingModel::Tsuji, {"restitution"}, &read_restitution, &tsuji_coef},
      {"tsuji_legacy", DampingModel::TsujiLegacy, {"restitution"}, &read_restitution, &tsuji_legacy_coef},
      {"coeff_restitution", DampingModel::CoeffRestitution, {"restitution"}, &read_restitution,
       &coeff_restitution_coef},
      {"viscoelastic", DampingModel::Viscoelastic, {"viscoelastic_damping"}, &read_viscoelastic, &viscoelastic_coef},
      {"none", DampingModel::None, {}, nullptr, nullptr},
  };
  return t;
}

const std::vector<SubModel<TangentialModel>>& tangential_models() {
  static const std::vector<SubModel<TangentialModel>> t = {
      {"mindlin", TangentialModel::Mindlin, {"tangential_stiffness"}, &read_mindlin, &mindlin_coef},
      {"linear_history", TangentialModel::LinearHistory, {"tangential_stiffness"}, &read_linear_history,
       &linear_history_coef},
      {"none", TangentialModel::None, {}, nullptr, nullptr},
  };
  return t;
}

const std::vector<SubModel<RollingModel>>& rolling_models() {
  static const std::vector<SubModel<RollingModel>> t = {
      {"none", RollingModel::None, {}, nullptr, nullptr},
      {"sds", RollingModel::Sds, {"rolling_stiffness_npm", "rolling_damping_nspm", "rolling_friction"}, &read_sds,
       nullptr},
  };
  return t;
}

template <class Id>
const SubModel<Id>& find_model(const std::vector<SubModel<Id>>& table, const std::string& name,
                               const std::string& path) {
  for (const auto& m : table) {
    if (name == m.name) return m;
  }
  throw ConfigError(path, path + " = \"" + name + "\": unknown choice; valid: " + model_names(table));
}

template <class Id>
const SubModel<Id>& model_of(const std::vector<SubModel<Id>>& table, Id id) {
  for (const auto& m : table) {
    if (m.id == id) return m;
  }
  throw std::logic_error("contact sub-model without a registry row");
}

template <class Id>
const SubModel<Id>& read_model(ConfigReader& r, const std::string& key, const std::string& fallback,
                               const std::vector<SubModel<Id>>& table, ContactParams& p) {
  const std::string name = r.string(key, fallback);
  const SubModel<Id>& m = find_model(table, name, r.path_of(key));
  for (const auto& other : table) {
    for (const char* k : other.keys) {
      if (owns(m.keys, k)) continue;
      const Json* v = r.raw(k);  // null stands for "not given" (a resolved config echoes k_t as null)
      if (v != nullptr && !v->is_null()) {
        r.fail(k, "only used with " + key + " " + users_of(table, k) + " (" + key + " is \"" + name + "\")");
      }
    }
  }
  if (m.read != nullptr) m.read(r, p);
  return m;
}

#define DRFT_SUBMODEL_FAMILY(Id)                                                                              \
  template const SubModel<Id>& find_model(const std::vector<SubModel<Id>>&, const std::string&,               \
                                          const std::string&);                                                \
  template const SubModel<Id>& model_of(const std::vector<SubModel<Id>>&, Id);                                \
  template const SubModel<Id>& read_model(ConfigReader&, const std::string&, const std::string&,              \
                                          const std::vector<SubModel<Id>>&, ContactParams&);
DRFT_SUBMODEL_FAMILY(NormalModel)
DRFT_SUBMODEL_FAMILY(DampingModel)
DRFT_SUBMODEL_FAMILY(TangentialModel)
DRFT_SUBMODEL_FAMILY(RollingModel)
#undef DRFT_SUBMODEL_FAMILY

}  // namespace drft::dem
