#pragma once
// Shared test machinery: shipped problems, random problems the project has never seen, and
// exact simulation of random piecewise-constant controls (half of them bang-bang).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace tie::test {

inline const std::vector<std::string> kShippedProblems = {"toy2d", "eightd", "moonlander",
                                                          "quadrotor", "quadrotor_free"};
// The dimension sweep (4 to 12) and the 12-D quadrotor in a 3-D workspace (docs/problems.md). Not
// in kShippedProblems: the tests that run every strategy and sampler on each of those would take
// minutes on them; the tests that name these run what they need.
inline const std::vector<std::string> kChainProblems = {"chain4", "chain6", "chain8", "chain10",
                                                        "chain12"};
inline const std::string kSpatialProblem = "quadrotor3d";

inline std::string problemPath(const std::string& name) {
  return std::string(TIE_SOURCE_DIR) + "/problems/" + name + ".yaml";
}

// A shipped problem with the configuration its file suggests.
inline ProblemFile shippedFile(const std::string& name) {
  return loadProblemFile(problemPath(name));
}
inline Problem shippedProblem(const std::string& name) {
  return shippedFile(name).problem;
}
inline PlanConfig shippedConfig(const std::string& name) {
  return shippedFile(name).config;
}
// The library options a shipped problem's file suggests.
inline ReachOptions shippedReachOptions(const std::string& name) {
  return ReachOptions::fromParams(shippedConfig(name).tie);
}
// The library of a shipped problem as its file suggests.
inline ReachLibrary shippedLibrary(const std::string& name) {
  const ProblemFile f = shippedFile(name);
  return ReachLibrary::build(f.problem, ReachOptions::fromParams(f.config.tie));
}

// A control drawn from U: on a vertex of the box / the boundary of the ellipsoid when
// `extreme`, uniform inside otherwise.
inline Eigen::VectorXd randomControl(const ControlSet& U, RandomStream& rng, bool extreme) {
  if (U.kind == ControlSet::Kind::box) {
    Eigen::VectorXd u(U.lower.size());
    for (Eigen::Index i = 0; i < u.size(); ++i) {
      u[i] = extreme ? (rng.uniform() < 0.5 ? U.lower[i] : U.upper[i])
                     : rng.uniform(U.lower[i], U.upper[i]);
    }
    return u;
  }
  Eigen::VectorXd z = sampleUnitBall(rng, U.dimension());
  if (extreme) z.normalize();
  const Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(U.shape).matrixL();
  return U.center + L * z;
}

// Simulates x' = sign (A x + B u + c) exactly under a random piecewise-constant control and
// returns the state at every grid time k * delta, k = 0 .. last. Switching times are random
// (not aligned with the grid); `bang_bang` draws every piece on the boundary of U.
inline std::vector<Eigen::VectorXd> simulateOnGrid(const LinearSystem& sys, double sign,
                                                   const Eigen::VectorXd& x0, double delta,
                                                   int last, bool bang_bang, RandomStream& rng,
                                                   double mean_piece = 1.0) {
  const Eigen::MatrixXd A = sign * sys.A, B = sign * sys.B;
  const Eigen::VectorXd c = sign * sys.c;
  std::vector<Eigen::VectorXd> out{x0};
  Eigen::VectorXd x = x0;
  double t = 0.0, next_switch = 0.0;
  Eigen::VectorXd u;
  for (int k = 1; k <= last; ++k) {
    const double grid_time = k * delta;
    while (t < grid_time) {
      if (t >= next_switch) {
        u = randomControl(sys.controls, rng, bang_bang);
        next_switch = t - mean_piece * std::log(rng.uniformOpenZero());
      }
      const double until = std::min(grid_time, next_switch);
      const ZeroOrderHold zoh(A, B, c, until - t);
      x = zoh.apply(x, u);
      t = until;
    }
    out.push_back(x);
  }
  return out;
}

// A random point of goal ∩ state bounds: the goal ball's coordinates from the ball (on its
// boundary when `boundary`), and for a goal on some coordinates the free ones uniform in the
// bounds (at a corner of their box when `boundary`: the points farthest from the centre). For a
// goal on every coordinate, center + radius z with z from sampleUnitBall, nothing else drawn.
inline Eigen::VectorXd goalPoint(const Problem& p, RandomStream& rng, bool boundary) {
  const GoalRegion& g = p.goal;
  Eigen::VectorXd z = sampleUnitBall(rng, int(g.center.size()));
  if (boundary) z.normalize();
  const Eigen::VectorXd in_ball = g.center + g.radius * z;
  if (!g.partial()) return in_ball;
  Eigen::VectorXd rest(p.dimension());
  for (Eigen::Index i = 0; i < rest.size(); ++i) {
    const double lo = p.state_bounds.lower[i], hi = p.state_bounds.upper[i];
    rest[i] = boundary ? (rng.uniform() < 0.5 ? lo : hi) : rng.uniform(lo, hi);
  }
  return g.embed(rest, in_ball);
}

