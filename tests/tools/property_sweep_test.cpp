// Property-based sweep: configs drawn (seeded, reproducible) from the documented ranges of the keys of
// `drft run`, `drft map`, `drft dem bed` and `drft dem impact` (docs/errors.md). For every config:
// no crash or signal, exit status 0, 2 or 3 only, no non-finite number in any output, every run
// classified or `unresolved` with a reason, wall time bounded.
//
// DRFT runs go through the library in-process (read_impact_config + run_impact: exit 2 = ConfigError,
// exit 3 = is_run_failure); maps, beds and DEM impacts go through the CLI binary on tiny beds. Keys that
// only scale the cost (solver.max_steps, solver.t_max_scaled, DEM outcome.t_max_scaled, settle times,
// grain counts) are drawn from the lower end of their ranges so the sweep stays within about a minute on
// two cores; output.max_rows is drawn low so that the row bound is exercised as well.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drft/common/error.hpp"
#include "drft/common/outcome.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/impact_config.hpp"
#include "map_cli_util.hpp"
#include "subprocess_util.hpp"

namespace drft {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::uint64_t kSeed = 20240614;
#if defined(__SANITIZE_ADDRESS__)
constexpr int kRunCases = 500;  // the same stream, cut short: sanitizers make each run several times slower
#else
constexpr int kRunCases = 2000;
#endif
constexpr int kMapCases = 12;
constexpr int kDemImpactCases = 10;
constexpr int kDemBedCases = 4;

// Draws from a std::mt19937_64 stream by explicit formulas (the std distributions differ between
// standard libraries; these do not).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  long integer(long lo, long hi) { return lo + static_cast<long>(rng_() % static_cast<std::uint64_t>(hi - lo + 1)); }
  bool chance(double p) { return unit() < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(integer(0, static_cast<long>(v.size()) - 1))]; }

 private:
  std::mt19937_64 rng_;
};

json gravity(Draw& d) {
  if (d.chance(0.5)) return d.pick(std::vector<std::string>{"earth", "moon", "mars", "bennu", "ceres"});
  return d.log_uniform(1e-5, 999.0);
}

json drft_run_config(Draw& d) {
  json c;
  c["gravity"] = gravity(d);
  c["medium"] = d.pick(std::vector<std::string>{"generic_li2013", "dem2d_sphere"});
  c["projectile"] = {{"radius_m", d.log_uniform(1e-4, 99.0)}, {"inertia_factor", d.uniform(0.01, 1.0)}};
  if (d.chance(0.5)) c["projectile"]["density_kgpm3"] = d.log_uniform(1.0, 9.9e5);
  c["launch"] = {{"angle_deg", d.uniform(0.01, 90.0)}};
  if (d.chance(0.8)) {
    c["launch"]["froude"] = d.log_uniform(0.01, 1000.0);
  } else {
    c["launch"]["speed_mps"] = d.log_uniform(0.01, 1e4);
  }
  if (d.chance(0.3)) c["launch"]["height_over_radius"] = d.log_uniform(1e-3, 1e4);
  if (d.chance(0.3)) c["launch"]["spin_radps"] = d.uniform(-1e3, 1e3);
  json s;
  s["method"] = d.pick(std::vector<std::string>{"bdf", "bdf", "adams", "fixed_rk4"});
  if (d.chance(0.3)) s["rtol"] = d.log_uniform(1e-10, 0.1);
  if (d.chance(0.3)) s["atol_scaled"] = d.log_uniform(1e-12, 0.1);
  s["max_steps"] = d.chance(0.15) ? d.integer(1, 500) : d.integer(1000, 20000);
  if (d.chance(0.5)) s["t_max_scaled"] = d.log_uniform(1e-3, 1e2);
  if (d.chance(0.4)) s["dt_scaled"] = d.log_uniform(1e-5, 1.0);
  if (d.chance(0.3)) s["max_step_scaled"] = d.log_uniform(1e-4, 1e6);
  if (d.chance(0.3)) s["initial_step_scaled"] = d.log_uniform(1e-12, 1.0);
  if (d.chance(0.3)) {
    s["integration"] = {{"mode", d.pick(std::vector<std::string>{"arc", "polygon"})},
                        {"order", d.integer(1, 100)},
                        {"transition_order", d.integer(1, 100)},
                        {"segments", d.integer(3, 100)},
                        {"v_reg_scaled", d.uniform(0.0, 1.0)}};
  }
  c["solver"] = s;
  if (d.chance(0.4)) {
    c["outcome"] = {{"kappa", d.uniform(0.01, 1.0)},
                    {"rollout_travel_over_radius", d.log_uniform(1e-3, 1e6)},
                    {"rest_speed_scaled", d.log_uniform(1e-6, 10.0)},
                    {"ricochet_min_apex_over_radius", d.log_uniform(1e-4, 1e3)}};
  }
  c["output"] = {{"trajectory", d.chance(0.7)}, {"max_rows", d.integer(1, 100000)}};
  if (d.chance(0.6)) c["output"]["sample_every_scaled"] = d.log_uniform(1e-12, 1e3);
  if (d.chance(0.02)) c["launch"]["angle_deg"] = d.uniform(-10.0, 200.0);  // out of range now and then
  return c;
}

