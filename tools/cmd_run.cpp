// drft run CONFIG.json [-o DIR] [--set KEY=VALUE]...: one impact.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/solver/impact.hpp"
#include "drft/solver/impact_config.hpp"
#include "drft/solver/impact_output.hpp"

namespace drft::cli {

namespace {
int run_once(const JobOptions& opts) {
  const nlohmann::json root = load_config(opts);
  const std::string dir = std::filesystem::path(opts.config).parent_path().string();
  const ImpactSpec spec = read_impact_config(root, dir);
  dry_run_point(opts.dry_run, [&] {
    char buf[160];
    std::snprintf(buf, sizeof buf, "1 impact (Fr %.4g, %.4g deg, g %.4g m/s^2, medium %s)", spec.launch.froude,
                  rad_to_deg(spec.launch.angle_rad), spec.gravity_mps2, spec.medium.name.c_str());
    return std::string(buf);
  });
  const ImpactResult r = run_impact(spec);
  write_impact_outputs(opts.out_dir, spec, r);
  if (!opts.quiet) {
    const double R = spec.projectile.radius_m;
    std::printf("%s: Fr %.4g, %.4g deg, g %.4g m/s^2 (v0 %.4g m/s): max depth %.4f R (%.4g m), end t %.4g s, "
                "%ld RHS evaluations, %.2f ms\n",
                to_string(r.outcome).c_str(), spec.launch.froude, rad_to_deg(spec.launch.angle_rad),
                spec.gravity_mps2, speed_from_froude(spec.launch.froude, spec.gravity_mps2, R),
                r.max_depth_over_radius, r.max_depth_over_radius * R,
                r.end_time_scaled * time_scale(spec.gravity_mps2, R), r.stats.rhs_evals,
                r.stats.wall_seconds * 1e3);
    if (r.outcome == Outcome::Unresolved) std::printf("  unresolved: %s\n", r.reason.c_str());
    if (spec.projectile.mass_convention != ProjectileConvention::PerMetre ||
        spec.projectile.given_mass_convention != spec.projectile.mass_convention) {
      std::printf("  projectile mass %.6g (%s, medium %s): %s\n", spec.projectile.mass_per_length_kgpm,
                  to_string(spec.projectile.mass_convention), spec.medium.name.c_str(), spec.projectile.mass_rule.c_str());
    }
    std::printf("  wrote %s/summary.json and %s/trajectory.csv\n", opts.out_dir.c_str(), opts.out_dir.c_str());
  }
  if (is_run_failure(r)) return kExitRuntime;
  return kExitOk;
}
}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<JobOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Solve one impact: summary.json + trajectory.csv");
  cmd->footer(
      "Example:\n  drft run data/configs/paper_example.json -o out/example --set gravity=moon\n"
      "Exit status: 0 solved (any outcome), 2 bad usage or config, 3 solver failure.");
  add_job_options(*cmd, *opts, "out/run", "launch.angle_deg=30");
  cmd->callback([opts, &exit_code]() { exit_code = guarded_job(opts->config, "run", [&] { return run_once(*opts); }); });
}

}  // namespace drft::cli
