#include "tie/engine/zero_order_hold.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace tie {

Eigen::MatrixXd matrixExponential(const Eigen::MatrixXd& M) {
  return M.exp();
}

double spectralNorm(const Eigen::MatrixXd& M) {
  if (M.size() == 0) return 0.0;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues()(0);
}

ZeroOrderHold::ZeroOrderHold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::VectorXd& c, double step)
    : dt(step) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m + 1, n + m + 1);
  M.topLeftCorner(n, n) = A;
  M.block(0, n, n, m) = B;
  M.block(0, n + m, n, 1) = c;
  const Eigen::MatrixXd E = matrixExponential(M * step);
  Phi = E.topLeftCorner(n, n);
  Gu = E.block(0, n, n, m);
  g = E.block(0, n + m, n, 1);
}

}  // namespace tie
