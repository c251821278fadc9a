// `drft run` end to end (README.md, One impact; docs/errors.md): exit codes, summary.json keys, trajectory.csv header,
// the paper example at three gravities, bad configs.
//
// Independent answers: the file contracts of README.md (One impact), the exit-status contract of docs/errors.md, and
// exact Froude scaling (same Fr -> same outcome and max depth / R at every gravity, design §6.3).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct Cmd {
  int code = -1;
  std::string out, err;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(DRFT_BUILD_DIR) / "test-out" / "cli_run" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// build/drft ARGS with stdout / stderr captured into files beside the outputs.
Cmd drft(const std::string& args, const std::string& scratch) {
  const std::string out = scratch + "/stdout.txt", err = scratch + "/stderr.txt";
  const std::string cmd = std::string("'") + DRFT_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  Cmd r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

std::string example() { return std::string(DRFT_SOURCE_DIR) + "/data/configs/paper_example.json"; }

const char* kHeader =
    "t_s,x_m,z_m,phi_rad,vx_mps,vz_mps,omega_radps,t_scaled,x_over_radius,z_over_radius,froude";

TEST(CliRun, PaperExampleAtThreeGravities) {
  const std::string base = fresh_dir("gravities");
  nlohmann::json first;
  for (const char* g : {"earth", "moon", "bennu"}) {
    const std::string out = base + "/" + g;
    const Cmd r = drft("run '" + example() + "' -o '" + out + "' --set gravity=" + g, base);
    ASSERT_EQ(r.code, 0) << g << ": " << r.err;
    ASSERT_TRUE(fs::exists(out + "/summary.json")) << g;
    ASSERT_TRUE(fs::exists(out + "/trajectory.csv")) << g;
    const nlohmann::json s = nlohmann::json::parse(read_text(out + "/summary.json"));
    // README.md, One impact: outcome, inputs echoed, max depth [m and /R], contact and end times [s and
    // scaled], event log, final state, solver stats, resolved config, metadata.
    for (const char* key : {"outcome", "inputs", "max_depth_m", "max_depth_over_radius", "first_contact_time_s",
                            "first_contact_time_scaled", "end_time_s", "end_time_scaled", "events", "final_state",
                            "solver_stats", "projectile_mass", "medium_file", "config", "metadata"}) {
      EXPECT_TRUE(s.contains(key)) << g << ": summary.json lacks " << key;
    }
    for (const char* old_name : {"contact_time_s", "contact_time_scaled"}) {  // renamed: one name, one meaning
      EXPECT_FALSE(s.contains(old_name)) << g << ": summary.json still has " << old_name;
    }
    for (const char* key : {"froude", "angle_deg", "gravity_mps2", "speed_mps"}) {
      EXPECT_TRUE(s["inputs"].contains(key)) << g << ": inputs lack " << key;
    }
    for (const char* key : {"steps", "rhs_evaluations", "root_evaluations", "wall_seconds"}) {
      EXPECT_TRUE(s["solver_stats"].contains(key)) << g << ": solver_stats lack " << key;
    }
    EXPECT_TRUE(s["events"].is_array());
    EXPECT_EQ(s["events"][0]["name"], "launch");
    EXPECT_NE(s["outcome"], "unresolved") << s["reason"];
    EXPECT_NEAR(s["inputs"]["froude"].get<double>(), 24.87, 1e-12);
    EXPECT_NEAR(s["max_depth_m"].get<double>(), s["max_depth_over_radius"].get<double>() * 0.00808, 1e-12);
    // Speed echoes Fr sqrt(g R).
    const double gv = s["inputs"]["gravity_mps2"].get<double>();
    EXPECT_NEAR(s["inputs"]["speed_mps"].get<double>(), 24.87 * std::sqrt(gv * 0.00808), 1e-9);
    std::istringstream csv(read_text(out + "/trajectory.csv"));
    std::string header, row;
    std::getline(csv, header);
    EXPECT_EQ(header, kHeader);
    ASSERT_TRUE(static_cast<bool>(std::getline(csv, row)));
    int commas = 0;
    for (char c : row) commas += c == ',';
    EXPECT_EQ(commas, 10);
    if (first.is_null()) {
      first = s;
    } else {
      EXPECT_EQ(s["outcome"], first["outcome"]) << g;
      EXPECT_NEAR(s["max_depth_over_radius"].get<double>(), first["max_depth_over_radius"].get<double>(), 1e-9)
          << g;
      // Times scale with sqrt(g_earth / g).
      EXPECT_NEAR(s["end_time_scaled"].get<double>(), first["end_time_scaled"].get<double>(), 1e-9) << g;
    }
  }
}

TEST(CliRun, BadConfigExitsTwoNamesThePathAndWritesNothing) {
  const std::string base = fresh_dir("bad");
  struct Bad {
    std::string set, path;
  };
  const Bad cases[] = {{"launch.angle_deg=95", "launch.angle_deg = 95"},
                       {"projectile.radius_m=-1", "projectile.radius_m = -1"},
                       {"gravity=jupiter", "gravity = \"jupiter\""},
                       {"solver.rtoll=1e-3", "solver.rtoll"}};
  int i = 0;
  for (const auto& c : cases) {
    const std::string out = base + "/case" + std::to_string(i++);
    const Cmd r = drft("run '" + example() + "' -o '" + out + "' --set " + c.set, base);
    EXPECT_EQ(r.code, 2) << c.set << ": " << r.err;
    EXPECT_NE(r.err.find("error: " + c.path), std::string::npos) << c.set << ": " << r.err;
    EXPECT_FALSE(fs::exists(out + "/summary.json")) << c.set;
    EXPECT_FALSE(fs::exists(out + "/trajectory.csv")) << c.set;
  }
  // A config file that is not JSON.
  const std::string broken = base + "/broken.json";
  std::ofstream(broken) << "{ \"launch\": ";
  const Cmd r = drft("run '" + broken + "' -o '" + base + "/broken_out'", base);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(broken), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(base + "/broken_out/summary.json"));
  // A missing config file.
  const Cmd m = drft("run '" + base + "/nope.json' -o '" + base + "/nope_out'", base);
  EXPECT_EQ(m.code, 2) << m.err;
  EXPECT_FALSE(fs::exists(base + "/nope_out/summary.json"));
}

TEST(CliRun, HelpExitsZero) {
  const std::string base = fresh_dir("help");
  const Cmd top = drft("--help", base);
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.out.find("run"), std::string::npos);
  const Cmd run = drft("run --help", base);
  EXPECT_EQ(run.code, 0);
  EXPECT_NE(run.out.find("--set"), std::string::npos);
  const Cmd none = drft("run", base);  // missing CONFIG: usage error
  EXPECT_EQ(none.code, 2);
}

TEST(CliRun, UnresolvedByTimeLimitStillExitsZeroWithReason) {
  // Exit 0 for any solved outcome (docs/errors.md, exit statuses); a t_max hit is unresolved with a reason.
  const std::string base = fresh_dir("tmax");
  const Cmd r = drft("run '" + example() + "' -o '" + base + "/out' --set solver.t_max_scaled=0.01", base);
  EXPECT_EQ(r.code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(read_text(base + "/out/summary.json"));
  EXPECT_EQ(s["outcome"], "unresolved");
  EXPECT_FALSE(s["reason"].get<std::string>().empty());
}

}  // namespace
