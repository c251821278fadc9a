#include "drft/calibration/plate_runs.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "drft/common/atomic_file.hpp"
#include "drft/common/error.hpp"
#include "drft/common/units.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::calibration {

namespace {

using nlohmann::json;

std::string angle_tag(double deg) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", deg);
  return buf;
}

// Grains whose disc overlaps the plate capsule at its start position (plus 5 % of r).
std::vector<bool> overlapping_grains(const dem::Bed& bed, const dem::PlateSpec& p, double x0, double z0) {
  const double ux = std::cos(p.beta_rad), uz = -std::sin(p.beta_rad);
  const double half = 0.5 * p.length_m;
  const auto& g = bed.grains;
  std::vector<bool> hit(g.size(), false);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double dx = g.x_m[i] - x0, dz = g.z_m[i] - z0;
    const double s = std::clamp(dx * ux + dz * uz, -half, half);
    const double ex = dx - s * ux, ez = dz - s * uz;
    const double reach = g.radius_m[i] * 1.05 + p.half_thickness_m;
    hit[i] = ex * ex + ez * ez < reach * reach;
  }
  return hit;
}

// A copy of the bed without the flagged grains (ids renumbered, history remapped).
dem::Bed remove_grains(const dem::Bed& bed, const std::vector<bool>& drop, int& removed) {
  dem::Bed out;
  out.walls = bed.walls;
  out.gravity_mps2 = bed.gravity_mps2;
  out.surface_z_m = bed.surface_z_m;
  out.mass_model = bed.mass_model;
  out.density_kgpm3 = bed.density_kgpm3;
  out.inertia_factor = bed.inertia_factor;
  out.info = bed.info;
  const auto& g = bed.grains;
  std::vector<int> map(g.size(), -1);
  removed = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (drop[i]) {
      ++removed;
      continue;
    }
    const std::size_t k = out.grains.add(g.x_m[i], g.z_m[i], g.radius_m[i], g.mass_kg[i], bed.inertia_factor);
    out.grains.vx_mps[k] = g.vx_mps[i];
    out.grains.vz_mps[k] = g.vz_mps[i];
    out.grains.omega_radps[k] = g.omega_radps[i];
    out.grains.phi_rad[k] = g.phi_rad[i];
    // Keep the bed's own inertia (not re-derived) in case it differs from the factor.
    out.grains.inv_inertia[k] = g.inv_inertia[i];
    map[i] = static_cast<int>(k);
  }
  for (const auto& ph : bed.contacts.pairs) {
    const int a = map[static_cast<std::size_t>(ph.i)], b = map[static_cast<std::size_t>(ph.j)];
    if (a < 0 || b < 0) continue;
    dem::PairHistory h = ph;
    h.i = std::min(a, b);
    h.j = std::max(a, b);
    out.contacts.pairs.push_back(h);
  }
  std::sort(out.contacts.pairs.begin(), out.contacts.pairs.end(),
            [](const dem::PairHistory& x, const dem::PairHistory& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
  for (const auto& wh : bed.contacts.walls) {
    const int a = map[static_cast<std::size_t>(wh.i)];
    if (a < 0) continue;
    dem::WallHistory h = wh;
    h.i = a;
    out.contacts.walls.push_back(h);
  }
  return out;
}

json samples_json(const std::vector<dem::IntrusionSample>& s) {
  json t = json::array(), x = json::array(), z = json::array(), d = json::array(), fx = json::array(),
       fz = json::array(), tq = json::array(), c = json::array();
  for (const auto& q : s) {
    t.push_back(q.t_s);
    x.push_back(q.x_m);
    z.push_back(q.z_m);
    d.push_back(q.depth_m);
    fx.push_back(q.fx_npm);
    fz.push_back(q.fz_npm);
    tq.push_back(q.torque_nmpm);
    c.push_back(q.contacts);
  }
  return {{"t_s", t}, {"x_m", x}, {"z_m", z}, {"depth_m", d}, {"fx_npm", fx}, {"fz_npm", fz}, {"torque_nmpm", tq},
          {"contacts", c}};
}

std::vector<dem::IntrusionSample> samples_from_json(const json& j) {
  std::vector<dem::IntrusionSample> out;
  const std::size_t n = j.at("t_s").size();
  for (std::size_t i = 0; i < n; ++i) {
    dem::IntrusionSample q;
    q.t_s = j.at("t_s").at(i);  // at(): a file of an older version (other names) throws and is run again
    q.x_m = j.at("x_m").at(i);
    q.z_m = j.at("z_m").at(i);
    q.depth_m = j.at("depth_m").at(i);
    q.fx_npm = j.at("fx_npm").at(i);
    q.fz_npm = j.at("fz_npm").at(i);
    q.torque_nmpm = j.at("torque_nmpm").at(i);
    q.contacts = j.at("contacts").at(i);
    out.push_back(q);
  }
  return out;
}

const char* bed_name(BedKind k) {
  switch (k) {
    case BedKind::Main: return "main";
    case BedKind::Wide: return "wide";
    case BedKind::Gravity: return "gravity";
    case BedKind::Replica: return "replica";
  }
  return "main";
}

}  // namespace

