// docs/api.md, "A custom exploration strategy": a strategy of our own (uniform samples, informed
// propagation and Alg. 2 pruning of new vertices, i.e. TIE without Alg. 1) and a validity checker
// of our own, run with tie's BatchSST on a problem built in code. The checks after the snippets
// confirm the text's claims: the plan is a valid path into the goal, the strategy's pruning ran,
// and the plan does not depend on the thread count. Exit status 0 iff they hold.
// The regions between "doc:begin NAME" and "doc:end NAME" are quoted in docs/api.md.
#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "example_support.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/zero_order_hold.hpp"
#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/packed_library.hpp"
#include "tie/planners/exploration_strategy.hpp"
#include "tie/planners/plan_setup.hpp"
#include "tie/planners/state_validity_checker.hpp"

using example::check;

namespace {

// doc:begin strategy
// Uniform samples, IP's propagation bound and Alg. 2 on every new vertex; no Alg. 1.
class PruningExploration : public tie::ExplorationStrategy {
 public:
  // `library` must outlive the strategy (the packed copy keeps a reference to it).
  PruningExploration(const tie::Problem& problem, const tie::ReachLibrary& library)
      : bounds_(problem.state_bounds), packed_(library), inclusion_(packed_) {}

  std::string name() const override { return "uniform+alg2"; }

  void sampleBatch(double /*best_cost*/, std::uint64_t seed, std::uint64_t first_index,
                   tie::StateBatch samples) override {
    // Column i only from the stream (seed, first_index + i): the plan is then the same for every
    // thread count and batch split.
    for (Eigen::Index i = 0; i < samples.cols(); ++i) {
      tie::RandomStream rng(seed, first_index + static_cast<std::uint64_t>(i));
      for (Eigen::Index d = 0; d < samples.rows(); ++d) {
        samples(d, i) = rng.uniform(bounds_.lower[d], bounds_.upper[d]);
      }
    }
  }

  // A vertex with cost-to-come t is propagated for at most best_cost - t (+inf before a solution).
  double propagationLimit(double t, double best_cost) const override { return best_cost - t; }

  void includeBatch(double best_cost, tie::ConstStateBatch states, std::span<const double> costs,
                    std::span<std::uint8_t> keep) override {
    if (best_cost == tie::kNoSolution) {  // nothing to compare with yet: keep everything
      std::fill(keep.begin(), keep.end(), std::uint8_t{1});
      return;
    }
    // The kernels read state i at states.data() + i * n: a StateBatch's columns are contiguous
    // by construction.
    const tie::kernels::StatesView batch{
        std::span(states.data(), static_cast<std::size_t>(states.size())),
        static_cast<int>(states.rows()), static_cast<std::size_t>(states.cols())};
    inclusion_.includeParallel(batch, costs, best_cost, keep);  // in BatchSST's thread arena
  }

 private:
  tie::Box bounds_;
  tie::kernels::PackedLibrary packed_;
  tie::kernels::BatchedInclusion inclusion_;
};
// doc:end strategy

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
  problem.tie.horizon = 12.0;  // library horizon: the longest cost TIE can prune against
  // problem.planner (step 0.05 s, 1..20 steps per control, SST radii, goal bias): the defaults.
  const auto validity =
      std::make_shared<DiskObstacle>(problem.state_bounds, Eigen::Vector2d(2.0, 1.6), 0.6);
  // doc:end problem

  // doc:begin run
  // The strategy as a row of our own: PlanSetup builds the library (problem.tie's grid) because
  // it says it needs one, and a fresh strategy for every run.
  const tie::StrategyInfo pruning{
      .name = "uniform+alg2",
      .description = "uniform samples, IP's bound and Alg. 2 on every new vertex",
      .uses_library = true,
      .options = {},
      .make = [](const tie::Problem& p, const tie::ReachLibrary* library,
                 const tie::StrategyOptions&) -> std::unique_ptr<tie::ExplorationStrategy> {
        return std::make_unique<PruningExploration>(p, *library);
      }};
  tie::PlanSetup setup(problem);
  setup.setStrategy(pruning);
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
  std::printf("%s: solved %d, cost %.2f s, %llu of %llu candidates pruned by Alg. 2\n",
              setup.strategy().name().c_str(), int(result.solved), result.cost,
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
  check(result.stats.rejected_by_inclusion > 0, "the strategy's Alg. 2 pruned candidates");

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
  std::printf("uniform: solved %d, cost %.2f s, %llu vertices (uniform+alg2: %llu)\n",
              int(u.solved), u.cost, static_cast<unsigned long long>(u.stats.vertices),
              static_cast<unsigned long long>(result.stats.vertices));
  return example::exitStatus();
}
