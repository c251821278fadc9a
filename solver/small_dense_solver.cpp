#include "small_dense_solver.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace drft::detail {
namespace {

struct Content {
  int n = 0;
  std::vector<double> lu;  // column-major factors (unit lower L below the diagonal, U on and above)
  std::vector<int> pivot;  // row exchanged with row k at step k
  sunindextype last_flag = 0;
};

Content& content(SUNLinearSolver s) { return *static_cast<Content*>(s->content); }

// Factor the column-major n x n matrix a in place; 0, or k + 1 when pivot k is zero.
template <int N>
int factor(int n_runtime, double* a, int* pivot) {
  const int n = N > 0 ? N : n_runtime;
  for (int k = 0; k < n; ++k) {
    double* col_k = a + k * n;
    int l = k;
    for (int i = k + 1; i < n; ++i) {
      if (std::fabs(col_k[i]) > std::fabs(col_k[l])) l = i;
    }
    pivot[k] = l;
    if (col_k[l] == 0.0) return k + 1;
    if (l != k) {
      for (int j = 0; j < n; ++j) std::swap(a[l + j * n], a[k + j * n]);
    }
    const double mult = 1.0 / col_k[k];
    for (int i = k + 1; i < n; ++i) col_k[i] *= mult;
    for (int j = k + 1; j < n; ++j) {
      double* col_j = a + j * n;
      const double a_kj = col_j[k];
      if (a_kj == 0.0) continue;
      for (int i = k + 1; i < n; ++i) col_j[i] -= a_kj * col_k[i];
    }
  }
  return 0;
}

// Solve with the factors: b is overwritten by the solution. The right-hand side is worked on in a
// local copy with b_k held apart (no store can alias the factors), the operations in the order
// of the dense solver's (denseGETRS), so the same solution bit for bit.
template <int N>
void substitute_in(int n, const double* a, const int* pivot, double* x) {
  for (int k = 0; k < n; ++k) {
    if (pivot[k] != k) std::swap(x[k], x[pivot[k]]);
  }
  for (int k = 0; k < n - 1; ++k) {
    const double* col_k = a + k * n;
    const double bk = x[k];
    for (int i = k + 1; i < n; ++i) x[i] -= col_k[i] * bk;
  }
  for (int k = n - 1; k > 0; --k) {
    const double* col_k = a + k * n;
    x[k] /= col_k[k];
    const double bk = x[k];
    for (int i = 0; i < k; ++i) x[i] -= col_k[i] * bk;
  }
  x[0] /= a[0];
}

template <int N>
void substitute(int n_runtime, const double* a, const int* pivot, double* b) {
  if constexpr (N > 0) {
    double x[N];
    for (int i = 0; i < N; ++i) x[i] = b[i];
    substitute_in<N>(N, a, pivot, x);
    for (int i = 0; i < N; ++i) b[i] = x[i];
  } else {
    substitute_in<0>(n_runtime, a, pivot, b);
  }
}

SUNLinearSolver_Type get_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID get_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver s) {
  content(s).last_flag = 0;
  return 0;
}

int setup(SUNLinearSolver s, SUNMatrix m) {
  Content& c = content(s);
  const double* src = SUNDenseMatrix_Data(m);
  for (int i = 0; i < c.n * c.n; ++i) c.lu[static_cast<std::size_t>(i)] = src[i];
  const int flag = c.n == 6 ? factor<6>(6, c.lu.data(), c.pivot.data()) : factor<0>(c.n, c.lu.data(), c.pivot.data());
  c.last_flag = flag;
  return flag == 0 ? 0 : SUNLS_LUFACT_FAIL;
}

int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  Content& c = content(s);
  double* xd = NV_DATA_S(x);
  const double* bd = NV_DATA_S(b);
  for (int i = 0; i < c.n; ++i) xd[i] = bd[i];
  if (c.n == 6) {
    substitute<6>(6, c.lu.data(), c.pivot.data(), xd);
  } else {
    substitute<0>(c.n, c.lu.data(), c.pivot.data(), xd);
  }
  c.last_flag = 0;
  return 0;
}

sunindextype last_flag(SUNLinearSolver s) { return content(s).last_flag; }

int free_solver(SUNLinearSolver s) {
  if (s == nullptr) return 0;
  delete static_cast<Content*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return 0;
}

// Matrix operations of CVODE's setups on a 6 x 6 dense matrix (column-major, contiguous): the library's
// versions go element by element through the column pointers. Same arithmetic per element.
constexpr int kSmall = 6;
int copy6(SUNMatrix a, SUNMatrix b) {  // b = a
  const double* ad = SUNDenseMatrix_Data(a);
  double* bd = SUNDenseMatrix_Data(b);
  for (int i = 0; i < kSmall * kSmall; ++i) bd[i] = ad[i];
  return 0;
}
int scale_add_identity6(sunrealtype c, SUNMatrix a) {  // a = c a + I
  double* ad = SUNDenseMatrix_Data(a);
  for (int i = 0; i < kSmall * kSmall; ++i) ad[i] *= c;
  for (int i = 0; i < kSmall; ++i) ad[i * (kSmall + 1)] += 1.0;
  return 0;
}
int zero6(SUNMatrix a) {
  double* ad = SUNDenseMatrix_Data(a);
  for (int i = 0; i < kSmall * kSmall; ++i) ad[i] = 0.0;
  return 0;
}

SUNMatrix clone6(SUNMatrix a);

}  // namespace

void use_lean_matrix_ops(SUNMatrix a) {
  if (SUNDenseMatrix_Rows(a) != kSmall || SUNDenseMatrix_Columns(a) != kSmall) return;
  a->ops->copy = copy6;
  a->ops->scaleaddi = scale_add_identity6;
  a->ops->zero = zero6;
  a->ops->clone = clone6;
}

namespace {
SUNMatrix clone6(SUNMatrix a) {  // as SUNMatClone_Dense, the clone with these operations too
  SUNMatrix b = SUNDenseMatrix(kSmall, kSmall, a->sunctx);
  if (b != nullptr) use_lean_matrix_ops(b);
  return b;
}
}  // namespace

SUNLinearSolver make_small_dense_solver(int n, SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (s == nullptr) return nullptr;
  auto* c = new Content;
  c->n = n;
  c->lu.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0);
  c->pivot.assign(static_cast<std::size_t>(n), 0);
  s->content = c;
  s->ops->gettype = get_type;
  s->ops->getid = get_id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = last_flag;
  s->ops->free = free_solver;
  return s;
}

}  // namespace drft::detail
