// Planner throughput: SST iterations per second for batch sizes 1 and 64 with 1 and 2 threads,
// each run planning from an empty tree for a fixed iteration budget (so the work is the same for
// every thread count: the plans are identical). BM_PlanLong plans for a fixed time instead and
// reports the rate at the start and at the end of the run, as the tree grows. BM_PlanSteering:
// tie with goal connection and refinement on and off on two Kino-PAX sets.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tie/engine/problem_file.hpp"
#include "tie/ompl/ompl_problem.hpp"
#include "tie/planners/plan_setup.hpp"

#include <ompl/control/PathControl.h>
#include <ompl/util/Console.h>

namespace {

constexpr std::uint64_t kIterations = 20000;

// tie's options for the paper's TIE: goal connection and refinement off (tie's defaults have
// both on).
tie::StrategyOptions paperTie() {
  return {{"goal_connection", "off"}, {"refinement", "off"}};
}

// Our SST for kIterations from an empty tree: iterations per second, the best cost reached and,
// with the steering on (tie's defaults), the LP solves it spent, its goal connections and
// refinements. BM_PlanSteering passes tie's steering options (docs/planner.md, "Steering"):
// `paper` is the paper's TIE, connection and refinement off.
void BM_Plan(benchmark::State& state, std::string problem_name, std::string strategy_name,
             tie::StrategyOptions options, int batch, int threads) {
  tie::PlanSetup setup(
      tie::loadProblem(std::string(TIE_SOURCE_DIR) + "/problems/" + problem_name + ".yaml"));
  setup.setStrategy(strategy_name, options);
  setup.settings().iterations = kIterations;
  setup.settings().batch = batch;
  setup.settings().threads = threads;
  setup.setup();  // the library and the validity checker, built once and kept by clear()
  tie::PlanResult r;
  for (auto _ : state) {
    setup.clear();
    r = setup.solve();
  }
  state.SetItemsProcessed(state.iterations() * kIterations);
  state.counters["best_cost"] = r.cost;
  if (r.stats.steer_attempts > 0 || r.stats.steer_lps > 0) {
    state.counters["steer_lps"] = double(r.stats.steer_lps);
    state.counters["goal_connections"] = double(r.stats.goal_connections);
    state.counters["refinements"] = double(r.stats.refinements);
  }
}

// The cost of the best exact solution OMPL's planner found, kNoSolution without one (as BM_Plan).
// PathControl::cost is not implemented in OMPL 1.5.2 (it logs an error and returns the identity
// cost, 0), so the path's states are summed with the objective's motion cost (here the time
// difference) as a geometric path.
double omplBestCost(ompl::control::SimpleSetup& setup) {
  if (!setup.haveExactSolutionPath()) return tie::kNoSolution;
  const auto& pdef = setup.getProblemDefinition();
  const auto& path = static_cast<const ompl::control::PathControl&>(*pdef->getSolutionPath());
  return path.asGeometric().cost(pdef->getOptimizationObjective()).value();
}

// OMPL 1.5.2's control::SST on the same problem, propagation, validity and time cost, for the
// same number of iterations (its loop evaluates the termination condition once per iteration).
void BM_OmplSst(benchmark::State& state, std::string problem_name) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const tie::ProblemFile file =
      tie::loadProblemFile(std::string(TIE_SOURCE_DIR) + "/problems/" + problem_name + ".yaml");
  std::shared_ptr<ompl::control::SimpleSetup> last;  // the last iteration's, for its cost
  for (auto _ : state) {
    auto setup = tie::ompl_adapter::makeSimpleSetup(file.problem, file.config.planner);
    setup->setPlanner(tie::ompl_adapter::makeOmplSst(setup, file.config.planner));
    setup->setup();
    std::uint64_t evaluations = 0;
    const ompl::base::PlannerTerminationCondition ptc([&] { return evaluations++ >= kIterations; });
    setup->solve(ptc);
    last = std::move(setup);
  }
  state.SetItemsProcessed(state.iterations() * kIterations);
  state.counters["best_cost"] = last ? omplBestCost(*last) : tie::kNoSolution;
}

// The (iterations, seconds) of a run's rounds, one point per millisecond or more, and the last.
class RateTrace {
 public:
  void add(std::uint64_t iterations, double seconds) {
    if (points_.empty() || seconds - points_.back().second >= 1e-3)
      points_.emplace_back(iterations, seconds);
    last_ = {iterations, seconds};
  }
  // Iterations per second over the first `seconds` of the run, and over its last `seconds`.
  double firstRate(double seconds) const { return rate({0, 0.0}, pointAt(seconds)); }
  double lastRate(double seconds) const { return rate(pointAt(last_.second - seconds), last_); }
  double wholeRate() const { return rate({0, 0.0}, last_); }

 private:
  using Point = std::pair<std::uint64_t, double>;
  // The first recorded point at or after `seconds` (the last one if none).
  Point pointAt(double seconds) const {
    const auto it = std::lower_bound(points_.begin(), points_.end(), seconds,
                                     [](const Point& p, double s) { return p.second < s; });
    return it == points_.end() ? last_ : *it;
  }
  static double rate(const Point& from, const Point& to) {
    return to.second > from.second ? double(to.first - from.first) / (to.second - from.second)
                                   : 0.0;
  }
  std::vector<Point> points_;
  Point last_{0, 0.0};
};

