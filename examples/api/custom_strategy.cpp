// docs/api.md, "A custom exploration strategy": a strategy composed of tie's own parts and one of
// ours, with no header of tie changed: Alg. 1's samples (tie's TimeInformedSampling), IP's
// propagation bound (tie's RemainingTime) and, instead of Alg. 2, an inclusion test of our own (a
// distance bound that knows the system's top speed); and a validity checker of our own, on a
// problem built in code, through PlanSetup. The checks after the snippets confirm the text's
// claims: the plan is a valid path into the goal, our test pruned candidates, and the plan does
// not depend on the thread count. Exit status 0 iff they hold.
// The regions between "doc:begin NAME" and "doc:end NAME" are quoted in docs/api.md.
#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <utility>

#include "example_support.hpp"
#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/zero_order_hold.hpp"
#include "tie/planners/composed_strategy.hpp"
#include "tie/planners/inclusion.hpp"
#include "tie/planners/plan_setup.hpp"
#include "tie/planners/propagation_bound.hpp"
#include "tie/planners/state_validity_checker.hpp"
#include "tie/planners/time_informed_sampling.hpp"

using example::check;

namespace {

// doc:begin part
// An inclusion test of our own: a candidate at position p with cost-to-come t cannot improve on
// T if even at top speed it needs longer than T - t to reach the goal's positions, so it is
// refused. Sound for this system: |p'| <= v_max (its state bounds) and the goal holds positions
// within `radius` of `goal`.
class DistanceInclusion : public tie::Inclusion {
 public:
  DistanceInclusion(double goal, double radius, double v_max)
      : goal_(goal), radius_(radius), v_max_(v_max) {}

  void includeBatch(double best_cost, tie::ConstStateBatch states, std::span<const double> costs,
                    std::span<std::uint8_t> keep) override {
    tests_ += costs.size();
    for (std::size_t i = 0; i < costs.size(); ++i) {
      const double p = states(0, Eigen::Index(i));
      const double to_go = std::max(0.0, std::abs(p - goal_) - radius_) / v_max_;
      keep[i] = costs[i] + to_go <= best_cost;  // +inf before the first solution: keep all
    }
  }
  void addCounters(tie::StrategyCounters& counters) const override {
    counters.emplace_back("distance_tests", tests_);
  }

 private:
  double goal_, radius_, v_max_;
  std::uint64_t tests_ = 0;
};
// doc:end part

// doc:begin validity
// Asked at every propagation step, from several threads at once: must be thread-safe.
class DiskObstacle : public tie::StateValidityChecker {
 public:
  DiskObstacle(tie::Box bounds, Eigen::Vector2d center, double radius)
      : bounds_(std::move(bounds)), center_(center), radius_(radius) {}

  bool isValid(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return (x.array() >= bounds_.lower.array()).all() &&
           (x.array() <= bounds_.upper.array()).all() && (x.head<2>() - center_).norm() > radius_;
  }

 private:
  tie::Box bounds_;
  Eigen::Vector2d center_;
  double radius_;
};
// doc:end validity

}  // namespace

