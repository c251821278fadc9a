// The slab mass convention (docs/physics.md D16): masses, bed files, imports of LAMMPS dumps with
// density/disc masses, and per-metre reporting of forces and projectile masses.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/impact.hpp"
#include "drft/dem/intrusion.hpp"

namespace drft::dem {
namespace {

constexpr double kD = 2.4e-3;   // mean grain diameter [m]
constexpr double kRho = 2500.0;  // [kg/m^3]

TEST(MassConvention, SlabDiscAndSphereMassesAreTheirClosedForms) {
  const double r = 1.2e-3, t = 2.4e-3;
  EXPECT_DOUBLE_EQ(grain_mass(MassModel::Slab, kRho, r, t), kRho * kPi * r * r * t);
  EXPECT_DOUBLE_EQ(grain_mass(MassModel::Disc, kRho, r, t), kRho * kPi * r * r);  // t ignored: unit slab
  EXPECT_DOUBLE_EQ(grain_mass(MassModel::Sphere, kRho, r, t), kRho * 4.0 / 3.0 * kPi * r * r * r);
  EXPECT_DOUBLE_EQ(per_metre_thickness(MassModel::Slab, t), t);
  EXPECT_DOUBLE_EQ(per_metre_thickness(MassModel::Disc, t), 1.0);
  EXPECT_DOUBLE_EQ(per_metre_thickness(MassModel::Sphere, t), 1.0);
}

DepositSpec deposit(MassModel model, double density, int n = 150, double width = 15 * kD) {
  DepositSpec s;
  s.grain_count = n;
  s.mean_diameter_m = kD;
  s.width_m = width;
  s.seed = 7;
  s.mass_model = model;
  s.density_kgpm3 = density;
  s.settle.max_time_s = 1.0;
  return s;
}

ContactLaw soft_law() {
  ContactParams p;
  p.youngs_modulus_pa = 1e7;
  return make_contact_law(p);
}

TEST(MassConvention, SlabBedDefaultsToTheMeanDiameterAndRecordsItInTheBedFile) {
  const Bed bed = deposit_grains(deposit(MassModel::Slab, kRho));
  EXPECT_EQ(bed.mass_model, MassModel::Slab);
  EXPECT_DOUBLE_EQ(bed.thickness_m, kD);
  for (std::size_t i = 0; i < bed.grains.size(); ++i) {
    const double r = bed.grains.radius_m[i];
    ASSERT_DOUBLE_EQ(bed.grains.mass_kg[i], kRho * kPi * r * r * kD);
  }
  const std::string path = (std::filesystem::temp_directory_path() / "drft_slab_bed.bed").string();
  save_bed(bed, path);
  const Bed back = load_bed(path);
  EXPECT_EQ(back.mass_model, MassModel::Slab);
  EXPECT_EQ(back.thickness_m, bed.thickness_m);
  EXPECT_EQ(back.grains.mass_kg, bed.grains.mass_kg);
  std::filesystem::remove(path);
}

// LAMMPS `set ... density/disc rho_A` gives 2D grains the mass rho_A pi r^2 (rho_A per area). A slab of
// thickness t and density rho with rho t = rho_A must reproduce the dump's mass column; a convention that
// does not is refused with the areal density the file implies.
TEST(MassConvention, ImportedDumpWithDiscMassesIsReproducedBySlabMasses) {
  const double rho_area = kRho * kD;  // 6 kg/m^2
  const auto path = (std::filesystem::temp_directory_path() / "drft_mass_column.dump").string();
  {
    std::ofstream out(path);
    out << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 1\n-0.5 0.5\n"
           "ITEM: ATOMS id type radius x y mass\n";
    const double r[3] = {1.1e-3, 1.3e-3, 1.2e-3};
    for (int k = 0; k < 3; ++k) {
      char line[160];
      std::snprintf(line, sizeof line, "%d 1 %.9g %.9g %.9g %.17g\n", k + 1, r[k], 0.003 * (k + 1), r[k],
                    rho_area * kPi * r[k] * r[k]);
      out << line;
    }
  }
  ImportOptions o;
  o.mass_model = MassModel::Slab;
  o.density_kgpm3 = kRho;
  o.thickness_m = kD;
  const Bed bed = import_bed(path, o);
  ASSERT_EQ(bed.grains.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const double r = bed.grains.radius_m[i];
    EXPECT_NEAR(bed.grains.mass_kg[i], rho_area * kPi * r * r, 1e-12 * rho_area * kPi * r * r);
  }
  o.mass_model = MassModel::Disc;  // 2500 kg per metre of thickness: 400 times the file's masses
  try {
    import_bed(path, o);
    ADD_FAILURE() << "a dump whose masses disagree with the convention must be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("areal density of 6 kg/m^2"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// A slab bed of density rho and thickness t and a unit-thickness (disc) bed of density rho t have the same
// grain masses and the same Hertz forces, so the same dynamics: the slab reports forces per metre of
// thickness, i.e. the disc bed's forces divided by t.
TEST(MassConvention, SlabForcesAreReportedPerMetreOfThickness) {
  const ContactLaw law = soft_law();
  Bed slab = build_bed(deposit(MassModel::Slab, kRho), law);
  Bed disc = slab;
  disc.mass_model = MassModel::Disc;
  disc.thickness_m = 1.0;
  disc.density_kgpm3 = kRho * kD;
  PlateSpec p;
  p.length_m = 5 * kD;
  p.speed_mps = 0.05;
  p.travel_m = 4 * kD;
  p.sample_every_steps = 50;
  p.dt_s = 2e-6;
  const IntrusionResult a = run_plate_intrusion(slab, law, p), b = run_plate_intrusion(disc, law, p);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double peak = 0.0;
  for (const auto& s : b.samples) peak = std::max(peak, std::fabs(s.fz_npm));
  ASSERT_GT(peak, 0.0);
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_NEAR(a.samples[k].fz_npm, b.samples[k].fz_npm / kD, 1e-6 * peak / kD) << k;
    EXPECT_NEAR(a.samples[k].fx_npm, b.samples[k].fx_npm / kD, 1e-6 * peak / kD) << k;
  }
}

TEST(MassConvention, SlabProjectileMassAndItsPerMetreValue) {
  const ContactLaw law = soft_law();
  const Bed bed = build_bed(deposit(MassModel::Slab, kRho, 150, 30 * kD), law);
  ImpactSpec s;
  s.projectile.radius_m = 2.5 * kD;
  s.launch.froude = 3;
  s.launch.angle_rad = deg_to_rad(60);
  s.outcome.t_max_scaled = 0.5;
  const ImpactResult r = run_impact(bed, law, s);
  const double R = s.projectile.radius_m;
  EXPECT_DOUBLE_EQ(r.simulated_mass_kg, kRho * kPi * R * R * kD);
  EXPECT_DOUBLE_EQ(r.mass_per_length_kgpm, r.simulated_mass_kg / kD);
  EXPECT_DOUBLE_EQ(r.mass_thickness_m, kD);
  EXPECT_EQ(r.mass_convention, "per_metre");
  EXPECT_NEAR(r.mass_per_length_kgpm, kRho * kPi * R * R, 1e-12 * r.mass_per_length_kgpm);  // the DRFT's m
}

}  // namespace
}  // namespace drft::dem
