#include "tie/engine/ellipsoid.hpp"

#include <cmath>

#include "tie/engine/input_error.hpp"

namespace tie {

Ellipsoid::Ellipsoid(Eigen::VectorXd center, const Eigen::MatrixXd& shape, const std::string& what)
    : center_(std::move(center)) {
  const Eigen::Index n = center_.size();
  if (shape.rows() != n || shape.cols() != n) {
    throw EngineError(what + ": shape is " + std::to_string(shape.rows()) + "x" +
                      std::to_string(shape.cols()) + ", centre has " + std::to_string(n) +
                      " entries");
  }
  if (!center_.allFinite() || !shape.allFinite()) {
    throw EngineError(what + ": non-finite centre or shape");
  }
  const Eigen::MatrixXd sym = 0.5 * (shape + shape.transpose());
  Eigen::LLT<Eigen::MatrixXd> llt(sym);
  if (llt.info() != Eigen::Success) {
    throw EngineError(what + ": shape is not positive definite (Cholesky failed)");
  }
  chol_ = llt.matrixL();
  if ((chol_.diagonal().array() <= 0.0).any()) {
    throw EngineError(what + ": shape is singular (Cholesky gave a zero pivot)");
  }
  inv_chol_ = chol_.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(n, n));
  log_det_ = 2.0 * chol_.diagonal().array().log().sum();
  // An upper bound of sqrt(lambda_max(Q)) that needs no eigen-solver: the smaller of the trace
  // and the Gershgorin (max absolute row sum) bounds.
  bounding_radius_ = std::sqrt(std::min(sym.trace(), sym.cwiseAbs().rowwise().sum().maxCoeff()));
  if (!inv_chol_.allFinite() || !std::isfinite(log_det_)) {
    throw EngineError(what + ": shape is too ill-conditioned to invert");
  }
}

Ellipsoid Ellipsoid::fromFactors(Eigen::VectorXd center, Eigen::MatrixXd chol,
                                 Eigen::MatrixXd inv_chol, double log_det, double bounding_radius) {
  Ellipsoid e;
  e.center_ = std::move(center);
  e.chol_ = std::move(chol);
  e.inv_chol_ = std::move(inv_chol);
  e.log_det_ = log_det;
  e.bounding_radius_ = bounding_radius;
  return e;
}

Ellipsoid Ellipsoid::ball(const Eigen::VectorXd& center, double radius) {
  const auto n = center.size();
  return Ellipsoid(center, radius * radius * Eigen::MatrixXd::Identity(n, n), "ball");
}

double Ellipsoid::normalizedDistance2(const Eigen::VectorXd& x) const {
  return (inv_chol_.triangularView<Eigen::Lower>() * (x - center_)).squaredNorm();
}

}  // namespace tie
