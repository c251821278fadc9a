#include "drft/calibration/job.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "drft/common/atomic_file.hpp"
#include "drft/dem/bed.hpp"
#include "drft/dem/bed_io.hpp"
#include "drft/dem/time_step.hpp"
#include "drft/solver/medium.hpp"

namespace drft::calibration {

namespace {

using nlohmann::json;

void note(const JobOptions& o, const std::string& s) {
  if (o.note) o.note(s);
}

dem::ProgressFn stop_when_cancelled(const JobOptions& o) {
  return [cancel = o.cancel](double, double) { throw_if_cancelled(cancel, "calibration stopped; rerun with --resume"); };
}

// A bed cached in the work directory under `stem`.bed with `stem`.key.json holding
// what it was made from; with resume an existing bed with the same key is reused.
bool load_cached_bed(const std::string& stem, const json& key, bool resume, dem::Bed& bed) {
  if (!resume) return false;
  std::ifstream in(stem + ".key.json");
  if (!in || !std::filesystem::exists(stem + ".bed")) return false;
  try {
    if (json::parse(in) != key) return false;
  } catch (const std::exception&) {
    return false;
  }
  bed = dem::load_bed(stem + ".bed");
  return true;
}

void store_bed(const std::string& stem, const json& key, const dem::Bed& bed) {
  dem::save_bed(bed, stem + ".bed");
  write_file_atomic(stem + ".key.json", key.dump(2) + "\n");
}

dem::Bed build_deposit(const dem::DepositSpec& d, const dem::ContactLaw& law, const JobOptions& o,
                       const std::string& label) {
  const auto t0 = std::chrono::steady_clock::now();
  dem::SettleReport rep;
  dem::Bed bed = dem::build_bed(d, law, &rep, stop_when_cancelled(o));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s bed: %d grains, %.4g m wide, settled in %.3g s simulated (%.0f s wall)%s",
                label.c_str(), d.grain_count, d.width_m, rep.time_s, s,
                rep.converged ? "" : " (kinetic-energy threshold NOT reached)");
  note(o, buf);
  if (rep.max_overlap_over_diameter > 0.01) {
    std::snprintf(buf, sizeof buf, "warning: %s bed: largest overlap %.2g %% of d (> 1 %%)", label.c_str(),
                  100.0 * rep.max_overlap_over_diameter);
    note(o, buf);
  }
  bed.info["settle"] = {{"time_s", rep.time_s}, {"steps", rep.steps}, {"converged", rep.converged},
                        {"max_overlap_over_diameter", rep.max_overlap_over_diameter}};
  return bed;
}

dem::Bed main_bed(const CalibrationSpec& spec, const dem::ContactLaw& law, const JobOptions& o) {
  dem::Bed bed;
  const std::string stem = o.work_dir + "/bed_main";
  const json key = {{"bed", spec.bed_config}};
  if (load_cached_bed(stem, key, o.resume, bed)) {
    note(o, "main bed: reusing " + stem + ".bed");
    return bed;
  }
  bed = build_deposit(spec.bed.deposit, law, o, "main");
  bed.info["contact"] = dem::to_json(spec.bed.contact);
  store_bed(stem, key, bed);
  return bed;
}

// The replica beds: the main deposit with another seed each, settled the same way.
std::vector<dem::Bed> replica_beds(const CalibrationSpec& spec, const dem::ContactLaw& law, const JobOptions& o) {
  std::vector<dem::Bed> out;
  for (const std::uint64_t seed : spec.replica_seeds) {
    const std::string label = "replica s" + std::to_string(seed);
    const std::string stem = o.work_dir + "/bed_replica_s" + std::to_string(seed);
    json config = spec.bed_config;
    config["seed"] = seed;
    const json key = {{"bed", config}};
    dem::Bed bed;
    if (load_cached_bed(stem, key, o.resume, bed)) {
      note(o, label + " bed: reusing " + stem + ".bed");
    } else {
      dem::DepositSpec d = spec.bed.deposit;
      d.seed = seed;
      bed = build_deposit(d, law, o, label);
      bed.info["contact"] = dem::to_json(spec.bed.contact);
      store_bed(stem, key, bed);
    }
    out.push_back(std::move(bed));
  }
  return out;
}

// The wall check's bed: the main deposit made wider (and with more grains) by wall_width_factor.
std::unique_ptr<dem::Bed> wide_bed(const CalibrationSpec& spec, const dem::ContactLaw& law, const JobOptions& o) {
  if (!spec.wall_check) return nullptr;
  auto bed = std::make_unique<dem::Bed>();
  const std::string stem = o.work_dir + "/bed_wide";
  const json key = {{"bed", spec.bed_config}, {"width_factor", spec.wall_width_factor}};
  if (load_cached_bed(stem, key, o.resume, *bed)) {
    note(o, "wide bed: reusing " + stem + ".bed");
    return bed;
  }
  dem::DepositSpec d = spec.bed.deposit;
  d.width_m *= spec.wall_width_factor;
  d.grain_count = static_cast<int>(std::lround(d.grain_count * spec.wall_width_factor));
  *bed = build_deposit(d, law, o, "wide");
  store_bed(stem, key, *bed);
  return bed;
}

// The gravity check's bed: the main bed relaxed at the other gravity.
std::unique_ptr<dem::Bed> gravity_bed(const CalibrationSpec& spec, const dem::Bed& main, const dem::ContactLaw& law,
                                      const JobOptions& o) {
  if (!spec.gravity.enabled) return nullptr;
  auto bed = std::make_unique<dem::Bed>();
  const std::string stem = o.work_dir + "/bed_gravity";
  const json key = {{"bed", spec.bed_config}, {"gravity_mps2", spec.gravity.gravity_mps2}};
  if (load_cached_bed(stem, key, o.resume, *bed)) {
    note(o, "gravity bed: reusing " + stem + ".bed");
    return bed;
  }
  *bed = main;
  const dem::TimeStepChoice ts = dem::choose_time_step(law, bed->grains, 0.1, 0.0);
  dem::SettleSpec relax;
  relax.ke_fraction = 1e-4;
  relax.min_time_s = 9000 * ts.dt_s;
  relax.max_time_s = 2.0;
  const dem::SettleReport rep =
      dem::regravitate_bed(*bed, law, spec.gravity.gravity_mps2, relax, ts.dt_s, stop_when_cancelled(o));
  char buf[200];
  std::snprintf(buf, sizeof buf, "gravity bed: relaxed at %.4g m/s^2 for %.3g s%s", spec.gravity.gravity_mps2,
                rep.time_s, rep.converged ? "" : " (kinetic-energy threshold NOT reached)");
  note(o, buf);
  store_bed(stem, key, *bed);
  return bed;
}

void write_outputs(const Calibration& cal, const std::string& medium_path, const std::string& work) {
  const std::filesystem::path mp(medium_path);
  if (mp.has_parent_path()) ensure_directory(mp.parent_path().string());
  write_file_atomic(medium_path, medium_to_json(cal.medium).dump(2) + "\n");
  write_file_atomic(work + "/medium.json", medium_to_json(cal.medium).dump(2) + "\n");
  if (cal.has_table_medium) {
    write_file_atomic(work + "/alpha_table_medium.json", medium_to_json(cal.table_medium).dump(2) + "\n");
  }
  if (cal.has_speed_medium) {
    write_file_atomic(work + "/medium_lambda_speed.json", medium_to_json(cal.speed_medium).dump(2) + "\n");
  }
  write_file_atomic(work + "/alpha_table.csv", table_csv(cal));
  write_file_atomic(work + "/calibration.json", cal.calibration_json.dump(2) + "\n");
}

}  // namespace