// The library options of the random problems below: a short horizon (their sets grow fast).
inline ReachOptions randomReachOptions() {
  ReachOptions o;
  o.horizon = 5.0;
  return o;
}

// A random problem unlike the shipped ones: dimension 2..6, 1..3 inputs, a random (possibly
// unstable, possibly defective) A, an affine term, an asymmetric box or an ellipsoidal control.
// Plan it with randomReachOptions().
inline Problem randomProblem(std::uint64_t seed) {
  RandomStream rng(seed, 999);
  const int n = 2 + static_cast<int>(rng.nextU64() % 5);
  const int m = 1 + static_cast<int>(rng.nextU64() % 3);
  Problem p;
  p.name = "random" + std::to_string(seed);
  p.system.A = Eigen::MatrixXd(n, n);
  p.system.B = Eigen::MatrixXd(n, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) p.system.A(i, j) = rng.uniform() < 0.4 ? rng.normal() * 0.6 : 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) p.system.B(i, j) = rng.uniform() < 0.6 ? rng.normal() : 0.0;
  for (int j = 0; j < m; ++j) {  // every input acts on some state
    if (p.system.B.col(j).norm() == 0.0) p.system.B(rng.nextU64() % n, j) = 1.0;
  }
  p.system.c = Eigen::VectorXd(n);
  for (int i = 0; i < n; ++i) p.system.c[i] = rng.uniform() < 0.3 ? rng.normal() * 0.3 : 0.0;
  if (rng.uniform() < 0.5) {
    Eigen::VectorXd lo(m), hi(m);
    for (int j = 0; j < m; ++j) {
      lo[j] = -rng.uniform(0.0, 1.5);
      hi[j] = lo[j] + rng.uniform(0.2, 2.0);
    }
    p.system.controls = ControlSet::makeBox(lo, hi);
  } else {
    Eigen::MatrixXd M(m, m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) M(i, j) = rng.normal();
    Eigen::VectorXd center(m);
    for (int j = 0; j < m; ++j) center[j] = rng.normal() * 0.3;
    p.system.controls = ControlSet::makeEllipsoid(
        center, M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(m, m));
  }
  p.state_bounds.lower = Eigen::VectorXd::Constant(n, -10.0);
  p.state_bounds.upper = Eigen::VectorXd::Constant(n, 10.0);
  p.start = Eigen::VectorXd(n);
  p.goal.center = Eigen::VectorXd(n);
  for (int i = 0; i < n; ++i) {
    p.start[i] = rng.uniform(-3.0, 3.0);
    p.goal.center[i] = rng.uniform(-3.0, 3.0);
  }
  p.goal.radius = rng.uniform(0.2, 1.0);
  return p;
}

// randomProblem(seed) with its goal on a random proper subset of the coordinates (at least one
// coordinate in, one out), the centre kept there; the bounds +-10 free the others.
inline Problem randomPartialGoalProblem(std::uint64_t seed) {
  Problem p = randomProblem(seed);
  RandomStream rng(seed, 998);
  const int n = p.dimension();
  std::vector<int> in;
  while (in.empty() || int(in.size()) == n) {
    in.clear();
    for (int i = 0; i < n; ++i)
      if (rng.uniform() < 0.5) in.push_back(i);
  }
  Eigen::VectorXd center(Eigen::Index(in.size()));
  for (std::size_t j = 0; j < in.size(); ++j) center[Eigen::Index(j)] = p.goal.center[in[j]];
  p.name += "_partial";
  p.goal.center = center;
  p.goal.indices = in;
  return p;
}

// The oracle tests' odd dimensions (the kernels' dynamic path and the straddling spare lane):
// calls test(problem, library, lower bound, seed) for random problems of odd dimension whose
// library (horizon 8, 3 directions) has a lower bound in (0, 5], until `wanted` were tested or
// 200 seeds were tried; returns how many were tested.
template <class Test>
int forOddDimensionLibraries(int wanted, const Test& test) {
  int tested = 0;
  for (std::uint64_t seed = 1; seed < 200 && tested < wanted; ++seed) {
    const Problem p = randomProblem(seed);
    if (p.dimension() % 2 == 0) continue;
    ReachOptions opt = randomReachOptions();
    opt.horizon = 8.0;
    opt.directions = 3;
    const ReachLibrary lib = ReachLibrary::build(p, opt);
    const double lower = lib.lowerBound(p.start);
    if (lower <= 0.0 || lower > 5.0) continue;
    test(p, lib, lower, seed);
    ++tested;
  }
  return tested;
}

}  // namespace tie::test
