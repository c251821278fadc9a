// Private: element-wise operations of a serial N_Vector as plain loops (cvode_integrator.cpp).
#pragma once

#include <sundials/sundials_nvector.h>

namespace drft::detail {

// Replace the most used operations of serial vector v (and of every clone made from it later) by
// single loops. Same arithmetic per element as the serial library, without its dispatch on the
// coefficients; results can differ from it in the last bit (a (x + y) is computed as a x + a y).
void use_lean_ops(N_Vector v);

}  // namespace drft::detail
