#include "tie/engine/exact_reach.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "tie/engine/input_error.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace tie {
namespace {

// Re-anchor the stepped columns e^{A sigma_j} G to a fresh exponential this often, so that the
// rounding of N successive products never accumulates beyond a few dozen steps.
constexpr int kAnchorEvery = 64;

bool allFinite(const Eigen::MatrixXd& m) {
  return m.allFinite();
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// integral over u in [-1, 1] of |p(u)|, p the quadratic through (-1, f0), (0, f1), (1, f2): the
// exact integral of the absolute value of Simpson's interpolant (equal to Simpson's rule
// (f0 + 4 f1 + f2) / 3 when p keeps its sign on the panel).
double absQuadraticPanel(double f0, double f1, double f2) {
  const double beta = 0.5 * (f2 - f0);
  const double gamma = 0.5 * (f2 - 2.0 * f1 + f0);
  // Roots of gamma u^2 + beta u + f1 inside (-1, 1), by the cancellation-free formula.
  std::array<double, 4> cuts{-1.0, 0.0, 0.0, 1.0};
  int count = 1;
  const double disc = beta * beta - 4.0 * gamma * f1;
  if (disc > 0.0) {
    const double q = -0.5 * (beta + std::copysign(std::sqrt(disc), beta));
    if (q != 0.0) {
      const double r1 = q / gamma;  // +-inf when gamma == 0: then p is linear, root f1 / q
      const double r2 = f1 / q;
      if (r1 > -1.0 && r1 < 1.0) cuts[count++] = r1;
      if (r2 > -1.0 && r2 < 1.0) cuts[count++] = r2;
    }
  }
  if (count == 1) return std::abs(f0 + 4.0 * f1 + f2) / 3.0;
  if (count == 3 && cuts[1] > cuts[2]) std::swap(cuts[1], cuts[2]);
  cuts[count++] = 1.0;
  const auto antiderivative = [&](double u) {
    return u * (f1 + u * (0.5 * beta + u * (gamma / 3.0)));
  };
  double total = 0.0;
  for (int i = 0; i + 1 < count; ++i) {
    total += std::abs(antiderivative(cuts[i + 1]) - antiderivative(cuts[i]));
  }
  return total;
}

// Composite rule on N (even) intervals of width h: integral of |f|.
double integrateAbs(const Eigen::RowVectorXd& f, double h) {
  const Eigen::Index intervals = f.size() - 1;
  double sum = 0.0;
  for (Eigen::Index j = 0; j + 2 <= intervals; j += 2) {
    sum += absQuadraticPanel(f[j], f[j + 1], f[j + 2]);
  }
  return sum * h;
}

// Composite Simpson on N (even) intervals of width h of a non-negative f.
double integrateSimpson(const Eigen::RowVectorXd& f, double h) {
  const Eigen::Index intervals = f.size() - 1;
  double sum = 0.0;
  for (Eigen::Index j = 0; j + 2 <= intervals; j += 2) sum += f[j] + 4.0 * f[j + 1] + f[j + 2];
  return sum * h / 3.0;
}

// The generators of the centred input set mapped by B: box columns a_i b_i (one segment each),
// or for an ellipsoid E(p, P) the scaled eigenvectors of B P B^T of non-negligible eigenvalue
// (so that a rank-one ellipsoidal input is integrated as a signed |.|, kinks and all).
Eigen::MatrixXd inputGenerators(const LinearSystem& system, bool* euclidean) {
  const ControlSet& u = system.controls;
  const Eigen::Index n = system.A.rows();
  if (u.kind == ControlSet::Kind::box) {
    *euclidean = false;
    if (u.lower.size() != system.B.cols() || u.upper.size() != system.B.cols()) {
      throw InputError("exact reach: the control box has " + std::to_string(u.lower.size()) +
                       " bounds but B has " + std::to_string(system.B.cols()) + " columns");
    }
    const Eigen::VectorXd half = 0.5 * (u.upper - u.lower);
    if ((half.array() < 0.0).any()) throw InputError("exact reach: control box lower > upper");
    Eigen::MatrixXd g(n, 0);
    for (Eigen::Index i = 0; i < system.B.cols(); ++i) {
      const Eigen::VectorXd column = half[i] * system.B.col(i);
      if (column.squaredNorm() == 0.0) continue;  // a zero segment adds nothing
      g.conservativeResize(n, g.cols() + 1);
      g.col(g.cols() - 1) = column;
    }
    return g;
  }
  if (u.shape.rows() != system.B.cols() || u.shape.cols() != system.B.cols()) {
    throw InputError("exact reach: the control ellipsoid is " + std::to_string(u.shape.rows()) +
                     "-D but B has " + std::to_string(system.B.cols()) + " columns");
  }
  Eigen::MatrixXd S = system.B * (0.5 * (u.shape + u.shape.transpose())) * system.B.transpose();
  S = 0.5 * (S + S.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  const double top = eig.eigenvalues().size() > 0 ? eig.eigenvalues().maxCoeff() : 0.0;
  if (eig.eigenvalues().size() > 0 && eig.eigenvalues().minCoeff() < -1e-9 * std::max(top, 1.0)) {
    throw InputError("exact reach: the control ellipsoid's shape is not positive semi-definite");
  }
  Eigen::MatrixXd g(n, 0);
  for (Eigen::Index k = 0; k < eig.eigenvalues().size(); ++k) {
    const double lambda = eig.eigenvalues()[k];
    if (!(lambda > 1e-14 * top)) continue;
    g.conservativeResize(n, g.cols() + 1);
    g.col(g.cols() - 1) = std::sqrt(lambda) * eig.eigenvectors().col(k);
  }
  *euclidean = g.cols() > 1;
  return g;
}

}  // namespace

ExactReachSupport::ExactReachSupport(const LinearSystem& system, const Eigen::VectorXd& start,
                                     double t, double start_radius, int quadrature)
    : t_(t), start_radius_(start_radius) {
  const Eigen::Index n = system.A.rows();
  if (n == 0 || system.A.cols() != n) throw InputError("exact reach: A must be square, non-empty");
  if (system.B.rows() != n) throw InputError("exact reach: B must have as many rows as A");
  if (system.c.size() != n) throw InputError("exact reach: c must have as many entries as A rows");
  if (start.size() != n) {
    throw InputError("exact reach: the start has " + std::to_string(start.size()) +
                     " entries, the system " + std::to_string(n) + " states");
  }
  if (!allFinite(system.A) || !allFinite(system.B) || !allFinite(system.c) || !start.allFinite()) {
    throw InputError("exact reach: the system or the start is not finite");
  }
  if (!(std::isfinite(t) && t >= 0.0)) throw InputError("exact reach: bad time t = " + number(t));
  if (!(std::isfinite(start_radius) && start_radius >= 0.0)) {
    throw InputError("exact reach: bad start radius " + number(start_radius));
  }
  if (quadrature < 2) {
    throw InputError("exact reach: quadrature needs at least 2 intervals, got " +
                     std::to_string(quadrature));
  }
  intervals_ = quadrature + (quadrature % 2);

  const Eigen::VectorXd p = system.controls.middle();
  if (p.size() != system.B.cols()) {
    throw InputError("exact reach: the control set is " + std::to_string(p.size()) +
                     "-D but B has " + std::to_string(system.B.cols()) + " columns");
  }
  if (t == 0.0) {
    center_ = start;
    phi_t_transpose_ = Eigen::MatrixXd::Identity(n, n);
  } else {
    const ZeroOrderHold hold(system.A, system.B, system.c, t);
    center_ = hold.Phi * start + hold.Gu * p + hold.g;
    phi_t_transpose_ = hold.Phi.transpose();
  }

  Eigen::MatrixXd g = inputGenerators(system, &euclidean_);
  if (t == 0.0 || g.cols() == 0) {
    generators_.clear();
    return;
  }
  const double h = t / intervals_;
  const Eigen::MatrixXd step = matrixExponential(system.A * h);
  generators_.assign(static_cast<std::size_t>(g.cols()), Eigen::MatrixXd(n, intervals_ + 1));
  Eigen::MatrixXd current = g;  // e^{A sigma_j} G
  for (int j = 0; j <= intervals_; ++j) {
    if (j > 0) {
      current = (j % kAnchorEvery == 0) ? Eigen::MatrixXd(matrixExponential(system.A * (j * h)) * g)
                                        : Eigen::MatrixXd(step * current);
    }
    for (Eigen::Index k = 0; k < g.cols(); ++k) generators_[k].col(j) = current.col(k);
  }
  for (const auto& block : generators_) {
    if (!block.allFinite()) {
      throw EngineError("exact reach: e^{A s} B overflowed on [0, " + number(t) + "]");
    }
  }
}

LinearSystem ExactReachSupport::reversed(const LinearSystem& system) {
  LinearSystem out = system;
  out.A = -system.A;
  out.B = -system.B;
  out.c = -system.c;
  return out;
}

double ExactReachSupport::support(const Eigen::VectorXd& l) const {
  if (l.size() != center_.size()) {
    throw InputError("exact reach: direction has " + std::to_string(l.size()) +
                     " entries, the set is " + std::to_string(center_.size()) + "-D");
  }
  double value = l.dot(center_);
  if (start_radius_ > 0.0) value += start_radius_ * (phi_t_transpose_ * l).norm();
  if (generators_.empty()) return value;
  const double h = t_ / intervals_;
  if (euclidean_) {
    Eigen::RowVectorXd squares = Eigen::RowVectorXd::Zero(intervals_ + 1);
    for (const auto& block : generators_)
      squares += (l.transpose() * block).array().square().matrix();
    value += integrateSimpson(squares.array().sqrt().matrix(), h);
  } else {
    for (const auto& block : generators_) {
      const Eigen::RowVectorXd f = l.transpose() * block;
      value += integrateAbs(f, h);
    }
  }
  return value;
}

double exactArea2d(const ExactReachSupport& support, int directions) {
  if (support.dimension() != 2) {
    throw InputError("exact area: the set is " + std::to_string(support.dimension()) +
                     "-D, not 2-D");
  }
  if (directions < 3) {
    throw InputError("exact area: needs at least 3 directions, got " + std::to_string(directions));
  }
  // Work about the centre: offsets h(l) - l^T q are the set's extent, free of the translation.
  const Eigen::Vector2d q = support.center();
  std::vector<Eigen::Vector2d> normals(static_cast<std::size_t>(directions));
  std::vector<double> offsets(static_cast<std::size_t>(directions));
  double reach = 0.0;
  for (int j = 0; j < directions; ++j) {
    const double theta = 2.0 * std::numbers::pi * j / directions;
    normals[j] = Eigen::Vector2d(std::cos(theta), std::sin(theta));
    offsets[j] = support.support(normals[j]) - normals[j].dot(q);
    reach = std::max(reach, offsets[j]);
  }
  if (!(reach > 0.0)) return 0.0;
  // A box certainly holding the polygon (its circumradius is at most reach / cos(pi / K)).
  const double R = 2.0 * reach / std::cos(std::numbers::pi / directions);
  std::vector<Eigen::Vector2d> polygon{{-R, -R}, {R, -R}, {R, R}, {-R, R}};
  std::vector<Eigen::Vector2d> next;
  for (int j = 0; j < directions && !polygon.empty(); ++j) {
    // Sutherland-Hodgman against n^T x <= o.
    next.clear();
    const Eigen::Vector2d& nrm = normals[j];
    const double o = offsets[j];
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d& a = polygon[i];
      const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
      const double da = nrm.dot(a) - o;
      const double db = nrm.dot(b) - o;
      if (da <= 0.0) next.push_back(a);
      if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
        next.push_back(a + (da / (da - db)) * (b - a));
      }
    }
    polygon.swap(next);
  }
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * std::abs(twice);
}

