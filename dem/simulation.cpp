#include "drft/dem/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "pair_kernel.hpp"

namespace drft::dem {

using detail::contact;
using detail::PairResult;

Simulation::Simulation(Particles grains, const ContactLaw& law, const BoxWalls& walls,
                       const SimulationOptions& options)
    : grains_(std::move(grains)), law_(law), walls_(walls), options_(options) {
  if (options_.skin_m <= 0.0) options_.skin_m = 0.3 * std::max(grains_.mean_radius(), 1e-9);
  nlist_ = NeighborList(options_.skin_m, std::max(0.0, options_.skin_horizon_steps) * options_.dt_s);
  refresh();
}

void Simulation::refresh() {
  wall_contacts_.resize(grains_.size());
  rmax_ = grains_.max_radius();
  rmin_ = grains_.min_radius();
  nlist_.build(grains_);
  if (freezing()) {
    frozen_.resize(grains_.size(), 0);
    quiet_checks_.resize(grains_.size(), 0);
    build_reverse_pairs();
  }
  wall_contacts_.select(nlist_, grains_, walls_);
  for (auto& d : discs_) rebuild_disc(d);
  for (auto& p : plates_) rebuild_plate(p);
  compute_forces(false);
}

int Simulation::add_disc(const DiscBody& disc) {
  discs_.push_back({disc, {}});
  refresh();
  return static_cast<int>(discs_.size()) - 1;
}

int Simulation::add_plate(const PlateBody& plate) {
  plates_.push_back({plate, {}});
  refresh();
  return static_cast<int>(plates_.size()) - 1;
}

void Simulation::step() {
  kick_drift();
  time_s_ += options_.dt_s;
  ++steps_;
  update_lists();
  compute_forces(true);
  kick();
}

namespace {

[[noreturn]] void state_error(std::int64_t step, double t, const std::string& what) {
  char head[96];
  std::snprintf(head, sizeof head, "DEM state at step %lld (t = %.9g s): ", static_cast<long long>(step), t);
  throw DemStateError(head + what);
}

}  // namespace

void Simulation::check_state() const {
  const Particles& p = grains_;
  const std::pair<const std::vector<double>*, const char*> fields[] = {
      {&p.x_m, "x_m"}, {&p.z_m, "z_m"}, {&p.vx_mps, "vx_mps"}, {&p.vz_mps, "vz_mps"}, {&p.omega_radps, "omega_radps"}};
  for (const auto& [v, name] : fields) {
    for (std::size_t i = 0; i < v->size(); ++i) {
      if (!std::isfinite((*v)[i])) {
        state_error(steps_, time_s_, "grain " + std::to_string(i) + " has a non-finite " + name + " (" +
                                         std::to_string((*v)[i]) + ")");
      }
    }
  }
  for (std::size_t k = 0; k < discs_.size(); ++k) {
    const DiscBody& b = discs_[k].body;
    for (const double v : {b.x_m, b.z_m, b.vx_mps, b.vz_mps, b.omega_radps}) {
      if (!std::isfinite(v)) state_error(steps_, time_s_, "disc body " + std::to_string(k) + " has a non-finite state");
    }
  }
}

// An overlap beyond the smallest grain radius: find the pair for the message.
void Simulation::check_overlap() const {
  const Particles& p = grains_;
  const auto& rows = nlist_.row_start();
  const auto& nb = nlist_.neighbors();
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    for (int k = rows[i]; k < rows[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(nb[static_cast<std::size_t>(k)]);
      const double delta = p.radius_m[i] + p.radius_m[j] - std::hypot(p.x_m[i] - p.x_m[j], p.z_m[i] - p.z_m[j]);
      if (delta > rmin_) {
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "grains %zu and %zu overlap by %.3g m, more than the smallest grain radius %.3g m (coincident "
                      "centres, or a time step or stiffness far outside the contact law's range)",
                      i, j, delta, rmin_);
        state_error(steps_, time_s_, buf);
      }
    }
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "a wall contact overlaps by %.3g m, more than the smallest grain radius %.3g m",
                max_overlap_m_, rmin_);
  state_error(steps_, time_s_, buf);
}