json RunSpec::to_json() const {
  json j = {{"id", id},
            {"group", group},
            {"bed", bed_name(bed)},
            {"beta_deg", beta_deg},
            {"gamma_deg", gamma_deg},
            {"speed_mps", plate.speed_mps},
            {"length_m", plate.length_m},
            {"half_thickness_m", plate.half_thickness_m},
            {"travel_m", plate.travel_m},
            {"dt_s", plate.dt_s},
            {"sample_every_steps", plate.sample_every_steps},
            {"constant_depth", constant_depth},
            {"cavity", cavity},
            {"window", {{"depth_lo_m", window.depth_lo_m}, {"depth_hi_m", window.depth_hi_m},
                        {"skip_travel_m", window.skip_travel_m}}}};
  if (plate.x_m) j["x_m"] = *plate.x_m;
  if (plate.start_depth_m) j["start_depth_m"] = *plate.start_depth_m;
  if (group == "lambda") j["froude"] = froude;
  if (bed == BedKind::Replica) j["replica_seed"] = replica_seed;
  return j;
}

const dem::Bed* CalibrationBeds::of(const RunSpec& r) const {
  switch (r.bed) {
    case BedKind::Main: return main;
    case BedKind::Wide: return wide;
    case BedKind::Gravity: return gravity;
    case BedKind::Replica:
      return r.replica >= 1 && static_cast<std::size_t>(r.replica) <= replicas.size() ? replicas[r.replica - 1] : nullptr;
  }
  return nullptr;
}

BedGeometry bed_geometry(const dem::Bed& bed) {
  return {bed.walls.left_x_m, bed.walls.right_x_m, bed.walls.floor_z_m, 2.0 * bed.grains.mean_radius(),
          bed.grains.min_radius()};
}

RunSpec plan_plate_run(const CalibrationSpec& spec, const BedGeometry& g, const dem::ContactLaw& law,
                       const dem::Bed& bed, double beta_deg, double gamma_deg, double speed) {
  const PlateSettings& ps = spec.plate;
  RunSpec r;
  r.beta_deg = beta_deg;
  r.gamma_deg = gamma_deg;
  dem::PlateSpec& p = r.plate;
  p.length_m = ps.length_m;
  p.half_thickness_m = ps.half_thickness_m;
  p.beta_rad = deg_to_rad(beta_deg);
  p.gamma_rad = deg_to_rad(gamma_deg);
  p.speed_mps = speed;
  p.steps_per_contact = ps.steps_per_contact;
  p.sample_every_steps = ps.sample_every_steps;
  const double d = g.mean_diameter_m;
  const double extent = 0.5 * ps.length_m * std::fabs(std::sin(p.beta_rad)) + ps.half_thickness_m;
  const double skip_depth = ps.skip_depth_over_d * d;
  const double sg = std::sin(p.gamma_rad), cg = std::cos(p.gamma_rad);
  r.window.speed_mps = speed;
  r.window.skip_travel_m = ps.skip_travel_over_d * d;
  r.window.depth_lo_m = extent + skip_depth;
  r.window.depth_hi_m = ps.max_depth_m;
  if (std::fabs(gamma_deg) < 1e-9) {
    const double z0 = std::max(ps.horizontal_depth_m, extent + skip_depth);
    p.start_depth_m = z0;
    p.travel_m = ps.horizontal_travel_m;
    r.window.depth_lo_m = -1e9;
    r.window.depth_hi_m = 1e9;
    r.window.skip_travel_m = ps.horizontal_skip_m;
    r.window.start_depth_m = z0;
    r.constant_depth = true;
    r.cavity = true;
  } else if (gamma_deg > 0) {
    const double start = -extent - 0.5 * g.min_radius_m;  // the API default: lowest point just above the surface
    r.window.start_depth_m = start;
    p.travel_m = (ps.max_depth_m - start) / sg;
  } else {
    p.start_depth_m = ps.max_depth_m;
    r.window.start_depth_m = ps.max_depth_m;
    p.travel_m = std::max(ps.max_depth_m - extent - 0.5 * d, d) / std::fabs(sg);
    r.cavity = true;
  }
  p.x_m = 0.5 * (g.left_x_m + g.right_x_m) - 0.5 * p.travel_m * cg;
  const dem::TimeStepChoice ts =
      dem::choose_time_step(law, bed.grains, std::max(10.0 * speed, 0.01), 0.0, ps.steps_per_contact);
  p.dt_s = ts.dt_s;  // fixed here so that the results file records it
  r.estimated_steps = p.travel_m / (speed * ts.dt_s);
  return r;
}

