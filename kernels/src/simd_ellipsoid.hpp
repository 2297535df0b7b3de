#pragma once
// Ellipsoid tests shared by the vector kernels. N is the compile-time dimension (2, 4, 6, 8, 10,
// 12) or 0 for the dynamic fallback (any n <= 64, rows padded to a multiple of 8).
#ifndef TIE_ISA_NS
#error "simd_ellipsoid.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

#include "simd.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

template <int N>
struct Dims {
  static constexpr int P = N > 0 ? paddedRows(N) : 8;   // rows (dynamic: per chunk of 8)
  static constexpr int RW = P < simd::W ? P : simd::W;  // lanes of one row vector
  static constexpr int C = P / RW;                      // row vectors per column
};

// ||L^-1 d||^2 with L^-1 column-major (P padded rows, lower triangle), d = x - q (n values).
template <int N>
inline double invCholNorm2(const double* Li, const double* d, int n, int P) {
  using namespace simd;
  if constexpr (N > 0) {
    constexpr int RW = Dims<N>::RW, C = Dims<N>::C;
    using V = typename Vec<RW>::d;
    V a0[C], a1[C];
    for (int c = 0; c < C; ++c) a0[c] = a1[c] = V{};
    for (int j = 0; j < N; ++j) {
      const V b = splat<RW>(d[j]);
      for (int c = 0; c < C; ++c) {
        if ((c + 1) * RW <= j) continue;  // rows above the diagonal are zero
        if (j % 2 == 0) {
          a0[c] = madd<RW>(load<RW>(Li + j * Dims<N>::P + c * RW), b, a0[c]);
        } else {
          a1[c] = madd<RW>(load<RW>(Li + j * Dims<N>::P + c * RW), b, a1[c]);
        }
      }
    }
    V s{};
    for (int c = 0; c < C; ++c) {
      const V y = a0[c] + a1[c];
      s = madd<RW>(y, y, s);
    }
    return hsum<RW>(s);
  } else {
    double total = 0.0;
    for (int r0 = 0; r0 < P; r0 += W) {
      vd acc{};
      const int jend = std::min(n, r0 + W);  // columns j > last row of the chunk are zero there
      for (int j = 0; j < jend; ++j) acc = madd(load<W>(Li + std::size_t(j) * P + r0), d[j], acc);
      total += hsum<W>(acc * acc);
    }
    return total;
  }
}

// Lane m of d2 = ||L_m^-1 d||^2 for the g <= 4 members from Li on (their factors contiguous,
// N * P apart), 0 in the lanes past g; the four members' FMA chains interleave (N > 0 only).
template <int N>
inline void invCholNorm2Four(const double* Li, int g, const double* d, simd::Vec<4>::d& d2) {
  using namespace simd;
  constexpr int RW = Dims<N>::RW, C = Dims<N>::C, P = Dims<N>::P, G = 4;
  using V = typename Vec<RW>::d;
  V acc[G][C];
  for (int mm = 0; mm < G; ++mm)
    for (int c = 0; c < C; ++c) acc[mm][c] = V{};
  for (int j = 0; j < N; ++j) {
    const V b = splat<RW>(d[j]);
    for (int mm = 0; mm < G; ++mm) {
      if (mm >= g) break;
      const double* col = Li + std::size_t(mm) * N * P + j * P;
      for (int c = 0; c < C; ++c) {
        if ((c + 1) * RW <= j) continue;  // rows above the diagonal are zero
        acc[mm][c] = madd<RW>(load<RW>(col + c * RW), b, acc[mm][c]);
      }
    }
  }
  V sq[G];
  for (int mm = 0; mm < G; ++mm) {
    sq[mm] = V{};
    for (int c = 0; c < C; ++c) sq[mm] = madd<RW>(acc[mm][c], acc[mm][c], sq[mm]);
  }
  sum4<RW>(sq, d2);
}

// x in every member of forward/backward set k except `skip` (ReachSet::containsExcept), with the
// engine deciding any member whose d2 falls inside the exactness window. d: scratch of n values.
template <int N>
inline bool setContains(const PackedLibrary& lib, bool forward, int k, const double* x, double* d,
                        int skip = -1, int* hint = nullptr) {
  const PackedSets& S = forward ? lib.forward() : lib.backward();
  const int n = N > 0 ? N : lib.dimension();
  const int P = N > 0 ? Dims<N>::P : lib.paddedDimension();
  const double* q = S.centerOf(k, P);
  for (int j = 0; j < n; ++j) d[j] = x[j] - q[j];
  const double thr = lib.threshold(), win = lib.exactWindow();
  const auto inside = [&](int m) {
    const double s = invCholNorm2<N>(S.invCholOf(k, m, n, P), d, n, P);
    if (s > thr + win) return false;
    return s < thr - win || engineContains(lib.library(), forward, k, m, x);
  };
  // The order of the members does not change the verdict (all must contain x), only the time.
  const int first = hint && *hint >= 0 && *hint != skip ? *hint : -1;
  if (first >= 0 && !inside(first)) return false;
  for (int m = 0; m < S.members; ++m) {
    if (m == skip || m == first) continue;
    if (!inside(m)) {
      if (hint) *hint = m;
      return false;
    }
  }
  return true;
}

}  // namespace tie::kernels::detail::TIE_ISA_NS
