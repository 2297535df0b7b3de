// ZohSteering (docs/steering.md) on random instances: every steer result re-simulates inside
// every set, the lower bound is never above the steps of a sequence that exists, both bounds
// equal an independent GLPK reference where the target is an interval (the polytopes are then
// exact), ellipsoidal control sets and targets on some coordinates, the acceptance numbers and
// the messages for bad input.
#include <glpk.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "test_support.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/zoh_steering.hpp"

namespace tie {
namespace {

ProblemFile fixture(const std::string& name) {
  return loadProblemFile(std::string(TIE_SOURCE_DIR) + "/tests/data/steering/" + name + ".yaml");
}

// A random stable-or-not system with n states and m inputs, a box (possibly asymmetric) or an
// ellipsoidal U, state bounds [-b, b].
struct Instance {
  LinearSystem system;
  Box bounds;
  double dt = 0.1;
};

Instance randomInstance(RandomStream& rng, int n, int m, bool ellipsoid) {
  Instance in;
  in.system.A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return rng.uniform(-0.6, 0.6); });
  in.system.B = Eigen::MatrixXd::NullaryExpr(n, m, [&] { return rng.uniform(-1.0, 1.0); });
  in.system.c = Eigen::VectorXd::NullaryExpr(n, [&] { return rng.uniform(-0.1, 0.1); });
  if (ellipsoid) {
    const Eigen::MatrixXd L =
        Eigen::MatrixXd::NullaryExpr(m, m, [&] { return rng.uniform(-1.0, 1.0); });
    in.system.controls = ControlSet::makeEllipsoid(
        Eigen::VectorXd::NullaryExpr(m, [&] { return rng.uniform(-0.2, 0.2); }),
        L * L.transpose() + 0.2 * Eigen::MatrixXd::Identity(m, m));
  } else {
    Eigen::VectorXd lo(m), up(m);
    for (int j = 0; j < m; ++j) {
      lo[j] = rng.uniform(-1.5, -0.2);
      up[j] = rng.uniform(0.2, 1.5);
    }
    in.system.controls = ControlSet::makeBox(lo, up);
  }
  const double b = rng.uniform(2.0, 5.0);
  in.bounds = {Eigen::VectorXd::Constant(n, -b), Eigen::VectorXd::Constant(n, b)};
  in.dt = rng.uniform(0.05, 0.2);
  return in;
}

Instance fromProblem(const Problem& p, double step) {
  return {p.system, p.state_bounds, step};
}

// The states of N random steps (controls held for `hold` steps, half of them on U's boundary)
// from x0, or nothing if one leaves the bounds.
std::vector<Eigen::VectorXd> rollout(const ZeroOrderHold& zoh, const Instance& in,
                                     const Eigen::VectorXd& x0, int steps, int hold,
                                     RandomStream& rng) {
  std::vector<Eigen::VectorXd> xs{x0};
  Eigen::VectorXd u;
  for (int k = 0; k < steps; ++k) {
    if (k % hold == 0) u = test::randomControl(in.system.controls, rng, rng.uniform() < 0.5);
    xs.push_back(zoh.apply(xs.back(), u));
    if (!in.bounds.contains(xs.back())) return {};
  }
  return xs;
}

// A start inside the bounds (uniform in their middle half).
Eigen::VectorXd randomStart(const Instance& in, RandomStream& rng) {
  Eigen::VectorXd x(in.bounds.lower.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double mid = 0.5 * (in.bounds.lower[i] + in.bounds.upper[i]);
    const double half = 0.25 * (in.bounds.upper[i] - in.bounds.lower[i]);
    x[i] = rng.uniform(mid - half, mid + half);
  }
  return x;
}

// A target on a random subset of coordinates (all of them half of the time) about `end`.
SteerTarget targetAbout(const Eigen::VectorXd& end, double radius, RandomStream& rng) {
  SteerTarget t;
  t.radius = radius;
  if (rng.uniform() < 0.5) {
    t.center = end;
    return t;
  }
  for (int i = 0; i < end.size(); ++i) {
    if (rng.uniform() < 0.5) t.indices.push_back(i);
  }
  if (t.indices.empty()) t.indices.push_back(0);
  t.center.resize(static_cast<Eigen::Index>(t.indices.size()));
  for (std::size_t j = 0; j < t.indices.size(); ++j) t.center[j] = end[t.indices[j]];
  return t;
}

