// DRFT force on the disc as a pure function of the scaled state (design §2, §5).
//
// Traction on a submerged element (per unit perimeter length, z-down world frame):
//   t = w_lead * [ ramp(|v_p|) * t_RFT(beta, gamma, depth)  -  lambda rho v_n^2 n ]
// scaled by m g: F~ = Pi_q-type term (alpha0 R^2/m) * depth~ ds~  and  Pi_i v~_n^2 ds~.
// w_lead is the leading-element weight (1 when v.n > 0 in the unregularised model) and
// ramp the magnitude ramp of the quasi-static term; both are smoothed over the scaled
// speed v_reg (docs/physics.md, "Near-rest regularisation"); v_reg = 0 is the sharp model.
#pragma once

#include <vector>

#include "drft/solver/projectile.hpp"
#include "drft/solver/rft.hpp"
#include "drft/solver/state.hpp"

namespace drft {

struct Medium;

enum class IntegrationMode { Arc, Polygon };

struct ForceModelOptions {
  IntegrationMode mode = IntegrationMode::Arc;
  int order = 16;        // Gauss-Legendre points on the fully leading arc piece (arc mode; D9)
  int transition_order = 8;  // Gauss-Legendre points on each thin leading/trailing transition piece
  // Fewer points on a piece where the integrand is smooth enough for them to meet a quadrature
  // goal of 1e-10 relative (solver/arc_order.hpp); false = always the full orders.
  bool adaptive_order = true;
  int segments = 20;     // polygon sides (polygon mode; 20 reproduces the seed paper)
  double v_reg = 5e-3;   // smoothing speed / sqrt(gR) for the leading switch and the ramp; 0 = sharp
  // Arc mode, Fourier alpha: the nodes of a Gauss-Legendre rule (positions and loads) evaluated together
  // in SIMD lanes, at most this many: 4 (where the processor has AVX, else 2), 2, or 1 (one node at a time).
  // The same result bit for bit for every choice.
  int node_lanes = 4;
};

// Force and torque on the disc, scaled: F / (m g), torque / (m g R).
struct Resultant {
  double fx = 0, fz = 0, torque = 0;
};

// The dimensionless groups that fully define a medium-projectile pair (D7).
struct ScaledMedium {
  AlphaModel alpha;          // alpha0 [kg/m^3]
  double alpha_scale = 0;    // R^2 / m [m^3/kg]: alpha0 * alpha_scale is dimensionless (Pi_q per unit alpha)
  double pi_i = 0;           // lambda rho R^2 / m (lambda at the reference speed when speed-dependent)
  // Speed-dependent lambda: lambda (u / u_ref)^-lambda_exponent with u = v_n / sqrt(g R) (0: constant).
  double lambda_exponent = 0;
  double inv_lambda_reference = 1;  // 1 / u_ref
  double inv_inertia = 2.0;  // m R^2 / I = 1 / k
};
ScaledMedium scale_medium(const Medium& medium, const Projectile& p);

// Partial derivatives of the resultant with respect to the scaled state (x does not enter):
// d[row][col], rows fx, fz, torque; columns z, phi, vx, vz, omega.
struct ResultantJacobian {
  Resultant value;
  double d[3][5] = {};
};

// A Gauss-Legendre rule stored as its symmetric pairs (+-x_i, w_i) plus an optional centre node.
struct GaussRule {
  std::vector<double> x, w;  // x_i > 0
  double w_centre = 0;       // weight of the node at 0 (odd orders)
  // Every node in the order the sums take them (the centre, then +x_i and -x_i of each pair), for SIMD
  // lanes: |offset| x, its sign (+-1) and the weight; lane_nodes of them, padded to a multiple of 4
  // with copies of the last node.
  std::vector<double> lane_x, lane_sign, lane_w;
  int lane_nodes = 0;
  static GaussRule make(int order);
};

class DrftForceModel {
 public:
  DrftForceModel(ScaledMedium medium, ForceModelOptions options);
  Resultant resultant(const ScaledState& s) const;
  // The resultant and its exact derivatives (forward-mode automatic differentiation of the
  // same quadrature or polygon sum that resultant() evaluates).
  ResultantJacobian jacobian(const ScaledState& s) const;
  const ForceModelOptions& options() const { return opt_; }
  const ScaledMedium& medium() const { return med_; }

 private:
  template <class T>
  struct Kernel;
  ScaledMedium med_;
  ForceModelOptions opt_;
  std::vector<GaussRule> rules_;  // rules_[n]: the n-point rule, n = 1 .. max(order, transition_order)
  // [n] for n points: the widest smooth piece and the nearest branch point allowed (solver/arc_order.hpp).
  std::vector<double> entire_half_width_, pole_rho_;
  std::vector<double> split_half_width_;  // [n]: entire_half_width_[n - 1] (a split transition side)
  int lanes_ = 1;  // nodes per SIMD evaluation in the double kernel (1: one node at a time)
  std::vector<double> polygon_c_, polygon_s_;  // cos, sin of j pi / segments, j = 0 .. 2 segments - 1
};

// Gauss-Legendre nodes and weights on [-1, 1] (GSL), order n >= 1.
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace drft
