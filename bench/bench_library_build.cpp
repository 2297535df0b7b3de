// Library build time per shipped problem (horizon from the problem file, delta 0.1, default
// directions): the budget is 50 ms.
#include <benchmark/benchmark.h>

#include "tie/engine/problem_file.hpp"
#include "tie/engine/reach_library.hpp"

namespace {

void BM_LibraryBuild(benchmark::State& state, const char* name) {
  const auto [problem, config] =
      tie::loadProblemFile(std::string(TIE_SOURCE_DIR) + "/problems/" + name + ".yaml");
  const auto options = tie::ReachOptions::fromParams(config.tie);
  for (auto _ : state) {
    auto library = tie::ReachLibrary::build(problem, options);
    benchmark::DoNotOptimize(library);
  }
  state.counters["grid_points"] = 1 + config.tie.horizon / config.tie.delta;
  state.counters["directions"] = options.directions;
}

}  // namespace

BENCHMARK_CAPTURE(BM_LibraryBuild, toy2d, "toy2d")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LibraryBuild, eightd, "eightd")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LibraryBuild, moonlander, "moonlander")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_LibraryBuild, quadrotor, "quadrotor")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
