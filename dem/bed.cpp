#include "drft/dem/bed.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <random>

#include "drft/common/units.hpp"
#include "drft/dem/time_step.hpp"

namespace drft::dem {

namespace {

// Uniform [0, 1) from the top 53 bits: identical on every platform for a seed.
double unit_random(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double mean_mass(const Particles& p) {
  return std::accumulate(p.mass_kg.begin(), p.mass_kg.end(), 0.0) / static_cast<double>(p.size());
}

}  // namespace

Bed deposit_grains(const DepositSpec& spec) {
  std::mt19937_64 rng(spec.seed);
  const double r_mean = 0.5 * spec.mean_diameter_m;
  const double r_max = r_mean * (1.0 + spec.polydispersity);
  const double pitch = 2.2 * r_max;
  const int cols = std::max(1, static_cast<int>(spec.width_m / pitch));
  const double sx = spec.width_m / cols;
  std::vector<double> x, z, r;
  for (int k = 0; k < spec.grain_count; ++k) {
    const int row = k / cols, col = k % cols;
    const double radius = r_mean * (1.0 + spec.polydispersity * (2.0 * unit_random(rng) - 1.0));
    const double jitter = (unit_random(rng) - 0.5) * (sx - 2.0 * r_max) * 0.9;
    x.push_back((col + 0.5) * sx + jitter);
    z.push_back(-(row + 0.5) * pitch);
    r.push_back(radius);
  }
  Bed bed;
  bed.thickness_m = spec.mass_model != MassModel::Slab ? 1.0
                    : spec.thickness_m > 0.0            ? spec.thickness_m
                                                        : spec.mean_diameter_m;
  bed.grains = make_particles(x, z, r, spec.mass_model, spec.density_kgpm3, spec.inertia_factor, bed.thickness_m);
  bed.walls.floor_z_m = 0.0;
  bed.walls.left_x_m = 0.0;
  bed.walls.right_x_m = spec.width_m;
  bed.gravity_mps2 = spec.gravity_mps2;
  bed.mass_model = spec.mass_model;
  bed.density_kgpm3 = spec.density_kgpm3;
  bed.inertia_factor = spec.inertia_factor;
  return bed;
}

Simulation make_simulation(const Bed& bed, const ContactLaw& law, double dt_s, double skin_m,
                           const FreezeOptions& freeze) {
  SimulationOptions o;
  o.freeze = freeze;
  o.gravity_mps2 = bed.gravity_mps2;
  o.dt_s = dt_s;
  o.skin_m = skin_m;
  Simulation sim(bed.grains, law, bed.walls, o);
  sim.import_contacts(bed.contacts);
  return sim;
}

void store_state(Bed& bed, const Simulation& sim) {
  bed.grains = sim.grains();
  bed.contacts = sim.export_contacts();
}

SettleReport settle_bed(Bed& bed, const ContactLaw& law, const SettleSpec& settle, double dt_s,
                        const ProgressFn& progress, const SettleStages& stages) {
  SettleReport rep;
  rep.dt_s = dt_s;
  std::optional<Simulation> sim;
  sim.emplace(make_simulation(bed, law, dt_s));
  const double d_mean = 2.0 * sim->grains().mean_radius();
  const double g = bed.gravity_mps2;
  const double ke_ref = mean_mass(sim->grains()) * g * d_mean;
  double min_time = settle.min_time_s;
  if (min_time <= 0.0) {
    double top = 0.0;
    const Particles& p = sim->grains();
    for (std::size_t i = 0; i < p.size(); ++i) top = std::min(top, p.z_m[i] - bed.walls.floor_z_m);
    min_time = std::sqrt(2.0 * std::fabs(top) / g) + 10.0 * std::sqrt(d_mean / g);
  }
  const auto check_steps = static_cast<std::int64_t>(
      settle.check_every_s > 0.0 ? std::max(1.0, settle.check_every_s / dt_s) : 200.0);
  double t0 = stages.resumed_time_s;       // time run by earlier stages [s]
  std::int64_t steps0 = stages.resumed_steps;
  const auto now = [&] { return t0 + sim->time_s(); };
  while (now() < settle.max_time_s) {
    sim->run_steps(check_steps);
    const Particles& p = sim->grains();
    rep.ke_per_grain_over_mgd = p.kinetic_energy_j() / static_cast<double>(p.size()) / ke_ref;
    if (progress) progress(now(), settle.max_time_s);
    if (now() >= min_time && rep.ke_per_grain_over_mgd < settle.ke_fraction) {
      rep.converged = true;
      break;
    }
    if (stages.stage_s > 0.0 && sim->time_s() >= stages.stage_s) {  // end of a stage
      store_state(bed, *sim);
      rep.time_s = now();
      rep.steps = steps0 + sim->steps();
      rep.max_overlap_over_diameter = sim->max_overlap_m() / d_mean;
      if (stages.on_stage) stages.on_stage(bed, rep);
      t0 = rep.time_s;
      steps0 = rep.steps;
      sim.reset();
      sim.emplace(make_simulation(bed, law, dt_s));
    }
  }
  rep.time_s = now();
  rep.steps = steps0 + sim->steps();
  rep.max_overlap_over_diameter = sim->max_overlap_m() / d_mean;
  store_state(bed, *sim);
  return rep;
}

Bed build_bed(const DepositSpec& spec, const ContactLaw& law, SettleReport* report,
              const ProgressFn& progress) {
  Bed bed = deposit_grains(spec);
  double column = 0.0;
  for (double z : bed.grains.z_m) column = std::max(column, -z);
  // Grains fall at most a fraction of the column while compacting; the
  // time step is resolved at the free-fall speed over the whole column.
  const double v_settle = std::max(std::sqrt(2.0 * spec.gravity_mps2 * column), 0.05);
  const TimeStepChoice ts = choose_time_step(law, bed.grains, v_settle, spec.dt_s, spec.steps_per_contact);
  enforce_time_step(ts, spec.allow_coarse_dt);
  SettleReport rep = settle_bed(bed, law, spec.settle, ts.dt_s, progress);
  rep.warning = ts.warning;
  normalise_surface(bed);
  sort_spatially(bed);
  bed.info["settle"] = {{"time_s", rep.time_s}, {"steps", rep.steps}, {"dt_s", rep.dt_s},
                        {"converged", rep.converged},
                        {"ke_per_grain_over_mgd", rep.ke_per_grain_over_mgd},
                        {"max_overlap_over_diameter", rep.max_overlap_over_diameter}};
  if (report != nullptr) *report = rep;
  return bed;
}

bool needs_gravity_ramp(const Bed& bed, const ContactLaw& law, double g_new, double dt_s) {
  if (!(g_new < bed.gravity_mps2)) return false;
  const Simulation sim = make_simulation(bed, law, dt_s);
  const double d_mean = 2.0 * bed.grains.mean_radius();
  return bed.gravity_mps2 / g_new * (sim.max_overlap_m() / d_mean) > 1.0;
}

namespace {

// Gravity from the bed's to g_new, geometrically over kDepressuriseSecondsPerEfold per e-fold. [s run]
double ramp_gravity(Bed& bed, const ContactLaw& law, double g_new, double dt_s, const ProgressFn& progress) {
  const double g_old = bed.gravity_mps2;
  const double duration = kDepressuriseSecondsPerEfold * std::log(g_old / g_new);
  const auto steps = static_cast<std::int64_t>(std::ceil(duration / dt_s));
  Simulation sim = make_simulation(bed, law, dt_s);
  for (std::int64_t k = 1; k <= steps; ++k) {
    sim.set_gravity(g_old * std::pow(g_new / g_old, static_cast<double>(k) / static_cast<double>(steps)));
    sim.step();
    if (progress && k % 2000 == 0) progress(sim.time_s(), duration);
  }
  store_state(bed, sim);
  return sim.time_s();
}

}  // namespace

SettleReport regravitate_bed(Bed& bed, const ContactLaw& law, double g_new, const SettleSpec& relax,
                             double dt_s, const ProgressFn& progress, const SettleStages& stages) {
  double ramp_s = 0.0;
  if (needs_gravity_ramp(bed, law, g_new, dt_s)) ramp_s = ramp_gravity(bed, law, g_new, dt_s, progress);
  bed.gravity_mps2 = g_new;
  SettleSpec s = relax;
  if (s.min_time_s <= 0.0) {
    // Elastic relaxation of the overlaps takes a few hundred contact times.
    s.min_time_s = 300.0 * dt_s * 30.0;
  }
  SettleReport rep = settle_bed(bed, law, s, dt_s, progress, stages);
  normalise_surface(bed);
  bed.info["regravitate"] = {{"gravity_mps2", g_new}, {"time_s", rep.time_s}, {"steps", rep.steps},
                             {"converged", rep.converged},
                             {"ke_per_grain_over_mgd", rep.ke_per_grain_over_mgd}};
  if (ramp_s > 0.0) bed.info["regravitate"]["depressurise_ramp_s"] = ramp_s;
  return rep;
}

double measure_surface_z(const Particles& p, const BoxWalls& walls) {
  const double d = 2.0 * p.mean_radius();
  const double bin = 2.0 * d;
  const double x0 = walls.left_x_m + 2.0 * d, x1 = walls.right_x_m - 2.0 * d;
  const int nbins = std::max(1, static_cast<int>((x1 - x0) / bin));
  std::vector<double> top(static_cast<std::size_t>(nbins), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int b = static_cast<int>((p.x_m[i] - x0) / bin);
    if (p.x_m[i] < x0 || b < 0 || b >= nbins) continue;
    auto& t = top[static_cast<std::size_t>(b)];
    t = std::min(t, p.z_m[i] - p.radius_m[i]);
  }
  double sum = 0.0;
  int n = 0;
  for (double t : top) {
    if (std::isfinite(t)) { sum += t; ++n; }
  }
  return n > 0 ? sum / n : 0.0;
}

void normalise_surface(Bed& bed) {
  const double s = measure_surface_z(bed.grains, bed.walls);
  for (double& z : bed.grains.z_m) z -= s;
  bed.walls.floor_z_m -= s;
  bed.surface_z_m = 0.0;
}

double packing_fraction(const Bed& bed, double margin) {
  const Particles& p = bed.grains;
  const double x0 = bed.walls.left_x_m + margin, x1 = bed.walls.right_x_m - margin;
  const double z0 = bed.surface_z_m + margin, z1 = bed.walls.floor_z_m - margin;
  if (x1 <= x0 || z1 <= z0) return 0.0;
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x_m[i] >= x0 && p.x_m[i] < x1 && p.z_m[i] >= z0 && p.z_m[i] < z1) {
      area += kPi * p.radius_m[i] * p.radius_m[i];
    }
  }
  return area / ((x1 - x0) * (z1 - z0));
}