double intersectionArea2d(const ReachSet& set, const Eigen::Vector2d& interior_point, int rays) {
  if (set.members().empty()) throw InputError("intersection area: the set has no members");
  if (rays < 3) throw InputError("intersection area: needs at least 3 rays");
  struct Member {
    Eigen::Matrix2d inv_chol;
    Eigen::Vector2d w;  // L^-1 (p - q)
    double slack;       // 1 - |w|^2 > 0
  };
  std::vector<Member> members;
  members.reserve(set.members().size());
  for (std::size_t k = 0; k < set.members().size(); ++k) {
    const Ellipsoid& e = set.members()[k];
    if (e.dimension() != 2) {
      throw InputError("intersection area: member " + std::to_string(k) + " is " +
                       std::to_string(e.dimension()) + "-D, not 2-D");
    }
    Member m;
    m.inv_chol = e.invChol();
    m.w = m.inv_chol * (interior_point - e.center());
    m.slack = 1.0 - m.w.squaredNorm();
    if (!(m.slack > 0.0)) {
      throw EngineError("intersection area: the point (" + number(interior_point.x()) + ", " +
                        number(interior_point.y()) + ") is not inside member " + std::to_string(k));
    }
    members.push_back(m);
  }
  double sum = 0.0;
  for (int j = 0; j < rays; ++j) {
    const double theta = 2.0 * std::numbers::pi * j / rays;
    const Eigen::Vector2d d(std::cos(theta), std::sin(theta));
    double r = std::numeric_limits<double>::infinity();
    for (const Member& m : members) {
      // |w + r v|^2 = 1, v = L^-1 d: a r^2 + 2 b r - slack = 0, positive root.
      const Eigen::Vector2d v = m.inv_chol * d;
      const double a = v.squaredNorm();
      const double b = m.w.dot(v);
      const double root = std::sqrt(b * b + a * m.slack);
      const double exit = b > 0.0 ? m.slack / (b + root) : (root - b) / a;
      r = std::min(r, exit);
    }
    sum += r * r;
  }
  return 0.5 * sum * (2.0 * std::numbers::pi / rays);
}