void Simulation::kick_drift() {
  const double dt = options_.dt_s, h = 0.5 * dt, g = options_.gravity_mps2;
  Particles& p = grains_;
  const std::size_t n = p.size();
  const unsigned char* frozen = frozen_.empty() ? nullptr : frozen_.data();
  for (std::size_t i = 0; i < n; ++i) {
    if (frozen != nullptr && frozen[i] != 0) continue;  // at rest, not integrated
    p.vx_mps[i] += h * p.fx_n[i] * p.inv_mass[i];
    p.vz_mps[i] += h * (p.fz_n[i] * p.inv_mass[i] + g);
    p.omega_radps[i] += h * p.torque_nm[i] * p.inv_inertia[i];
    p.x_m[i] += dt * p.vx_mps[i];
    p.z_m[i] += dt * p.vz_mps[i];
    p.phi_rad[i] += dt * p.omega_radps[i];
  }
  integrated_grain_steps_ += static_cast<double>(n - frozen_count_);
  for (auto& d : discs_) {
    DiscBody& b = d.body;
    if (b.motion == BodyMotion::Free) {
      b.vx_mps += h * b.fx_n / b.mass_kg;
      b.vz_mps += h * (b.fz_n / b.mass_kg + g);
      b.omega_radps += h * b.torque_nm / b.inertia_kgm2;
    }
    b.x_m += dt * b.vx_mps;
    b.z_m += dt * b.vz_mps;
    b.phi_rad += dt * b.omega_radps;
  }
  for (auto& pl : plates_) {
    pl.body.x_m += dt * pl.body.vx_mps;
    pl.body.z_m += dt * pl.body.vz_mps;
  }
}

void Simulation::kick() {
  const double h = 0.5 * options_.dt_s, g = options_.gravity_mps2;
  Particles& p = grains_;
  const std::size_t n = p.size();
  const unsigned char* frozen = frozen_.empty() ? nullptr : frozen_.data();
  for (std::size_t i = 0; i < n; ++i) {
    if (frozen != nullptr && frozen[i] != 0) continue;
    p.vx_mps[i] += h * p.fx_n[i] * p.inv_mass[i];
    p.vz_mps[i] += h * (p.fz_n[i] * p.inv_mass[i] + g);
    p.omega_radps[i] += h * p.torque_nm[i] * p.inv_inertia[i];
  }
  for (auto& d : discs_) {
    DiscBody& b = d.body;
    if (b.motion != BodyMotion::Free) continue;
    b.vx_mps += h * b.fx_n / b.mass_kg;
    b.vz_mps += h * (b.fz_n / b.mass_kg + g);
    b.omega_radps += h * b.torque_nm / b.inertia_kgm2;
  }
}

void Simulation::update_lists() {
  if (nlist_.needs_rebuild(grains_)) {
    check_state();
    nlist_.build(grains_);
    wall_contacts_.select(nlist_, grains_, walls_);
    if (freezing()) build_reverse_pairs();
  }
  auto stale = [&](const BodyNeighbors& nb, double x, double z) {
    const double dx = x - nb.x_ref, dz = z - nb.z_ref;
    return nb.list_build != nlist_.builds() || dx * dx + dz * dz > nb.allowance * nb.allowance;
  };
  for (auto& d : discs_) {
    if (stale(d.nb, d.body.x_m, d.body.z_m)) rebuild_disc(d);
  }
  for (auto& p : plates_) {
    if (stale(p.nb, p.body.x_m, p.body.z_m)) rebuild_plate(p);
  }
}

void Simulation::rebuild_disc(DiscEntry& d) {
  const DiscBody& b = d.body;
  rebuild_body(d.nb, b.x_m, b.z_m, b.vx_mps, b.vz_mps, b.radius_m, nullptr);
}

void Simulation::rebuild_plate(PlateEntry& p) {
  const PlateBody& b = p.body;
  rebuild_body(p.nb, b.x_m, b.z_m, b.vx_mps, b.vz_mps, 0.5 * b.length_m + b.half_thickness_m, &b);
}

