// The engine's exact arithmetic for Alg. 1 (RandomStream::normal, sampleUnitBall's squared norm,
// Ellipsoid::fromUnitBall's GEMV), reproduced operation by operation. This file is compiled with
// -ffp-contract=off: every FMA the engine's compiled code performs is written out as std::fma and
// no other multiply-add may be fused (GCC fuses a * b + c by default in C++ with -march=native,
// which is why the engine has FMAs at all). Eigen-free; the hot loops call it once per accepted
// attempt, never per rejected one.
#include <cmath>
#include <numbers>

#include "detail.hpp"

namespace tie::kernels::detail {

void exactPairs(const double* u1, const double* u2, int count, double* c, double* s) {
  for (int i = 0; i < count; ++i) {
    const double radius = std::sqrt(-2.0 * std::log(u1[i]));
    const double angle = 2.0 * std::numbers::pi * u2[i];
    s[i] = radius * std::sin(angle);  // the spare
    c[i] = radius * std::cos(angle);  // returned first
  }
}

// Eigen 3.4's squaredNorm of a dynamic vector with AVX packets of 4, as compiled in the engine:
// n <= 3 scalar (z0^2, then FMAs); else p0 = z[0:4]^2 and (n >= 8) p1 = z[4:8]^2, FMAs over further
// pairs of packets, p0 + p1, one more packet by FMA if any, the horizontal sum
// (p2 + p0) + (p3 + p1), then the remaining (< 4) coefficients by scalar FMA.
double eigenSquaredNorm(const double* z, int n) {
  if (n < 4) {
    double r = z[0] * z[0];
    for (int i = 1; i < n; ++i) r = std::fma(z[i], z[i], r);
    return r;
  }
  const int a = n & ~3, a2 = n & ~7;
  double p0[4], p1[4];
  for (int l = 0; l < 4; ++l) p0[l] = z[l] * z[l];
  if (a > 4) {
    for (int l = 0; l < 4; ++l) p1[l] = z[4 + l] * z[4 + l];
    for (int idx = 8; idx < a2; idx += 8) {
      for (int l = 0; l < 4; ++l) {
        p0[l] = std::fma(z[idx + l], z[idx + l], p0[l]);
        p1[l] = std::fma(z[idx + 4 + l], z[idx + 4 + l], p1[l]);
      }
    }
    for (int l = 0; l < 4; ++l) p0[l] = p0[l] + p1[l];
    if (a > a2) {
      for (int l = 0; l < 4; ++l) p0[l] = std::fma(z[a2 + l], z[a2 + l], p0[l]);
    }
  }
  double r = (p0[2] + p0[0]) + (p0[3] + p0[1]);
  for (int i = a; i < n; ++i) r = std::fma(z[i], z[i], r);
  return r;
}

double scaleToBall(double w, double inv_n, double norm2) {
  const double radius = std::pow(w, inv_n);
  return radius / std::sqrt(norm2);
}

// Eigen's column-major GEMV for an even row count (packets of 4 and 2 cover every row): per row an
// FMA chain over all columns starting from 0, then added to the centre (dst = q; dst += L z).
void exactAffineEven(const double* q, const double* L, int n, int P, const double* z, double* x) {
  for (int i = 0; i < n; ++i) {
    double c = 0.0;
    for (int j = 0; j < n; ++j) c = std::fma(L[std::size_t(j) * P + i], z[j], c);
    x[i] = q[i] + c;
  }
}

}  // namespace tie::kernels::detail