// Property (a): the sequence is what ZeroOrderHold::apply makes of its controls, inside the
// closed bounds at every step, in U exactly and ending in the exact target.
void expectValid(const SteerResult& r, const Instance& in, const ZeroOrderHold& zoh,
                 const Eigen::VectorXd& x0, const SteerTarget& target, int hold) {
  ASSERT_TRUE(r.found);
  ASSERT_EQ(r.controls.size(), std::size_t(r.steps));
  ASSERT_EQ(r.states.size(), std::size_t(r.steps) + 1);
  EXPECT_EQ(r.steps % hold, 0);
  EXPECT_EQ(r.states[0], x0);
  for (int k = 0; k < r.steps; ++k) {
    EXPECT_TRUE(in.system.controls.contains(r.controls[k], 0.0)) << "control " << k;
    if (k % hold != 0) {
      EXPECT_EQ(r.controls[k], r.controls[k - 1]);
    }
    EXPECT_EQ(r.states[k + 1], zoh.apply(r.states[k], r.controls[k])) << "step " << k;
    EXPECT_TRUE(in.bounds.contains(r.states[k + 1])) << "state " << k + 1;
  }
  EXPECT_TRUE(target.contains(r.states.back()));
}

struct Case {
  const char* name;
  int n, m;
  bool ellipsoid;
};

class RandomSteering : public ::testing::TestWithParam<Case> {};

// (a), (b), (d), (e), (f): random systems, random reachable targets, every hold from 1 to 3.
TEST_P(RandomSteering, SteerIsValidAndLowerBoundIsSound) {
  const Case c = GetParam();
  RandomStream rng(7, static_cast<std::uint64_t>(c.n * 10 + c.m + (c.ellipsoid ? 100 : 0)));
  int found = 0, tries = 0, exact = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const Instance in = randomInstance(rng, c.n, c.m, c.ellipsoid);
    const int hold = 1 + trial % 3;
    ZohSteering steering(in.system, in.dt, in.bounds, hold);
    for (int q = 0; q < 8; ++q) {
      const Eigen::VectorXd x0 = randomStart(in, rng);
      const int steps = hold * (1 + static_cast<int>(rng.uniform() * 12));
      const std::vector<Eigen::VectorXd> xs =
          rollout(steering.zeroOrderHold(), in, x0, steps, hold, rng);
      if (xs.empty()) continue;
      ++tries;
      const double radius = q == 0 ? 0.0 : rng.uniform(0.01, 0.5);
      const SteerTarget target = targetAbout(xs.back(), radius, rng);
      const MinimumTime b = steering.minimumTime(x0, target, 3 * steps);
      // (b) a sequence of `steps` steps exists, so no lower bound may exceed it.
      EXPECT_GE(b.steps_lower, 0);
      EXPECT_LE(b.steps_lower, steps) << c.name << " trial " << trial << " q " << q;
      EXPECT_LE(b.lower, steps * in.dt * (1 + 1e-12));
      // (d)
      EXPECT_GE(b.upper, b.lower);
      if (b.exact) {
        EXPECT_EQ(b.upper, b.lower);
      }
      exact += b.exact;
      const SteerResult r = steering.steer(x0, target, 3 * steps);
      // Both searches agree, except where the verdict depends on which of equally near LP
      // solutions the warm start returns: a point target (radius 0) is hit only when the
      // re-simulation lands on its bits, and an outer solution for an ellipsoidal U re-simulates
      // into the target or not once its controls are pulled into U.
      if (radius > 0.0 && !c.ellipsoid) {
        EXPECT_EQ(r.found, b.steps_upper >= 0);
        if (r.found) {
          EXPECT_EQ(r.steps, b.steps_upper);
        }
      }
      if (r.found) {
        EXPECT_GE(r.steps, b.steps_lower);
      }
      if (r.found) {
        ++found;
        expectValid(r, in, steering.zeroOrderHold(), x0, target, hold);
      }
    }
  }
  std::printf("%s: %d targets, %d steered, %d exact\n", c.name, tries, found, exact);
  ASSERT_GT(tries, 20);
  // The targets are reachable and (but for the radius-0 ones) have room: nearly all are found.
  EXPECT_GE(found, tries * 3 / 4);
}