void sort_spatially(Bed& bed) {
  Particles& p = bed.grains;
  const double strip = 4.0 * p.max_radius();
  std::vector<int> perm(p.size());
  std::iota(perm.begin(), perm.end(), 0);
  auto key = [&](int i) {
    return std::make_pair(static_cast<long>(std::floor(p.z_m[static_cast<std::size_t>(i)] / strip)),
                          p.x_m[static_cast<std::size_t>(i)]);
  };
  std::stable_sort(perm.begin(), perm.end(), [&](int a, int b) { return key(a) < key(b); });
  const std::vector<int> old_to_new = permute(p, perm);
  for (auto& h : bed.contacts.pairs) {
    const int a = old_to_new[static_cast<std::size_t>(h.i)], b = old_to_new[static_cast<std::size_t>(h.j)];
    h.i = std::min(a, b);
    h.j = std::max(a, b);
    // Swapping the roles of i and j flips n and t together, which leaves the
    // tangential slip (and its spring) unchanged; the rolling velocity
    // R_eff (w_i - w_j) changes sign, so its spring does too.
    if (a > b) h.xi_roll_m = -h.xi_roll_m;
  }
  for (auto& w : bed.contacts.walls) w.i = old_to_new[static_cast<std::size_t>(w.i)];
}

}  // namespace drft::dem
