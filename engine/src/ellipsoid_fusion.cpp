#include "tie/engine/ellipsoid_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "tie/engine/input_error.hpp"

namespace tie {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kFusionPasses = 3;

// E_lambda for one lambda (see the header). Its log volume up to a constant, +inf if P is not
// positive definite, -inf (with empty = true) if r < 0 certifies an empty intersection.
struct Candidate {
  double lambda = 1.0;
  double log_volume = kInfinity;
  bool empty = false;
  QuadraticRegion region;
};

// What every evaluation of one fusion reuses, so that the 1-D search allocates nothing per lambda
// (the same operations as with temporaries, so the same bits).
struct FusionScratch {
  Eigen::MatrixXd P;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::VectorXd d, pb_d, pa_d, v;
};

Candidate evaluate(const QuadraticRegion& a, const QuadraticRegion& b, double lambda,
                   bool keep_region, FusionScratch& w) {
  Candidate c;
  c.lambda = lambda;
  const Eigen::Index n = a.center.size();
  w.P = lambda * a.precision + (1.0 - lambda) * b.precision;
  w.llt.compute(w.P);
  if (w.llt.info() != Eigen::Success) return c;
  const auto L_diagonal = w.llt.matrixLLT().diagonal();
  if ((L_diagonal.array() <= 0.0).any()) return c;
  w.d = a.center - b.center;
  w.pb_d.noalias() = b.precision * w.d;
  w.v = w.pb_d;
  w.llt.solveInPlace(w.v);  // P^-1 P_b d
  w.pa_d.noalias() = a.precision * w.d;
  const double kappa = lambda * (1.0 - lambda) * w.pa_d.dot(w.v);
  const double scale = lambda * a.rhs + (1.0 - lambda) * b.rhs;
  const double r = scale - kappa;
  if (!(r > 1e-12 * scale)) {
    // r < 0: no point satisfies both; r ~ 0: at most a point (measure zero either way).
    c.empty = true;
    c.log_volume = -kInfinity;
    return c;
  }
  const double log_det_P = 2.0 * L_diagonal.array().log().sum();
  c.log_volume = 0.5 * (double(n) * std::log(r) - log_det_P);
  if (!std::isfinite(c.log_volume)) {
    c.log_volume = kInfinity;
    return c;
  }
  if (keep_region) {
    c.region.center = a.center - (1.0 - lambda) * w.v;
    c.region.precision = w.P;
    c.region.rhs = r * (1.0 + kFusionInflation);
  }
  return c;
}

}  // namespace

QuadraticRegion regionOf(const Ellipsoid& e) {
  return {e.center(), e.invChol().transpose() * e.invChol(), 1.0 + kMembershipSlack};
}

QuadraticRegion slabOf(const Box& box, int i) {
  const Eigen::Index n = box.lower.size();
  QuadraticRegion s;
  s.center = 0.5 * (box.lower + box.upper);
  s.precision = Eigen::MatrixXd::Zero(n, n);
  const double w = 0.5 * (box.upper[i] - box.lower[i]);
  s.precision(i, i) = 1.0 / (w * w);
  s.rhs = 1.0;  // the bounds are tested exactly
  return s;
}

std::optional<QuadraticRegion> fuse(const QuadraticRegion& a, const QuadraticRegion& b) {
  FusionScratch w;
  // A coarse scan of (0, 1), then golden-section refinement around the best point: robust even
  // where the volume has several local minima, and lambda = 1 (a itself) always competes.
  constexpr int kScan = 16;
  const Candidate keep = evaluate(a, b, 1.0, false, w);
  Candidate best = keep;
  std::vector<Candidate> scan;
  for (int s = 1; s < kScan; ++s) {
    Candidate c = evaluate(a, b, double(s) / kScan, false, w);
    if (c.empty) return std::nullopt;
    if (c.log_volume < best.log_volume) best = c;
  }
  if (best.lambda == 1.0) return a;
  double lo = std::max(0.0, best.lambda - 1.0 / kScan),
         hi = std::min(1.0, best.lambda + 1.0 / kScan);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  Candidate c1 = evaluate(a, b, x1, false, w), c2 = evaluate(a, b, x2, false, w);
  for (int it = 0; it < 40 && hi - lo > 1e-7; ++it) {
    if (c1.empty || c2.empty) return std::nullopt;
    if (c1.log_volume < c2.log_volume) {
      hi = x2;
      x2 = x1;
      c2 = c1;
      x1 = hi - g * (hi - lo);
      c1 = evaluate(a, b, x1, false, w);
    } else {
      lo = x1;
      x1 = x2;
      c1 = c2;
      x2 = lo + g * (hi - lo);
      c2 = evaluate(a, b, x2, false, w);
    }
  }
  for (const Candidate* c : {&c1, &c2})
    if (c->log_volume < best.log_volume) best = *c;
  if (best.empty) return std::nullopt;
  Candidate out = evaluate(a, b, best.lambda, true, w);
  if (out.empty) return std::nullopt;
  if (!(out.log_volume < keep.log_volume)) return a;
  return out.region;
}

