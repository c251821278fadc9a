// Private: a direct linear solver for CVODE's Newton systems of a small dense matrix
// (cvode_integrator.cpp). LU with partial pivoting, the same algorithm as SUNDIALS' dense solver
// (row of the largest pivot, column-oriented elimination), written for a fixed size so that the
// 6 x 6 systems of the impact ODE cost a few hundred instructions instead of the generic
// routine's dispatch.
#pragma once

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace drft::detail {

// A solver for n x n dense matrices (SUNDenseMatrix); free it with SUNLinSolFree.
SUNLinearSolver make_small_dense_solver(int n, SUNContext ctx);

// Copy, zero and c A + I of a 6 x 6 SUNDenseMatrix (and of its clones, such as CVODE's saved Jacobian) as
// single loops over the contiguous data; the same values as the library's. Other sizes are left alone.
void use_lean_matrix_ops(SUNMatrix a);

}  // namespace drft::detail
