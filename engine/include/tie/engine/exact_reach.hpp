#pragma once
// The EXACT reachable set of x' = A x + B u + c at one time t, through its support function
// (docs/reachability.md section 7), and the 2-D area measurements that turn it into the
// tightness figure of the library: stored area / exact area.
//
// From the start ball Ball(x_s, r) (r = 0: the start point), with u centred at the middle p of U,
//   h_t(l) = l^T q(t) + r ||e^{A^T t} l|| + integral_0^t g(l, sigma) d sigma,
//   q(t)   = e^{A t} x_s + (integral_0^t e^{A s} ds) (B p + c),
// where sigma = t - s and
//   box U:        g = sum_i a_i |l^T e^{A sigma} b_i|          (a_i the half-widths)
//   ellipsoid U:  g = sqrt(l^T e^{A sigma} B P B^T e^{A^T sigma} l)   (U = E(p, P)).
// The integral is a composite Simpson rule on a uniform grid of sigma whose panels integrate the
// absolute value of the interpolating quadratic exactly, so the kinks of |.| where the integrand
// changes sign cost no order of accuracy. The columns e^{A sigma_j} B are computed once per t by
// stepping with e^{A d sigma}, re-anchored to a fresh matrix exponential every few steps.
//
// Backward sets: the set of states that reach Ball(x_g, r) at exactly t is the forward set of the
// reversed system (reversed(system)) from that ball.
#include <Eigen/Dense>
#include <vector>

#include "tie/engine/linear_system.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/reach_set.hpp"

namespace tie {

class ExactReachSupport {
 public:
  static constexpr int kDefaultQuadrature = 4000;

  // Throws InputError on mismatched dimensions, t < 0, r < 0, a non-finite value or
  // quadrature < 2 (it is rounded up to an even number of intervals).
  ExactReachSupport(const LinearSystem& system, const Eigen::VectorXd& start, double t,
                    double start_radius = 0.0, int quadrature = kDefaultQuadrature);

  // z' = -A z - B u - c: its forward sets from the goal are the backward sets of `system`.
  static LinearSystem reversed(const LinearSystem& system);

  int dimension() const { return static_cast<int>(center_.size()); }
  double time() const { return t_; }
  int quadrature() const { return intervals_; }
  // q(t): the exact centre (the set is symmetric about it).
  const Eigen::VectorXd& center() const { return center_; }
  // h_t(l) = max over the exact set of l^T x; l need not be a unit vector.
  double support(const Eigen::VectorXd& l) const;
  double operator()(const Eigen::VectorXd& l) const { return support(l); }

 private:
  double t_ = 0.0;
  double start_radius_ = 0.0;
  int intervals_ = 0;  // even number of quadrature intervals
  Eigen::VectorXd center_;
  Eigen::MatrixXd phi_t_transpose_;  // e^{A^T t}, for the start-ball term
  // One block per input generator: row j of the block product l^T W_k is the generator's
  // contribution at sigma_j. For a box, generator k is a_k e^{A sigma} b_k (one column per
  // node); for an ellipsoid, the generators are the columns of e^{A sigma} B L (P = L L^T).
  // Stored as n x (N + 1) matrices, node j in column j.
  std::vector<Eigen::MatrixXd> generators_;
  bool euclidean_ = false;  // ellipsoid control with more than one generator: g = ||.||
};

// Area of the polygon cut out by the support half-planes l_j^T x <= h(l_j) for `directions`
// evenly spaced unit directions (an outer polygon of the exact set; it converges to the exact
// area as directions grow: on toy2d, 720 directions exceed it by < 1e-4 relative, the excess
// coming from the corners of the exact set). The polygon is computed by
// exact half-plane clipping. Throws InputError if the set is not 2-D or directions < 3.
double exactArea2d(const ExactReachSupport& support, int directions = 720);

// Area of the intersection of the member ellipsoids of `set` from its radial function about
// `interior_point`: per ray the exit distance is the least positive root over the members, and
// area = 1/2 integral r(theta)^2 d theta (periodic trapezoid rule on `rays` rays). Throws
// InputError if the set is not 2-D or rays < 3, EngineError if interior_point is not strictly
// inside every member.
double intersectionArea2d(const ReachSet& set, const Eigen::Vector2d& interior_point,
                          int rays = 20000);

struct TightnessRow {
  double t = 0.0;      // the grid time t_k of the stored set nearest to the requested time
  double ratio = 0.0;  // area(stored forward set at t_k) / area(exact forward set at t_k)
};

// Builds the library of `problem` with `options` (its horizon raised to cover the latest time if
// needed) and measures its forward sets against the exact forward sets from the start point
// (the library's tiny start ball, options.start_radius, is negligible). Throws InputError if the
// problem is not 2-D or a time is not finite and positive.
std::vector<TightnessRow> measureTightness(const Problem& problem, const ReachOptions& options,
                                           const std::vector<double>& times);

}  // namespace tie
