#include "tie/kernels/packed_library.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "kernel_table.hpp"
#include "tie/engine/ellipsoid.hpp"
#include "tie/engine/reach_library.hpp"

namespace tie::kernels {

static_assert(kSlack == tie::kMembershipSlack, "kernels must use the engine's membership slack");

namespace {

// Relative safety factor on the prefilter balls, far above any rounding of ||x - q||^2.
constexpr double kBallSafety = 1e-12;

void pack(const ReachLibrary& lib, bool forward, int P, double window, PackedSets& out,
          double& kappa_max) {
  const int n = lib.dimension();
  const int count = lib.lastIndex() + 1;
  const int M = static_cast<int>((forward ? lib.forward(0) : lib.backward(0)).members().size());
  out.count = count;
  out.padded_count = roundUp(count, 16);
  out.members = M;
  const int Kp = out.padded_count;
  out.center.assign(std::size_t(count) * P, 0.0);
  // Padding lanes: a far-away centre (finite, so that no inf - inf appears) that never passes.
  out.center_soa.assign(std::size_t(n) * Kp, 1e150);
  out.inv_chol.assign(std::size_t(count) * M * n * P, 0.0);
  out.chol.assign(std::size_t(count) * n * P, 0.0);
  out.chol_all.assign(std::size_t(count) * M * n * P, 0.0);
  out.outer2.assign(Kp, -1.0);
  out.halfwidth_soa.assign(std::size_t(n) * Kp, -1.0);
  out.first_soa.assign(std::size_t(n) * (n + 1) / 2 * Kp, 0.0);
  out.inner2.assign(Kp, -1.0);
  out.first_inner2.assign(Kp, -1.0);
  out.inv_chol_fro.assign(std::size_t(count) * M, 0.0);
  out.max_inv_chol_fro.assign(count, 0.0);
  out.chol_fro.assign(count, 0.0);
  out.center_abs_max.assign(count, 0.0);
  out.log_det.assign(count, 0.0);
  out.smallest.assign(count, 0);
  const double thr = 1.0 + kSlack;
  for (int k = 0; k < count; ++k) {
    const ReachSet& set = forward ? lib.forward(k) : lib.backward(k);
    if (static_cast<int>(set.members().size()) != M) {
      throw std::invalid_argument("PackedLibrary: sets with different member counts");
    }
    const Eigen::VectorXd& q = set.members()[0].center();
    for (int d = 0; d < n; ++d) {
      out.center[std::size_t(k) * P + d] = q[d];
      out.center_soa[std::size_t(d) * Kp + k] = q[d];
      out.center_abs_max[k] = std::max(out.center_abs_max[k], std::abs(q[d]));
    }
    double min_radius = std::numeric_limits<double>::infinity();
    double max_inv_fro = 0.0;
    for (int m = 0; m < M; ++m) {
      const Ellipsoid& e = set.members()[m];
      if (e.center() != q) {
        throw std::invalid_argument("PackedLibrary: members of set " + std::to_string(k) +
                                    " do not share their centre");
      }
      double* dc = out.chol_all.data() + (std::size_t(k) * M + m) * std::size_t(n) * P;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) dc[std::size_t(j) * P + i] = e.chol()(i, j);
      const Eigen::MatrixXd& Li = e.invChol();
      double* dst = out.inv_chol.data() + (std::size_t(k) * M + m) * std::size_t(n) * P;
      for (int j = 0; j < n; ++j)
        for (int i = j; i < n; ++i) dst[std::size_t(j) * P + i] = Li(i, j);
      const double inv_fro = Li.triangularView<Eigen::Lower>().toDenseMatrix().norm();
      out.inv_chol_fro[std::size_t(k) * M + m] = inv_fro;
      max_inv_fro = std::max(max_inv_fro, inv_fro);
      min_radius = std::min(min_radius, e.boundingRadius());
      kappa_max = std::max(kappa_max, inv_fro * e.chol().norm());
    }
    out.max_inv_chol_fro[k] = max_inv_fro;
    for (int i = 0, t = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j, ++t)
        out.first_soa[std::size_t(t) * Kp + k] = set.members()[0].invChol()(i, j);
    // |(x - q)_i| = |(L z)_i| <= ||row i of L|| ||z|| and ||z||^2 = d2 <= 1 + slack + window.
    for (int i = 0; i < n; ++i) {
      double h = std::numeric_limits<double>::infinity();
      for (int m = 0; m < M; ++m) h = std::min(h, set.members()[m].chol().row(i).norm());
      out.halfwidth_soa[std::size_t(i) * Kp + k] =
          h * std::sqrt(thr + window) * (1.0 + kBallSafety);
    }
    // Outside the bounding ball of the tightest member (inflated by the exactness window) means
    // d2 > 1 + slack for that member in the engine too; inside the ball of radius 1/||L^-1||_F of
    // every member (shrunk by the window) means d2 <= 1 + slack for all of them.
    out.outer2[k] = min_radius * min_radius * (thr + window) * (1.0 + kBallSafety);
    out.inner2[k] = (thr - window) / (max_inv_fro * max_inv_fro) * (1.0 - kBallSafety);
    const Ellipsoid& s = set.smallest();
    out.smallest[k] = set.smallestIndex();
    out.log_det[k] = set.logDet();
    out.chol_fro[k] = s.chol().norm();
    double* dst = out.chol.data() + std::size_t(k) * n * P;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) dst[std::size_t(j) * P + i] = s.chol()(i, j);
  }
}

