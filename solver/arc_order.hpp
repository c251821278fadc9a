// Private: how many Gauss-Legendre points an arc piece needs (force_model.cpp, adaptive_order).
//
// The arc integrand is analytic in psi except at
//  - kinks on the real axis: the element's horizontal velocity changing sign (|v_x| in the Li
//    angles), its speed crossing v_reg (the C1 ramp) and, with the inertial term, its normal velocity
//    changing sign (v_n^2 for v_n > 0 only: inside each transition piece);
//  - a branch point off the axis: the element speed |v_c + omega x r| vanishing at complex psi.
// A piece holding a kink gets the full rule, and so does every piece of a slow state (centre speed
// below 20 v_reg, where the wide transition pieces are not covered by the bandwidth model). Otherwise the rule is the smallest meeting the goal
// kQuadratureGoal for both the branch point (Bernstein-ellipse bound rho^(-2n)) and the smooth part
// (the classical Gauss-Legendre remainder for an integrand of bandwidth kBandwidth per radian).
#pragma once

#include <vector>

namespace drft::detail {

inline constexpr double kQuadratureGoal = 1e-10;  // relative to the piece's integral
inline constexpr double kBandwidth = 6.0;         // depth (1), alpha (2 beta), lever (1), weight / v_n^2 (2)

struct ArcFeatures {
  bool reducible = true;  // false: the full rules everywhere (slow states, below 20 v_reg)
  double kink[8] = {};  // angles [rad] of the kinks
  int n_kinks = 0;
  // The first n_normal_kinks kinks are those of v_n = 0 (psi_v + pi/2, then psi_v - pi/2), the middles
  // of the transition pieces, where a piece may be split (split_order); the others force the full rule.
  int n_normal_kinks = 0;
  bool pole = false;    // a branch point at pole_re +- i pole_im
  double pole_re = 0, pole_im = 0;
};

// The features for a centre velocity (vx, vz) of direction psi_v, spin omega and ramp speed v_reg
// (scaled), in the frame of the force model (design §5); inertial: the v_n^2 term is on.
ArcFeatures arc_features(double vx, double vz, double omega, double psi_v, double v_reg, bool inertial);

// [n]: the widest half-width on which n points meet the goal for the smooth part, n = 0 .. n_max.
std::vector<double> entire_half_widths(int n_max);
// [n]: the smallest Bernstein-ellipse parameter of the branch point for which n points meet the goal.
std::vector<double> pole_rho_minima(int n_max);

// Points for the piece [lo, hi] with those tables (entries up to full): between min_order and full
// (full when a kink lies inside).
int piece_order(const ArcFeatures& f, const double* entire_hw, const double* pole_rho, double lo, double hi,
                int min_order, int full);

// A transition piece [lo, hi] split at the v_n = 0 kink (normal kink k, at cut = kink[k] + 2 pi m strictly
// inside, no other kink inside): the points of each side, for the bounds entire_hw of the smooth part
// and pole_rho of the branch point, at least min_order each; returns false (no split) when the piece
// holds no such kink, another kink, or f is not reducible.
bool split_order(const ArcFeatures& f, const double* entire_hw, const double* pole_rho, double lo, double hi,
                 int min_order, int full, int& k, double& m, int& n_lo, int& n_hi);

}  // namespace drft::detail
