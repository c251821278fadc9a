// `drft dem export-lammps` / `classify-lammps` from the command line (no LAMMPS needed): the deck's
// files, and exit 2 naming the option for everything that has no LAMMPS equivalent.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dem/dem_cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using drft_cli_test::cfg;
using drft_cli_test::drft;

fs::path out_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("drft_lammps_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(LammpsCli, ExportWritesTheDeck) {
  const fs::path d = out_dir("deck");
  const auto r = drft("dem export-lammps " + cfg("dem_impact.json") + " -o " + d.string() + " --duration-s 0.01 -q");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"bed.data", "in.lammps", "lammps_export.json", "run_all.sh"}) EXPECT_TRUE(fs::exists(d / f)) << f;
  const std::string script = read(d / "in.lammps");
  for (const char* s : {"pair_style granular", "pair_coeff * * hertz/material 5000000000 ", " damping tsuji tangential mindlin NULL 1 0.5",
                        "fix floor all wall/gran granular hertz/material ", "fix sides all wall/gran granular ",
                        "fix gravity all gravity 9.8100000000000005 vector 0 -1 0", "nve/sphere disc", "enforce2d",
                        "create_atoms 2 single ", "dump projectile projectile custom 10 projectile.dump"}) {
    EXPECT_NE(script.find(s), std::string::npos) << s << "\n" << script;
  }
  fs::remove_all(d);
}

TEST(LammpsCli, OptionsWithoutALammpsEquivalentExitTwoNamingTheOption) {
  const fs::path d = out_dir("errors");
  const std::string base = "dem export-lammps " + cfg("dem_impact.json") + " -o " + d.string() + " -q ";
  struct Case {
    std::string args, named;
  };
  for (const Case& c : {Case{"--set 'freeze={\"enabled\":true}'", "freeze"},
                        Case{"--set projectile.inertia_factor=0.45", "projectile.inertia_factor"},
                        Case{"--set gravity=moon", "gravity"},
                        Case{"--set contact.restitution=0.05", "contact.restitution"},
                        Case{"--lammps-release 2023", "--lammps-release"}}) {
    const auto r = drft(base + c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << c.args << ": " << r.err;
  }
  fs::remove_all(d);
}

TEST(LammpsCli, ClassifyWithoutAnExportExitsTwo) {
  const fs::path d = out_dir("empty");
  fs::create_directories(d);
  const auto r = drft("dem classify-lammps " + d.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("lammps_export.json"), std::string::npos) << r.err;
  fs::remove_all(d);
}

TEST(LammpsCli, ADiscIntrusionExportsAndAPlateExitsTwoNamingBody) {
  const fs::path d = out_dir("intrude");
  const std::string disc = " --set body=disc --unset plate --set 'disc={\"radius_m\":0.004,\"travel_m\":0.002}'";
  const auto ok = drft("dem export-lammps " + cfg("dem_intrude.json") + " -o " + (d / "disc").string() + " -q" + disc);
  ASSERT_EQ(ok.status, 0) << ok.err;
  const std::string script = read(d / "disc" / "in.lammps");
  for (const char* s : {"fix gravity grains gravity", "fix drive intruder move linear ", "fix log intruder ave/time 1 200 200 ",
                        "compute torque intruder property/atom tqz"}) {
    EXPECT_NE(script.find(s), std::string::npos) << s << "\n" << script;
  }
  const auto m = nlohmann::json::parse(read(d / "disc" / "lammps_export.json"));
  EXPECT_EQ(m["command"], "dem intrude");
  const auto plate = drft("dem export-lammps " + cfg("dem_intrude.json") + " -o " + (d / "plate").string() + " -q");
  EXPECT_EQ(plate.status, 2) << plate.err;
  EXPECT_NE(plate.err.find("body: plate intrusions have no LAMMPS equivalent"), std::string::npos) << plate.err;
  EXPECT_EQ(plate.err.find("run it with drft dem intrude"), std::string::npos) << plate.err;  // the command is right
  EXPECT_FALSE(fs::exists(d / "plate" / "in.lammps"));
  const auto dur = drft("dem export-lammps " + cfg("dem_intrude.json") + " -o " + (d / "dur").string() + " -q --duration-s 1" + disc);
  EXPECT_EQ(dur.status, 2) << dur.err;
  EXPECT_NE(dur.err.find("--duration-s"), std::string::npos) << dur.err;
  const auto unrun = drft("dem classify-lammps " + (d / "disc").string());
  EXPECT_EQ(unrun.status, 2) << unrun.err;
  EXPECT_NE(unrun.err.find("intruder.txt"), std::string::npos) << unrun.err;
  fs::remove_all(d);
}

}  // namespace
