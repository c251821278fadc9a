// The LAMMPS script writer: one pair_coeff line per contact-law option, the wall modulus
// correction of the 2021 release, and an error for every option with no LAMMPS equivalent.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "drft/common/error.hpp"
#include "drft/dem/lammps_script.hpp"

namespace drft::dem {
namespace {

ContactParams base() {
  ContactParams p;
  p.youngs_modulus_pa = 1e7;
  p.poisson_ratio = 0.25;
  p.restitution = 0.5;
  p.friction = 0.4;
  return p;
}

// The restitution LAMMPS is given in "... damping tsuji" lines: the number after the modulus.
double written_restitution(const std::string& line) {
  const auto first = line.find(' ');
  return std::stod(line.substr(line.find(' ', first + 1) + 1));
}

std::string path_of_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.path();
  }
  return "(no error)";
}

TEST(LammpsScript, TsujiOnThe2026ReleaseIsWrittenAsIs) {
  EXPECT_EQ(lammps_pair_model(base(), LammpsRelease::Granular2026),
            "hertz/material 10000000 0.5 0.25 damping tsuji tangential mindlin NULL 1 0.40000000000000002");
}

TEST(LammpsScript, TsujiLegacyOnThe2021ReleaseIsWrittenAsIs) {
  ContactParams p = base();
  p.damping = DampingModel::TsujiLegacy;
  EXPECT_EQ(lammps_pair_model(p, LammpsRelease::Stable2021),
            "hertz/material 10000000 0.5 0.25 damping tsuji tangential mindlin NULL 1 0.40000000000000002");
}

TEST(LammpsScript, TsujiOnThe2021ReleaseGetsTheRestitutionWithTheSqrt2Coefficient) {
  const std::string line = lammps_pair_model(base(), LammpsRelease::Stable2021);
  const double e = written_restitution(line);
  EXPECT_LT(e, 0.5);
  EXPECT_NEAR(tsuji_alpha(e), std::sqrt(2.0) * tsuji_alpha(0.5), 1e-14);
  EXPECT_NE(line.find(" damping tsuji tangential mindlin NULL 1 "), std::string::npos) << line;
}

TEST(LammpsScript, TsujiLegacyOnThe2026ReleaseDividesTheCoefficientBySqrt2) {
  ContactParams p = base();
  p.damping = DampingModel::TsujiLegacy;
  const double e = written_restitution(lammps_pair_model(p, LammpsRelease::Granular2026));
  EXPECT_NEAR(std::sqrt(2.0) * tsuji_alpha(e), tsuji_alpha(0.5), 1e-14);
}

TEST(LammpsScript, CoeffRestitutionBecomesTsujiWithTheSameCoefficient) {
  ContactParams p = base();
  p.damping = DampingModel::CoeffRestitution;
  const double e = written_restitution(lammps_pair_model(p, LammpsRelease::Stable2021));
  EXPECT_NEAR(tsuji_alpha(e), make_contact_law(p).damp_coef, 1e-14);
}

TEST(LammpsScript, ViscoelasticAndNoDamping) {
  ContactParams p = base();
  p.damping = DampingModel::Viscoelastic;
  p.viscoelastic_damping = 123.5;
  EXPECT_EQ(lammps_pair_model(p, LammpsRelease::Stable2021),
            "hertz/material 10000000 123.5 0.25 damping viscoelastic tangential mindlin NULL 1 0.40000000000000002");
  p.damping = DampingModel::None;
  EXPECT_EQ(lammps_pair_model(p, LammpsRelease::Stable2021),
            "hertz/material 10000000 0 0.25 damping viscoelastic tangential mindlin NULL 1 0.40000000000000002");
}

TEST(LammpsScript, HookeLinearHistoryRollingAndLimitDamping) {
  ContactParams p = base();
  p.normal = NormalModel::Hooke;
  p.hooke_stiffness_npm = 2000;
  p.damping = DampingModel::TsujiLegacy;
  p.tangential = TangentialModel::LinearHistory;
  p.tangential_stiffness = 1500;
  p.tangential_damping_ratio = 0.5;
  p.rolling = RollingModel::Sds;
  p.rolling_stiffness_npm = 100;
  p.rolling_damping_nspm = 0.25;
  p.rolling_friction = 0.125;
  p.limit_damping = true;
  EXPECT_EQ(lammps_pair_model(p, LammpsRelease::Stable2021),
            "hooke 2000 0.5 damping tsuji tangential linear_history 1500 0.5 0.40000000000000002 rolling sds 100 "
            "0.25 0.125 limit_damping");
}

