// Planner throughput: SST iterations per second for batch sizes 1 and 64 with 1 and 2 threads,
// each run planning from an empty tree for a fixed iteration budget (so the work is the same for
// every thread count: the plans are identical).
#include <benchmark/benchmark.h>

#include <optional>

#include "tie/engine/problem_file.hpp"
#include "tie/ompl/ompl_problem.hpp"
#include "tie/planners/plan_setup.hpp"

#include <ompl/util/Console.h>

namespace {

constexpr std::uint64_t kIterations = 20000;

void BM_Plan(benchmark::State& state, std::string problem_name, std::string strategy_name,
             int batch, int threads) {
  tie::PlanSetup setup(
      tie::loadProblem(std::string(TIE_SOURCE_DIR) + "/problems/" + problem_name + ".yaml"));
  setup.setStrategy(strategy_name);
  setup.settings().iterations = kIterations;
  setup.settings().batch = batch;
  setup.settings().threads = threads;
  setup.setup();  // the library and the validity checker, built once and kept by clear()
  double cost = 0.0;
  for (auto _ : state) {
    setup.clear();
    cost = setup.solve().cost;
  }
  state.SetItemsProcessed(state.iterations() * kIterations);
  state.counters["best_cost"] = cost;
}

// OMPL 1.5.2's control::SST on the same problem, propagation, validity and time cost, for the
// same number of iterations (its loop evaluates the termination condition once per iteration).
void BM_OmplSst(benchmark::State& state, std::string problem_name) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const tie::ProblemFile file =
      tie::loadProblemFile(std::string(TIE_SOURCE_DIR) + "/problems/" + problem_name + ".yaml");
  double cost = 0.0;
  for (auto _ : state) {
    auto setup = tie::ompl_adapter::makeSimpleSetup(file.problem, file.config.planner);
    setup->setPlanner(tie::ompl_adapter::makeOmplSst(setup, file.config.planner));
    setup->setup();
    std::uint64_t evaluations = 0;
    const ompl::base::PlannerTerminationCondition ptc([&] { return evaluations++ >= kIterations; });
    setup->solve(ptc);
    cost = setup->haveExactSolutionPath()
               ? setup->getProblemDefinition()
                     ->getSolutionPath()
                     ->cost(setup->getProblemDefinition()->getOptimizationObjective())
                     .value()
               : 0.0;
  }
  state.SetItemsProcessed(state.iterations() * kIterations);
  state.counters["best_cost"] = cost;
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
          benchmark::RegisterBenchmark(name.c_str(), BM_Plan, p, s, batch, threads)
              ->Unit(benchmark::kMillisecond)
              ->UseRealTime()
              ->MinTime(1.0);
        }
      }
    }
  }
  return true;
}();

}  // namespace
