// Internal: one contact in world components, shared by the grain-grain,
// grain-wall and grain-body loops.
#pragma once

#include "drft/dem/contact_law.hpp"

namespace drft::dem::detail {

// Result of one contact in world components: force on i, torques on i and j.
struct PairResult {
  double fx, fz;    // force on i (on j: minus this)
  double ft;        // tangential component along t = (-nz, nx)
  double froll;     // rolling force (torque r_eff * froll on i, -r_eff * froll on j)
};

// n = unit vector from j to i; dvx, dvz = v_i - v_j; wsum = R_i w_i + R_j w_j
// (contact-point spin velocity, full radii as in LAMMPS); wdiff = w_i - w_j.
inline PairResult contact(const ContactLaw& law, double nx, double nz, double delta, double r_eff,
                          double m_eff, double dvx, double dvz, double wsum, double wdiff,
                          double dt, double& xi_t, double& xi_r) {
  const double tx = -nz, tz = nx;
  ContactInput in;
  in.overlap_m = delta;
  in.r_eff_m = r_eff;
  in.m_eff_kg = m_eff;
  in.vn_mps = dvx * nx + dvz * nz;
  in.vt_mps = dvx * tx + dvz * tz - wsum;
  in.vroll_mps = r_eff * wdiff;
  in.dt_s = dt;
  const ContactOutput out = evaluate_contact(law, in, xi_t, xi_r);
  return {out.fn_n * nx + out.ft_n * tx, out.fn_n * nz + out.ft_n * tz, out.ft_n, out.froll_n};
}

}  // namespace drft::dem::detail