TEST(LammpsScript, NoTangentialForceIsLinearNoHistoryWithZeroCoefficients) {
  ContactParams p = base();
  p.damping = DampingModel::TsujiLegacy;
  p.tangential = TangentialModel::None;
  EXPECT_EQ(lammps_pair_model(p, LammpsRelease::Stable2021),
            "hertz/material 10000000 0.5 0.25 damping tsuji tangential linear_nohistory 0 0");
}

TEST(LammpsScript, MindlinWithAGivenStiffness) {
  ContactParams p = base();
  p.damping = DampingModel::TsujiLegacy;
  p.tangential_stiffness = 3e6;
  EXPECT_EQ(lammps_pair_model(p, LammpsRelease::Stable2021),
            "hertz/material 10000000 0.5 0.25 damping tsuji tangential mindlin 3000000 1 0.40000000000000002");
}

TEST(LammpsScript, WallsOfThe2021ReleaseGetACorrectedModulusAndAnExplicitShearStiffness) {
  ContactParams p = base();
  p.damping = DampingModel::TsujiLegacy;
  const double kt = 8.0 * make_contact_law(p).g_eff_pa;
  EXPECT_EQ(lammps_wall_model(p, LammpsRelease::Stable2021),
            "hertz/material 8000000 0.5 0.25 damping tsuji tangential mindlin " + lammps_number(kt) +
                " 1 0.40000000000000002");
  EXPECT_EQ(lammps_wall_model(p, LammpsRelease::Granular2026), lammps_pair_model(p, LammpsRelease::Granular2026));
}

TEST(LammpsScript, RestitutionBeyondTheRangeOfLammpsTsujiIsAnError) {
  ContactParams p = base();
  p.restitution = 0.05;  // sqrt(2) alpha(0.05) > alpha(0): no LAMMPS 2021 restitution gives it
  EXPECT_EQ(path_of_error([&] { lammps_pair_model(p, LammpsRelease::Stable2021); }), "contact.restitution");
  EXPECT_NO_THROW(lammps_pair_model(p, LammpsRelease::Granular2026));
}

TEST(LammpsScript, InertiaFactorsOtherThanSphereOrDiscAreErrors) {
  EXPECT_EQ(nve_sphere_inertia_option(0.5, "projectile.inertia_factor"), " disc");
  EXPECT_EQ(nve_sphere_inertia_option(0.4, "projectile.inertia_factor"), "");
  EXPECT_EQ(path_of_error([] { nve_sphere_inertia_option(0.45, "projectile.inertia_factor"); }),
            "projectile.inertia_factor");
}

TEST(LammpsScript, ReleaseNames) {
  EXPECT_EQ(parse_lammps_release("2021"), LammpsRelease::Stable2021);
  EXPECT_EQ(parse_lammps_release("2026"), LammpsRelease::Granular2026);
  EXPECT_EQ(path_of_error([] { parse_lammps_release("2023"); }), "--lammps-release");
}

TEST(LammpsScript, TsujiAlphaInverse) {
  for (double e : {0.01, 0.3, 0.5, 0.8, 0.99}) EXPECT_NEAR(restitution_for_tsuji_alpha(tsuji_alpha(e)), e, 1e-13);
  EXPECT_LT(restitution_for_tsuji_alpha(1.3), 0.0);
}

TEST(LammpsScript, SphereDensityReproducesTheMass) {
  const double r = 1.2e-3, m = 2500 * M_PI * r * r * 2.4e-3;  // a slab grain
  EXPECT_NEAR(4.0 / 3.0 * M_PI * r * r * r * lammps_sphere_density(m, r), m, 1e-18);
}

}  // namespace
}  // namespace drft::dem