// The body gets an allowance s_b like a grain (skin/2, or the distance it
// covers in the horizon at its speed). Candidates: grains whose surface is
// within 2 a_j + s_b of the body. Grains move <= a_j from their list positions
// (so <= 2 a_j from where they are now) and the body <= s_b from its
// reference, so no contact can be missed until the next refresh.
void Simulation::rebuild_body(BodyNeighbors& nb, double x, double z, double vx, double vz, double reach,
                              const PlateBody* pl) {
  const auto& g = nlist_.grid();
  const double half = 0.5 * nlist_.skin_m();
  const double sb = std::min(std::max(half, std::hypot(vx, vz) * nlist_.horizon_s()), half + 2.0 * rmax_);
  const std::vector<double>& allow = nlist_.allowance();
  const double ext = reach + rmax_ + 3.0 * nlist_.max_allowance() + sb;
  const int cx0 = std::max(0, static_cast<int>(std::floor((x - ext - g.x0) / g.cell)));
  const int cx1 = std::min(g.nx - 1, static_cast<int>(std::floor((x + ext - g.x0) / g.cell)));
  const int cz0 = std::max(0, static_cast<int>(std::floor((z - ext - g.z0) / g.cell)));
  const int cz1 = std::min(g.nz - 1, static_cast<int>(std::floor((z + ext - g.z0) / g.cell)));
  std::vector<int>& ids = body_ids_;
  ids.clear();
  for (int cz = cz0; cz <= cz1; ++cz) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cz * g.nx + cx);
      for (int k = g.cell_start[c]; k < g.cell_start[c + 1]; ++k) {
        const int j = g.cell_items[static_cast<std::size_t>(k)];
        const auto jj = static_cast<std::size_t>(j);
        double dist = 0.0;
        if (pl != nullptr) {
          const double ux = std::cos(pl->beta_rad), uz = -std::sin(pl->beta_rad);
          const double px = grains_.x_m[jj] - x, pz = grains_.z_m[jj] - z;
          const double s = std::clamp(px * ux + pz * uz, -0.5 * pl->length_m, 0.5 * pl->length_m);
          dist = std::hypot(px - s * ux, pz - s * uz) - pl->half_thickness_m;
        } else {
          dist = std::hypot(grains_.x_m[jj] - x, grains_.z_m[jj] - z) - reach;
        }
        if (dist < grains_.radius_m[jj] + 2.0 * allow[jj] + sb) ids.push_back(j);
      }
    }
  }
  std::sort(ids.begin(), ids.end());
  carry_body_history(nb, ids);
  nb.x_ref = x;
  nb.z_ref = z;
  nb.allowance = sb;
  nb.list_build = nlist_.builds();
}

// New candidate ids (sorted) with the springs of those already listed.
void Simulation::carry_body_history(BodyNeighbors& nb, std::vector<int>& ids) {
  std::vector<double> xt(ids.size(), 0.0), xr(ids.size(), 0.0);
  std::size_t a = 0;
  for (std::size_t b = 0; b < ids.size() && a < nb.ids.size(); ++b) {
    while (a < nb.ids.size() && nb.ids[a] < ids[b]) ++a;
    if (a < nb.ids.size() && nb.ids[a] == ids[b]) {
      xt[b] = nb.xi_t[a];
      xr[b] = nb.xi_roll[a];
    }
  }
  nb.ids.swap(ids);
  nb.xi_t.swap(xt);
  nb.xi_roll.swap(xr);
}

void Simulation::compute_forces(bool update_history) {
  hist_dt_ = update_history ? options_.dt_s : 0.0;
  std::fill(grains_.fx_n.begin(), grains_.fx_n.end(), 0.0);
  std::fill(grains_.fz_n.begin(), grains_.fz_n.end(), 0.0);
  std::fill(grains_.torque_nm.begin(), grains_.torque_nm.end(), 0.0);
  contact_count_ = 0;
  max_overlap_m_ = 0.0;
  if (freezing()) full_step_ = full_step_ || steps_ >= next_full_step_;
  pair_forces();
  wall_forces();
  if (max_overlap_m_ > rmin_) check_overlap();  // before anything moves with such forces
  for (auto& d : discs_) disc_forces(d);
  for (auto& p : plates_) plate_forces(p);
  if (!freezing()) return;
  if (full_step_) {
    update_frozen_set();
    next_full_step_ = steps_ + std::max(1, options_.freeze.check_every_steps);
  }
  wake_grains();
  full_step_ = false;
}

