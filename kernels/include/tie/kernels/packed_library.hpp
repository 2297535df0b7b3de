#pragma once
// The reachability library repacked for the vector units. Built once from a tie::ReachLibrary;
// the engine stays the scalar reference ("oracle") and is kept by reference for the rare exact
// re-checks (points within the rounding window of a boundary).
//
// Layout of one direction (forward or backward), K + 1 sets of M member ellipsoids in dimension n,
// rows padded to P = paddedRows(n) (2 for n = 2, 4 for n = 4, else a multiple of 8), zeros:
//   center      [K+1][P]          the set's centre (all members of a library set share it)
//   center_soa  [n][Kp]           the same centres transposed: lanes = grid points (prefilters)
//   inv_chol    [K+1][M][n][P]    column j of L_m^-1, column-major, rows padded
//   chol        [K+1][n][P]       L of the least-volume member (the one Alg. 1 samples)
//   chol_all    [K+1][M][n][P]    L of every member (support functions: disjointness tests)
//   outer2/inner2 [Kp]            ||x - q||^2 > outer2 => outside the set (bounding ball of the
//                                  tightest member); <= inner2 => inside every member
//   halfwidth_soa [n][Kp]         |x_i - q_i| > halfwidth => outside the set (min over members of
//                                  sqrt(Q_ii) = ||row i of L||: the intersection's bounding box)
//   first_soa     [n(n+1)/2][Kp]  member 0's L^-1 (row-major lower triangle), lanes = grid points:
//                                  the first member test for W horizons at once
//   first_inner2  [Kp]            member 0's d2 (kernel arithmetic) <= first_inner2 => inside every
//                                  member: member 0 shrunk until it fits in all of them, less
//                                  the rounding of both sides (backward sets; -1 in the forward)
// All arrays are 64-byte aligned; Kp = K + 1 rounded up to 16 (padding never passes a test).
// This header does not include Eigen, so that the AVX-512 translation units can use it.
#include <cstdint>
#include <vector>

#include "tie/kernels/aligned.hpp"

namespace tie {
class ReachLibrary;
}

namespace tie::kernels {

// Same value as tie::kMembershipSlack (checked by a static_assert in packed_library.cpp).
inline constexpr double kSlack = 1e-9;

// Padded row count of a column of an n x n factor.
constexpr int paddedRows(int n) {
  return n == 2 ? 2 : n == 4 ? 4 : roundUp(n, 8);
}

struct PackedSets {
  int count = 0;         // K + 1
  int padded_count = 0;  // Kp
  int members = 0;       // M
  AlignedVector<double> center, center_soa, inv_chol, chol, chol_all, outer2, inner2;
  AlignedVector<double> halfwidth_soa;   // [n][Kp] bounding box of the intersection, inflated
  AlignedVector<double> first_soa;       // [n(n+1)/2][Kp] L_0^-1(i, j), j <= i, of member 0
  AlignedVector<double> first_inner2;    // [Kp] member 0's d2 below it: inside the whole set
  std::vector<double> inv_chol_fro;      // [K+1][M] Frobenius norm of L_m^-1
  std::vector<double> max_inv_chol_fro;  // [K+1]
  std::vector<double> chol_fro;          // [K+1]   Frobenius norm of the sampled member's L
  std::vector<double> center_abs_max;    // [K+1]   max_i |q_i|
  std::vector<double> log_det;           // [K+1]   ReachSet::logDet()
  std::vector<int> smallest;             // [K+1]   ReachSet::smallestIndex()

  const double* centerOf(int k, int P) const { return center.data() + std::size_t(k) * P; }
  const double* invCholOf(int k, int m, int n, int P) const {
    return inv_chol.data() + (std::size_t(k) * members + m) * std::size_t(n) * P;
  }
  const double* cholOf(int k, int m, int n, int P) const {
    return chol_all.data() + (std::size_t(k) * members + m) * std::size_t(n) * P;
  }
  const double* cholOf(int k, int n, int P) const {
    return chol.data() + std::size_t(k) * std::size_t(n) * P;
  }
};

class PackedLibrary {
 public:
  explicit PackedLibrary(const ReachLibrary& library);

  const ReachLibrary& library() const { return *library_; }
  int dimension() const { return n_; }
  int paddedDimension() const { return P_; }
  int lastIndex() const { return last_; }
  int members() const { return forward_.members; }
  double delta() const { return delta_; }
  const PackedSets& forward() const { return forward_; }
  const PackedSets& backward() const { return backward_; }
  // Membership threshold 1 + slack, and the half-width of the window around it inside which a
  // kernel's d2 may round differently from Ellipsoid::normalizedDistance2: there the engine
  // decides.
  double threshold() const { return 1.0 + kSlack; }
  double exactWindow() const { return window_; }
  // Nearest grid index of t, clamped (ReachLibrary::nearestIndex).
  int nearestIndex(double t) const;

 private:
  const ReachLibrary* library_;
  int n_ = 0, P_ = 0, last_ = 0;
  double delta_ = 0.0, window_ = 0.0;
  PackedSets forward_, backward_;
};

}  // namespace tie::kernels
