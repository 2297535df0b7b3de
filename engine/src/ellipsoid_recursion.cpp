#include "ellipsoid_recursion.hpp"

#include <cmath>

namespace tie::detail {
namespace {

template <int N>
FactoredShape factor(const Eigen::Matrix<double, N, N>& Q) {
  using Mat = Eigen::Matrix<double, N, N>;
  FactoredShape out;
  if (!Q.allFinite()) return out;
  const Eigen::LLT<Mat> llt(Q);
  if (llt.info() != Eigen::Success) return out;
  const Mat L = llt.matrixL();
  if ((L.diagonal().array() <= 0.0).any()) return out;
  const Mat Linv =
      L.template triangularView<Eigen::Lower>().solve(Mat::Identity(Q.rows(), Q.cols()));
  out.log_det = 2.0 * L.diagonal().array().log().sum();
  // >= sqrt(lambda_max): the smaller of the trace and Gershgorin bounds.
  out.bounding_radius = std::sqrt(std::min(Q.trace(), Q.cwiseAbs().rowwise().sum().maxCoeff()));
  out.ok = Linv.allFinite() && std::isfinite(out.log_det);
  out.chol = L;
  out.inv_chol = Linv;
  return out;
}

// Compile-time dimension for the common small systems (the inner loop is a few small matrix
// products, where fixed sizes let Eigen unroll and vectorise); Eigen::Dynamic otherwise.
template <int N>
std::vector<FactoredShape> run(const RecursionSystem& sys, const Eigen::VectorXd* direction,
                               double weight_floor) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  const Eigen::Index n = sys.Phi.rows();
  const Mat Phi = sys.Phi;
  const Mat Identity = Mat::Identity(n, n);
  std::vector<Mat> pieces;
  std::vector<double> piece_trace_weight;
  for (const auto& G : sys.pieces) {
    pieces.emplace_back(G);
    piece_trace_weight.push_back(std::sqrt(G.trace()));
  }
  const double rho2 = sys.rho * sys.rho;

  // Zero until used (only with a direction); initialised so GCC sees it is never read unset.
  Vec l = Vec::Zero(n);
  Mat PhiInvT = Mat::Zero(n, n);
  if (direction) {
    l = *direction;
    l.normalize();
    PhiInvT = Phi.inverse().transpose();
  }

  std::vector<FactoredShape> shapes;
  shapes.reserve(sys.last_index + 1);
  Mat Q = sys.Q0;
  shapes.push_back(factor<N>(Q));
  Mat P0(n, n), sum(n, n);
  for (int k = 1; k <= sys.last_index; ++k) {
    for (int s = 0; s < sys.substeps; ++s) {
      P0.noalias() = Phi * Q * Phi.transpose();
      const double trace0 = std::sqrt(std::max(0.0, P0.trace()));
      if (direction) {
        l = PhiInvT * l;  // l(t + dt) = e^{-A^T dt} l(t): keeps the bound tight along l
        l.normalize();
      }
      auto weight = [&](const Mat& M, double trace_weight) {
        if (!direction) return trace_weight;
        const double w = std::sqrt(std::max(0.0, l.dot(M * l)));
        return std::max(w, weight_floor * trace_weight);
      };
      double total = 0.0;
      sum.setZero();
      if (trace0 > 0.0) {
        const double w = weight(P0, trace0);
        total += w;
        sum += P0 / w;
      }
      for (std::size_t j = 0; j < pieces.size(); ++j) {
        const double w = weight(pieces[j], piece_trace_weight[j]);
        total += w;
        sum += pieces[j] / w;
      }
      if (rho2 > 0.0) {
        // Ball: l^T (rho^2 I) l = rho^2 for a unit l; trace weight sqrt(n) rho.
        const double w = direction ? sys.rho : std::sqrt(double(n)) * sys.rho;
        total += w;
        sum += (rho2 / w) * Identity;
      }
      Q = total * sum;
      Q = 0.5 * (Q + Q.transpose()).eval();
    }
    shapes.push_back(factor<N>(Q));
  }
  return shapes;
}

}  // namespace

FactoredShape factorShape(const Eigen::MatrixXd& Q) {
  return factor<Eigen::Dynamic>(Q);
}

std::vector<FactoredShape> runRecursion(const RecursionSystem& system,
                                        const Eigen::VectorXd* direction, double weight_floor) {
  switch (system.Phi.rows()) {
    case 2:
      return run<2>(system, direction, weight_floor);
    case 3:
      return run<3>(system, direction, weight_floor);
    case 4:
      return run<4>(system, direction, weight_floor);
    case 6:
      return run<6>(system, direction, weight_floor);
    case 8:
      return run<8>(system, direction, weight_floor);
    default:
      return run<Eigen::Dynamic>(system, direction, weight_floor);
  }
}

}  // namespace tie::detail