namespace {

// The grid runs on one bed (id suffix for a replica).
void plan_grid_runs(const CalibrationSpec& spec, const dem::Bed& bed, const dem::ContactLaw& law,
                    const std::string& suffix, std::vector<RunSpec>& out) {
  const BedGeometry g = bed_geometry(bed);
  for (double b : spec.beta_deg) {
    for (double gdeg : spec.gamma_deg) {
      RunSpec r = plan_plate_run(spec, g, law, bed, b, gdeg, spec.plate.speed_mps);
      r.group = "grid";
      r.id = "grid_b" + angle_tag(b) + "_g" + angle_tag(gdeg) + suffix;
      out.push_back(r);
    }
  }
}

// The constant-speed lambda runs on one bed (Froude numbers with the main bed's gravity).
void plan_lambda_runs(const CalibrationSpec& spec, const dem::Bed& bed, double g_main, const dem::ContactLaw& law,
                      const std::string& suffix, std::vector<RunSpec>& out) {
  if (!spec.lambda.enabled) return;
  const BedGeometry g = bed_geometry(bed);
  const double R = spec.lambda.radius_m > 0.0 ? spec.lambda.radius_m : 0.5 * spec.plate.length_m;
  for (double fr : spec.lambda.froude) {
    const double speed = fr * std::sqrt(g_main * R);
    RunSpec r = plan_plate_run(spec, g, law, bed, 0.0, 90.0, speed);
    r.group = "lambda";
    r.froude = fr;
    r.id = "lambda_fr" + angle_tag(fr) + suffix;
    r.plate.sample_every_steps =
        std::max(1, static_cast<int>(r.estimated_steps / std::max(1, spec.lambda.samples_per_run)));
    out.push_back(r);
  }
}

}  // namespace

std::vector<RunSpec> plan_all_runs(const CalibrationSpec& spec, const CalibrationBeds& beds, const dem::ContactLaw& law) {
  std::vector<RunSpec> out;
  const dem::Bed& main = *beds.main;
  const BedGeometry gm = bed_geometry(main);
  const double v = spec.plate.speed_mps;
  plan_grid_runs(spec, main, law, "", out);
  if (spec.speed_check) {
    RunSpec r = plan_plate_run(spec, gm, law, main, spec.speed_check_deg.first, spec.speed_check_deg.second, 0.5 * v);
    r.group = "speed_halving";
    r.id = "speed_half_b" + angle_tag(spec.speed_check_deg.first) + "_g" + angle_tag(spec.speed_check_deg.second);
    // Same time step as the full-speed run, so that only the speed differs.
    const RunSpec ref = plan_plate_run(spec, gm, law, main, spec.speed_check_deg.first, spec.speed_check_deg.second, v);
    r.estimated_steps *= r.plate.dt_s / ref.plate.dt_s;
    r.plate.dt_s = ref.plate.dt_s;
    r.plate.sample_every_steps *= 2;
    out.push_back(r);
  }
  if (spec.wall_check && beds.wide != nullptr) {
    RunSpec r = plan_plate_run(spec, bed_geometry(*beds.wide), law, *beds.wide, spec.wall_check_deg.first,
                               spec.wall_check_deg.second, v);
    r.group = "wall";
    r.bed = BedKind::Wide;
    r.id = "wall_b" + angle_tag(spec.wall_check_deg.first) + "_g" + angle_tag(spec.wall_check_deg.second);
    out.push_back(r);
  }
  if (spec.gravity.enabled && beds.gravity != nullptr) {
    // Same inertial number as at the main gravity: v scales with sqrt(g).
    const double vg = v * std::sqrt(beds.gravity->gravity_mps2 / main.gravity_mps2);
    for (const auto& q : spec.gravity.points_deg) {
      RunSpec r = plan_plate_run(spec, bed_geometry(*beds.gravity), law, *beds.gravity, q.first, q.second, vg);
      r.group = "gravity";
      r.bed = BedKind::Gravity;
      r.id = "gravity_b" + angle_tag(q.first) + "_g" + angle_tag(q.second);
      // Keep the number of force windows per path as at the main gravity.
      r.plate.sample_every_steps = std::max(1, static_cast<int>(std::lround(r.plate.sample_every_steps * v / vg)));
      out.push_back(r);
    }
  }
  plan_lambda_runs(spec, main, main.gravity_mps2, law, "", out);
  for (std::size_t k = 0; k < spec.replica_seeds.size() && k < beds.replicas.size(); ++k) {
    const std::size_t first = out.size();
    const std::string suffix = "_s" + std::to_string(spec.replica_seeds[k]);
    plan_grid_runs(spec, *beds.replicas[k], law, suffix, out);
    plan_lambda_runs(spec, *beds.replicas[k], main.gravity_mps2, law, suffix, out);
    for (std::size_t i = first; i < out.size(); ++i) {
      out[i].bed = BedKind::Replica;
      out[i].replica = static_cast<int>(k + 1);
      out[i].replica_seed = spec.replica_seeds[k];
    }
  }
  return out;
}

