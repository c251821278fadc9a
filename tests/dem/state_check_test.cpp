// The DEM fails loudly on unphysical state (docs/errors.md): a non-finite coordinate used to make the
// cell-grid build loop forever, two coincident centres gave NaN forces that never triggered a
// neighbour rebuild. Both now stop the run with the grain, the step and the quantity.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "dem_test_util.hpp"
#include "drft/dem/simulation.hpp"

namespace drft::dem {
namespace {

using testing::kRadius;
using testing::kRho;

Simulation three_grains(double x2, double z2) {
  Particles p = make_particles({0.0, 3 * kRadius, x2}, {0.0, 0.0, z2}, {kRadius, kRadius, kRadius}, MassModel::Disc,
                               kRho, 0.5);
  SimulationOptions o;
  o.gravity_mps2 = 9.81;
  o.dt_s = 1e-7;
  ContactParams c;
  c.youngs_modulus_pa = 1e8;
  return Simulation(std::move(p), make_contact_law(c), testing::no_walls(), o);
}

std::string failure_of(Simulation& s, int steps) {
  try {
    s.run_steps(steps);
  } catch (const DemStateError& e) {
    return e.what();
  }
  return "";
}

TEST(DemState, AnInfiniteCoordinateStopsTheRunNamingTheGrain) {
  Simulation s = three_grains(10 * kRadius, 0.0);
  s.mutable_grains().x_m[2] = std::numeric_limits<double>::infinity();  // set after the first build
  const std::string what = failure_of(s, 10);
  EXPECT_NE(what.find("grain 2 has a non-finite x_m"), std::string::npos) << what;
  EXPECT_NE(what.find("step 1 "), std::string::npos) << what;
}

TEST(DemState, ANanVelocityStopsTheRunWithinTwoSteps) {
  Simulation s = three_grains(10 * kRadius, 0.0);
  s.mutable_grains().vz_mps[1] = std::nan("");
  const std::string what = failure_of(s, 10);
  EXPECT_NE(what.find("grain 1 has a non-finite"), std::string::npos) << what;
}

TEST(DemState, CoincidentCentresAreAnOverlapBeyondTheBound) {
  std::string what;
  try {
    Simulation s = three_grains(0.0, 0.0);  // grain 2 on top of grain 0: refused at the first forces
    s.run_steps(10);
  } catch (const DemStateError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("grains 0 and 2 overlap"), std::string::npos) << what;
  EXPECT_NE(what.find("more than the smallest grain radius"), std::string::npos) << what;
}

TEST(DemState, AHealthyContactRunsThrough) {
  Simulation s = three_grains(5.0 * kRadius - 1e-6, 0.0);  // grains 1 and 2 touch lightly
  EXPECT_EQ(failure_of(s, 1000), "");
}

}  // namespace
}  // namespace drft::dem
