#pragma once
// The sound discrete ellipsoid recursion of docs/reachability.md section 3 (engine-internal).
//
// One step of length dt maps the exact set X to Phi X + sum_j W_j, and
//   W_j ⊆ E(0, G_j) + Ball(rho_j)
// (a segment per box input, or one ellipsoid for an ellipsoidal input, plus a ball for the part of
// e^{A (dt - s)} that is not the identity). For ANY positive weights s_j,
//   E(0,Q_1) + ... + E(0,Q_m) ⊆ E(0, (sum_j s_j) (sum_j Q_j / s_j)),
// so every family of weights below gives an external ellipsoid of the exact set.
#include <Eigen/Dense>
#include <vector>

namespace tie::detail {

struct RecursionSystem {
  Eigen::MatrixXd Phi;                  // e^{A dt} for one substep
  std::vector<Eigen::MatrixXd> pieces;  // G_j, one per non-zero input piece (PSD)
  double rho = 0.0;                     // radius of the remainder ball per substep
  Eigen::MatrixXd Q0;                   // shape at grid point 0
  int substeps = 1;                     // substeps per grid interval
  int last_index = 0;                   // grid points 0 .. last_index
};

// The factorised shape at one grid point (see Ellipsoid): Q = L L^T.
struct FactoredShape {
  Eigen::MatrixXd chol, inv_chol;
  double log_det = 0.0;
  double bounding_radius = 0.0;
  bool ok = false;  // false: Q not positive definite or not finite (the caller reports where)
};

// Factorised shapes at grid points 0 .. last_index. direction == nullptr: trace-minimising weights;
// otherwise direction-tight weights along l(t) = e^{-A^T t} l0 (floored at weight_floor times the
// trace weight, never dropped).
std::vector<FactoredShape> runRecursion(const RecursionSystem& system,
                                        const Eigen::VectorXd* direction, double weight_floor);

// The factorisation alone (used for the sphere method's shapes).
FactoredShape factorShape(const Eigen::MatrixXd& Q);

}  // namespace tie::detail