RunResult execute_run(const RunSpec& spec, const dem::Bed& bed, const dem::ContactLaw& law, const CancelToken* cancel) {
  RunResult r;
  r.spec = spec;
  dem::IntrusionCallbacks cb;
  cb.progress = [cancel](double, double) { throw_if_cancelled(cancel, "calibration stopped; rerun with --resume"); };
  dem::IntrusionResult ir;
  if (spec.cavity) {
    const double x0 = *spec.plate.x_m;
    const double z0 = bed.surface_z_m + *spec.plate.start_depth_m;
    const dem::Bed cut = remove_grains(bed, overlapping_grains(bed, spec.plate, x0, z0), r.removed_grains);
    ir = dem::run_plate_intrusion(cut, law, spec.plate, cb);
  } else {
    ir = dem::run_plate_intrusion(bed, law, spec.plate, cb);
  }
  r.samples = std::move(ir.samples);
  r.dt_s = ir.dt_s;
  r.steps = ir.steps;
  r.wall_seconds = ir.wall_seconds;
  r.dt_warning = ir.dt_warning;
  return r;
}

void save_run(const std::string& path, const RunResult& r) {
  const json j = {{"spec", r.spec.to_json()},
                  {"result", {{"dt_s", r.dt_s}, {"steps", r.steps}, {"wall_seconds", r.wall_seconds},
                              {"dt_warning", r.dt_warning}, {"removed_grains", r.removed_grains}}},
                  {"samples", samples_json(r.samples)}};
  write_file_atomic(path, j.dump() + "\n");
}

std::optional<RunResult> load_run(const std::string& path, const RunSpec& spec) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const json j = json::parse(in);
    if (j.at("spec") != spec.to_json()) return std::nullopt;
    RunResult r;
    r.spec = spec;
    const json& res = j.at("result");
    r.dt_s = res.at("dt_s");
    r.steps = res.at("steps");
    r.wall_seconds = res.at("wall_seconds");
    r.dt_warning = res.at("dt_warning");
    r.removed_grains = res.at("removed_grains");
    r.samples = samples_from_json(j.at("samples"));
    r.from_cache = true;
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable (e.g. from an older version): run again
  }
}

std::vector<RunResult> run_all(const std::vector<RunSpec>& specs, const CalibrationBeds& beds, const dem::ContactLaw& law,
                               int threads, bool resume, const std::string& run_dir, const RunDone& on_done,
                               const CancelToken* cancel) {
  std::vector<RunResult> results(specs.size());
  std::vector<std::size_t> order(specs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // Longest first: better balance across threads.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return specs[a].estimated_steps > specs[b].estimated_steps;
  });
  double total = 0.0;
  for (const auto& s : specs) total += s.estimated_steps;
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  double done_weight = 0.0;
  std::exception_ptr failure;
  auto worker = [&]() {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= order.size()) return;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (failure) return;
      }
      const std::size_t i = order[k];
      const RunSpec& s = specs[i];
      try {
        const std::string path = run_dir + "/" + s.id + ".json";
        std::optional<RunResult> cached = resume ? load_run(path, s) : std::nullopt;
        RunResult r;
        if (cached) {
          r = std::move(*cached);
        } else {
          const dem::Bed* bed = beds.of(s);
          if (bed == nullptr) throw Error("calibrate: run " + s.id + " needs a bed that was not built");
          r = execute_run(s, *bed, law, cancel);
          save_run(path, r);
        }
        std::lock_guard<std::mutex> lock(mu);
        done_weight += s.estimated_steps;
        results[i] = std::move(r);
        if (on_done) on_done(results[i], done_weight, total);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
        return;
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(specs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace drft::calibration