constexpr double kLongSeconds = 10.0;

// One plan of kLongSeconds (wall clock) per benchmark iteration, from an empty tree: the
// iterations per second over the whole run (it_per_s), over its first and its last second
// (it_per_s_first, it_per_s_last, from the planner's per-round progress) and their ratio
// (first_over_last: 1 if the rate holds as the tree grows); best_cost and the tree's vertices at
// the end.
void BM_PlanLong(benchmark::State& state, std::string problem_name, std::string strategy_name,
                 tie::StrategyOptions options, int batch, int threads) {
  tie::PlanSetup setup(
      tie::loadProblem(std::string(TIE_SOURCE_DIR) + "/problems/" + problem_name + ".yaml"));
  setup.setStrategy(strategy_name, options);
  setup.settings().iterations.reset();
  setup.settings().time_limit = kLongSeconds;
  setup.settings().batch = batch;
  setup.settings().threads = threads;
  setup.setup();  // the library, built once and kept by clear()
  RateTrace trace;
  double cost = 0.0;
  std::uint64_t iterations = 0, vertices = 0;
  for (auto _ : state) {
    setup.clear();
    setup.setup();
    trace = RateTrace();
    setup.planner().onRound([&](std::uint64_t it, double s, double) { trace.add(it, s); });
    const tie::PlanResult result = setup.solve();
    cost = result.cost;
    iterations += result.stats.iterations;
    vertices = result.stats.vertices;
  }
  state.SetItemsProcessed(std::int64_t(iterations));
  const double first = trace.firstRate(1.0), last = trace.lastRate(1.0);
  state.counters["it_per_s"] = trace.wholeRate();
  state.counters["it_per_s_first"] = first;
  state.counters["it_per_s_last"] = last;
  state.counters["first_over_last"] = last > 0.0 ? first / last : 0.0;
  state.counters["best_cost"] = cost;
  state.counters["vertices"] = double(vertices);
}

const bool plan_benchmarks_registered = [] {
  for (const char* p : {"toy2d", "quadrotor"}) {
    benchmark::RegisterBenchmark((std::string("BM_OmplSst/") + p).c_str(), BM_OmplSst, p)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MinTime(1.0);
  }
  for (const char* p : {"toy2d", "eightd", "moonlander", "quadrotor"}) {
    for (const char* s : {"uniform", "tie"}) {
      for (int batch : {1, 64}) {
        for (int threads : {1, 2}) {
          if (batch == 1 && threads == 2) continue;  // a batch of one has nothing to share
          const std::string name = std::string("BM_Plan/") + p + "/" + s + "/B" +
                                   std::to_string(batch) + "/T" + std::to_string(threads);
          benchmark::RegisterBenchmark(name.c_str(), BM_Plan, p, s, tie::StrategyOptions{}, batch,
                                       threads)
              ->Unit(benchmark::kMillisecond)
              ->UseRealTime()
              ->MinTime(1.0);
        }
      }
    }
  }
  // The paper's TIE (no steering): the planner's rate and thread scaling without the serial LPs
  // of tie's defaults, against OMPL's SST at B = 1 (docs/performance.md, "Ratios per ISA").
  for (const auto& [batch, threads] : {std::pair{1, 1}, {64, 1}, {64, 2}}) {
    const std::string name =
        "BM_Plan/quadrotor/tie-paper/B" + std::to_string(batch) + "/T" + std::to_string(threads);
    benchmark::RegisterBenchmark(name.c_str(), BM_Plan, "quadrotor", "tie", paperTie(), batch,
                                 threads)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MinTime(1.0);
  }
  const std::pair<const char*, tie::StrategyOptions> steering[] = {
      {"paper", paperTie()},
      {"refine", {{"goal_connection", "off"}, {"refinement", "on"}}},
      {"connect", {{"goal_connection", "on"}, {"refinement", "off"}}},
      {"defaults", {}}};
  for (const char* p : {"kinopax_trees", "kinopax_house"}) {
    for (const auto& [label, options] : steering) {
      const std::string name = std::string("BM_PlanSteering/") + p + "/" + label;
      benchmark::RegisterBenchmark(name.c_str(), BM_Plan, std::string("benchmarks/") + p, "tie",
                                   options, 1, 1)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MinTime(1.0);
    }
  }
  // One iteration (a 10 s plan) each; part of the full sweep (no CI job runs tie_bench). tie is
  // its defaults (steering on); tie-paper the paper's TIE, whose rate is all tree growth.
  for (const auto& [label, options] :
       {std::pair<const char*, tie::StrategyOptions>{"tie", {}}, {"tie-paper", paperTie()}}) {
    benchmark::RegisterBenchmark((std::string("BM_PlanLong/quadrotor/") + label + "/B1/T1").c_str(),
                                 BM_PlanLong, "quadrotor", "tie", options, 1, 1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime()
        ->Iterations(1);
  }
  return true;
}();

}  // namespace
