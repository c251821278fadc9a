// drft dem export-lammps CONFIG -o DIR: a `dem impact` case as a LAMMPS deck;
// drft dem classify-lammps DIR: the LAMMPS run judged by drft's outcome rules (docs/dem.md, "LAMMPS bridge").
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/metadata.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/dem_config.hpp"
#include "drft/dem/dem_output.hpp"
#include "drft/dem/lammps_classify.hpp"
#include "drft/dem/lammps_deck.hpp"
#include "drft/dem/lammps_intrude.hpp"
#include "drft/dem/lammps_map.hpp"

namespace drft::cli {

namespace {

using namespace drft::dem;

struct ExportOptions {
  JobOptions job;
  std::string release = "2021";
  double duration_s = 0.0;
};

void print_export(const ExportOptions& o, const nlohmann::json& m, std::size_t grains, const char* what) {
  if (o.job.quiet) return;
  std::printf("export-lammps: %zu grains + %s, dt %.4g s, %lld steps, LAMMPS %s conventions\n", grains, what,
              m.at("dt_s").get<double>(), m.at("run_steps").get<long long>(), o.release.c_str());
  std::printf("  pair_coeff * * %s\n", m.at("pair_coeff").get<std::string>().c_str());
  for (const auto& n : m.at("not_mapped")) std::printf("  not mapped: %s\n", n.get<std::string>().c_str());
  std::printf("  wrote %s/{bed.data,in.lammps,lammps_export.json,run_all.sh}; run: NP=2 %s/run_all.sh, then "
              "drft dem classify-lammps %s\n",
              o.job.out_dir.c_str(), o.job.out_dir.c_str(), o.job.out_dir.c_str());
}

int run_export(const ExportOptions& o) {
  const nlohmann::json root = load_config(o.job);
  const std::string dir = std::filesystem::path(o.job.config).parent_path().string();
  LammpsExportOptions opts;
  opts.release = parse_lammps_release(o.release);
  opts.duration_s = o.duration_s;
  if (root.is_object() && root.contains("body")) {  // a `dem intrude` config
    const IntrudeJob job = read_intrude_job(root, dir);
    if (o.duration_s > 0.0) throw ConfigError("--duration-s", "--duration-s: an intrusion runs over its travel (disc.travel_m)");
    const Bed bed = load_bed(job.bed_path);
    dry_run_point(o.job.dry_run, [&] { return "a LAMMPS intrusion deck of " + std::to_string(bed.grains.size()) + " grains"; });
    print_export(o, export_intrude_deck(job, bed, opts, o.job.out_dir), bed.grains.size(), "driven disc");
    return kExitOk;
  }
  const ImpactJob job = read_impact_job(root, dir);
  const Bed bed = load_bed(job.bed_path);
  dry_run_point(o.job.dry_run, [&] { return "a LAMMPS deck of " + std::to_string(bed.grains.size()) + " grains"; });
  print_export(o, export_impact_deck(job, bed, opts, o.job.out_dir), bed.grains.size(), "projectile");
  return kExitOk;
}

struct ClassifyOptions {
  std::string dir;
  std::string out_dir;  // empty: DIR
  bool quiet = false;
};

int classify_intrusion(const ClassifyOptions& o, const nlohmann::json& m) {
  IntrusionResult r = read_lammps_intrusion(o.dir, m);
  const LammpsRunCost cost = read_lammps_log(o.dir + "/log.lammps");
  r.wall_seconds = cost.loop_seconds;
  const std::string out = o.out_dir.empty() ? o.dir : o.out_dir;
  ensure_directory(out);
  write_force_log_csv(out + "/force_log.csv", r, 1.0);
  std::optional<std::pair<double, double>> fit;
  if (m.at("fit_depth_m").is_array()) fit = std::make_pair(m["fit_depth_m"][0].get<double>(), m["fit_depth_m"][1].get<double>());
  nlohmann::json summary = {{"command", "dem classify-lammps"}};
  summary.update(intrusion_summary_json(r, false, 1.0, m.at("grains").get<std::size_t>(), fit, m.at("config")));
  summary["engine"] = lammps_engine_json(m, cost);
  summary["metadata"] = run_metadata();
  write_file_atomic(out + "/summary.json", summary.dump(2) + "\n");
  if (!o.quiet) {
    const auto& last = r.samples.back();
    std::printf("intrude (disc, LAMMPS, %d ranks, %.3g s loop): %zu samples, final depth %.4g m, force (%.4g, %.4g) N "
                "per metre of thickness\n",
                cost.ranks, cost.loop_seconds, r.samples.size(), last.depth_m, last.fx_npm, last.fz_npm);
    std::printf("  wrote %s/summary.json, %s/force_log.csv\n", out.c_str(), out.c_str());
  }
  return kExitOk;
}

int run_classify(const ClassifyOptions& o) {
  if (is_lammps_map_export(o.dir)) return classify_lammps_map(o.dir, o.out_dir, o.quiet);
  const nlohmann::json manifest = read_lammps_manifest(o.dir);
  if (is_intrude_manifest(manifest)) return classify_intrusion(o, manifest);
  const LammpsCaseResult c = classify_lammps_deck(o.dir, "dem classify-lammps");
  const ImpactResult& r = c.result;
  const std::string out = o.out_dir.empty() ? o.dir : o.out_dir;
  write_lammps_case(c, out);
  if (!o.quiet) {
    const double R = r.radius_m;
    const nlohmann::json& e = c.summary.at("engine");
    std::printf("%s (%s): Fr %.4g, %.4g deg (LAMMPS, %d ranks, %.3g s loop): max depth %.3f R, end t %.4g s\n",
                to_string(r.outcome).c_str(), r.reason.c_str(), r.froude, rad_to_deg(r.angle_rad),
                e.at("ranks").get<int>(), r.wall_seconds, r.max_depth_m / R, r.end_time_s);
    std::printf("  wrote %s/summary.json, %s/trajectory.csv\n", out.c_str(), out.c_str());
  }
  return kExitOk;
}

}  // namespace

void add_dem_lammps_commands(CLI::App& dem, int& exit_code) {
  auto eo = std::make_shared<ExportOptions>();
  CLI::App* ex = dem.add_subcommand("export-lammps", "Write a `dem impact` or disc `dem intrude` case as a LAMMPS "
                                                     "deck (data file, input script, manifest, run_all.sh)");
  add_job_options(*ex, eo->job, "out/lammps", "launch.froude=5");
  ex->add_option("--lammps-release", eo->release,
                 "Contact-law conventions of the LAMMPS that will run it: 2021 (29 Sep 2021, Debian) or 2026")
      ->capture_default_str();
  ex->add_option("--duration-s", eo->duration_s,
                 "Simulated time after the nominal launch [s] (default: outcome.t_max_scaled sqrt(R/g))");
  ex->footer("Example:\n  drft dem export-lammps data/configs/dem_impact.json -o out/lammps\n"
             "  NP=2 out/lammps/run_all.sh && drft dem classify-lammps out/lammps\n"
             "Exit status: 0 success, 2 bad usage, bad config or an option with no LAMMPS equivalent.");
  ex->callback([eo, &exit_code]() { exit_code = guarded_job(eo->job.config, "dem export-lammps", [&] { return run_export(*eo); }); });

  auto co = std::make_shared<ClassifyOptions>();
  CLI::App* cl = dem.add_subcommand("classify-lammps", "Judge a LAMMPS run of an exported deck by drft's outcome "
                                                       "rules: summary.json + trajectory.csv (an intrusion: force_log.csv; "
                                                       "a map export: the map)");
  cl->add_option("DIR", co->dir, "Directory written by export-lammps, after the LAMMPS run")->required();
  cl->add_option("-o,--out", co->out_dir, "Output directory (default DIR)");
  cl->add_flag("-q,--quiet", co->quiet, "No summary line on stdout");
  cl->footer("Example:\n  drft dem classify-lammps out/lammps\n"
             "Exit status: 0 success (any outcome), 2 bad usage or a missing or malformed LAMMPS output.");
  cl->callback([co, &exit_code]() { exit_code = guarded([&] { return run_classify(*co); }); });
}

}  // namespace drft::cli
