// Granular contact law assembled from named sub-models, in the style of
// LAMMPS `pair_style granular` (doc/src/pair_granular.rst):
//
//   normal      hertz_material | hooke
//   damping     tsuji | tsuji_legacy | coeff_restitution | viscoelastic | none
//   tangential  mindlin | linear_history | none           (Coulomb cap, spring reset)
//   rolling     none | sds                                 (optional rolling resistance)
//
// Everything is 2D: contact normal n lies in the (x, z) plane, the tangent is
// t = (-n_z, n_x), spins are scalars about the out-of-plane axis, and the
// tangential spring is a scalar displacement along t (the 2D equivalent of the
// LAMMPS rotate-and-rescale of the 3D spring). Units are SI; with the project's
// unit-thickness convention (docs/physics.md D7) a force acts on a 1 m thick slab.
//
// The kernel `evaluate_contact` is a pure function of the geometry, the
// relative velocity and the contact's history; it never throws.
#pragma once

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

namespace drft {
class ConfigReader;
}

namespace drft::dem {

enum class NormalModel { HertzMaterial, Hooke };
enum class DampingModel { None, Viscoelastic, Tsuji, TsujiLegacy, CoeffRestitution };
enum class TangentialModel { None, LinearHistory, Mindlin };
enum class RollingModel { None, Sds };

std::string to_string(NormalModel m);
std::string to_string(DampingModel m);
std::string to_string(TangentialModel m);
std::string to_string(RollingModel m);

// User-facing parameters (JSON object `contact`), SI units.
struct ContactParams {
  NormalModel normal = NormalModel::HertzMaterial;
  DampingModel damping = DampingModel::Tsuji;
  TangentialModel tangential = TangentialModel::Mindlin;
  RollingModel rolling = RollingModel::None;

