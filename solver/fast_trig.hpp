// Private: sine and cosine of one angle together, for the node offsets of the arc quadrature
// (force_model.cpp), without a library call. Reduction by multiples of pi/2 (Cody-Waite, pi/2 in two
// parts) to |r| <= pi/4, then the fdlibm minimax kernels (k_sin.c, k_cos.c): absolute error below
// 3e-16 for |x| <= 4 pi (tested in force_model_test.cpp). Not for large arguments.
#pragma once

#include <cmath>

namespace drft::detail {

// std::nearbyint for |x| < 2^51 in the default rounding mode (to nearest, ties to even), without the
// library call that the x86-64 baseline (no SSE4.1 roundsd) makes of it: adding and subtracting
// 1.5 * 2^52 leaves x rounded to an integer (IEEE arithmetic: the build has no -ffast-math), and the
// sign of x goes back on a zero result. The same value bit for bit (tested).
inline double round_to_integer(double x) {
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52
  return std::copysign((x + kShift) - kShift, x);
}

// The constants of fast_sincos, shared with the SIMD lanes of the node offsets (node_lanes.hpp), which
// repeat its operations in the same order.
inline constexpr double kTwoOverPi = 6.36619772367581382433e-01;
inline constexpr double kPiOver2Hi = 1.57079632673412561417e+00;  // first 33 bits of pi/2
inline constexpr double kPiOver2Lo = 6.07710050650619224932e-11;  // pi/2 - kPiOver2Hi
inline constexpr double kRoundShift = 6755399441055744.0;          // 1.5 * 2^52 (round_to_integer)
inline constexpr double kSin[6] = {-1.66666666666666324348e-01, 8.33333333332248946124e-03,
                                   -1.98412698298579493134e-04, 2.75573137070700676789e-06,
                                   -2.50507602534068634195e-08, 1.58969099521155010221e-10};
inline constexpr double kCos[6] = {4.16666666666666019037e-02, -1.38888888888741095749e-03,
                                   2.48015872894767294178e-05, -2.75573143513906633035e-07,
                                   2.08757232129817482790e-09, -1.13596475577881948265e-11};

inline void fast_sincos(double x, double& s, double& c) {
  const double k = round_to_integer(x * kTwoOverPi);
  const double r = (x - k * kPiOver2Hi) - k * kPiOver2Lo;
  const double z = r * r;
  const double sr = r + r * z * (kSin[0] + z * (kSin[1] + z * (kSin[2] + z * (kSin[3] + z * (kSin[4] + z * kSin[5])))));
  const double cr =
      1.0 - 0.5 * z + z * z * (kCos[0] + z * (kCos[1] + z * (kCos[2] + z * (kCos[3] + z * (kCos[4] + z * kCos[5])))));
  switch (static_cast<int>(k) & 3) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

}  // namespace drft::detail