int main() {
  // doc:begin problem
  // The double integrator p'' = u, |u| <= 1: from rest at p = 0 to rest at p = 4, around a disk in
  // the (p, p') plane that blocks the bang-bang solution (4 s without it).
  tie::Problem problem;
  problem.name = "double_integrator_disk";
  problem.system.A = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, 0.0, 0.0).finished();
  problem.system.B = (Eigen::MatrixXd(2, 1) << 0.0, 1.0).finished();
  problem.system.c = Eigen::VectorXd::Zero(2);
  problem.system.controls = tie::ControlSet::makeBox(Eigen::VectorXd::Constant(1, -1.0),
                                                     Eigen::VectorXd::Constant(1, 1.0));
  problem.state_bounds.lower = Eigen::Vector2d(-2.0, -3.0);
  problem.state_bounds.upper = Eigen::Vector2d(6.0, 3.0);
  problem.start = Eigen::Vector2d(0.0, 0.0);
  problem.goal.center = Eigen::Vector2d(4.0, 0.0);
  problem.goal.radius = 0.3;
  // How it is planned: the defaults (step 0.05 s, 1..20 steps per control, SST radii, goal bias)
  // but the library's horizon, the longest cost Alg. 1 can sample for.
  tie::PlanConfig config;
  config.tie.horizon = 12.0;
  const auto validity =
      std::make_shared<DiskObstacle>(problem.state_bounds, Eigen::Vector2d(2.0, 1.6), 0.6);
  // doc:end problem

  // doc:begin run
  // The strategy as a row of our own, composed of its parts: PlanSetup builds the library (the
  // config's tie grid) because the row says it needs one, and a fresh strategy for every run.
  const tie::StrategyInfo alg1_distance{
      .name = "alg1+distance",
      .description = "Alg. 1 samples, IP's bound, a distance test instead of Alg. 2",
      .sampling = "Alg. 1 (tie::TimeInformedSampling)",
      .inclusion = "the distance test (DistanceInclusion)",
      .propagation = "the time left, T - t (tie::RemainingTime)",
      .uses_library = true,
      .options = {},
      .make = [](const tie::StrategyContext& c,
                 const tie::StrategyOptions&) -> std::unique_ptr<tie::ExplorationStrategy> {
        const auto packed = std::make_shared<const tie::KernelLibrary>(*c.library);
        return std::make_unique<tie::ComposedStrategy>(
            std::make_unique<tie::TimeInformedSampling>(
                c.problem, packed, tie::SamplerOptions{.n_s = c.config.tie.n_s}),
            std::make_unique<DistanceInclusion>(c.problem.goal.center[0], c.problem.goal.radius,
                                                c.problem.state_bounds.upper[1]),
            std::make_unique<tie::RemainingTime>());
      }};
  tie::PlanSetup setup(problem, config);
  setup.setStrategy(alg1_distance);
  setup.setValidityChecker(validity);
  tie::SstSettings& settings = setup.settings();
  settings.seed = 1;
  settings.batch = 32;          // samples per round: one sampleBatch and one includeBatch call
  settings.threads = 2;         // propagation and the kernels in parallel; same plan for any value
  settings.iterations = 30000;  // or settings.time_limit, in seconds
  setup.setup();
  setup.planner().onImprovement(
      [](const tie::PlanResult& r) { std::printf("  best cost %.2f s\n", r.cost); });
  const tie::PlanResult result = setup.solve();
  std::printf("%s: solved %d, cost %.2f s, %llu of %llu candidates refused by the distance test\n",
              setup.strategyInfo().name.c_str(), int(result.solved), result.cost,
              static_cast<unsigned long long>(result.stats.rejected_by_inclusion),
              static_cast<unsigned long long>(result.stats.candidates));
  // doc:end run

  // The path: re-simulated from its controls, valid at every step and ending in the goal.
  check(result.solved, "solved");
  bool valid = true;
  Eigen::VectorXd x = problem.start;
  const tie::ZeroOrderHold zoh(problem.system, result.step);
  for (const tie::PlanControl& c : result.controls) {
    for (int s = 0; s < c.steps; ++s) {
      x = zoh.apply(x, c.u);
      valid = valid && validity->isValid(x);
    }
  }
  check(valid, "every step of the re-simulated path is valid");
  check(problem.goal.contains(x), "the re-simulated path ends in the goal");
  // The start is in B_k for some k <= ceil(cost / delta) (Alg. 2 keeps the start of any
  // solution), so no real path beats the library's lower bound by a grid step or more.
  const tie::ReachLibrary& library = *setup.library();
  const double bound = library.lowerBound(problem.start);
  check(bound > 0.0 && result.cost > bound - library.delta(),
        "the cost respects the library's lower bound");
  check(result.stats.rejected_by_inclusion > 0, "our distance test refused candidates");
  check(result.stats.counter("sampler_calls") > 0, "Alg. 1 drew the samples after a solution");

  // Same seed and budget on one thread: the same plan (a new run of the same setup; the library
  // is kept).
  setup.clear();
  settings.threads = 1;
  const tie::PlanResult result1 = setup.solve();
  check(result1.cost == result.cost && result1.states.size() == result.states.size() &&
            result1.stats.vertices == result.stats.vertices,
        "one thread plans the same path as two");

  // For comparison: uniform exploration with the same seed and budget (not a claim, a number).
  setup.setStrategy("uniform");
  const tie::PlanResult u = setup.solve();
  std::printf("uniform: solved %d, cost %.2f s, %llu vertices (alg1+distance: %llu)\n",
              int(u.solved), u.cost, static_cast<unsigned long long>(u.stats.vertices),
              static_cast<unsigned long long>(result.stats.vertices));
  return example::exitStatus();
}