bool finite_state(const ScaledState& s) {
  return std::isfinite(s.x) && std::isfinite(s.z) && std::isfinite(s.phi) && std::isfinite(s.vx) &&
         std::isfinite(s.vz) && std::isfinite(s.omega);
}

// One in-process `drft run`: the exit status it would have, with every property checked.
int run_in_process(const json& cfg, std::string& why, std::string& reason) {
  ImpactSpec spec;
  try {
    spec = read_impact_config(cfg, std::string(DRFT_SOURCE_DIR) + "/data/configs");
  } catch (const ConfigError& e) {
    if (std::string(e.what()).empty()) why = "empty ConfigError";
    reason = std::string(e.what()).find("; at most") != std::string::npos ? "bound" : "range";
    return 2;
  }
  ImpactResult r;
  try {
    r = run_impact(spec);
  } catch (const Error& e) {
    return 3;  // reported by the CLI as error: ... with exit 3
  }
  if (r.outcome == Outcome::Unresolved && r.reason.empty()) why = "unresolved without a reason";
  reason = r.outcome == Outcome::Unresolved ? r.reason.substr(0, r.reason.find_first_of("(0123456789")) : to_string(r.outcome);
  if (!std::isfinite(r.max_depth_over_radius) || !std::isfinite(r.end_time_scaled) || !finite_state(r.final_state)) {
    why = "non-finite summary value";
  }
  for (const auto& e : r.events) {
    if (!std::isfinite(e.t_scaled) || !finite_state(e.state)) why = "non-finite event " + e.name;
  }
  for (const auto& p : r.trajectory) {
    if (!std::isfinite(p.t_scaled) || !finite_state(p.state)) why = "non-finite trajectory row";
  }
  if (static_cast<double>(r.trajectory.size()) > spec.output.max_rows + 1000.0) why = "more rows than output.max_rows";
  return is_run_failure(r) ? 3 : 0;
}

TEST(PropertySweep, DrftRunsAlwaysClassifyOrExplain) {
  Draw d(kSeed);
  int counts[4] = {0, 0, 0, 0};
  std::map<std::string, int> tally;  // exit status and outcome / reason
  double slowest = 0;
  int slowest_case = -1;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < kRunCases; ++k) {
    const json cfg = drft_run_config(d);
    std::string why, reason;
    const auto c0 = std::chrono::steady_clock::now();
    const int code = run_in_process(cfg, why, reason);
    ++tally[std::to_string(code) + " " + reason];
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    ASSERT_TRUE(why.empty()) << "case " << k << ": " << why << "\n" << cfg.dump();
    // A hang guard, not a speed test: bounded work ends in well under a second on an idle machine.
    ASSERT_LT(seconds, 120.0) << "case " << k << " took " << seconds << " s\n" << cfg.dump();
    ASSERT_TRUE(code == 0 || code == 2 || code == 3);
    ++counts[code];
    if (seconds > slowest) slowest = seconds, slowest_case = k;
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("drft run sweep: %d configs, %d solved, %d refused (exit 2), %d failed (exit 3), %.1f s (slowest: "
              "case %d, %.3f s)\n", kRunCases, counts[0], counts[2], counts[3], total, slowest_case, slowest);
  for (const auto& kv : tally) std::printf("  %5d  exit %s\n", kv.second, kv.first.c_str());
  EXPECT_GT(counts[0], kRunCases / 3);  // the sweep mostly solves, it does not only exercise the reader
}

// ---- through the CLI -------------------------------------------------------------------------

struct CliRun {
  test::ChildExit exit;
  std::string err;
  double seconds = 0;
};

CliRun run_cli(const std::vector<std::string>& args, const std::string& dir, int timeout_s) {
  fs::create_directories(dir);
  const auto t0 = std::chrono::steady_clock::now();
  CliRun r;
  r.exit = test::wait_child(test::spawn_drft(args, {dir + "/stdout.log", dir + "/stderr.log", ""}), timeout_s);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.err = test::slurp(dir + "/stderr.log");
  return r;
}

