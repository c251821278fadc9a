#include "drft/dem/lammps_script.hpp"

#include <cmath>
#include <cstdio>

#include "drft/common/error.hpp"
#include "drft/common/units.hpp"

namespace drft::dem {

namespace {

// LAMMPS' Tsuji prefactor is sqrt(2) alpha(e) from the 2026 granular fixes on, alpha(e) before.
double tsuji_scale(LammpsRelease r) { return r == LammpsRelease::Granular2026 ? std::sqrt(2.0) : 1.0; }

// The damping parameter LAMMPS reads after the normal stiffness, and the damping keyword.
struct Damping {
  double value;
  const char* keyword;
};

Damping lammps_damping(const ContactParams& p, LammpsRelease release) {
  if (p.damping == DampingModel::None) return {0.0, "viscoelastic"};  // eta_0 = 0: no damping force
  if (p.damping == DampingModel::Viscoelastic) return {p.viscoelastic_damping, "viscoelastic"};
  const bool same = (p.damping == DampingModel::Tsuji && release == LammpsRelease::Granular2026) ||
                    (p.damping == DampingModel::TsujiLegacy && release == LammpsRelease::Stable2021);
  if (same) return {p.restitution, "tsuji"};
  const double coef = make_contact_law(p).damp_coef;  // eta_n = coef sqrt(m_eff F_ne / delta)
  const double e = restitution_for_tsuji_alpha(coef / tsuji_scale(release));
  if (e < 0.0) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "contact.restitution = %.6g with damping \"%s\" needs a Tsuji coefficient %.6g that LAMMPS %s's "
                  "`damping tsuji` cannot give (its range is %.4g to %.4g): no LAMMPS equivalent",
                  p.restitution, to_string(p.damping).c_str(), coef, to_string(release).c_str(),
                  tsuji_scale(release) * tsuji_alpha(1.0), tsuji_scale(release) * tsuji_alpha(0.0));
    throw ConfigError("contact.restitution", buf);
  }
  return {e, "tsuji"};
}

std::string normal_args(const ContactParams& p, double modulus, const Damping& d) {
  if (p.normal == NormalModel::Hooke) return "hooke " + lammps_number(p.hooke_stiffness_npm) + " " + lammps_number(d.value);
  return "hertz/material " + lammps_number(modulus) + " " + lammps_number(d.value) + " " + lammps_number(p.poisson_ratio);
}

// `tangential_k` < 0 writes NULL (LAMMPS mixes 8 G_eff itself).
std::string tangential_args(const ContactParams& p, double tangential_k) {
  switch (p.tangential) {
    case TangentialModel::None: return "tangential linear_nohistory 0 0";  // no damping, no friction: F_t = 0
    case TangentialModel::LinearHistory:
      return "tangential linear_history " + lammps_number(p.tangential_stiffness) + " " +
             lammps_number(p.tangential_damping_ratio) + " " + lammps_number(p.friction);
    case TangentialModel::Mindlin: break;
  }
  const std::string k = tangential_k < 0.0 ? "NULL" : lammps_number(tangential_k);
  return "tangential mindlin " + k + " " + lammps_number(p.tangential_damping_ratio) + " " + lammps_number(p.friction);
}

std::string rolling_and_limit(const ContactParams& p) {
  std::string s;
  if (p.rolling == RollingModel::Sds) {
    s += " rolling sds " + lammps_number(p.rolling_stiffness_npm) + " " + lammps_number(p.rolling_damping_nspm) + " " +
         lammps_number(p.rolling_friction);
  }
  if (p.limit_damping) s += " limit_damping";
  return s;
}

std::string model(const ContactParams& p, LammpsRelease release, double modulus, double tangential_k) {
  const Damping d = lammps_damping(p, release);
  return normal_args(p, modulus, d) + " damping " + d.keyword + " " + tangential_args(p, tangential_k) +
         rolling_and_limit(p);
}

}  // namespace

std::string to_string(LammpsRelease r) { return r == LammpsRelease::Granular2026 ? "2026" : "2021"; }

LammpsRelease parse_lammps_release(const std::string& s) {
  if (s == "2021") return LammpsRelease::Stable2021;
  if (s == "2026") return LammpsRelease::Granular2026;
  throw ConfigError("--lammps-release", "--lammps-release = \"" + s +
                                             "\": must be 2021 (29 Sep 2021, Debian) or 2026 (granular fixes of 2026)");
}

double restitution_for_tsuji_alpha(double alpha) {
  if (!(alpha >= tsuji_alpha(1.0) && alpha <= tsuji_alpha(0.0))) return -1.0;
  double lo = 0.0, hi = 1.0;  // tsuji_alpha decreases on [0, 1]
  for (int k = 0; k < 200 && hi - lo > 0.0; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (tsuji_alpha(mid) > alpha ? lo : hi) = mid;
  }
  return std::fabs(tsuji_alpha(lo) - alpha) <= std::fabs(tsuji_alpha(hi) - alpha) ? lo : hi;
}

std::string lammps_pair_model(const ContactParams& p, LammpsRelease release) {
  return model(p, release, p.youngs_modulus_pa, p.tangential_stiffness);
}

std::string lammps_wall_model(const ContactParams& p, LammpsRelease release) {
  if (release == LammpsRelease::Granular2026) return lammps_pair_model(p, release);
  // The 2021 walls use E/(2(1 - nu)): E/(1 + nu) gives drft's E/(2(1 - nu^2)). Mindlin's NULL
  // stiffness would be mixed from that modulus, so the wall gets drft's k_t = 8 G_eff explicitly.
  const ContactLaw law = make_contact_law(p);
  const double modulus = p.youngs_modulus_pa / (1.0 + p.poisson_ratio);
  const double kt = p.tangential == TangentialModel::Mindlin ? law.tangential_coef : p.tangential_stiffness;
  return model(p, release, modulus, kt);
}

std::string nve_sphere_inertia_option(double inertia_factor, const std::string& path) {
  if (std::fabs(inertia_factor - 0.5) < 1e-12) return " disc";
  if (std::fabs(inertia_factor - 0.4) < 1e-12) return "";
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "%s = %.6g: LAMMPS fix nve/sphere knows I = 0.4 m r^2 (sphere) and 0.5 m r^2 (disc) only: no "
                "LAMMPS equivalent",
                path.c_str(), inertia_factor);
  throw ConfigError(path, buf);
}

double lammps_sphere_density(double mass_kg, double radius_m) {
  return mass_kg / (4.0 / 3.0 * kPi * radius_m * radius_m * radius_m);
}

std::string lammps_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace drft::dem