std::string default_work_dir(const CalibrationSpec& spec) { return "out/calibrate_" + spec.name; }

JobResult run_calibration_job(const CalibrationSpec& spec, const JobOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  const dem::ContactLaw law = dem::make_contact_law(spec.bed.contact);
  const std::string& work = o.work_dir;
  ensure_directory(work);
  ensure_directory(work + "/runs");
  JobResult out;
  out.medium_path = o.medium_path.empty() ? work + "/medium.json" : o.medium_path;
  out.threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  const dem::Bed main = main_bed(spec, law, o);
  const std::unique_ptr<dem::Bed> wide = wide_bed(spec, law, o);
  const std::unique_ptr<dem::Bed> gbed = gravity_bed(spec, main, law, o);
  const std::vector<dem::Bed> replicas = replica_beds(spec, law, o);
  CalibrationBeds beds{&main, wide.get(), gbed.get(), {}};
  for (const auto& b : replicas) beds.replicas.push_back(&b);

  const std::vector<RunSpec> specs = plan_all_runs(spec, beds, law);
  double total_steps = 0.0;
  for (const auto& s : specs) total_steps += s.estimated_steps;
  char buf[200];
  std::snprintf(buf, sizeof buf, "calibrate: %zu plate runs, %.3g M steps on %zu grains (main bed), %d threads",
                specs.size(), total_steps * 1e-6, main.grains.size(), out.threads);
  note(o, buf);
  if (o.runs_started) o.runs_started(specs.size());
  out.results = run_all(specs, beds, law, out.threads, o.resume, work + "/runs", o.run_done, o.cancel);

  out.main_bed = bed_stats(main);
  std::unique_ptr<BedStats> wide_stats, g_stats;
  if (wide) wide_stats = std::make_unique<BedStats>(bed_stats(*wide));
  if (gbed) g_stats = std::make_unique<BedStats>(bed_stats(*gbed));
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::vector<BedStats> replica_stats;
  for (const auto& b : replicas) replica_stats.push_back(bed_stats(b));
  out.calibration = analyse(spec, out.results, out.main_bed, wide_stats.get(), g_stats.get(), out.wall_seconds,
                            replica_stats);
  out.runs = specs.size();
  write_outputs(out.calibration, out.medium_path, work);
  return out;
}

}  // namespace drft::calibration
