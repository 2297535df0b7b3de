// The engine's exact arithmetic for Alg. 1 (RandomStream::normal, sampleUnitBall's squared norm
// and scaling, Ellipsoid::fromUnitBall's q + L z), for the kernels' exact attempts. The rounding
// is the engine's by construction, not by imitation: the same libm calls in the same order, and
// Eigen itself for the reductions and the matrix-vector product, on maps of the kernels' arrays
// (an expression over a Map runs the same Eigen kernels, in the same summation order, as over the
// engine's VectorXd / MatrixXd). This file is compiled with the engine's flags (it is not a
// hot-loop source), and the whole project with -ffp-contract=off (engine/CMakeLists.txt), so
// that the only fused multiply-adds on either side are the ones Eigen writes as intrinsics, and
// neither the optimisation level nor instrumentation (sanitizers) can change where a * b + c is
// fused. The hot loops call this once per attempt that survived the prefilter, never per
// rejected one.
#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "engine_arithmetic.hpp"

namespace tie::kernels::detail {

void exactPairs(const double* u1, const double* u2, int count, double* c, double* s) {
  for (int i = 0; i < count; ++i) {
    const double radius = std::sqrt(-2.0 * std::log(u1[i]));
    const double angle = 2.0 * std::numbers::pi * u2[i];
    s[i] = radius * std::sin(angle);  // the spare
    c[i] = radius * std::cos(angle);  // returned first
  }
}

double eigenSquaredNorm(const double* z, int n) {
  return Eigen::Map<const Eigen::VectorXd>(z, n).squaredNorm();
}

double scaleToBall(double w, double inv_n, double norm2) {
  const double radius = std::pow(w, inv_n);
  return radius / std::sqrt(norm2);
}

void exactAffine(const double* q, const double* L, int n, int P, const double* z, double* x) {
  using Factor = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
  Eigen::Map<Eigen::VectorXd> out(x, n);
  // Ellipsoid::fromUnitBall is center_ + chol_ * z: Eigen evaluates it as dst = q; dst += L z
  // (its rule for "xpr + product"), which noalias() keeps without a temporary.
  out.noalias() =
      Eigen::Map<const Eigen::VectorXd>(q, n) +
      Factor(L, n, n, Eigen::OuterStride<>(P)) * Eigen::Map<const Eigen::VectorXd>(z, n);
}

}  // namespace tie::kernels::detail
