// The limits at the library boundary (engine/include/tie/engine/limits.hpp): a problem or library
// built in code beyond them is refused with an InputError describing the value, before any work
// and before any Eigen operation could assert on mismatched sizes: ReachLibrary::build, BatchSST
// (also through PlanSetup, the path of the OMPL adapter); and Algorithm 2 with a cost beyond the
// int range of grid indices keeps what it cannot test instead of wrapping (scalar and batched).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/vertex_inclusion.hpp"
#include "tie/kernels/batched_inclusion.hpp"
#include "tie/planners/plan_setup.hpp"

namespace tie {
namespace {

// The message of the InputError `f` throws ("" if it throws none).
template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string buildError(const Problem& p, const ReachOptions& o) {
  return inputErrorOf([&] { ReachLibrary::build(p, o); });
}

TEST(LibraryLimits, ReachLibraryBuildRefusesValuesBeyondTheLimits) {
  const Problem toy = test::shippedProblem("toy2d");
  const PlanConfig toy_config = test::shippedConfig("toy2d");
  const ReachOptions o = ReachOptions::fromParams(toy_config.tie);
  Problem p = toy;
  p.system.A(0, 1) = 1e308;
  EXPECT_EQ(buildError(p, o),
            "reach: dynamics.A[0][1]: 1e+308 is above the maximum magnitude of 1e+15");
  p = toy;
  p.start[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(buildError(p, o), "reach: start[1]: must be a finite number, got nan");
  p = toy;
  p.goal.radius = 1e308;
  EXPECT_EQ(buildError(p, o), "reach: goal.radius: 1e+308 is above the maximum magnitude of 1e+15");
  p = toy;
  p.start.resize(3);
  p.start.setZero();
  EXPECT_EQ(buildError(p, o),
            "reach: start: has 3 entries, expected 2 (the state dimension, from dynamics.A)");
  p = toy;
  p.system.B.resize(3, 1);
  EXPECT_EQ(buildError(p, o),
            "reach: dynamics.B: has 3 rows, expected 2 (the state dimension, from dynamics.A)");
  p = toy;
  p.system.A(0, 1) = 20.0;  // ||A|| horizon = 600: e^600 is beyond what the library can square
  EXPECT_EQ(buildError(p, o).substr(0, 58),
            "reach: horizon: the reachable sets over 30 s may reach a r");

  ReachOptions big = o;
  big.directions = 100000;
  EXPECT_EQ(buildError(toy, big), "reach: 100000 directions is above the maximum of 1000");
  big = o;
  big.horizon = 1e9;
  big.delta = 1e-6;
  EXPECT_EQ(buildError(toy, big),
            "reach: horizon 1e+09 / delta 1e-06 makes more than 100000 grid points (the "
            "maximum)");
  big = o;
  big.horizon = 1e5;
  big.delta = 1e-3;
  EXPECT_EQ(buildError(toy, big),
            "reach: horizon 1e+05 / delta 0.001 makes more than 100000 grid points (the maximum)");
  big = o;
  big.substeps = 100000000;
  EXPECT_EQ(buildError(toy, big), "reach: 100000000 substeps is above the maximum of 10000");
  big = o;
  big.delta = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(buildError(toy, big), "reach: delta: must be a finite number, got nan");
}

TEST(LibraryLimits, PlannerRefusesSettingsAndProblemsBeyondTheLimits) {
  const Problem toy = test::shippedProblem("toy2d");
  const PlanConfig config = test::shippedConfig("toy2d");
  const auto setupError = [&config](const Problem& p, auto change, PlanConfig c = {}) {
    PlanSetup setup(p, c.tie.horizon == TieParams{}.horizon ? config : c);
    setup.setStrategy("tie");
    setup.settings().iterations = 10;
    change(setup.settings());
    return inputErrorOf([&] { setup.setup(); });
  };
  const auto same = [](SstSettings&) {};
  EXPECT_EQ(setupError(toy, [](SstSettings& s) { s.batch = 100000; }),
            "batch: must be an integer from 1 to 65536, got 100000");
  EXPECT_EQ(setupError(toy, [](SstSettings& s) { s.threads = 1000; }),
            "threads: must be an integer from 1 to 256, got 1000");
  EXPECT_EQ(setupError(toy,
                       [](SstSettings& s) {
                         s.iterations.reset();
                         s.time_limit = std::numeric_limits<double>::quiet_NaN();
                       }),
            "time limit: must be > 0 and at most 1e+06, got nan");
  Problem p = toy;
  p.start.resize(3);
  p.start.setZero();
  EXPECT_EQ(setupError(p, same),
            test::problemPath("toy2d") +
                ": start: has 3 entries, expected 2 (the state dimension, from dynamics.A)");
  PlanConfig big = config;
  big.planner.max_steps = 1000000;
  big.tie.horizon = 29.0;
  EXPECT_EQ(setupError(toy, same, big),
            "config: planner.max_steps: 1000000 is above the maximum of 100000");
  p = toy;
  p.goal.radius = 1e308;  // the problem's own check, before the library
  EXPECT_EQ(
      setupError(p, same),
      test::problemPath("toy2d") + ": goal.radius: 1e+308 is above the maximum magnitude of 1e+15");
  EXPECT_EQ(setupError(toy, same), "");
}

// A cost so large that ceil((T - t) / delta) leaves int range: the horizon is untestable, so the
// sound grid keeps the vertex (it used to wrap to a negative index and reject it).
TEST(LibraryLimits, InclusionBeyondIntRangeKeepsTheVertex) {
  const Problem toy = test::shippedProblem("toy2d");
  const PlanConfig toy_config = test::shippedConfig("toy2d");
  const ReachLibrary library = ReachLibrary::build(toy, ReachOptions::fromParams(toy_config.tie));
  const VertexInclusion inclusion(library);
  const Eigen::Vector2d far(4.9, 2.9);
  EXPECT_TRUE(inclusion.include(far, 0.0, 1e300));
  EXPECT_TRUE(inclusion.include(far, 0.0, 1e10));
  EXPECT_EQ(library.nearestIndex(1e300), library.lastIndex());
  // The batched kernel gives the same verdicts.
  const kernels::PackedLibrary packed(library);
  const kernels::BatchedInclusion batched(packed);
  const std::vector<double> states = {4.9, 2.9, 4.9, 2.9};
  const std::vector<double> cost_to_come = {0.0, 1.0};
  std::vector<std::uint8_t> keep(2, 0);
  batched.include({states, 2, 2}, cost_to_come, 1e300, keep);
  EXPECT_EQ(keep, (std::vector<std::uint8_t>{1, 1}));
}

}  // namespace
}  // namespace tie
