// Internal: the touching grain pairs of a block of list rows, gathered into arrays (one entry per
// contact, in list order) for the contact law in SIMD lanes (contact_lanes.cpp).
#pragma once

#include <array>
#include <cstddef>

#include "drft/dem/contact_law.hpp"

namespace drft::dem::detail {

struct ContactBatch {
  static constexpr int kCapacity = 256;
  static constexpr int kPadded = kCapacity + 4;  // room to fill the last group of lanes
  using Column = std::array<double, kPadded>;
  // Inputs, pair i-j (i the row): dx = x_i - x_j, dz, r2 = dx^2 + dz^2, rsum = R_i + R_j, the pair
  // constants, dv = v_i - v_j, wsum = R_i w_i + R_j w_j, the radii, and the tangential spring (updated).
  Column dx, dz, r2, rsum, r_eff, m_eff, dvx, dvz, wsum, ri, rj, xi_t;
  // Outputs: the force on i, the torques on i and j, the overlap.
  Column fx, fz, tq_i, tq_j, delta;
  // Where each contact is: list slot, row, partner.
  std::array<int, kCapacity> slot, row, partner;
};

// Whether the lanes handle this law: hertz_material, the tsuji damping family, mindlin, no rolling
// (the maps' law); other laws take the scalar loop.
bool lanes_support(const ContactLaw& law);
// Lanes available on this processor: 4 (AVX), 2 (SSE2) or 1.
int lanes_available();
// Evaluates the first m contacts of b (law as evaluate_contact, geometry as the pair loop, bit for bit)
// with lanes 1 (detail::contact, one at a time), 2 or 4; entries m .. the next multiple of the lanes are
// overwritten.
void evaluate_batch(const ContactLaw& law, double dt, ContactBatch& b, int m, int lanes);

}  // namespace drft::dem::detail