// Any NaN / infinity in a text output (CSV) or a null where a number belongs (JSON writes NaN as null).
void expect_finite_outputs(const std::string& out, const std::string& what) {
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(out, ec)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    const std::string text = test::slurp(e.path().string());
    if (name.size() > 4 && name.substr(name.size() - 4) != ".png") {  // one outcome vocabulary in every text output
      EXPECT_EQ(text.find("roll-out"), std::string::npos) << what << ": " << name << " says roll-out";
      EXPECT_EQ(text.find("full-stop"), std::string::npos) << what << ": " << name << " says full-stop";
    }
    if (name.size() > 4 && name.substr(name.size() - 4) == ".csv") {
      for (const char* bad : {"nan", "inf", "NaN", "Inf"}) {
        // status and reason columns are text; numbers never spell these
        std::size_t p = 0;
        while ((p = text.find(bad, p)) != std::string::npos) {
          const bool word = (p == 0 || text[p - 1] == ',') &&
                            (p + 3 >= text.size() || text[p + 3] == ',' || text[p + 3] == '\n');
          EXPECT_FALSE(word) << what << ": " << name << " holds " << bad;
          p += 3;
        }
      }
    }
    if (name == "summary.json") {
      const json j = json::parse(text, nullptr, false);
      ASSERT_FALSE(j.is_discarded()) << what << ": summary.json does not parse";
      if (j.contains("outcome")) {
        const std::string o = j["outcome"].get<std::string>();
        EXPECT_TRUE(parse_outcome(o).has_value() && to_string(*parse_outcome(o)) == o) << what << ": outcome " << o;
        if (o == "unresolved") {
          EXPECT_FALSE(j.value("reason", "").empty()) << what << ": unresolved without reason";
        }
      }
    }
  }
}

void expect_clean_exit(const CliRun& r, const std::string& what, int timeout_s) {
  ASSERT_FALSE(r.exit.timed_out) << what << ": no exit within " << timeout_s << " s";
  ASSERT_TRUE(r.exit.exited) << what << ": signal " << r.exit.signal << "\n" << r.err;
  EXPECT_TRUE(r.exit.code == 0 || r.exit.code == 2 || r.exit.code == 3) << what << ": exit " << r.exit.code;
  if (r.exit.code == 2) {
    EXPECT_NE(r.err.find("error:"), std::string::npos) << what << ": " << r.err;
  }
  EXPECT_EQ(r.err.find("internal"), std::string::npos) << what << ": " << r.err;
}

std::string write_config(const std::string& dir, const json& cfg) {
  fs::create_directories(dir);
  const std::string path = dir + "/config.json";
  std::ofstream(path) << cfg.dump(2);
  return path;
}

const std::string kSweepDir = std::string(DRFT_BUILD_DIR) + "/test-out/sweep";

TEST(PropertySweep, MapsThroughTheCli) {
  Draw d(kSeed + 1);
  for (int k = 0; k < kMapCases; ++k) {
    json cfg = drft_run_config(d);
    cfg.erase("launch");
    cfg["output"].erase("trajectory");
    cfg.erase("output");
    cfg["gravity"] = d.chance(0.5) ? json::array({gravity(d), gravity(d)}) : gravity(d);
    const double fr = d.log_uniform(0.01, 1000.0), a = d.uniform(0.01, 90.0);
    cfg["map"] = {{"froude", {{"min", fr}, {"max", std::min(1000.0, fr * d.uniform(1.0, 3.0))}, {"count", d.integer(1, 4)}}},
                  {"angle_deg", {{"min", a}, {"max", std::min(90.0, a + d.uniform(0.0, 30.0))}, {"count", d.integer(1, 4)}}},
                  {"refine", {{"mode", d.pick(std::vector<std::string>{"full", "adaptive"})}, {"coarse_step", 2}}}};
    if (cfg["map"]["froude"]["min"] == cfg["map"]["froude"]["max"]) cfg["map"]["froude"]["count"] = 1;
    if (cfg["map"]["angle_deg"]["min"] == cfg["map"]["angle_deg"]["max"]) cfg["map"]["angle_deg"]["count"] = 1;
    const std::string dir = kSweepDir + "/map_" + std::to_string(k);
    fs::remove_all(dir);
    const CliRun r = run_cli({"map", write_config(dir, cfg), "-o", dir + "/out", "--threads", "1"}, dir, 120);
    const std::string said = test::slurp(dir + "/stdout.log");
    EXPECT_EQ(said.find("roll-out"), std::string::npos) << said;
    EXPECT_EQ(said.find("full-stop"), std::string::npos) << said;
    const std::string what = "map case " + std::to_string(k) + " " + cfg.dump();
    expect_clean_exit(r, what, 120);
    EXPECT_LT(r.seconds, 300.0) << what;  // a hang guard (sanitized builds are slow), not a speed test
    expect_finite_outputs(dir + "/out", what);
  }
}

