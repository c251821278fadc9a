// The LAMMPS bridge end to end: decks exported by drft, run by the installed `lmp` (skipped with a
// message when it is absent), read back and judged by drft's classifier, against drft's own runs.
//
//   TwoGrainStepByStep  one grain dropping onto the floor, hit obliquely by a spinning projectile:
//                       pair, wall, gravity, both fix nve/sphere inertias, mass convention and the
//                       launch state; the projectile state agrees with drft's at every step.
//   BedImpact           a ~300-grain bed, Fr 4 at 45 deg: same outcome,
//                       trajectories within a stated tolerance over the first contact.
//   DataFileRoundTrip   the exported data file imported by drft's bed importer gives the same grains.
//   DiscIntrusion       a disc driven down into the 300-grain bed: the window-averaged grain force on
//                       it agrees with drft's over the first contact; plates and spin are refused.
// DRFT_LAMMPS_KEEP=1 keeps the decks (and drft's trajectory.csv beside them) in the temporary directory.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "drft/common/units.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/dem_output.hpp"
#include "drft/dem/impact.hpp"
#include "drft/dem/lammps_classify.hpp"
#include "drft/dem/lammps_deck.hpp"
#include "drft/dem/lammps_intrude.hpp"
#include "drft/common/error.hpp"

namespace drft::dem {
namespace {

namespace fs = std::filesystem;

bool have_lammps() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

#define SKIP_WITHOUT_LAMMPS()                                                                            \
  if (!have_lammps())                                                                                   \
  GTEST_SKIP() << "lmp not found: install the Debian lammps package (tools/install-deps.sh) to run "     \
                  "the LAMMPS comparison"

fs::path work_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("drft_lammps_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void run_lammps(const fs::path& dir, int ranks) {
  const std::string cmd = "NP=" + std::to_string(ranks) + " " + (dir / "run_all.sh").string() + " > " +
                          (dir / "run_all.out").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "LAMMPS failed, see " << (dir / "run_all.out") << " and log.lammps";
}

ImpactJob job_for(const ContactParams& contact, const ImpactSpec& spec) {
  ImpactJob job;
  job.contact = contact;
  job.impact = spec;
  job.output.sample_every_steps = spec.sample_every_steps;
  job.resolved = nlohmann::json::object();
  return job;
}

// One grain (slab masses, I = 0.5 m r^2) 5 mm above the floor (it does not reach it during the
// comparison: walls are compared separately), no side walls.
Bed one_grain_bed() {
  Bed bed;
  bed.mass_model = MassModel::Slab;
  bed.thickness_m = 2e-3;
  bed.inertia_factor = 0.5;
  bed.walls.has_sides = false;
  bed.walls.floor_z_m = 0.01;
  const double r = 1e-3, z = bed.walls.floor_z_m - r - 5e-3;
  bed.grains.add(0.0, z, r, grain_mass(bed.mass_model, bed.density_kgpm3, r, bed.thickness_m), 0.5);
  bed.surface_z_m = z - r;
  return bed;
}

ImpactSpec oblique_hit() {
  ImpactSpec s;
  s.projectile = {2e-3, 2500.0, 0.4};  // sphere inertia: the projectile's own fix nve/sphere
  s.launch.speed_mps = 1.0;
  s.launch.angle_rad = deg_to_rad(60.0);
  s.launch.height_over_radius = 0.25;
  s.launch.x_m = -2.2e-3;
  s.launch.spin_radps = 30.0;
  s.outcome.t_max_scaled = 1.0;
  s.sample_every_steps = 1;
  return s;
}

struct StepDifference {
  double position_over_radius = 0.0, velocity_over_speed = 0.0, spin_over_speed = 0.0;
  std::size_t steps = 0, contact_steps = 0;
  long first_divergent_step = -1;  // first step with a velocity difference above 1e-9 v0
};

StepDifference compare_step_by_step(const ImpactResult& ours, const std::vector<ProjectileState>& theirs,
                                    double R, double v0) {
  StepDifference d;
  d.steps = std::min(ours.trajectory.size(), theirs.size());
  for (std::size_t k = 0; k < d.steps; ++k) {
    const TrajectorySample& a = ours.trajectory[k];
    const ProjectileState& b = theirs[k];
    EXPECT_NEAR(a.t_s, b.t_s, 1e-12) << "step " << k;
    d.position_over_radius = std::max({d.position_over_radius, std::fabs(a.x_m - b.x_m) / R, std::fabs(a.z_m - b.z_m) / R});
    d.velocity_over_speed =
        std::max({d.velocity_over_speed, std::fabs(a.vx_mps - b.vx_mps) / v0, std::fabs(a.vz_mps - b.vz_mps) / v0});
    d.spin_over_speed = std::max(d.spin_over_speed, std::fabs(a.omega_radps - b.omega_radps) * R / v0);
    if (b.grain_contacts > 0) ++d.contact_steps;
      if (d.first_divergent_step < 0 && d.velocity_over_speed > 1e-9) {
      d.first_divergent_step = static_cast<long>(k);
      std::printf("  first divergent step %zu (t %.9g s, LAMMPS contacts %d): drft v (%.12g, %.12g) w %.12g, LAMMPS v "
                  "(%.12g, %.12g) w %.12g\n",
                  k, a.t_s, b.grain_contacts, a.vx_mps, a.vz_mps, a.omega_radps, b.vx_mps, b.vz_mps, b.omega_radps);
    }
  }
  return d;
}

class TwoGrain : public ::testing::TestWithParam<int> {};

ContactParams two_grain_law(int variant) {
  ContactParams p;
  p.youngs_modulus_pa = 1e7;
  p.poisson_ratio = 0.3;
  p.friction = 0.3;
  if (variant == 1) {  // the other damping and tangential forms, rolling resistance, limit_damping
    p.damping = DampingModel::Viscoelastic;
    p.viscoelastic_damping = 2e3;
    p.tangential = TangentialModel::LinearHistory;
    p.tangential_stiffness = 2e3;
    p.rolling = RollingModel::Sds;
    p.rolling_stiffness_npm = 500;
    p.rolling_damping_nspm = 1e-3;
    p.rolling_friction = 0.05;
    p.limit_damping = true;
  } else if (variant == 2) {
    p.damping = DampingModel::CoeffRestitution;
    p.restitution = 0.7;
  }
  return p;
}

TEST_P(TwoGrain, StepByStepAgreement) {
  SKIP_WITHOUT_LAMMPS();
  const Bed bed = one_grain_bed();
  const ContactParams contact = two_grain_law(GetParam());
  const ImpactSpec spec = oblique_hit();
  const fs::path dir = work_dir("two_grain_" + std::to_string(GetParam()));
  LammpsExportOptions opts;
  opts.duration_s = 3e-3;
  const nlohmann::json m = export_impact_deck(job_for(contact, spec), bed, opts, dir.string());
  run_lammps(dir, GetParam() == 0 ? 2 : 1);  // variant 0 on two MPI ranks
  const std::vector<ProjectileState> theirs = read_lammps_projectile_dump((dir / "projectile.dump").string(), m);
  const ImpactResult ours = run_impact(bed, make_contact_law(contact), spec);
  ASSERT_GE(ours.first_contact_time_s, 0.0);
  const StepDifference d = compare_step_by_step(ours, theirs, spec.projectile.radius_m, 1.0);
  std::printf("two grains, variant %d: %zu steps (%zu in contact): max |dx|/R %.3g, |dv|/v0 %.3g, |dw| R/v0 %.3g\n",
              GetParam(), d.steps, d.contact_steps, d.position_over_radius, d.velocity_over_speed, d.spin_over_speed);
  if (std::getenv("DRFT_LAMMPS_KEEP") != nullptr) {  // keep the deck and write drft's side beside it
    write_trajectory_csv((dir / "drft_trajectory.csv").string(), ours);
    return;
  }
  EXPECT_GT(d.contact_steps, 20u);
  EXPECT_LT(d.position_over_radius, 1e-11);
  EXPECT_LT(d.velocity_over_speed, 1e-9);
  EXPECT_LT(d.spin_over_speed, 1e-9);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Lammps, TwoGrain, ::testing::Values(0, 1, 2));

// The projectile alone against the floor (fix wall/gran with the 2021 modulus correction), the grain
// far away, without friction: LAMMPS 2021 walls apply the tangential force at the lever arm R where
// drft (and LAMMPS pairs) use R - delta/2, so with friction the spin change per wall contact differs by
// delta/(2R) (0.35 % in this bounce; docs/dem.md, "LAMMPS bridge").
TEST(LammpsBridge, ProjectileOnTheFloorStepByStep) {
  SKIP_WITHOUT_LAMMPS();
  Bed bed = one_grain_bed();
  bed.grains.x_m[0] = 0.05;
  ContactParams contact = two_grain_law(0);
  ImpactSpec spec = oblique_hit();
  spec.launch.x_m = 0.0;
  contact.friction = 0.0;
  spec.launch.height_over_radius = 0.0;  // 2 mm above the floor
  const fs::path dir = work_dir("floor");
  LammpsExportOptions opts;
  opts.duration_s = 5e-3;
  const nlohmann::json m = export_impact_deck(job_for(contact, spec), bed, opts, dir.string());
  run_lammps(dir, 1);
  const std::vector<ProjectileState> theirs = read_lammps_projectile_dump((dir / "projectile.dump").string(), m);
  const ImpactResult ours = run_impact(bed, make_contact_law(contact), spec);
  const StepDifference d = compare_step_by_step(ours, theirs, spec.projectile.radius_m, 1.0);
  double vz_min = 0.0;
  for (const TrajectorySample& q : ours.trajectory) vz_min = std::min(vz_min, q.vz_mps);
  EXPECT_LT(vz_min, -0.1) << "the projectile must bounce off the floor";
  if (std::getenv("DRFT_LAMMPS_KEEP") != nullptr) {
    write_trajectory_csv((dir / "drft_trajectory.csv").string(), ours);
    return;
  }
  std::printf("projectile on the floor: %zu steps: max |dx|/R %.3g, |dv|/v0 %.3g, |dw| R/v0 %.3g\n", d.steps,
              d.position_over_radius, d.velocity_over_speed, d.spin_over_speed);
  EXPECT_LT(d.position_over_radius, 1e-11);
  EXPECT_LT(d.velocity_over_speed, 1e-9);
  EXPECT_LT(d.spin_over_speed, 1e-9);
  fs::remove_all(dir);
}

// A 300-grain slab bed (E = 1e7 Pa, as the paper's), settled by drft.
Bed small_bed() {
  ContactParams p;
  p.youngs_modulus_pa = 1e7;
  DepositSpec s;
  s.grain_count = 300;
  s.mean_diameter_m = 2.4e-3;
  s.width_m = 25 * s.mean_diameter_m;
  s.seed = 7;
  return build_bed(s, make_contact_law(p));
}

double time_of_max_depth(const ImpactResult& r) {
  double z = -1e300, t = 0.0;
  for (const TrajectorySample& q : r.trajectory) {
    if (q.z_m > z) z = q.z_m, t = q.t_s;
  }
  return t;
}

TEST(LammpsBridge, BedImpactAgreesWithDrft) {
  SKIP_WITHOUT_LAMMPS();
  const Bed bed = small_bed();
  ContactParams contact;
  contact.youngs_modulus_pa = 1e7;
  ImpactSpec spec;
  spec.projectile = {2 * 2.4e-3, 2500.0, 0.5};
  spec.launch.froude = 4.0;
  spec.launch.angle_rad = deg_to_rad(45.0);
  spec.sample_every_steps = 10;
  // drft on the bed as LAMMPS gets it: the same grains without the contact history.
  Bed fresh = bed;
  fresh.contacts = {};
  const ImpactResult ours = run_impact(fresh, make_contact_law(contact), spec);
  const ImpactResult with_history = run_impact(bed, make_contact_law(contact), spec);
  const double R = spec.projectile.radius_m, window = std::sqrt(R / bed.gravity_mps2);
  const fs::path dir = work_dir("bed_impact");
  LammpsExportOptions opts;
  opts.duration_s = std::max(0.5, 1.5 * ours.end_time_s + 2.0 * window);
  const nlohmann::json m = export_impact_deck(job_for(contact, spec), bed, opts, dir.string());
  if (std::getenv("DRFT_LAMMPS_KEEP") != nullptr) save_bed(bed, (dir / "drft.bed").string());
  run_lammps(dir, 1);  // one rank: two ranks on the two shared cores of the test machine run 30 times slower
  const std::vector<ProjectileState> states = read_lammps_projectile_dump((dir / "projectile.dump").string(), m);
  const ImpactResult theirs = classify_lammps_states(m, states);
  const LammpsRunCost cost = read_lammps_log((dir / "log.lammps").string());
  // Over the first contact (first touch to drft's deepest point) the paths follow each other. Both
  // runs start from the same history-free bed (a data file holds no springs; drft's run with the
  // bed's springs is printed beside: the springs alone change the depth by about 10 %). What is left
  // is the wall lever arm (LAMMPS 2021 walls: R, drft: R - delta/2, a relative torque difference of
  // delta/2r ~ 1e-3 on grains at the walls) and round-off, both amplified by the many-contact
  // dynamics of the bed: 0.03 R allows for that over the first contact, about 4 times the measured
  // difference; after it the paths drift apart as any two runs of a granular bed do.
  const double t0 = ours.first_contact_time_s, t1 = time_of_max_depth(ours);
  double dx = 0.0, dz = 0.0;
  const std::size_t n = std::min(ours.trajectory.size(), theirs.trajectory.size());
  for (std::size_t k = 0; k < n; ++k) {
    const TrajectorySample& a = ours.trajectory[k];
    const TrajectorySample& b = theirs.trajectory[k];
    if (a.t_s < t0 || a.t_s > t1) continue;
    dx = std::max(dx, std::fabs(a.x_m - b.x_m) / R);
    dz = std::max(dz, std::fabs(a.z_m - b.z_m) / R);
  }
  std::printf("300-grain impact, Fr 4 / 45 deg: drft %s (%s) max depth %.4f R end %.4g s, %lld steps, %.3g s CPU; "
              "LAMMPS %s (%s) max depth %.4f R end %.4g s, %lld steps, %.3g s loop on %d ranks; first contact "
              "%.4g..%.4g s: max |dx| %.3g R, |dz| %.3g R\n",
              to_string(ours.outcome).c_str(), ours.reason.c_str(), ours.max_depth_m / R, ours.end_time_s,
              static_cast<long long>(ours.steps), ours.cpu_seconds, to_string(theirs.outcome).c_str(),
              theirs.reason.c_str(), theirs.max_depth_m / R, theirs.end_time_s, static_cast<long long>(cost.steps),
              cost.loop_seconds, cost.ranks, t0, t1, dx, dz);
  std::printf("  drft with the bed's contact history: %s (%s) max depth %.4f R end %.4g s\n",
              to_string(with_history.outcome).c_str(), with_history.reason.c_str(), with_history.max_depth_m / R,
              with_history.end_time_s);
  EXPECT_EQ(to_string(theirs.outcome), to_string(ours.outcome));
  EXPECT_NEAR(theirs.first_contact_time_s, ours.first_contact_time_s, 2.0 * ours.dt_s * spec.sample_every_steps);
  EXPECT_LT(dx, 0.03);
  EXPECT_LT(dz, 0.03);
  // Not asserted: the maximum depth. It is reached after the first contact, during the slow
  // ploughing that follows, where the two runs part (measured: drft 0.48 R, LAMMPS 0.87 R; docs/dem.md).
  if (std::getenv("DRFT_LAMMPS_KEEP") == nullptr) fs::remove_all(dir);
}

TEST(LammpsBridge, DataFileRoundTripsThroughTheBedImporter) {
  const Bed bed = load_bed(std::string(DRFT_SOURCE_DIR) + "/data/beds/dem_small.bed");
  const fs::path dir = work_dir("round_trip");
  const std::string path = (dir / "bed.data").string();
  write_lammps_data(path, bed, {bed.walls.left_x_m - 0.01, bed.walls.right_x_m + 0.01, -bed.walls.floor_z_m - 0.01, 0.05});
  ImportOptions o;
  o.format = ImportFormat::LammpsData;
  o.mass_model = bed.mass_model;
  o.thickness_m = bed.thickness_m;
  o.density_kgpm3 = bed.density_kgpm3;
  o.inertia_factor = bed.inertia_factor;
  const Bed back = import_bed(path, o);
  ASSERT_EQ(back.grains.size(), bed.grains.size());
  // The importer re-measures the surface (a vertical shift) and re-sorts: match grains by x and radius.
  auto key = [](const Particles& p) {
    std::vector<std::array<double, 4>> v;
    for (std::size_t i = 0; i < p.size(); ++i) v.push_back({p.x_m[i], p.radius_m[i], p.z_m[i], p.mass_kg[i]});
    std::sort(v.begin(), v.end());
    return v;
  };
  const auto a = key(bed.grains), b = key(back.grains);
  const double shift = b[0][2] - a[0][2];
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i][0], b[i][0]) << i;
    ASSERT_EQ(a[i][1], b[i][1]) << i;
    ASSERT_NEAR(b[i][2] - a[i][2], shift, 1e-15) << i;
    ASSERT_DOUBLE_EQ(a[i][3], b[i][3]) << i;
  }
  fs::remove_all(dir);
}