// For grain j, the list slots where it is the partner (rows of lower ids): a woken grain needs
// the pairs it has with frozen grains, which are in its own row and in those slots.
void Simulation::build_reverse_pairs() {
  const auto& nb = nlist_.neighbors();
  const std::size_t n = grains_.size();
  rev_start_.assign(n + 1, 0);
  for (const int j : nb) ++rev_start_[static_cast<std::size_t>(j) + 1];
  for (std::size_t i = 0; i < n; ++i) rev_start_[i + 1] += rev_start_[i];
  rev_slot_.assign(nb.size(), 0);
  std::vector<int> fill(rev_start_.begin(), rev_start_.end() - 1);
  for (std::size_t k = 0; k < nb.size(); ++k) rev_slot_[static_cast<std::size_t>(fill[static_cast<std::size_t>(nb[k])]++)] = static_cast<int>(k);
  fref_x_.assign(nb.size(), 0.0);
  fref_z_.assign(nb.size(), 0.0);
  full_step_ = true;  // references are per slot: refresh them all
}

// At a full step every force is complete: freeze the grains that stayed quiet for enough checks,
// wake the frozen ones whose net force left the balance.
void Simulation::update_frozen_set() {
  const FreezeOptions& f = options_.freeze;
  Particles& p = grains_;
  const double g = options_.gravity_mps2;
  const double v_quiet = f.speed_scaled * std::sqrt(std::max(g, 0.0) * 2.0 * p.mean_radius());
  const double a_quiet = f.accel_over_g * g;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ax = p.fx_n[i] * p.inv_mass[i], az = p.fz_n[i] * p.inv_mass[i] + g;
    const bool balanced = ax * ax + az * az < a_quiet * a_quiet && !in_awake_zone(i);
    if (frozen_[i] != 0) {
      if (!balanced) wake_.push_back(static_cast<int>(i));
      continue;
    }
    const double v2 = p.vx_mps[i] * p.vx_mps[i] + p.vz_mps[i] * p.vz_mps[i];
    const double spin = p.omega_radps[i] * p.radius_m[i];
    const bool quiet = balanced && v2 < v_quiet * v_quiet && spin * spin < v_quiet * v_quiet;
    quiet_checks_[i] = quiet ? static_cast<unsigned char>(std::min(255, quiet_checks_[i] + 1)) : 0;
    if (quiet_checks_[i] >= f.quiet_checks || (quiet && f.at_start && steps_ == 0)) {
      frozen_[i] = 1;
      ++frozen_count_;
      p.vx_mps[i] = p.vz_mps[i] = p.omega_radps[i] = 0.0;
    }
  }
}

// Whether grain i's surface lies within body_margin_radii radii of a disc body's surface.
bool Simulation::in_awake_zone(std::size_t i) const {
  const double margin = options_.freeze.body_margin_radii;
  if (margin <= 0.0) return false;
  for (const auto& d : discs_) {
    const double dx = grains_.x_m[i] - d.body.x_m, dz = grains_.z_m[i] - d.body.z_m;
    const double reach = d.body.radius_m * (1.0 + margin) + grains_.radius_m[i];
    if (dx * dx + dz * dz < reach * reach) return true;
  }
  return false;
}

// Wake the listed grains. Outside a full step a frozen grain's pairs with other frozen grains were
// skipped: evaluate them now (both ends at rest, so no spring moves), so that the woken grain is
// integrated with its complete force. A pair of two woken grains is evaluated once: the second
// grain finds the first already awake.
void Simulation::wake_grains() {
  if (wake_.empty()) return;
  std::sort(wake_.begin(), wake_.end());
  wake_.erase(std::unique(wake_.begin(), wake_.end()), wake_.end());
  Particles& p = grains_;
  const auto& rows = nlist_.row_start();
  const auto& nb = nlist_.neighbors();
  auto add_pair = [&](std::size_t i, std::size_t j, std::size_t k) {  // i < j, slot k
    const double dx = p.x_m[i] - p.x_m[j], dz = p.z_m[i] - p.z_m[j];
    const double rsum = p.radius_m[i] + p.radius_m[j];
    const double r2 = dx * dx + dz * dz;
    if (r2 >= rsum * rsum) return;
    const double r = std::sqrt(r2), nx = dx / r, nz = dz / r, delta = rsum - r;
    const double r_eff = nlist_.r_eff()[k];
    const PairResult c = contact(law_, nx, nz, delta, r_eff, nlist_.m_eff()[k], p.vx_mps[i] - p.vx_mps[j],
                                 p.vz_mps[i] - p.vz_mps[j], p.radius_m[i] * p.omega_radps[i] + p.radius_m[j] * p.omega_radps[j],
                                 p.omega_radps[i] - p.omega_radps[j], hist_dt_, nlist_.xi_t()[k], nlist_.xi_roll()[k]);
    p.fx_n[i] += c.fx;
    p.fz_n[i] += c.fz;
    p.fx_n[j] -= c.fx;
    p.fz_n[j] -= c.fz;
    p.torque_nm[i] += -(p.radius_m[i] - 0.5 * delta) * c.ft + r_eff * c.froll;
    p.torque_nm[j] += -(p.radius_m[j] - 0.5 * delta) * c.ft - r_eff * c.froll;
  };
  for (const int id : wake_) {
    const auto j = static_cast<std::size_t>(id);
    if (frozen_[j] == 0) continue;
    frozen_[j] = 0;
    quiet_checks_[j] = 0;
    --frozen_count_;
    if (full_step_) continue;  // every pair was evaluated
    for (int k = rows[j]; k < rows[j + 1]; ++k) {
      const auto partner = static_cast<std::size_t>(nb[static_cast<std::size_t>(k)]);
      if (frozen_[partner] != 0) add_pair(j, partner, static_cast<std::size_t>(k));
    }
    for (int r = rev_start_[j]; r < rev_start_[j + 1]; ++r) {
      const auto k = static_cast<std::size_t>(rev_slot_[static_cast<std::size_t>(r)]);
      const auto owner = static_cast<std::size_t>(std::upper_bound(rows.begin(), rows.end(), static_cast<int>(k)) - rows.begin() - 1);
      if (frozen_[owner] != 0) add_pair(owner, j, k);
    }
  }
  wake_.clear();
}

