// The projectile convention of a medium (docs/physics.md section 1, "Projectile conventions") and the
// provenance of the medium file (docs/architecture.md "Output names and provenance"), end to end
// through `drft run` and `drft map`.
//
// Independent answers: the projectile masses are computed here by hand from R and rho_p (disc
// pi R^2 rho_p per metre, sphere 4/3 pi R^3 rho_p); the content hash is FNV-1a 64 computed here over
// the file's bytes; the absolute path is std::filesystem's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tools/map_cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using drft::test::run_drft;
using drft::test::slurp;
using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 0.00808;    // paper_example.json's projectile radius [m]
constexpr double kRho = 2500.0;   // and density [kg/m^3]

std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(DRFT_BUILD_DIR) / "test-out" / "medium_convention" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string src(const std::string& rel) { return std::string(DRFT_SOURCE_DIR) + "/" + rel; }
std::string example() { return src("data/configs/paper_example.json"); }
std::string sphere_medium() { return src("data/media/dem2d_sphere.json"); }  // shipped, sphere_monolayer

// FNV-1a 64 of the bytes, written out here rather than taken from the code under test.
std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

json summary_of(const std::string& out) { return json::parse(slurp(out + "/summary.json")); }

double rel_diff(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// --- projectile conventions -------------------------------------------------------------------

TEST(MediumConvention, ShippedMediaDeclareTheirConvention) {
  EXPECT_EQ(json::parse(slurp(src("data/media/generic_li2013.json")))["projectile_convention"], "per_metre");
  EXPECT_EQ(json::parse(slurp(src("data/media/paper_fit.json")))["projectile_convention"], "per_metre");
  EXPECT_EQ(json::parse(slurp(sphere_medium()))["projectile_convention"], "sphere_monolayer");
}

// The trap: the usual projectile (density_kgpm3) with a sphere-monolayer medium. The density
// is turned into the sphere mass, which equals a hand computation and gives exactly the run with that
// mass stated explicitly.
TEST(MediumConvention, DensityIsConvertedToTheSphereMass) {
  const std::string dir = scratch("density");
  const auto r = run_drft("run '" + example() + "' -o '" + dir + "/a' -q --set 'medium=" + sphere_medium() + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = summary_of(dir + "/a");
  const double sphere = 4.0 / 3.0 * kPi * kR * kR * kR * kRho;  // 5.5246e-3 kg per monolayer
  const json& p = s["config"]["projectile"];
  EXPECT_LT(rel_diff(p["mass_per_length_kgpm"].get<double>(), sphere), 1e-12) << p.dump();
  EXPECT_EQ(p["mass_convention"], "sphere_monolayer");
  EXPECT_EQ(s["config"]["medium"]["projectile_convention"], "sphere_monolayer");
  EXPECT_EQ(s["projectile_mass"]["rule"], "4/3 pi R^3 density_kgpm3 (sphere_monolayer)");
  EXPECT_EQ(s["projectile_mass"]["density_kgpm3"], kRho);
  EXPECT_TRUE(s["projectile_mass"]["given_mass_per_length_kgpm"].is_null());

  char mass[64];
  std::snprintf(mass, sizeof mass, "%.17g", sphere);
  const auto b = run_drft("run '" + example() + "' -o '" + dir + "/b' -q --set 'medium=" + sphere_medium() +
                              "' --set 'projectile={\"radius_m\":0.00808,\"mass_per_length_kgpm\":" + mass +
                              ",\"mass_convention\":\"sphere_monolayer\"}'",
                          dir);
  ASSERT_EQ(b.code, 0) << b.err;
  const json t = summary_of(dir + "/b");
  EXPECT_EQ(t["projectile_mass"]["rule"], "as given (sphere_monolayer)");
  EXPECT_LT(rel_diff(t["config"]["projectile"]["mass_per_length_kgpm"].get<double>(), sphere), 1e-15);
  EXPECT_EQ(t["outcome"], s["outcome"]);
  EXPECT_NEAR(t["max_depth_over_radius"].get<double>(), s["max_depth_over_radius"].get<double>(), 1e-9);

  // The disc mass per metre (what density_kgpm3 gave before the convention existed) is ~94 times
  // heavier: it sinks far deeper. The converted run is not that run.
  const double disc = kPi * kR * kR * kRho;
  std::snprintf(mass, sizeof mass, "%.17g", disc);
  const auto c = run_drft("run '" + example() + "' -o '" + dir + "/c' -q --set 'medium=" + sphere_medium() +
                              "' --set 'projectile={\"radius_m\":0.00808,\"mass_per_length_kgpm\":" + mass +
                              ",\"mass_convention\":\"sphere_monolayer\"}'",
                          dir);
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_GT(summary_of(dir + "/c")["max_depth_over_radius"].get<double>(),
            3.0 * s["max_depth_over_radius"].get<double>());
}

// A per-metre disc mass declared as such is converted exactly: m_sphere = 4/3 R m_disc.
TEST(MediumConvention, DeclaredPerMetreMassIsConverted) {
  const std::string dir = scratch("declared");
  const double disc = kPi * kR * kR * kRho;
  char mass[64];
  std::snprintf(mass, sizeof mass, "%.17g", disc);
  const auto r = run_drft("run '" + example() + "' -o '" + dir + "/a' -q --set 'medium=" + sphere_medium() +
                              "' --set 'projectile={\"radius_m\":0.00808,\"mass_per_length_kgpm\":" + mass +
                              ",\"mass_convention\":\"per_metre\"}'",
                          dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = summary_of(dir + "/a");
  const double sphere = 4.0 / 3.0 * kPi * kR * kR * kR * kRho;
  EXPECT_LT(rel_diff(s["config"]["projectile"]["mass_per_length_kgpm"].get<double>(), sphere), 1e-12);
  EXPECT_EQ(s["projectile_mass"]["rule"], "4/3 R mass_per_length_kgpm (per_metre -> sphere_monolayer)");
  EXPECT_EQ(s["projectile_mass"]["given_mass_convention"], "per_metre");
  EXPECT_LT(rel_diff(s["projectile_mass"]["given_mass_per_length_kgpm"].get<double>(), disc), 1e-15);

  // And the other way: a sphere mass declared as such, with a per-metre medium, becomes the disc mass.
  std::snprintf(mass, sizeof mass, "%.17g", sphere);
  const auto b = run_drft("run '" + example() + "' -o '" + dir + "/b' -q --set 'projectile={\"radius_m\":0.00808,"
                              "\"mass_per_length_kgpm\":" + std::string(mass) + ",\"mass_convention\":\"sphere_monolayer\"}'",
                          dir);
  ASSERT_EQ(b.code, 0) << b.err;
  const json t = summary_of(dir + "/b");
  EXPECT_LT(rel_diff(t["config"]["projectile"]["mass_per_length_kgpm"].get<double>(), disc), 1e-12);
  EXPECT_EQ(t["config"]["projectile"]["mass_convention"], "per_metre");
}

// A bare mass with a sphere-monolayer medium could be either mass: exit 2, naming the key to set,
// the values it takes and what the conversion would give.
TEST(MediumConvention, BareMassWithSphereMediumExitsTwoNamingTheKey) {
  const std::string dir = scratch("bare");
  const auto r = run_drft("run '" + example() + "' -o '" + dir + "/a' -q --set 'medium=" + sphere_medium() +
                              "' --set 'projectile={\"radius_m\":0.00808,\"mass_per_length_kgpm\":0.5128}'",
                          dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/a/summary.json"));
  char converted[32];
  std::snprintf(converted, sizeof converted, "%.6g", 4.0 / 3.0 * kR * 0.5128);  // 0.00552457
  for (const std::string want :
       {std::string("projectile.mass_per_length_kgpm = 0.5128: medium \"dem2d_sphere\""),
        std::string("projectile_convention \"sphere_monolayer\""),
        std::string("set projectile.mass_convention = \"sphere_monolayer\""), std::string("or \"per_metre\""),
        std::string("4/3 R m = ") + converted + " kg", std::string("projectile.density_kgpm3")}) {
    EXPECT_NE(r.err.find(want), std::string::npos) << "missing \"" << want << "\" in: " << r.err;
  }
}

TEST(MediumConvention, BareMassWithPerMetreMediumIsTakenAsGiven) {
  const std::string dir = scratch("bare_per_metre");
  const auto r = run_drft("run '" + example() + "' -o '" + dir + "/a' -q "
                              "--set 'projectile={\"radius_m\":0.00808,\"mass_per_length_kgpm\":0.3}'",
                          dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = summary_of(dir + "/a");
  EXPECT_EQ(s["config"]["projectile"]["mass_per_length_kgpm"], 0.3);
  EXPECT_EQ(s["config"]["projectile"]["mass_convention"], "per_metre");
  EXPECT_EQ(s["projectile_mass"]["rule"], "as given (per_metre)");
}

TEST(MediumConvention, MassConventionWithoutMassExitsTwo) {
  const std::string dir = scratch("convention_alone");
  const auto r = run_drft("run '" + example() + "' -o '" + dir + "/a' -q --set projectile.mass_convention=per_metre", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("projectile.mass_convention = \"per_metre\": qualifies projectile.mass_per_length_kgpm"),
            std::string::npos)
      << r.err;
  const auto b = run_drft("run '" + example() + "' -o '" + dir + "/b' -q --set 'projectile={\"radius_m\":0.00808,"
                              "\"mass_per_length_kgpm\":0.3,\"mass_convention\":\"sphere\"}'",
                          dir);
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("projectile.mass_convention = \"sphere\": unknown choice; valid: per_metre, sphere_monolayer"),
            std::string::npos)
      << b.err;
}

// A medium file written before the field existed is the generic per-metre convention; a wrong value
// is refused with the file and the key.
TEST(MediumConvention, AbsentFieldIsPerMetreAndBadValueExitsTwo) {
  const std::string dir = scratch("old_file");
  json m = json::parse(slurp(src("data/media/generic_li2013.json")));
  m.erase("projectile_convention");
  std::ofstream(dir + "/old.json") << m.dump(2);
  const auto r = run_drft("run '" + example() + "' -o '" + dir + "/a' -q --set 'medium=" + dir + "/old.json'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = summary_of(dir + "/a");
  EXPECT_EQ(s["config"]["medium"]["projectile_convention"], "per_metre");
  EXPECT_LT(rel_diff(s["config"]["projectile"]["mass_per_length_kgpm"].get<double>(), kPi * kR * kR * kRho), 1e-12);

  m["projectile_convention"] = "per_monolayer";
  std::ofstream(dir + "/bad.json") << m.dump(2);
  const auto b = run_drft("run '" + example() + "' -o '" + dir + "/b' -q --set 'medium=" + dir + "/bad.json'", dir);
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("bad.json: projectile_convention = \"per_monolayer\": unknown choice; valid: per_metre, "
                       "sphere_monolayer"),
            std::string::npos)
      << b.err;
}

// --- provenance of the medium file -------------------------------------------------------------

TEST(MediumProvenance, RunRecordsPathAsGivenAbsolutePathAndContentHash) {
  const std::string dir = scratch("run_provenance");
  fs::create_directories(dir + "/media");
  const std::string bytes = slurp(src("data/media/generic_li2013.json"));
  std::ofstream(dir + "/media/mine.json", std::ios::binary) << bytes;
  json cfg = json::parse(slurp(example()));
  cfg["medium"] = "media/mine.json";  // relative to the config's folder
  std::ofstream(dir + "/config.json") << cfg.dump(2);
  const auto r = run_drft("run '" + dir + "/config.json' -o '" + dir + "/a' -q", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const json f = summary_of(dir + "/a")["medium_file"];
  EXPECT_EQ(f["path_given"], "media/mine.json");
  EXPECT_EQ(f["path_absolute"], fs::absolute(fs::path(dir) / "media" / "mine.json").lexically_normal().string());
  EXPECT_EQ(f["content_fnv1a64"], fnv1a64(bytes));
  EXPECT_EQ(f["content_fnv1a64"].get<std::string>().size(), 16u);

  // One changed byte, another hash (and still the file's).
  std::string edited = bytes;
  edited[edited.find("generic")] = 'G';
  std::ofstream(dir + "/media/mine.json", std::ios::binary | std::ios::trunc) << edited;
  const auto b = run_drft("run '" + dir + "/config.json' -o '" + dir + "/b' -q", dir);
  ASSERT_EQ(b.code, 0) << b.err;
  const json g = summary_of(dir + "/b")["medium_file"];
  EXPECT_EQ(g["content_fnv1a64"], fnv1a64(edited));
  EXPECT_NE(g["content_fnv1a64"], f["content_fnv1a64"]);
}

TEST(MediumProvenance, InlineMediumHasNoFile) {
  const std::string dir = scratch("inline");
  json cfg = json::parse(slurp(example()));
  cfg["medium"] = json::parse(slurp(src("data/media/generic_li2013.json")));
  std::ofstream(dir + "/config.json") << cfg.dump(2);
  const auto r = run_drft("run '" + dir + "/config.json' -o '" + dir + "/a' -q", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = summary_of(dir + "/a");
  ASSERT_TRUE(s.contains("medium_file"));
  EXPECT_TRUE(s["medium_file"].is_null());
}

TEST(MediumProvenance, MapRecordsTheMediumFileAndTheProjectileMass) {
  const std::string dir = scratch("map_provenance");
  json cfg = drft::test::small_map_config(2, 2);
  cfg["medium"] = sphere_medium();
  const std::string path = drft::test::write_config(dir, cfg);
  const auto r = run_drft("map '" + path + "' -o '" + dir + "/m' --threads 1 --no-pictures -q", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const json m = json::parse(slurp(dir + "/m/map.json"));
  EXPECT_EQ(m["medium_file"]["path_given"], sphere_medium());
  EXPECT_EQ(m["medium_file"]["path_absolute"], fs::path(sphere_medium()).lexically_normal().string());
  EXPECT_EQ(m["medium_file"]["content_fnv1a64"], fnv1a64(slurp(sphere_medium())));
  EXPECT_EQ(m["projectile_mass"]["mass_convention"], "sphere_monolayer");
  EXPECT_LT(rel_diff(m["config"]["projectile"]["mass_per_length_kgpm"].get<double>(),
                     4.0 / 3.0 * kPi * kR * kR * kR * kRho),
            1e-12);
}

}  // namespace
