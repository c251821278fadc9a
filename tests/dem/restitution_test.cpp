// Head-on restitution of the Tsuji damping conventions (LAMMPS unittest
// `collision_restitution`: -(v1' - v2') / (v1 - v2) = e, momentum conserved).
#include <gtest/gtest.h>

#include <cstdio>

#include "dem_test_util.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {
namespace {

using testing::head_on;
using testing::run_until_separated;

double measured_restitution(DampingModel model, double e, double* momentum_error = nullptr) {
  const ContactParams params = testing::frictionless(model, e);
  const ContactLaw law = make_contact_law(params);
  const double v = 1.0;
  Particles probe = make_particles({0.0}, {0.0}, {testing::kRadius}, MassModel::Disc, testing::kRho, 0.5);
  const double tc = shortest_contact_time_s(law, probe, v);
  Simulation s = head_on(params, v, tc / 200.0);
  run_until_separated(s);
  const auto& g = s.grains();
  if (momentum_error != nullptr) {
    *momentum_error = std::fabs(g.mass_kg[0] * g.vx_mps[0] + g.mass_kg[1] * g.vx_mps[1]) /
                      (g.mass_kg[0] * 0.5 * v);
  }
  return -(g.vx_mps[0] - g.vx_mps[1]) / v;
}

class TsujiRestitution : public ::testing::TestWithParam<double> {};

TEST_P(TsujiRestitution, DefaultConventionGivesRequestedRestitutionWithin2Percent) {
  const double e = GetParam();
  double dp = 0.0;
  const double measured = measured_restitution(DampingModel::Tsuji, e, &dp);
  std::printf("tsuji requested e = %.2f measured e = %.4f\n", e, measured);
  EXPECT_NEAR(measured, e, 0.02 * e);
  EXPECT_LT(dp, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Restitution, TsujiRestitution, ::testing::Values(0.3, 0.5, 0.8));

TEST(TsujiRestitution, LegacyConventionIsLessDissipative) {
  // Without the sqrt(2) the damping is weaker, so the measured e is higher than requested.
  for (double e : {0.3, 0.5, 0.8}) {
    const double legacy = measured_restitution(DampingModel::TsujiLegacy, e);
    std::printf("tsuji_legacy requested e = %.2f measured e = %.4f\n", e, legacy);
    EXPECT_GT(legacy, e * 1.02);
  }
}

TEST(CoeffRestitution, HertzVariantGivesRequestedRestitution) {
  for (double e : {0.3, 0.5, 0.8}) {
    const double m = measured_restitution(DampingModel::CoeffRestitution, e);
    std::printf("coeff_restitution requested e = %.2f measured e = %.4f\n", e, m);
    EXPECT_NEAR(m, e, 0.05 * e);
  }
}

TEST(TsujiRestitution, NoDampingIsElastic) {
  EXPECT_NEAR(measured_restitution(DampingModel::None, 1.0), 1.0, 1e-4);
}

}  // namespace
}  // namespace drft::dem