INSTANTIATE_TEST_SUITE_P(Systems, RandomSteering,
                         ::testing::Values(Case{"box_1d", 1, 1, false}, Case{"box_2d", 2, 1, false},
                                           Case{"box_4d", 4, 2, false},
                                           Case{"ellipsoid_3d", 3, 2, true},
                                           Case{"ellipsoid_4d_1input", 4, 1, true},
                                           Case{"ellipsoid_5d", 5, 3, true}),
                         [](const auto& info) { return std::string(info.param.name); });

// The same properties on the shipped problems, from random states, to the goal and to states
// with a tolerance.
TEST(ZohSteering, ShippedProblemsSteerValidly) {
  RandomStream rng(11, 0);
  for (const std::string name : {"toy2d", "moonlander", "quadrotor_free"}) {
    const Problem p = test::shippedProblem(name);
    const PlanConfig config = test::shippedConfig(name);
    const Instance in = fromProblem(p, config.planner.step);
    ZohSteering steering(p.system, config.planner.step, p.state_bounds);
    int found = 0;
    for (int q = 0; q < 6; ++q) {
      const Eigen::VectorXd x0 = randomStart(in, rng);
      const std::vector<Eigen::VectorXd> xs = rollout(steering.zeroOrderHold(), in, x0, 20, 5, rng);
      if (xs.empty()) continue;
      const SteerTarget near = targetAbout(xs.back(), 0.1, rng);
      const SteerResult r = steering.steer(x0, near, 40);
      ASSERT_TRUE(r.found) << name;
      expectValid(r, in, steering.zeroOrderHold(), x0, near, 1);
      const SteerResult g = steering.steer(x0, SteerTarget::goal(p.goal), 300);
      if (g.found) expectValid(g, in, steering.zeroOrderHold(), x0, SteerTarget::goal(p.goal), 1);
      found += g.found;
    }
    std::printf("%s: %d of 6 random states steered to the goal\n", name.c_str(), found);
  }
}

// (c) The smallest N with an N-step sequence into the interval |x_j - c| <= r, by GLPK on the
// condensed LP (controls only, states as affine rows), built without any of ZohSteering's code.
int glpkMinimumSteps(const Instance& in, const Eigen::VectorXd& x0, int j, double c, double r,
                     int max_steps) {
  const ZeroOrderHold zoh(in.system, in.dt);
  const int n = static_cast<int>(x0.size()), m = in.system.controlDimension();
  for (int N = 0; N <= max_steps; ++N) {
    // x_k = Phi^k x0 + sum_{i<k} Phi^(k-1-i) (Gu u_i + g)
    glp_prob* lp = glp_create_prob();
    if (N > 0) glp_add_cols(lp, N * m);
    for (int i = 0; i < N; ++i) {
      for (int q = 0; q < m; ++q) {
        const double lo = in.system.controls.lower[q], up = in.system.controls.upper[q];
        glp_set_col_bnds(lp, i * m + q + 1, lo == up ? GLP_FX : GLP_DB, lo, up);
      }
    }
    bool empty = false;  // a row with lower > upper: infeasible without asking GLPK
    std::vector<int> ia{0}, ja{0};
    std::vector<double> ar{0.0};
    Eigen::VectorXd free_motion = x0;
    std::vector<Eigen::MatrixXd> gains;  // gains[i] = Phi^(k-1-i) Gu
    const auto addRow = [&](const Eigen::RowVectorXd& coef, double lo, double up) {
      const int row = glp_add_rows(lp, 1);
      glp_set_row_bnds(lp, row, GLP_DB, lo, up);
      for (int q = 0; q < coef.size(); ++q) {
        ia.push_back(row);
        ja.push_back(q + 1);
        ar.push_back(coef[q]);
      }
    };
    for (int k = 1; k <= N; ++k) {
      for (Eigen::MatrixXd& gk : gains) gk = zoh.Phi * gk;
      gains.push_back(zoh.Gu);
      free_motion = zoh.Phi * free_motion + zoh.g;
      Eigen::MatrixXd row_block(n, N * m);
      row_block.setZero();
      for (int i = 0; i < k; ++i) row_block.middleCols(i * m, m) = gains[i];
      for (int s = 0; s < n; ++s) {
        double lo = in.bounds.lower[s] - free_motion[s], up = in.bounds.upper[s] - free_motion[s];
        if (k == N && s == j) {
          lo = std::max(lo, c - r - free_motion[s]);
          up = std::min(up, c + r - free_motion[s]);
        }
        if (lo > up) {
          empty = true;
          up = lo;
        }
        addRow(row_block.row(s), lo, up);
      }
    }
    bool feasible = false;
    if (N == 0) {
      feasible = std::abs(x0[j] - c) <= r;
    } else if (!empty) {
      glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
      glp_smcp parm;
      glp_init_smcp(&parm);
      parm.msg_lev = GLP_MSG_OFF;
      if (glp_simplex(lp, &parm) == 0) {
        const int st = glp_get_status(lp);
        feasible = st == GLP_OPT || st == GLP_FEAS;
      }
    }
    glp_delete_prob(lp);
    if (feasible) return N;
  }
  return -1;
}