// PackedSets::first_inner2 of the packed backward sets, the only ones Alg. 2 reads (the final
// packing only: the first pass, which finds kappa, never tests a point). With z = L_0^-1 (x - q):
// d2_m = ||L_m^-1 L_0 z||^2 <= sigma_m^2 ||z||^2, sigma_m^2 the largest eigenvalue of (L_m^-1
// L_0)^T (L_m^-1 L_0) (1 for m = 0). So ||z||^2 <= s2 = 1 / max_m sigma_m^2 puts x in every member
// (d2_m <= 1). Kernel and engine each round d2 by less than the window, and the kernel's d2_0 is at
// most s2 here, hence the margin 3 window (1 + 1 / s2).
void packFirstInner(const ReachLibrary& lib, double window, PackedSets& backward) {
  const double thr = 1.0 + kSlack;
  for (int k = 0; k < backward.count; ++k) {
    const ReachSet& set = lib.backward(k);
    const Eigen::MatrixXd& L0 = set.members()[0].chol();
    double sigma2 = 1.0;
    for (std::size_t m = 1; m < set.members().size(); ++m) {
      const Eigen::MatrixXd T = set.members()[m].invChol().triangularView<Eigen::Lower>() * L0;
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(T.transpose() * T,
                                                               Eigen::EigenvaluesOnly);
      sigma2 = std::max(sigma2, eig.eigenvalues().maxCoeff());
    }
    const double s2 = (1.0 - 1e-9) / (sigma2 * (1.0 + 1e-9));
    const double limit = s2 * (thr - 3.0 * window * (1.0 + 1.0 / s2));
    if (std::isfinite(limit) && limit > 0.0) backward.first_inner2[std::size_t(k)] = limit;
  }
}

}  // namespace

PackedLibrary::PackedLibrary(const ReachLibrary& library)
    : library_(&library),
      n_(library.dimension()),
      P_(paddedRows(library.dimension())),
      last_(library.lastIndex()),
      delta_(library.delta()) {
  if (n_ < 1 || n_ > 64) throw std::invalid_argument("PackedLibrary: dimension must be 1..64");
  // Bound on |d2_kernel - d2_engine| near d2 = 1 for an ellipsoid of Frobenius condition number
  // kappa: both evaluate ||L^-1 (x - q)|| with error <= (n + 2) u ||L^-1||_F ||x - q|| and
  // ||x - q|| <= ||L||_F ||L^-1 (x - q)||. A first pass finds kappa, the second packs with it.
  double kappa = 0.0;
  PackedSets scratch;
  pack(library, true, P_, 0.0, scratch, kappa);
  pack(library, false, P_, 0.0, scratch, kappa);
  const double u = std::numeric_limits<double>::epsilon() / 2;
  window_ = std::max(1e-9, 16.0 * (n_ + 2) * u * kappa);
  pack(library, true, P_, window_, forward_, kappa);
  pack(library, false, P_, window_, backward_, kappa);
  // Only Alg. 2 uses it, on the backward sets; the forward sets' stays -1 (never passes).
  packFirstInner(library, window_, backward_);
  // Every kernel needs a library: an unusable TIE_ISA is reported here, before the first call.
  detail::activeKernels();
}

int PackedLibrary::nearestIndex(double t) const {
  return library_->nearestIndex(t);
}

}  // namespace tie::kernels