const json kContact = {{"normal", "hertz_material"}, {"damping", "tsuji"},       {"tangential", "mindlin"},
                       {"youngs_modulus_pa", 5e9},   {"poisson_ratio", 0.3},     {"restitution", 0.5},
                       {"friction", 0.5}};

json dem_bed_config(Draw& d) {
  json c = {{"gravity", "earth"},
            {"seed", d.integer(0, 1000)},
            {"grains",
             {{"count", d.integer(20, 150)},
              {"mean_diameter_m", d.uniform(1.5e-3, 3e-3)},
              {"polydispersity", d.uniform(0.0, 0.3)},
              {"density_kgpm3", d.uniform(1000.0, 4000.0)},
              {"mass_model", d.pick(std::vector<std::string>{"slab", "disc", "sphere"})}}},
            {"box", {{"width_m", d.uniform(0.03, 0.05)}}},
            {"contact", kContact},
            {"settle", {{"max_time_s", d.uniform(0.02, 0.08)}}},
            {"output", {{"frames", "none"}}}};
  if (d.chance(0.3)) c["time"] = {{"dt_s", d.log_uniform(1e-7, 1e-4)}};  // some above t_c / 5: refused
  return c;
}

TEST(PropertySweep, DemBedsAndImpactsThroughTheCli) {
  Draw d(kSeed + 2);
  // The bed the impacts use: drawn too, then built once (a few hundred grains at most).
  std::string bed_file;
  for (int k = 0; k < kDemBedCases; ++k) {
    const json cfg = dem_bed_config(d);
    const std::string dir = kSweepDir + "/dem_bed_" + std::to_string(k);
    fs::remove_all(dir);
    const CliRun r = run_cli({"dem", "bed", write_config(dir, cfg), "-o", dir + "/out", "-q"}, dir, 120);
    const std::string what = "dem bed case " + std::to_string(k) + " " + cfg.dump();
    expect_clean_exit(r, what, 120);
    expect_finite_outputs(dir + "/out", what);
    if (r.exit.code == 0 && bed_file.empty() && cfg["grains"]["mass_model"] != "sphere") bed_file = dir + "/out/bed.bed";
  }
  if (bed_file.empty()) {  // every drawn bed refused: the impacts still need one
    const std::string dir = kSweepDir + "/dem_bed_fallback";
    json cfg = dem_bed_config(d);
    cfg.erase("time");
    const CliRun r = run_cli({"dem", "bed", write_config(dir, cfg), "-o", dir + "/out", "-q"}, dir, 120);
    ASSERT_EQ(r.exit.code, 0) << r.err;
    bed_file = dir + "/out/bed.bed";
  }
  const json header = json::parse(test::slurp(bed_file).substr(15, test::slurp(bed_file).find('\n', 15) - 15), nullptr, false);
  for (int k = 0; k < kDemImpactCases; ++k) {
    json cfg = {{"bed", bed_file},
                {"contact", kContact},
                {"projectile", {{"radius_m", d.uniform(1e-3, 4e-3)}, {"density_kgpm3", d.uniform(1000.0, 8000.0)}}},
                {"launch", {{"froude", d.log_uniform(0.5, 30.0)}, {"angle_deg", d.uniform(5.0, 90.0)}}},
                {"outcome", {{"t_max_scaled", d.uniform(0.5, 4.0)}}},
                {"output", {{"frames", "none"}, {"sample_every_steps", d.integer(1, 100)}}}};
    if (header.is_object() && header.contains("walls")) {  // near the middle, now and then anywhere (refused)
      const double l = header["walls"].value("left_x_m", 0.0), w = header["walls"].value("right_x_m", 0.04) - l;
      cfg["launch"]["x_m"] = l + w * (d.chance(0.8) ? d.uniform(0.4, 0.6) : d.uniform(-0.5, 1.5));
    }
    if (d.chance(0.3)) cfg["time"] = {{"dt_s", d.log_uniform(1e-7, 1e-4)}};
    const std::string dir = kSweepDir + "/dem_impact_" + std::to_string(k);
    fs::remove_all(dir);
    const CliRun r = run_cli({"dem", "impact", write_config(dir, cfg), "-o", dir + "/out", "-q"}, dir, 120);
    const std::string what = "dem impact case " + std::to_string(k) + " " + cfg.dump();
    expect_clean_exit(r, what, 120);
    EXPECT_LT(r.seconds, 300.0) << what;  // a hang guard (sanitized builds are slow), not a speed test
    expect_finite_outputs(dir + "/out", what);
  }
}

}  // namespace
}  // namespace drft