std::vector<TightnessRow> measureTightness(const Problem& problem, const ReachOptions& options,
                                           const std::vector<double>& times) {
  if (problem.dimension() != 2) {
    throw InputError("tightness: the problem is " + std::to_string(problem.dimension()) +
                     "-D; the area measurement needs a 2-D problem");
  }
  if (times.empty()) throw InputError("tightness: no times given");
  double latest = 0.0;
  for (double t : times) {
    if (!(std::isfinite(t) && t > 0.0)) {
      throw InputError("tightness: times must be finite and positive, got " + number(t));
    }
    latest = std::max(latest, t);
  }
  ReachOptions opts = options;
  if (opts.horizon < latest) opts.horizon = latest + 0.5 * opts.delta;
  const ReachLibrary library = ReachLibrary::build(problem, opts);
  std::vector<TightnessRow> rows;
  rows.reserve(times.size());
  for (double t : times) {
    const int k = library.nearestIndex(t);
    const double tk = k * library.delta();
    if (!(tk > 0.0)) throw InputError("tightness: time " + number(t) + " rounds to the grid's 0");
    const ExactReachSupport exact(problem.system, problem.start, tk);
    const double exact_area = exactArea2d(exact);
    if (!(exact_area > 0.0)) {
      throw EngineError("tightness: the exact set at t = " + number(tk) + " has no area");
    }
    const double stored = intersectionArea2d(library.forward(k), exact.center());
    rows.push_back({tk, stored / exact_area});
  }
  return rows;
}

}  // namespace tie