void Simulation::pair_forces() {
  PairForceStats st;
  if (freezing()) {
    FreezeView v;
    v.frozen = frozen_.data();
    v.fref_x = fref_x_.data();
    v.fref_z = fref_z_.data();
    v.full = full_step_;
    v.tolerance = options_.freeze.force_change;
    v.weight_mps2 = options_.gravity_mps2;
    v.wake = &wake_;
    st = add_pair_forces(law_, nlist_, hist_dt_, grains_, v);
  } else {
    st = add_pair_forces(law_, nlist_, hist_dt_, grains_);
  }
  contact_count_ += st.contacts;
  max_overlap_m_ = std::max(max_overlap_m_, st.max_overlap_m);
}

void Simulation::wall_forces() {
  max_overlap_m_ = std::max(max_overlap_m_, wall_contacts_.add_forces(law_, walls_, hist_dt_, grains_));
}

void Simulation::disc_forces(DiscEntry& d) {
  DiscBody& b = d.body;
  BodyNeighbors& nb = d.nb;
  Particles& p = grains_;
  const double dt = hist_dt_;
  const bool free = b.motion == BodyMotion::Free;
  double fxb = 0.0, fzb = 0.0, tqb = 0.0;
  int touching = 0;
  for (std::size_t k = 0; k < nb.ids.size(); ++k) {
    const auto i = static_cast<std::size_t>(nb.ids[k]);
    const double dx = p.x_m[i] - b.x_m, dz = p.z_m[i] - b.z_m;
    const double rsum = p.radius_m[i] + b.radius_m;
    const double r2 = dx * dx + dz * dz;
    if (r2 >= rsum * rsum) {
      nb.xi_t[k] = 0.0;
      nb.xi_roll[k] = 0.0;
      continue;
    }
    const double r = std::sqrt(r2);
    const double nx = dx / r, nz = dz / r, delta = rsum - r;
    const double ri = p.radius_m[i];
    const double r_eff = ri * b.radius_m / rsum;
    const double mi = p.mass_kg[i];
    const double m_eff = free ? mi * b.mass_kg / (mi + b.mass_kg) : mi;
    const PairResult c = contact(law_, nx, nz, delta, r_eff, m_eff, p.vx_mps[i] - b.vx_mps,
                                 p.vz_mps[i] - b.vz_mps, ri * p.omega_radps[i] + b.radius_m * b.omega_radps,
                                 p.omega_radps[i] - b.omega_radps, dt, nb.xi_t[k], nb.xi_roll[k]);
    p.fx_n[i] += c.fx;
    p.fz_n[i] += c.fz;
    p.torque_nm[i] += -(ri - 0.5 * delta) * c.ft + r_eff * c.froll;
    if (!frozen_.empty() && frozen_[i] != 0) wake_.push_back(static_cast<int>(i));  // touched by the body
    fxb -= c.fx;
    fzb -= c.fz;
    tqb += -(b.radius_m - 0.5 * delta) * c.ft - r_eff * c.froll;
    ++touching;
  }
  // The disc against the box walls (same law, wall = infinite radius and mass).
  b.wall_contact = false;
  const double R = b.radius_m;
  struct Plane { bool on; double delta; double nx, nz; int id; };
  const Plane planes[kWallCount] = {{walls_.has_floor, b.z_m + R - walls_.floor_z_m, 0.0, -1.0, 0},
                                    {walls_.has_sides, walls_.left_x_m - (b.x_m - R), 1.0, 0.0, 1},
                                    {walls_.has_sides, b.x_m + R - walls_.right_x_m, -1.0, 0.0, 2}};
  for (const Plane& pl : planes) {
    double& xi = nb.wall_xi_t[pl.id];
    if (!pl.on || pl.delta <= 0.0) {
      xi = 0.0;
      continue;
    }
    double xr = 0.0;
    const PairResult c = contact(law_, pl.nx, pl.nz, pl.delta, R, b.mass_kg, b.vx_mps, b.vz_mps,
                                 R * b.omega_radps, b.omega_radps, dt, xi, xr);
    fxb += c.fx;
    fzb += c.fz;
    tqb += -(R - 0.5 * pl.delta) * c.ft;
    b.wall_contact = true;
  }
  b.fx_n = fxb;
  b.fz_n = fzb;
  b.torque_nm = tqb;
  b.grain_contacts = touching;
}

