// Private: forward-mode automatic differentiation with N directions (exact derivatives of
// the force kernel for the Jacobian; force_model.cpp). A Dual carries a value and its partial
// derivatives; the kernel is written once for double and Dual<N>. Comparisons use the value,
// so a branch takes the derivative of the branch taken (exact away from the branch points).
#pragma once

#include <array>
#include <cmath>

namespace drft::detail {

template <int N>
struct Dual {
  double v = 0.0;
  std::array<double, N> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants promote implicitly, as doubles do
  static Dual variable(double value, int i) {
    Dual x(value);
    x.d[i] = 1.0;
    return x;
  }
};

inline double value(double x) { return x; }
template <int N>
double value(const Dual<N>& x) {
  return x.v;
}

// f(x) with f'(x) = slope: the chain rule for every unary function below.
template <int N>
Dual<N> chain(const Dual<N>& x, double f, double slope) {
  Dual<N> r(f);
  for (int i = 0; i < N; ++i) r.d[i] = slope * x.d[i];
  return r;
}

template <int N>
Dual<N> operator-(const Dual<N>& a) {
  return chain(a, -a.v, -1.0);
}
template <int N>
Dual<N> operator+(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v + b.v);
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] + b.d[i];
  return r;
}
template <int N>
Dual<N> operator-(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v - b.v);
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] - b.d[i];
  return r;
}
template <int N>
Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r(a.v * b.v);
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
template <int N>
Dual<N> operator/(const Dual<N>& a, const Dual<N>& b) {
  const double q = a.v / b.v;
  Dual<N> r(q);
  for (int i = 0; i < N; ++i) r.d[i] = (a.d[i] - q * b.d[i]) / b.v;
  return r;
}
template <int N> Dual<N> operator+(const Dual<N>& a, double b) { return chain(a, a.v + b, 1.0); }
template <int N> Dual<N> operator+(double a, const Dual<N>& b) { return chain(b, a + b.v, 1.0); }
template <int N> Dual<N> operator-(const Dual<N>& a, double b) { return chain(a, a.v - b, 1.0); }
template <int N> Dual<N> operator-(double a, const Dual<N>& b) { return chain(b, a - b.v, -1.0); }
template <int N> Dual<N> operator*(const Dual<N>& a, double b) { return chain(a, a.v * b, b); }
template <int N> Dual<N> operator*(double a, const Dual<N>& b) { return chain(b, a * b.v, a); }
template <int N> Dual<N> operator/(const Dual<N>& a, double b) { return chain(a, a.v / b, 1.0 / b); }
template <int N> Dual<N> operator/(double a, const Dual<N>& b) {
  const double q = a / b.v;
  return chain(b, q, -q / b.v);
}
template <int N> Dual<N>& operator+=(Dual<N>& a, const Dual<N>& b) { return a = a + b; }

template <int N> bool operator<(const Dual<N>& a, double b) { return a.v < b; }
template <int N> bool operator>(const Dual<N>& a, double b) { return a.v > b; }
template <int N> bool operator<=(const Dual<N>& a, double b) { return a.v <= b; }
template <int N> bool operator>=(const Dual<N>& a, double b) { return a.v >= b; }
template <int N> bool operator==(const Dual<N>& a, double b) { return a.v == b; }
template <int N> bool operator<(double a, const Dual<N>& b) { return a < b.v; }
template <int N> bool operator>(double a, const Dual<N>& b) { return a > b.v; }
template <int N> bool operator<(const Dual<N>& a, const Dual<N>& b) { return a.v < b.v; }
template <int N> bool operator>(const Dual<N>& a, const Dual<N>& b) { return a.v > b.v; }

template <int N>
Dual<N> sqrt(const Dual<N>& x) {
  const double r = std::sqrt(x.v);
  return chain(x, r, r > 0 ? 0.5 / r : 0.0);  // no slope at 0 (|v| at v = 0: take 0)
}
// x^q for x > 0.
template <int N>
Dual<N> pow(const Dual<N>& x, double q) {
  const double r = std::pow(x.v, q);
  return chain(x, r, q * r / x.v);
}
template <int N>
Dual<N> cos(const Dual<N>& x) {
  return chain(x, std::cos(x.v), -std::sin(x.v));
}
template <int N>
Dual<N> sin(const Dual<N>& x) {
  return chain(x, std::sin(x.v), std::cos(x.v));
}
template <int N>
Dual<N> acos(const Dual<N>& x) {
  return chain(x, std::acos(x.v), -1.0 / std::sqrt(1.0 - x.v * x.v));
}
template <int N>
Dual<N> atan2(const Dual<N>& y, const Dual<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  Dual<N> r(std::atan2(y.v, x.v));
  for (int i = 0; i < N; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / r2;
  return r;
}
template <int N>
Dual<N> fabs(const Dual<N>& x) {
  return x.v < 0 ? -x : x;
}
template <int N>
Dual<N> max(const Dual<N>& a, const Dual<N>& b) {
  return a.v < b.v ? b : a;  // std::max: the first when equal
}
template <int N>
Dual<N> min(const Dual<N>& a, const Dual<N>& b) {
  return b.v < a.v ? b : a;  // std::min: the first when equal
}

}  // namespace drft::detail