  double youngs_modulus_pa = 1e8;        // E (hertz_material, mindlin NULL k_t)
  double poisson_ratio = 0.3;            // nu in [0, 0.5)
  double hooke_stiffness_npm = 0.0;      // k_n for `hooke` [N/m]; required there
  double restitution = 0.5;              // e in (0, 1] for tsuji, tsuji_legacy, coeff_restitution
  double viscoelastic_damping = 0.0;     // eta_0 for viscoelastic: eta = eta_0 m_eff a [1/(m s)]
  double tangential_stiffness = -1.0;    // k_t: linear_history [N/m]; mindlin [Pa]; < 0 = from E, nu
  double tangential_damping_ratio = 1.0; // x_gamma_t: eta_t = x_gamma_t * eta_n
  double friction = 0.5;                 // mu >= 0 (Coulomb)
  double rolling_stiffness_npm = 0.0;    // k_roll [N/m] (sds)
  double rolling_damping_nspm = 0.0;     // gamma_roll [N s/m] (sds)
  double rolling_friction = 0.0;         // mu_roll (sds)
  bool limit_damping = false;            // clamp total normal force at >= 0 (LAMMPS limit_damping)
};

// Read `contact` from JSON; every rule is checked with the JSON path in the message.
ContactParams read_contact_params(ConfigReader& reader);
// The resolved parameters as JSON (for summaries).
nlohmann::json to_json(const ContactParams& p);

// Marshall (2009) Eq. 53 fit of the Tsuji damping coefficient to e, as in LAMMPS:
// alpha(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6
double tsuji_alpha(double restitution);

// Precomputed constants of the law for one material (grains, walls and intruders share it).
struct ContactLaw {
  ContactParams params;
  double e_eff_pa = 0.0;      // [(1-nu^2)/E + (1-nu^2)/E]^-1 = E / (2 (1 - nu^2))
  double g_eff_pa = 0.0;      // [2(2-nu)(1+nu)/E * 2]^-1  (LAMMPS mix_stiffnessG)
  double normal_coef = 0.0;   // hertz: 4/3 E_eff [Pa]; hooke: k_n [N/m]
  double damp_coef = 0.0;     // dimensionless alpha (tsuji family) or eta_0 (viscoelastic)
  double tangential_coef = 0.0;  // k_t [N/m] (linear_history) or [Pa] (mindlin: k = k_t a)
};

// Validates the combination and precomputes constants. Throws ConfigError
// (path "contact") for combinations no single key check can catch.
ContactLaw make_contact_law(const ContactParams& params);

// Per-contact input (pair i-j or grain-body; j may have infinite mass/radius).
struct ContactInput {
  double overlap_m;       // delta > 0
  double r_eff_m;         // R_i R_j / (R_i + R_j), or R_i against a wall
  double m_eff_kg;        // m_i m_j / (m_i + m_j), or m_i against a wall / driven body
  double vn_mps;          // (v_i - v_j) . n, negative when approaching
  double vt_mps;          // tangential slip velocity of i relative to j at the contact, along t
  double vroll_mps;       // R_eff (omega_i - omega_j), rolling velocity
  double dt_s;            // time step (history increment)
};

struct ContactOutput {
  double fn_n;        // normal force on i along n (> 0 repulsive)
  double ft_n;        // tangential force on i along t
  double froll_n;     // rolling "force": torque on i is r_eff * froll, on j -r_eff * froll
  double fn_elastic_n;  // elastic part of the normal force (diagnostics, LAMMPS comparison)
  double fn_damp_n;     // damping part of the normal force
};

// Evaluate one contact and update its tangential / rolling history in place [m].
inline ContactOutput evaluate_contact(const ContactLaw& law, const ContactInput& in,
                                      double& xi_t_m, double& xi_roll_m) {
  const ContactParams& p = law.params;
  const double delta = in.overlap_m;
  double a = 0.0;  // contact radius sqrt(R_eff delta)
  double fne = 0.0;
  double stiff = 0.0;  // secant stiffness F_ne / delta
  if (p.normal == NormalModel::HertzMaterial) {
    a = std::sqrt(in.r_eff_m * delta);
    stiff = law.normal_coef * a;
  } else {
    stiff = law.normal_coef;
    a = std::sqrt(in.r_eff_m * delta);
  }
  fne = stiff * delta;

  double eta_n = 0.0;
  switch (p.damping) {
    case DampingModel::None: break;
    case DampingModel::Viscoelastic: eta_n = law.damp_coef * in.m_eff_kg * a; break;
    case DampingModel::Tsuji:
    case DampingModel::TsujiLegacy:
    case DampingModel::CoeffRestitution: eta_n = law.damp_coef * std::sqrt(in.m_eff_kg * stiff); break;
  }
  const double fdamp = -eta_n * in.vn_mps;
  double fn = fne + fdamp;
  if (p.limit_damping && fn < 0.0) fn = 0.0;
  const double fncrit = std::fabs(fn);

  double ft = 0.0;
  if (p.tangential != TangentialModel::None) {
    const double k = p.tangential == TangentialModel::Mindlin ? law.tangential_coef * a
                                                              : law.tangential_coef;
    const double eta_t = p.tangential_damping_ratio * eta_n;
    xi_t_m += in.vt_mps * in.dt_s;
    const double fdt = -eta_t * in.vt_mps;
    ft = -k * xi_t_m + fdt;
    const double cap = p.friction * fncrit;
    if (std::fabs(ft) > cap) {
      if (xi_t_m != 0.0 && k > 0.0) {
        ft = std::copysign(cap, ft);
        xi_t_m = -(ft - fdt) / k;  // spring reset to the elastic part of the capped force
      } else {
        ft = 0.0;
      }
    }
  }

  double froll = 0.0;
  if (p.rolling == RollingModel::Sds) {
    xi_roll_m += in.vroll_mps * in.dt_s;
    const double fdr = -p.rolling_damping_nspm * in.vroll_mps;
    froll = -p.rolling_stiffness_npm * xi_roll_m + fdr;
    const double cap = p.rolling_friction * fncrit;
    if (std::fabs(froll) > cap) {
      froll = std::copysign(cap, froll);
      xi_roll_m = p.rolling_stiffness_npm > 0.0 ? -(froll - fdr) / p.rolling_stiffness_npm : 0.0;
    }
  }
  return {fn, ft, froll, fne, fdamp};
}

}  // namespace drft::dem