void Simulation::plate_forces(PlateEntry& e) {
  PlateBody& b = e.body;
  BodyNeighbors& nb = e.nb;
  Particles& p = grains_;
  const double dt = hist_dt_;
  const double ux = std::cos(b.beta_rad), uz = -std::sin(b.beta_rad);
  const double half = 0.5 * b.length_m;
  double fxb = 0.0, fzb = 0.0, tqb = 0.0;
  int touching = 0;
  for (std::size_t k = 0; k < nb.ids.size(); ++k) {
    const auto i = static_cast<std::size_t>(nb.ids[k]);
    const double px = p.x_m[i] - b.x_m, pz = p.z_m[i] - b.z_m;
    const double s = std::clamp(px * ux + pz * uz, -half, half);
    const double qx = s * ux, qz = s * uz;  // closest point on the mid-line, relative to centre
    const double dx = px - qx, dz = pz - qz;
    const double r = std::sqrt(dx * dx + dz * dz);
    const double ri = p.radius_m[i];
    const double delta = ri + b.half_thickness_m - r;
    if (delta <= 0.0 || r <= 0.0) {
      nb.xi_t[k] = 0.0;
      nb.xi_roll[k] = 0.0;
      continue;
    }
    const double nx = dx / r, nz = dz / r;
    const PairResult c = contact(law_, nx, nz, delta, ri, p.mass_kg[i], p.vx_mps[i] - b.vx_mps,
                                 p.vz_mps[i] - b.vz_mps, ri * p.omega_radps[i], p.omega_radps[i], dt,
                                 nb.xi_t[k], nb.xi_roll[k]);
    p.fx_n[i] += c.fx;
    p.fz_n[i] += c.fz;
    p.torque_nm[i] += -(ri - 0.5 * delta) * c.ft + ri * c.froll;
    if (!frozen_.empty() && frozen_[i] != 0) wake_.push_back(static_cast<int>(i));  // touched by the body
    // Force on the plate acts at the contact point on its surface.
    const double cx = qx + nx * b.half_thickness_m, cz = qz + nz * b.half_thickness_m;
    fxb -= c.fx;
    fzb -= c.fz;
    tqb += cx * (-c.fz) - cz * (-c.fx);
    ++touching;
  }
  b.fx_n = fxb;
  b.fz_n = fzb;
  b.torque_nm = tqb;
  b.grain_contacts = touching;
}

ContactState Simulation::export_contacts() const {
  ContactState s;
  s.pairs = nlist_.export_history();
  s.walls = wall_contacts_.export_history();
  return s;
}

void Simulation::import_contacts(const ContactState& s) {
  nlist_.import_history(s.pairs);
  wall_contacts_.import_history(s.walls);
  wall_contacts_.select(nlist_, grains_, walls_);  // zero grains that cannot touch a wall
  full_step_ = true;  // the springs changed every force: a full evaluation, and (at_start) the freeze
  compute_forces(false);
}

}  // namespace drft::dem
