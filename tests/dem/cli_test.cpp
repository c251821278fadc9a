// End to end: drft dem bed -> impact -> intrude on the example configs (shrunk
// with --set), and exit status 2 with the JSON path on bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "dem/dem_cli_util.hpp"
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

using drft_cli_test::cfg;
using drft_cli_test::CliRun;
using drft_cli_test::drft;

std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string s;
  std::getline(in, s);
  return s;
}

TEST(DemCli, BedImpactIntrudeEndToEnd) {
  const fs::path out = fs::temp_directory_path() / ("drft_dem_cli_" + std::to_string(::getpid()));
  fs::remove_all(out);
  CliRun r = drft("dem bed " + cfg("dem_bed.json") + " -o " + (out / "bed").string() +
               " --set grains.count=300 --set box.width_m=0.06 --set output.frame_every_s=0 -q");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "bed" / "bed.bed"));
  EXPECT_FALSE(fs::exists(out / "bed" / "frames")) << "frame_every_s 0 means no frames";
  const auto summary = nlohmann::json::parse(std::ifstream(out / "bed" / "summary.json"));
  EXPECT_EQ(summary["bed"]["grains"], 300);
  EXPECT_TRUE(summary.contains("metadata"));
  EXPECT_TRUE(summary["config"].contains("contact"));

  const std::string bed = (out / "bed" / "bed.bed").string();
  r = drft("dem impact " + cfg("dem_impact.json") + " -o " + (out / "impact").string() + " --set bed=" + bed +
           " --set outcome.t_max_scaled=5 --set projectile.radius_m=0.005 --set output.frame_every_s=0.02 -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(first_line(out / "impact" / "trajectory.csv"),
            "t_s,x_m,z_m,phi_rad,vx_mps,vz_mps,omega_radps,t_scaled,x_over_radius,z_over_radius,froude");
  const auto imp = nlohmann::json::parse(std::ifstream(out / "impact" / "summary.json"));
  EXPECT_TRUE(imp["outcome"] == "ricochet" || imp["outcome"] == "roll_out" || imp["outcome"] == "full_stop" ||
              imp["outcome"] == "unresolved");
  EXPECT_NEAR(imp["inputs"]["froude"].get<double>(), 10.0, 1e-9);
  // One name, one meaning, unit in the name (docs/architecture.md "Output names and provenance").
  for (const char* key : {"simulated_mass_kg", "mass_thickness_m", "mass_per_length_kgpm", "mass_convention"}) {
    EXPECT_TRUE(imp["inputs"].contains(key)) << key;
  }
  EXPECT_FALSE(imp["inputs"].contains("mass_kg"));
  EXPECT_TRUE(imp.contains("first_contact_time_s"));
  EXPECT_FALSE(imp.contains("first_contact_s"));
  EXPECT_DOUBLE_EQ(imp["inputs"]["mass_per_length_kgpm"].get<double>(),
                   imp["inputs"]["simulated_mass_kg"].get<double>() / imp["inputs"]["mass_thickness_m"].get<double>());
  EXPECT_EQ(imp["inputs"]["mass_convention"], summary["bed"]["mass_model"] == "sphere" ? "sphere_monolayer" : "per_metre");
  // Provenance of the bed: the path as given, absolute, and FNV-1a 64 of its bytes (computed here).
  {
    std::ifstream in(bed, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char ch : bytes.str()) {
      h ^= ch;
      h *= 0x100000001b3ULL;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    EXPECT_EQ(imp["bed_file"]["path_given"], bed);
    EXPECT_EQ(imp["bed_file"]["path_absolute"], fs::absolute(bed).lexically_normal().string());
    EXPECT_EQ(imp["bed_file"]["content_fnv1a64"], hex);
  }
  EXPECT_TRUE(fs::exists(out / "impact" / "frames" / "frame_000000.dump"));
  EXPECT_TRUE(fs::exists(out / "impact" / "frames" / "frame_000000.vtk"));

  r = drft("dem intrude " + cfg("dem_intrude.json") + " -o " + (out / "intrude").string() + " --set bed=" + bed +
           " --set plate.travel_m=0.004 --set plate.speed_mps=0.1 -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(first_line(out / "intrude" / "force_log.csv"),
            "t_s,x_m,z_m,depth_m,fx_npm,fz_npm,torque_nmpm,fx_per_length_npm2,fz_per_length_npm2,contacts");
  const auto intr = nlohmann::json::parse(std::ifstream(out / "intrude" / "summary.json"));
  EXPECT_TRUE(intr["time_step"].contains("collision_duration_s"));
  EXPECT_TRUE(intr["fit"].contains("dfz_per_length_ddepth_npm3"));
  EXPECT_FALSE(intr["fit"].contains("dfz_per_length_ddepth_npm2"));
  EXPECT_EQ(intr["bed_file"]["path_given"], bed);
  fs::remove_all(out);
}

// dem bed writes no frames while settling; a positive frame_every_s (dem_bed.json has 1 s) asks for the
// settled bed's frame, in both formats.
TEST(DemCli, BedFrameOnlyWhenAsked) {
  const fs::path out = fs::temp_directory_path() / ("drft_dem_cli_frame_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const CliRun r = drft("dem bed " + cfg("dem_bed.json") + " -o " + out.string() +
                        " --set grains.count=40 --set box.width_m=0.03 -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_000000.dump"));
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_000000.vtk"));
  EXPECT_FALSE(fs::exists(out / "frames" / "frame_000001.dump"));
  fs::remove_all(out);
}

TEST(DemCli, BadConfigExitsTwoNamingThePath) {
  const CliRun r = drft("dem impact " + cfg("dem_impact.json") + " -o /tmp/drft_dem_cli_bad --set contact.restitution=1.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("contact.restitution = 1.5"), std::string::npos) << r.err;
}

TEST(DemCli, MissingBedFileExitsTwo) {
  const CliRun r = drft("dem impact " + cfg("dem_impact.json") + " -o /tmp/drft_dem_cli_bad --set bed=/nonexistent.bed");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent.bed"), std::string::npos) << r.err;
}

}  // namespace
