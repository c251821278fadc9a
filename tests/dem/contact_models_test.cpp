// The contact sub-model registry (contact_models.hpp): one row per model, unknown names always an
// error naming the JSON path and the accepted names, keys of other models refused, and the
// constants the kernel uses taken from the row. Also the DEM work bounds (work_bounds.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "drft/common/config_reader.hpp"
#include "drft/common/error.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/contact_models.hpp"
#include "drft/dem/particles.hpp"
#include "drft/dem/work_bounds.hpp"

namespace drft::dem {
namespace {

std::string contact_error(const nlohmann::json& contact) {
  try {
    ConfigReader r(contact, "contact");
    (void)read_contact_params(r);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

template <class Id>
void expect_table_is_complete(const std::vector<SubModel<Id>>& table, int enum_count) {
  std::set<std::string> names;
  std::set<int> ids;
  for (const auto& m : table) {
    names.insert(m.name);
    ids.insert(static_cast<int>(m.id));
    EXPECT_EQ(&find_model(table, m.name, "contact.x"), &m);
    EXPECT_EQ(&model_of(table, m.id), &m);
    EXPECT_EQ(to_string(m.id), m.name);
  }
  EXPECT_EQ(names.size(), table.size());
  EXPECT_EQ(static_cast<int>(ids.size()), enum_count);  // every enum value has exactly one row
}

TEST(ContactModels, EveryEnumValueHasOneRowAndOneName) {
  expect_table_is_complete(normal_models(), 2);
  expect_table_is_complete(damping_models(), 5);
  expect_table_is_complete(tangential_models(), 3);
  expect_table_is_complete(rolling_models(), 2);
}

TEST(ContactModels, UnknownNamesNameThePathAndTheAcceptedNames) {
  EXPECT_EQ(contact_error({{"damping", "tsuij"}}),
            "contact.damping = \"tsuij\": unknown choice; valid: tsuji, tsuji_legacy, coeff_restitution, "
            "viscoelastic, none");
  EXPECT_EQ(contact_error({{"normal", "hertz"}}),
            "contact.normal = \"hertz\": unknown choice; valid: hertz_material, hooke");
  EXPECT_EQ(contact_error({{"tangential", ""}}),
            "contact.tangential = \"\": unknown choice; valid: mindlin, linear_history, none");
  EXPECT_EQ(contact_error({{"rolling", "SDS"}}), "contact.rolling = \"SDS\": unknown choice; valid: none, sds");
  EXPECT_NE(contact_error({{"rolling", 3}}).find("must be a string"), std::string::npos);
}

TEST(ContactModels, KeysOfAnotherModelAreRefused) {
  EXPECT_NE(contact_error({{"hooke_stiffness_npm", 1e5}}).find("only used with normal hooke"), std::string::npos);
  EXPECT_NE(contact_error({{"damping", "none"}, {"restitution", 0.5}})
                .find("only used with damping tsuji, tsuji_legacy or coeff_restitution"),
            std::string::npos);
  EXPECT_NE(contact_error({{"tangential", "none"}, {"tangential_stiffness", 1e6}})
                .find("only used with tangential mindlin or linear_history"),
            std::string::npos);
  // null stands for "derive from E and nu" (the resolved form echoes it): accepted with any model
  EXPECT_EQ(contact_error({{"tangential", "none"}, {"tangential_stiffness", nullptr}}), "");
  EXPECT_NE(contact_error({{"rolling_damping_nspm", 1.0}}).find("only used with rolling sds"), std::string::npos);
}

TEST(ContactModels, ResolvedContactReadsBackToTheSameParameters) {
  for (const char* damping : {"tsuji", "tsuji_legacy", "coeff_restitution", "none"}) {
    nlohmann::json c = {{"damping", damping}, {"tangential", "none"}, {"rolling", "none"}};
    ConfigReader r(c, "contact");
    const ContactParams p = read_contact_params(r);
    const nlohmann::json j = to_json(p);
    ConfigReader r2(j, "contact");
    EXPECT_EQ(to_json(read_contact_params(r2)), j) << damping;
  }
}

TEST(ContactModels, KernelConstantsComeFromTheRows) {
  ContactParams p;
  p.restitution = 0.5;
  p.damping = DampingModel::TsujiLegacy;
  const double legacy = make_contact_law(p).damp_coef;
  p.damping = DampingModel::Tsuji;
  EXPECT_NEAR(make_contact_law(p).damp_coef, std::sqrt(2.0) * legacy, 1e-15);
  EXPECT_DOUBLE_EQ(legacy, tsuji_alpha(0.5));
  p.normal = NormalModel::Hooke;
  p.hooke_stiffness_npm = 1234.0;
  EXPECT_DOUBLE_EQ(make_contact_law(p).normal_coef, 1234.0);
  p.tangential = TangentialModel::None;
  EXPECT_DOUBLE_EQ(make_contact_law(p).tangential_coef, 0.0);
}

TEST(ContactModels, OtherParsersNeverFallBackToADefault) {
  EXPECT_THROW(parse_mass_model("cube"), ConfigError);
  EXPECT_EQ(parse_mass_model("sphere"), MassModel::Sphere);
  EXPECT_THROW(parse_import_format("xyz"), ConfigError);
  EXPECT_EQ(parse_import_format("auto"), ImportFormat::Auto);
}

std::string work_error(const DemWork& w, const DemLimits& l = {}) {
  try {
    check_dem_work(w, l);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DemBounds, StepsRowsAndFramesAreBoundedWithTheirKeys) {
  DemWork w{"outcome.t_max_scaled 100 (2.7 s)", 2.7, 1e-6, 10, 0.0};
  EXPECT_EQ(work_error(w), "");
  DemLimits l;
  l.max_steps = 1e6;
  EXPECT_EQ(work_error(w, l),
            "time.dt_s = 1e-06: 2.7e+06 steps over outcome.t_max_scaled 100 (2.7 s); at most 1e+06 (raise "
            "time.max_steps, take a larger time.dt_s or a shorter run)");
  w.sample_every_steps = 1;
  DemLimits rows;
  rows.max_rows = 1e6;
  EXPECT_NE(work_error(w, rows).find("output.sample_every_steps = 1: 2.7e+06 trajectory rows"), std::string::npos);
  w.sample_every_steps = 10;
  w.frame_every_s = 1e-7;
  EXPECT_NE(work_error(w).find("output.frame_every_s = 1e-07: 2.7e+07 frames"), std::string::npos);
  w.frame_every_s = 0.0;
  w.dt_s = 0.0;  // never a silent pass: an infinite count is refused
  EXPECT_NE(work_error(w).find("inf steps"), std::string::npos);
}

TEST(DemBounds, DepositStepFollowsTheGivenOrTheContactTime) {
  DepositSpec d;
  d.dt_s = 2e-6;
  EXPECT_EQ(deposit_time_step_s(d, make_contact_law(ContactParams{})), 2e-6);
  d.dt_s = 0.0;
  const double dt = deposit_time_step_s(d, make_contact_law(ContactParams{}));
  EXPECT_GT(dt, 1e-8);
  EXPECT_LT(dt, 1e-3);
}

}  // namespace
}  // namespace drft::dem
