#include "lean_vector.hpp"

#include <cmath>

#include <nvector/nvector_serial.h>

namespace drft::detail {
namespace {

// Every operation below is one plain loop over the elements. The serial library's versions branch on
// the coefficients and aliasing into helper calls, which for a 6-component state costs more than
// the arithmetic (docs/benchmarks.md, profile).
// N > 0: the length known at compile time (the loops unroll); N = 0: the vector's own length.
template <int N>
inline sunindextype length(N_Vector v) {
  return N > 0 ? N : NV_LENGTH_S(v);
}
inline sunrealtype* data(N_Vector v) { return NV_DATA_S(v); }

template <int N>
void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const sunrealtype *xd = data(x), *yd = data(y);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = length<N>(z); i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

template <int N>
void scale(sunrealtype c, N_Vector x, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = length<N>(z); i < n; ++i) zd[i] = c * xd[i];
}

template <int N>
void set_const(sunrealtype c, N_Vector z) {
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = length<N>(z); i < n; ++i) zd[i] = c;
}

template <int N>
void prod(N_Vector x, N_Vector y, N_Vector z) {
  const sunrealtype *xd = data(x), *yd = data(y);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = length<N>(z); i < n; ++i) zd[i] = xd[i] * yd[i];
}

template <int N>
void abs_value(N_Vector x, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = length<N>(z); i < n; ++i) zd[i] = std::fabs(xd[i]);
}

template <int N>
void add_const(N_Vector x, sunrealtype b, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = length<N>(z); i < n; ++i) zd[i] = xd[i] + b;
}

template <int N>
void inv(N_Vector x, N_Vector z) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = length<N>(z); i < n; ++i) zd[i] = 1.0 / xd[i];
}

template <int N>
sunrealtype min_value(N_Vector x) {
  const sunrealtype* xd = data(x);
  sunrealtype m = xd[0];
  for (sunindextype i = 1, n = length<N>(x); i < n; ++i) m = xd[i] < m ? xd[i] : m;
  return m;
}

template <int N>
sunrealtype wsqrsum(N_Vector x, N_Vector w) {
  const sunrealtype *xd = data(x), *wd = data(w);
  sunrealtype sum = 0;
  for (sunindextype i = 0, n = length<N>(x); i < n; ++i) {
    const sunrealtype p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

template <int N>
sunrealtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(wsqrsum<N>(x, w) / static_cast<sunrealtype>(length<N>(x)));
}

// z = sum_j c_j X_j (z may be X_0).
template <int N>
int linear_combination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  sunrealtype* zd = data(z);
  for (sunindextype i = 0, n = length<N>(z); i < n; ++i) {
    sunrealtype s = c[0] * data(X[0])[i];
    for (int j = 1; j < nvec; ++j) s += c[j] * data(X[j])[i];
    zd[i] = s;
  }
  return 0;
}

// Z_j = a_j x + Y_j.
template <int N>
int scale_add_multi(int nvec, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const sunrealtype* xd = data(x);
  for (int j = 0; j < nvec; ++j) {
    const sunrealtype* yd = data(Y[j]);
    sunrealtype* zd = data(Z[j]);
    for (sunindextype i = 0, n = length<N>(x); i < n; ++i) zd[i] = a[j] * xd[i] + yd[i];
  }
  return 0;
}

// Z_j = c_j X_j (Z_j may be X_j).
template <int N>
int scale_vector_array(int nvec, sunrealtype* c, N_Vector* X, N_Vector* Z) {
  for (int j = 0; j < nvec; ++j) {
    const sunrealtype* xd = data(X[j]);
    sunrealtype* zd = data(Z[j]);
    for (sunindextype i = 0, n = length<N>(X[j]); i < n; ++i) zd[i] = c[j] * xd[i];
  }
  return 0;
}

template <int N>
void install(N_Vector_Ops ops) {
  ops->nvlinearsum = linear_sum<N>;
  ops->nvscale = scale<N>;
  ops->nvconst = set_const<N>;
  ops->nvprod = prod<N>;
  ops->nvabs = abs_value<N>;
  ops->nvaddconst = add_const<N>;
  ops->nvinv = inv<N>;
  ops->nvmin = min_value<N>;
  ops->nvwrmsnorm = wrms_norm<N>;
  ops->nvwsqrsumlocal = wsqrsum<N>;
  ops->nvlinearcombination = linear_combination<N>;
  ops->nvscaleaddmulti = scale_add_multi<N>;
  ops->nvscalevectorarray = scale_vector_array<N>;
}

}  // namespace

void use_lean_ops(N_Vector v) {
  if (NV_LENGTH_S(v) == 6) {
    install<6>(v->ops);  // the impact ODE's state
  } else {
    install<0>(v->ops);
  }
}

}  // namespace drft::detail