TEST(ZohSteering, IntervalTargetsMatchGlpk) {
  glp_term_out(GLP_OFF);
  RandomStream rng(13, 0);
  int compared = 0, reached = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const int n = 1 + trial % 2;
    const Instance in = randomInstance(rng, n, 1, false);
    ZohSteering steering(in.system, in.dt, in.bounds);
    for (int q = 0; q < 5; ++q) {
      const Eigen::VectorXd x0 = randomStart(in, rng);
      const int j = static_cast<int>(rng.uniform() * n);
      const double c = rng.uniform(in.bounds.lower[j], in.bounds.upper[j]);
      const double r = rng.uniform(0.01, 0.3);
      const int max_steps = 30;
      const int reference = glpkMinimumSteps(in, x0, j, c, r, max_steps);
      const MinimumTime b =
          steering.minimumTime(x0, {Eigen::VectorXd::Constant(1, c), r, {j}}, max_steps);
      ++compared;
      EXPECT_EQ(b.steps_lower, reference) << "trial " << trial << " q " << q;
      EXPECT_EQ(b.steps_upper, reference) << "trial " << trial << " q " << q;
      reached += reference >= 0;
    }
  }
  std::printf("%d interval targets compared with GLPK, %d reachable within 30 steps\n", compared,
              reached);
  EXPECT_GT(reached, compared / 4);
}

// (g) The acceptance numbers: quadrotor_free's known optimum 2.75 s at step 0.05, the Kino-PAX
// double integrator's about 4.2 s at step 0.1.
TEST(ZohSteering, AcceptanceNumbers) {
  const Problem quad = test::shippedProblem("quadrotor_free");
  const PlanConfig quad_config = test::shippedConfig("quadrotor_free");
  ZohSteering q(quad.system, quad_config.planner.step, quad.state_bounds);
  const MinimumTime bq = q.minimumTime(quad.start, SteerTarget::goal(quad.goal), 400);
  std::printf("quadrotor_free: [%g, %g]\n", bq.lower, bq.upper);
  EXPECT_NEAR(bq.lower, 2.75, 0.05 + 1e-9);
  EXPECT_NEAR(bq.upper, 2.75, 0.05 + 1e-9);

  const ProblemFile kf = fixture("kinopax_double_integrator");
  const Problem& kp = kf.problem;
  ZohSteering k(kp.system, kf.config.planner.step, kp.state_bounds);
  const MinimumTime bk = k.minimumTime(kp.start, SteerTarget::goal(kp.goal), 400);
  std::printf("kinopax_double_integrator: [%g, %g]\n", bk.lower, bk.upper);
  EXPECT_NEAR(bk.lower, 4.2, 0.1 + 1e-9);
  EXPECT_NEAR(bk.upper, 4.2, 0.1 + 1e-9);
}