std::optional<Ellipsoid> fuseIntersection(std::span<const Ellipsoid* const> members,
                                          const Box* bounds) {
  if (members.empty()) throw EngineError("fuseIntersection: no members");
  std::vector<std::size_t> order(members.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return members[x]->logDet() < members[y]->logDet();
  });
  std::vector<QuadraticRegion> parts;
  for (std::size_t k : order) parts.push_back(regionOf(*members[k]));
  if (bounds) {
    for (int i = 0; i < int(bounds->lower.size()); ++i) parts.push_back(slabOf(*bounds, i));
  }
  // Every fusion mixes one more part into the running combination: repeated passes are a
  // coordinate descent over the weights of all parts at once.
  QuadraticRegion current = parts[0];
  for (int pass = 0; pass < kFusionPasses; ++pass) {
    for (std::size_t k = pass == 0 ? 1 : 0; k < parts.size(); ++k) {
      auto fused = fuse(current, parts[k]);
      if (!fused) return std::nullopt;
      current = std::move(*fused);
    }
  }
  const Eigen::Index n = current.center.size();
  Eigen::VectorXd center = current.center;
  Eigen::MatrixXd shape =
      current.rhs * current.precision.llt().solve(Eigen::MatrixXd::Identity(n, n));
  if (bounds && !cutByBox(center, shape, *bounds)) return std::nullopt;
  return Ellipsoid(center, shape, "fused proposal");
}

bool cutByBox(Eigen::VectorXd& center, Eigen::MatrixXd& shape, const Box& box) {
  const Eigen::Index n = center.size();
  if (n == 1) {  // an interval: the intersection itself
    const double r = std::sqrt(shape(0, 0)), lo = std::max(center[0] - r, box.lower[0]),
                 hi = std::min(center[0] + r, box.upper[0]);
    if (!(hi >= lo)) return false;
    center[0] = 0.5 * (lo + hi);
    shape(0, 0) = 0.25 * (hi - lo) * (hi - lo) * (1.0 + kFusionInflation);
    return true;
  }
  const double floor = -1.0 / double(n);
  // Deepest face first, until no face cuts (a face with alpha <= -1/n cannot reduce the volume).
  for (Eigen::Index round = 0; round < 4 * n; ++round) {
    double best_alpha = floor;
    Eigen::Index best_i = -1;
    double best_sign = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double s = std::sqrt(shape(i, i));
      // Faces x_i <= upper_i (a = e_i) and -x_i <= -lower_i (a = -e_i).
      const double up = (center[i] - box.upper[i]) / s, lo = (box.lower[i] - center[i]) / s;
      if (up > best_alpha) best_alpha = up, best_i = i, best_sign = 1.0;
      if (lo > best_alpha) best_alpha = lo, best_i = i, best_sign = -1.0;
    }
    if (best_i < 0) break;
    if (best_alpha >= 1.0 + 1e-9) return false;  // the box misses the ellipsoid
    const double alpha = std::min(best_alpha, 1.0 - 1e-12), nd = double(n);
    const double s = std::sqrt(shape(best_i, best_i));
    const Eigen::VectorXd Qa = best_sign * shape.col(best_i);  // Q a, a = sign e_i
    const double tau = (1.0 + nd * alpha) / (nd + 1.0);
    const double sigma = 2.0 * (1.0 + nd * alpha) / ((nd + 1.0) * (1.0 + alpha));
    const double scale = nd * nd * (1.0 - alpha * alpha) / (nd * nd - 1.0);
    center -= (tau / s) * Qa;
    shape =
        (scale * (1.0 + kFusionInflation)) * (shape - (sigma / (s * s)) * (Qa * Qa.transpose()));
    shape = 0.5 * (shape + shape.transpose());
  }
  return true;
}

}  // namespace tie
