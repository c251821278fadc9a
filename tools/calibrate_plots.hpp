// PNG pictures of a calibration (cairo): force-depth data with the fitted lines
// for every grid run, and alpha0(beta, gamma) measured vs the Fourier fit.
#pragma once

#include <string>

#include "drft/calibration/analysis.hpp"

namespace drft::calibration {

// Grid of panels (rows beta, columns gamma): -F_z/L and -F_x/L [N/m] against the
// centre depth [mm], fitted window in bold with the fitted line. Atomic write.
void plot_force_depth(const Calibration& c, const CalibrationSpec& spec, const std::string& png_path);

// Two panels (alpha0_z, alpha0_x) against gamma, one colour per beta: measured
// points with error bars, generic Fourier fit as lines. Atomic write.
void plot_alpha_fit(const Calibration& c, const CalibrationSpec& spec, const std::string& png_path);

}  // namespace drft::calibration
