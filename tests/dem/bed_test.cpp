// Bed builder: packing fraction of a settled polydisperse bed, determinism,
// bed files round trip, imports, re-gravitation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "drft/common/error.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/bed_io.hpp"

namespace drft::dem {
namespace {

ContactLaw bed_law() {
  ContactParams p;
  p.youngs_modulus_pa = 5e9;  // disc masses: static overlap ~0.5 % of d at 20 grains depth
  p.restitution = 0.5;
  p.friction = 0.5;
  return make_contact_law(p);
}

DepositSpec small_deposit(int n, std::uint64_t seed) {
  DepositSpec s;
  s.grain_count = n;
  s.mean_diameter_m = 2.4e-3;
  s.width_m = 25 * 2.4e-3;
  s.seed = seed;
  s.mass_model = MassModel::Disc;  // the stiffness above is chosen for unit-thickness masses
  s.settle.ke_fraction = 1e-4;
  s.settle.max_time_s = 2.0;
  return s;
}

const Bed& settled_500() {
  static const Bed bed = [] {
    SettleReport rep;
    Bed b = build_bed(small_deposit(500, 3), bed_law(), &rep);
    std::printf("500-grain bed: settled in %.3f s (%lld steps, dt %.3g s), KE/(m g d) = %.2e, "
                "max overlap %.3f %% of d\n",
                rep.time_s, static_cast<long long>(rep.steps), rep.dt_s, rep.ke_per_grain_over_mgd,
                100 * rep.max_overlap_over_diameter);
    EXPECT_TRUE(rep.converged);
    return b;
  }();
  return bed;
}

TEST(BedBuilder, FiveHundredGrainBedSettlesToPackingFractionOfA2DPacking) {
  const Bed& bed = settled_500();
  const double phi = packing_fraction(bed, 3 * 2.4e-3);
  std::printf("packing fraction %.4f, depth %.4f m\n", phi, bed.walls.floor_z_m);
  EXPECT_GE(phi, 0.78);
  EXPECT_LE(phi, 0.86);
  EXPECT_NEAR(bed.surface_z_m, 0.0, 1e-15);
  EXPECT_NEAR(measure_surface_z(bed.grains, bed.walls), 0.0, 1e-12);
  EXPECT_GT(bed.contacts.pairs.size(), 400u);  // the settled bed carries its contact history
}

TEST(BedBuilder, SameSeedGivesBitIdenticalBeds) {
  const Bed a = build_bed(small_deposit(120, 9), bed_law());
  const Bed b = build_bed(small_deposit(120, 9), bed_law());
  ASSERT_EQ(a.grains.size(), b.grains.size());
  EXPECT_EQ(a.grains.x_m, b.grains.x_m);
  EXPECT_EQ(a.grains.z_m, b.grains.z_m);
  EXPECT_EQ(a.grains.vx_mps, b.grains.vx_mps);
  EXPECT_EQ(a.grains.omega_radps, b.grains.omega_radps);
  ASSERT_EQ(a.contacts.pairs.size(), b.contacts.pairs.size());
  for (std::size_t k = 0; k < a.contacts.pairs.size(); ++k) {
    EXPECT_EQ(a.contacts.pairs[k].xi_t_m, b.contacts.pairs[k].xi_t_m);
  }
  const Bed c = build_bed(small_deposit(120, 10), bed_law());
  EXPECT_NE(a.grains.x_m, c.grains.x_m);
}

TEST(BedFile, SaveLoadRoundTripIsExact) {
  const Bed& bed = settled_500();
  const std::string path = (std::filesystem::temp_directory_path() / "drft_bed_roundtrip.bed").string();
  save_bed(bed, path);
  const Bed back = load_bed(path);
  EXPECT_EQ(back.grains.x_m, bed.grains.x_m);
  EXPECT_EQ(back.grains.z_m, bed.grains.z_m);
  EXPECT_EQ(back.grains.radius_m, bed.grains.radius_m);
  EXPECT_EQ(back.grains.mass_kg, bed.grains.mass_kg);
  EXPECT_EQ(back.grains.vz_mps, bed.grains.vz_mps);
  ASSERT_EQ(back.contacts.pairs.size(), bed.contacts.pairs.size());
  EXPECT_EQ(back.contacts.pairs.back().xi_t_m, bed.contacts.pairs.back().xi_t_m);
  EXPECT_EQ(back.contacts.walls.size(), bed.contacts.walls.size());
  EXPECT_EQ(back.walls.floor_z_m, bed.walls.floor_z_m);
  std::filesystem::remove(path);
}

// A bed file with a valid header and then `body`; loading it must throw a ConfigError whose message
// contains `expected` (with FILE replaced by the file's path).
void expect_bad_bed(const std::string& name, const std::string& body, std::string expected) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << "drft-dem-bed 1\n{\"gravity_mps2\":9.81,\"surface_z_m\":0,\"mass_model\":\"disc\","
                         "\"density_kgpm3\":2500,\"inertia_factor\":0.5,\"walls\":{\"has_floor\":true,"
                         "\"floor_z_m\":0.1,\"has_sides\":true,\"left_x_m\":0,\"right_x_m\":0.1}}\n"
                      << body;
  if (const auto at = expected.find("FILE"); at != std::string::npos) expected.replace(at, 4, path);
  try {
    load_bed(path);
    ADD_FAILURE() << "expected ConfigError for " << name;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(BedFile, BadFileNamesFileAndLine) {
  expect_bad_bed("drft_bad.bed", "grains 2\n0 0 0 0 0 0 0 0.001\n1 0 0 0 0 0 0 -1\n", "FILE:5:");
}

// A grain count far beyond the file's lines (fuzz finding: 1e17 grains, one grain line) is reported as a
// truncated file, without first trying to allocate memory for the count.
TEST(BedFile, HugeGrainCountIsATruncatedFileNotAnAllocation) {
  expect_bad_bed("drft_huge_count.bed", "grains 105503054250748784\n0 0 0 0 0 0 0 0.001\n",
                 "unexpected end of file in grains");
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(BedImport, LammpsDumpDataAndTableGiveTheSameBed) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string dump = (dir / "drft_import.dump").string();
  const std::string data = (dir / "drft_import.data").string();
  const std::string table = (dir / "drft_import.txt").string();
  // Three grains in the LAMMPS frame (y up); two frames in the dump, the last is used.
  write(dump,
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 1\n-0.5 0.5\n"
        "ITEM: ATOMS id type x y z radius\n1 1 9 9 0 0.001\n2 1 9 9 0 0.001\n3 1 9 9 0 0.001\n"
        "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 1\n-0.5 0.5\n"
        "ITEM: ATOMS id type radius x y z vx vy\n2 1 0.0012 0.004 0.0011 0 0.1 0.2\n"
        "1 1 0.001 0.001 0.001 0 0 0\n3 1 0.0009 0.0065 0.0009 0 0 0\n");
  write(data,
        "LAMMPS data file\n\n3 atoms\n1 atom types\n0 0.01 xlo xhi\n0 0.01 ylo yhi\n-0.5 0.5 zlo zhi\n\n"
        "Atoms # sphere\n\n1 1 0.002 2500 0.001 0.001 0\n2 1 0.0024 2500 0.004 0.0011 0\n"
        "3 1 0.0018 2500 0.0065 0.0009 0\n\nVelocities\n\n1 0 0 0 0 0 0\n2 0.1 0.2 0 0 0 0\n3 0 0 0 0 0 0\n");
  write(table, "# id x y radius\n1 0.001 0.001 0.001\n2 0.004 0.0011 0.0012\n3 0.0065 0.0009 0.0009\n");
  ImportOptions o;
  const Bed a = import_bed(dump, o), b = import_bed(data, o), c = import_bed(table, o);
  ASSERT_EQ(a.grains.size(), 3u);
  EXPECT_EQ(a.grains.x_m, b.grains.x_m);
  EXPECT_EQ(a.grains.z_m, b.grains.z_m);
  EXPECT_EQ(a.grains.x_m, c.grains.x_m);
  EXPECT_EQ(a.grains.radius_m, c.grains.radius_m);
  EXPECT_EQ(a.grains.vz_mps, b.grains.vz_mps);
  // y up -> z down: the floor is the lowest grain bottom, the top lies above it.
  EXPECT_GT(a.walls.floor_z_m, 0.0);
  EXPECT_DOUBLE_EQ(a.walls.left_x_m, 0.0);
  double vz = 0.0;
  for (std::size_t i = 0; i < 3; ++i) if (a.grains.radius_m[i] == 0.0012) vz = a.grains.vz_mps[i];
  EXPECT_DOUBLE_EQ(vz, -0.2);
  for (const auto& p : {dump, data, table}) std::filesystem::remove(p);
}

TEST(Regravitate, MoonBedKeepsPacking) {
  Bed bed = settled_500();
  const double phi_earth = packing_fraction(bed, 3 * 2.4e-3);
  SettleSpec relax;
  relax.ke_fraction = 1e-4;
  relax.max_time_s = 0.5;
  const SettleReport rep = regravitate_bed(bed, bed_law(), 1.62, relax, 1e-5);
  const double phi_moon = packing_fraction(bed, 3 * 2.4e-3);
  std::printf("regravitated to 1.62: %.3f s, phi %.4f -> %.4f\n", rep.time_s, phi_earth, phi_moon);
  EXPECT_DOUBLE_EQ(bed.gravity_mps2, 1.62);
  EXPECT_NEAR(phi_moon, phi_earth, 0.01);
  EXPECT_LT(phi_moon, phi_earth + 1e-3);  // depressurised: overlaps shrink, never compacts
}

// A relax in stages, killed after its first stage and resumed from the stored stage file, ends
// bit-identical to the same staged relax run straight through; a relax shorter than one stage is
// the unstaged relax bit for bit.
TEST(Regravitate, StagedRelaxResumedFromAStoredStageIsBitIdentical) {
  SettleSpec relax;
  relax.ke_fraction = 1e-12;  // never met: the run goes to max_time_s
  relax.max_time_s = 0.03;
  relax.min_time_s = 0.01;
  const double g_bennu = 6.27e-5, dt = 1e-5;
  const std::string stage_file = (std::filesystem::temp_directory_path() / "drft_relax_stage_test.bed").string();
  int stages_seen = 0;
  SettleStages staged;
  staged.stage_s = 0.01;
  staged.on_stage = [&](const Bed& b, const SettleReport& rep) {
    if (stages_seen++ == 0) {
      Bed copy = b;
      copy.info["stage_time_s"] = rep.time_s;
      copy.info["stage_steps"] = rep.steps;
      save_bed(copy, stage_file);
    }
  };
  Bed straight = settled_500();
  const SettleReport rep_straight = regravitate_bed(straight, bed_law(), g_bennu, relax, dt, nullptr, staged);
  EXPECT_EQ(stages_seen, 2);  // stage ends near 0.01 s and 0.02 s; the run ends at 0.03 s

  Bed resumed = load_bed(stage_file);
  SettleStages from_stage;
  from_stage.stage_s = 0.01;
  from_stage.resumed_time_s = resumed.info.at("stage_time_s").get<double>();
  from_stage.resumed_steps = resumed.info.at("stage_steps").get<std::int64_t>();
  EXPECT_GT(from_stage.resumed_steps, 0);
  const SettleReport rep_resumed = regravitate_bed(resumed, bed_law(), g_bennu, relax, dt, nullptr, from_stage);
  EXPECT_EQ(rep_resumed.steps, rep_straight.steps);
  EXPECT_EQ(rep_resumed.time_s, rep_straight.time_s);
  EXPECT_EQ(rep_resumed.ke_per_grain_over_mgd, rep_straight.ke_per_grain_over_mgd);
  ASSERT_EQ(resumed.grains.size(), straight.grains.size());
  for (std::size_t i = 0; i < straight.grains.size(); ++i) {
    ASSERT_EQ(resumed.grains.x_m[i], straight.grains.x_m[i]) << "grain " << i;
    ASSERT_EQ(resumed.grains.z_m[i], straight.grains.z_m[i]) << "grain " << i;
    ASSERT_EQ(resumed.grains.vx_mps[i], straight.grains.vx_mps[i]) << "grain " << i;
    ASSERT_EQ(resumed.grains.omega_radps[i], straight.grains.omega_radps[i]) << "grain " << i;
  }
  std::filesystem::remove(stage_file);

  Bed unstaged = settled_500(), long_stage = settled_500();
  SettleStages one_stage;
  one_stage.stage_s = 1.0;  // longer than the run
  one_stage.on_stage = [&](const Bed&, const SettleReport&) { ADD_FAILURE() << "no stage end expected"; };
  regravitate_bed(unstaged, bed_law(), g_bennu, relax, dt);
  regravitate_bed(long_stage, bed_law(), g_bennu, relax, dt, nullptr, one_stage);
  for (std::size_t i = 0; i < unstaged.grains.size(); ++i) ASSERT_EQ(long_stage.grains.z_m[i], unstaged.grains.z_m[i]);
}

// Largest rise of a grain relative to the bed's median shift, in mean grain diameters.
double largest_relative_rise(const Bed& before, const Bed& after) {
  std::vector<double> dz;
  for (std::size_t i = 0; i < before.grains.size(); ++i) dz.push_back(after.grains.z_m[i] - before.grains.z_m[i]);
  std::vector<double> sorted = dz;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  double rise = 0.0;  // z is depth: rising is a decrease
  for (double v : dz) rise = std::max(rise, median - v);
  return rise / (2.0 * before.grains.mean_radius());
}

// Lowering gravity 1.6e5 times at once releases the Earth overlaps' elastic energy: grains leave at
// about sqrt(g delta) and, at Bennu gravity, rise without coming back (energy: rise ~ g/g_B x delta,
// hundreds of diameters here). The quasi-static ramp keeps every grain in place (a small fraction of
// a diameter) and the packing fraction, as the paper's depressurised bed does.
TEST(Regravitate, BennuBedIsDepressurisedQuasiStaticallyInsteadOfThrownApart) {
  const Bed& earth = settled_500();
  const double g_bennu = 6.27e-5, dt = 1e-5;
  EXPECT_TRUE(needs_gravity_ramp(earth, bed_law(), g_bennu, dt));
  EXPECT_FALSE(needs_gravity_ramp(earth, bed_law(), 1.62, dt));   // Moon: a few hundredths of a grain
  EXPECT_FALSE(needs_gravity_ramp(earth, bed_law(), 20.0, dt));   // compression: nothing flies

  Bed sudden = earth;  // the switch at once, as before the ramp
  sudden.gravity_mps2 = g_bennu;
  SettleSpec quick;
  quick.ke_fraction = 1e-12;
  quick.min_time_s = 0.3;
  quick.max_time_s = 0.3;
  settle_bed(sudden, bed_law(), quick, dt);
  const double thrown = largest_relative_rise(earth, sudden);

  Bed ramped = earth;
  SettleSpec relax;
  relax.ke_fraction = 1e-12;
  relax.min_time_s = 0.05;
  relax.max_time_s = 0.05;
  const SettleReport rep = regravitate_bed(ramped, bed_law(), g_bennu, relax, dt);
  const double kept = largest_relative_rise(earth, ramped);
  const double phi_earth = packing_fraction(earth, 3 * 2.4e-3), phi_bennu = packing_fraction(ramped, 3 * 2.4e-3);
  std::printf("to Bennu gravity: sudden switch, largest rise %.3g d in 0.3 s; ramp of %.3g s + %.3g s relax: "
              "largest rise %.3g d, phi %.4f -> %.4f, KE/(m g d) %.3g\n",
              thrown, ramped.info["regravitate"]["depressurise_ramp_s"].get<double>(), rep.time_s, kept, phi_earth,
              phi_bennu, rep.ke_per_grain_over_mgd);
  // What the ramp may not prevent is the elastic rebound itself: a column of n grains, each contact
  // compressed by at most delta_max under the Earth load, grows by at most n delta_max.
  const Simulation probe = make_simulation(earth, bed_law(), dt);
  const double d = 2.0 * earth.grains.mean_radius();
  const double rebound = (earth.walls.floor_z_m / d) * (probe.max_overlap_m() / d);
  std::printf("  elastic rebound bound: %.3g rows x %.3g d = %.3g d\n", earth.walls.floor_z_m / d,
              probe.max_overlap_m() / d, rebound);
  EXPECT_GT(thrown, 1.0);
  EXPECT_LT(kept, rebound);
  EXPECT_LT(kept, 0.5);
  EXPECT_NEAR(phi_bennu, phi_earth, 0.005);
  EXPECT_NEAR(ramped.info["regravitate"]["depressurise_ramp_s"].get<double>(),
              kDepressuriseSecondsPerEfold * std::log(9.81 / g_bennu), dt);
}

}  // namespace
}  // namespace drft::dem