IntrudeJob disc_intrusion_job() {
  IntrudeJob job;
  job.contact.youngs_modulus_pa = 1e7;
  job.plate = false;
  job.disc_spec.radius_m = 2 * 2.4e-3;
  job.disc_spec.speed_mps = 0.04;
  job.disc_spec.travel_m = 0.006;
  job.disc_spec.sample_every_steps = 50;
  return job;
}

TEST(LammpsBridge, DiscIntrusionForceAgreesWithDrftOverTheFirstContact) {
  SKIP_WITHOUT_LAMMPS();
  Bed bed = small_bed();
  bed.contacts = {};  // the state LAMMPS starts from (a data file holds no springs)
  const IntrudeJob job = disc_intrusion_job();
  const IntrusionResult ours = run_disc_intrusion(bed, make_contact_law(job.contact), job.disc_spec);
  const fs::path dir = work_dir("disc_intrusion");
  const nlohmann::json m = export_intrude_deck(job, bed, LammpsExportOptions{}, dir.string());
  run_lammps(dir, 1);
  const IntrusionResult theirs = read_lammps_intrusion(dir.string(), m);
  // Every full window of drft's has its LAMMPS twin: same time stamp and centre (the drive is exact).
  ASSERT_EQ(theirs.samples.size(), ours.samples.size() - (ours.steps % 50 != 0 ? 1 : 0));
  for (std::size_t k = 0; k < theirs.samples.size(); ++k) {
    ASSERT_NEAR(theirs.samples[k].t_s, ours.samples[k].t_s, 1e-12) << k;
    ASSERT_NEAR(theirs.samples[k].z_m, ours.samples[k].z_m, 1e-12) << k;
  }
  // Over the first contact (the first three windows with a force) the two forces are the same
  // force: they part only as the grains' paths do (chaotic many-contact dynamics; from the same
  // history-free bed the first windows agree to about 1e-4 of the force, 1e-2 is the bound).
  std::size_t first = 0;
  while (first < ours.samples.size() && ours.samples[first].contacts == 0.0) ++first;
  ASSERT_LT(first + 3, theirs.samples.size());
  for (std::size_t k = first; k < first + 3; ++k) {
    const IntrusionSample &a = ours.samples[k], &b = theirs.samples[k];
    const double scale = std::max(std::fabs(a.fz_npm), std::fabs(a.fx_npm));
    std::printf("window %zu (depth %.4g m): fz drft %.6g LAMMPS %.6g, fx drft %.6g LAMMPS %.6g N/m, contacts %.3g %.3g\n",
                k, a.depth_m, a.fz_npm, b.fz_npm, a.fx_npm, b.fx_npm, a.contacts, b.contacts);
    EXPECT_LT(a.fz_npm, 0.0);  // pushed down, the grains push back up (z is depth)
    EXPECT_NEAR(b.fz_npm, a.fz_npm, 1e-2 * scale) << k;
    EXPECT_NEAR(b.fx_npm, a.fx_npm, 1e-2 * scale) << k;
  }
  if (std::getenv("DRFT_LAMMPS_KEEP") == nullptr) fs::remove_all(dir);
}

TEST(LammpsBridge, PlatesAndSpinningDiscsAreRefusedNamingTheKey) {
  const Bed bed = load_bed(std::string(DRFT_SOURCE_DIR) + "/data/beds/dem_small.bed");
  const fs::path dir = work_dir("refused");
  IntrudeJob plate = disc_intrusion_job();
  plate.plate = true;
  IntrudeJob spin = disc_intrusion_job();
  spin.disc_spec.spin_radps = 1.0;
  for (const auto& [job, path] : {std::make_pair(plate, std::string("body")), std::make_pair(spin, std::string("disc.spin_radps"))}) {
    try {
      export_intrude_deck(job, bed, LammpsExportOptions{}, (dir / "x").string());
      ADD_FAILURE() << path << " not refused";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), path);
    }
  }
  EXPECT_FALSE(fs::exists(dir / "x" / "in.lammps"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace drft::dem
