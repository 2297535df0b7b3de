#pragma once
// Exact discretisation of x' = A x + B u + c over a step dt with u held constant:
//   x(t + dt) = Phi x(t) + Gu u + g,   Phi = e^{A dt},  [Gu g] = (int_0^dt e^{A s} ds) [B c].
// All three come from ONE matrix exponential of the augmented matrix [[A, B, c], [0, 0, 0]] dt.
#include <Eigen/Dense>

#include "tie/engine/linear_system.hpp"

namespace tie {

struct ZeroOrderHold {
  Eigen::MatrixXd Phi;  // n x n
  Eigen::MatrixXd Gu;   // n x m
  Eigen::VectorXd g;    // n
  double dt = 0.0;

  ZeroOrderHold() = default;
  ZeroOrderHold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::VectorXd& c,
                double dt);
  ZeroOrderHold(const LinearSystem& system, double dt)
      : ZeroOrderHold(system.A, system.B, system.c, dt) {}

  Eigen::VectorXd apply(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
    return Phi * x + Gu * u + g;
  }
};

// e^{M} of a square matrix (Eigen's Pade scaling-and-squaring).
Eigen::MatrixXd matrixExponential(const Eigen::MatrixXd& M);

// Spectral norm ||M||_2 (largest singular value).
double spectralNorm(const Eigen::MatrixXd& M);

}  // namespace tie