// Both lower bounds, the reachability library's (continuous time, no state bounds, ellipsoidal
// sets) and the LP's (ZOH at the planner's step, with state bounds), are bounds on the same
// minimum; neither may be more than a library step above the LP's upper bound, and the library's
// is compared with the LP's lower one as the issue asks.
TEST(ZohSteering, LibraryLowerBoundAgainstTheLp) {
  RandomStream rng(17, 0);
  for (const std::string& name : test::kShippedProblems) {
    const Problem p = test::shippedProblem(name);
    const PlanConfig config = test::shippedConfig(name);
    const ReachLibrary library = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
    ZohSteering steering(p.system, config.planner.step, p.state_bounds);
    const int max_steps = static_cast<int>(std::ceil(config.tie.horizon / config.planner.step));
    double sum_library = 0.0, sum_lp = 0.0;
    int compared = 0;
    for (int q = 0; q < 8; ++q) {
      const Eigen::VectorXd x0 =
          q == 0 ? p.start : randomStart(fromProblem(p, config.planner.step), rng);
      const double lib = library.lowerBound(x0);
      if (lib < 0.0) continue;
      const MinimumTime b = steering.minimumTime(x0, SteerTarget::goal(p.goal), max_steps);
      EXPECT_LE(lib, b.lower + library.delta() + 1e-9) << name << " state " << q;
      EXPECT_LE(lib, b.upper + library.delta() + 1e-9) << name << " state " << q;
      sum_library += lib;
      sum_lp += b.lower;
      ++compared;
    }
    std::printf("%s: %d states, mean library lower bound %.3f s, mean LP lower bound %.3f s\n",
                name.c_str(), compared, compared ? sum_library / compared : 0.0,
                compared ? sum_lp / compared : 0.0);
  }
}

// (h) Bad input: InputError with these messages.
TEST(ZohSteering, RefusesBadInputWithExactMessages) {
  const Problem p = test::shippedProblem("toy2d");
  const auto message = [](auto&& call) {
    try {
      call();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no InputError)");
  };
  EXPECT_EQ(message([&] { ZohSteering(p.system, 0.0, p.state_bounds); }),
            "dt: 0 is not a finite number > 0");
  EXPECT_EQ(message([&] { ZohSteering(p.system, 0.1, p.state_bounds, 0); }),
            "hold: 0 is less than 1");
  EXPECT_EQ(message([&] {
              ZohSteering(p.system, 0.1, {Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3)});
            }),
            "state_bounds: 3 entries and 3 entries, expected 2 (the state dimension)");
  ZohSteering s(p.system, 0.1, p.state_bounds);
  const SteerTarget goal = SteerTarget::goal(p.goal);
  EXPECT_EQ(message([&] { s.steer(Eigen::VectorXd::Zero(3), goal, 10); }),
            "x0: 3 entries, expected 2 (the state dimension)");
  EXPECT_EQ(message([&] { s.steer(p.start, SteerTarget::ball(p.goal.center, -1.0), 10); }),
            "target.radius: -1 is not a finite number >= 0");
  EXPECT_EQ(
      message([&] { s.minimumTime(p.start, SteerTarget::ball(Eigen::VectorXd::Zero(3), 1), 10); }),
      "target.center: 3 entries, expected 2 (one per target coordinate)");
  EXPECT_EQ(message([&] {
              s.steer(p.start, {Eigen::VectorXd::Zero(1), 1.0, {2}}, 10);
            }),
            "target.indices: 2 is not a state coordinate (expected 0 to 1)");
  EXPECT_EQ(message([&] {
              s.steer(p.start, {Eigen::VectorXd::Zero(2), 1.0, {1, 0}}, 10);
            }),
            "target.indices: not strictly increasing (0 after 1)");
  EXPECT_EQ(message([&] { s.steer(p.start, goal, kMaxSteerSteps + 1); }),
            "max_steps: 5001 is outside 0 .. 5000 (kMaxSteerSteps)");
  EXPECT_EQ(message([&] { s.minimumTime(p.start, goal, -1); }),
            "max_steps: -1 is outside 0 .. 5000 (kMaxSteerSteps)");
  // A large system: the LP's size is refused before any work.
  LinearSystem big;
  big.A = Eigen::MatrixXd::Zero(64, 64);
  big.B = Eigen::MatrixXd::Identity(64, 64);
  big.c = Eigen::VectorXd::Zero(64);
  big.controls = ControlSet::makeBox(-Eigen::VectorXd::Ones(64), Eigen::VectorXd::Ones(64));
  ZohSteering large(big, 0.1, {-Eigen::VectorXd::Ones(64), Eigen::VectorXd::Ones(64)});
  EXPECT_EQ(message([&] {
              large.steer(Eigen::VectorXd::Zero(64),
                          SteerTarget::ball(Eigen::VectorXd::Ones(64), 0.1), 400);
            }),
            "max_steps: 400 steps x 64 x (64 + 2 x 64 + 1) = 4940800 LP entries is above the "
            "maximum of 4194304 (kMaxSteerEntries)");
}

}  // namespace
}  // namespace tie
