// docs/api.md, "Building a ReachLibrary from matrices": the library of a system given as matrices
// (no problem file), queried with the scalar Algorithms 1 and 2. The checks after the snippets
// confirm what the text claims: the sets contain real trajectories, and the scalar algorithms
// answer as described. Exit status 0 iff they hold. The regions between "doc:begin NAME" and
// "doc:end NAME" are quoted in docs/api.md (tools/checks/check_api_doc.py keeps them equal).
#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "example_support.hpp"
#include "tie/engine/linear_system.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/time_informed_sampler.hpp"
#include "tie/engine/vertex_inclusion.hpp"
#include "tie/engine/zero_order_hold.hpp"

using example::check;

int main() {
  // doc:begin build
  // A planar double integrator: state (x, y, vx, vy), acceleration u in the unit disk.
  tie::LinearSystem system;
  system.A = Eigen::MatrixXd::Zero(4, 4);
  system.A.topRightCorner(2, 2) = Eigen::Matrix2d::Identity();
  system.B = Eigen::MatrixXd::Zero(4, 2);
  system.B.bottomRows(2) = Eigen::Matrix2d::Identity();
  system.c = Eigen::VectorXd::Zero(4);
  system.controls =
      tie::ControlSet::makeEllipsoid(Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Identity(2, 2));
  // (A box U would be tie::ControlSet::makeBox(lower, upper).)

  const Eigen::VectorXd start = Eigen::VectorXd::Zero(4);  // at rest at the origin
  tie::GoalRegion goal;                                    // the ball E(center, radius^2 I)
  goal.center = (Eigen::VectorXd(4) << 3.0, 1.0, 0.0, 0.0).finished();
  goal.radius = 0.25;

  tie::ReachOptions options;  // defaults: ellipsoid method, 10 substeps, sound goal inflation
  options.delta = 0.1;        // grid spacing [s]
  options.horizon = 6.0;      // the largest cost (time) the library must serve
  options.directions = 8;     // direction-tight ellipsoids per set: tighter sets, slower tests
  const tie::ReachLibrary library = tie::ReachLibrary::build(system, start, goal, options);
  // doc:end build

  // doc:begin query
  // forward(k) ⊇ states reachable from the start at t_k = k delta; backward(k) ⊇ states from
  // which the (inflated) goal is reachable in t_k. Each set is an intersection of ellipsoids.
  const int k = library.nearestIndex(2.0);  // k = 20 for delta = 0.1
  const tie::ReachSet& F = library.forward(k);
  std::printf("grid 0..%d, F(%.1f) = intersection of %zu ellipsoids, centre %s\n",
              library.lastIndex(), k * library.delta(), F.members().size(),
              F.contains(F.smallest().center()) ? "inside" : "outside");

  // Algorithm 2, scalar: may a vertex v with cost-to-come t improve a solution of cost T?
  const tie::VertexInclusion inclusion(library);
  const double T = 5.0;
  const bool keep_start = inclusion.include(start, /*t=*/0.0, T);

  // Algorithm 1, scalar: sample `index` of a seeded run for the best cost T, drawn from
  // F(t) ∩ B(T - t) for a uniform t in [0, T] (or uniform over the bounds after n_s misses).
  tie::Box bounds;
  bounds.lower = Eigen::Vector4d(-1.0, -2.0, -3.0, -3.0);
  bounds.upper = Eigen::Vector4d(4.0, 3.0, 3.0, 3.0);
  tie::TimeInformedSampler sampler(library, bounds, /*n_s=*/10);
  const std::uint64_t seed = 1;
  const tie::InformedSample s = sampler.sample(T, seed, /*index=*/0);
  // doc:end query

  check(library.lastIndex() == 60, "the grid has horizon / delta = 60 intervals");
  check(k == 20, "nearestIndex(2.0) is grid point 20");

  // Soundness on real motions: full thrust along a fixed direction from the start stays in every
  // forward set, and a state from which that thrust reaches the goal centre in t_k is in B_k.
  bool forward_ok = true, backward_ok = true;
  for (double angle : {0.0, 0.3, 1.7, 3.5, 5.0}) {
    const Eigen::VectorXd u = Eigen::Vector2d(std::cos(angle), std::sin(angle));
    for (int j = 0; j <= library.lastIndex(); j += 5) {
      const tie::ZeroOrderHold zoh(system, j * library.delta());
      forward_ok = forward_ok && library.forward(j).contains(zoh.apply(start, u));
      // x(t_j) = Phi y + Gu u + g = goal.center  =>  y = Phi^-1 (goal.center - Gu u - g).
      const Eigen::VectorXd y = zoh.Phi.inverse() * (goal.center - zoh.Gu * u - zoh.g);
      backward_ok = backward_ok && library.backward(j).contains(y);
    }
  }
  check(forward_ok, "every full-thrust motion from the start lies in the forward sets");
  check(backward_ok, "every full-thrust motion into the goal starts in the backward sets");

  // The goal is sqrt(10) = 3.16 away: from rest, with |u| <= 1, it takes about 2 sqrt(2.9) = 3.4 s
  // to come to rest in the goal ball, and 2 s cover at most 2.
  check(keep_start, "Alg. 2 keeps the start for T = 5 (a 5 s solution exists)");
  check(!inclusion.include(start, 0.0, 2.0), "Alg. 2 rejects the start for T = 2 (too short)");
  check(!s.fallback, "Alg. 1 sample 0 comes from the sets, not from the uniform fallback");
  check(library.forward(library.nearestIndex(s.t)).contains(s.x) &&
            library.backward(library.nearestIndex(T - s.t)).contains(s.x) && bounds.contains(s.x),
        "the Alg. 1 sample lies in F(t), B(T - t) and the bounds");
  check(inclusion.include(s.x, s.t, T), "Alg. 2 keeps the Alg. 1 sample at its own time t");
  const tie::InformedSample again = sampler.sample(T, seed, 0);
  check(again.x == s.x && again.t == s.t, "sample (seed, index) is reproducible");

  return example::exitStatus();
}
