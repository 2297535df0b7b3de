// PlanSetup assembles exactly the run one would wire by hand, keeps the library while its inputs
// stay the same, and the strategy registry is the one source of names, options and messages.
#include <gtest/gtest.h>

#include "planner_support.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/planners/problem_validity_checker.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie {
namespace {

void expectSamePlan(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.solved, b.solved);
  EXPECT_EQ(a.cost, b.cost);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t i = 0; i < a.states.size(); ++i) EXPECT_EQ(a.states[i], b.states[i]) << i;
  EXPECT_EQ(a.stats.vertices, b.stats.vertices);
  EXPECT_EQ(a.stats.candidates, b.stats.candidates);
  EXPECT_EQ(a.stats.rejected_by_inclusion, b.stats.rejected_by_inclusion);
  EXPECT_EQ(a.stats.fallbacks, b.stats.fallbacks);
}

// The run PlanSetup assembles, wired by hand.
PlanResult handWired(const Problem& p, const std::string& strategy, const StrategyOptions& options,
                     std::uint64_t iterations, int batch) {
  const ReachLibrary library = ReachLibrary::build(p);
  auto s = makeStrategy(strategy, p, &library, options);
  const ProblemValidityChecker validity(p);
  SstSettings settings;
  settings.planner = p.planner;
  settings.iterations = iterations;
  settings.batch = batch;
  settings.seed = 7;
  BatchSST sst(p, validity, *s, settings);
  return sst.solve();
}

TEST(PlanSetup, PlansExactlyWhatAHandWiredRunPlans) {
  const Problem p = test::shippedProblem("quadrotor");
  for (const std::string& name : strategyNames()) {
    SCOPED_TRACE(name);
    StrategyOptions options;
    options.tie.recheck_tree = false;
    PlanSetup setup(p);
    setup.setStrategy(name, options);
    setup.settings().iterations = 8000;
    setup.settings().batch = 16;
    setup.settings().seed = 7;
    expectSamePlan(setup.solve(), handWired(p, name, options, 8000, 16));
  }
}

TEST(PlanSetup, ANewRunAfterClearPlansTheSameAndKeepsTheLibrary) {
  PlanSetup setup(test::shippedProblem("eightd"));
  setup.setStrategy("tie");
  setup.settings().iterations = 5000;
  const PlanResult first = setup.solve();
  const auto library = setup.library();
  setup.clear();
  expectSamePlan(setup.solve(), first);
  EXPECT_EQ(setup.library(), library) << "the library was rebuilt for an unchanged problem";
}

TEST(PlanSetup, TheLibraryIsRebuiltExactlyWhenItsInputsChange) {
  Problem p = test::shippedProblem("toy2d");
  PlanSetup setup(p);
  setup.setStrategy("tie");
  const auto library = setup.library();
  p.planner.selection_radius *= 2;  // the planner's parameters are not an input of the library
  p.obstacles.state_boxes.clear();  // nor are the obstacles
  setup.setProblem(p);
  EXPECT_EQ(setup.library(), library);
  p.goal.radius *= 1.5;
  setup.setProblem(p);
  const auto other = setup.library();
  EXPECT_NE(other, library);
  EXPECT_EQ(other->inflatedGoal().radius, ReachLibrary::build(p).inflatedGoal().radius);
  ReachOptions o = setup.reachOptions();
  o.directions = 2;
  setup.setReachOptions(o);
  EXPECT_NE(setup.library(), other);
  EXPECT_EQ(setup.library()->options().directions, 2);
}

TEST(PlanSetup, BuildsNoLibraryForAStrategyThatNeedsNone) {
  // Options no library can be built with: a strategy without one must not try.
  PlanSetup setup(test::shippedProblem("toy2d"));
  ReachOptions o = setup.reachOptions();
  o.delta = -1.0;
  setup.setReachOptions(o);
  setup.setStrategy("ip");
  setup.settings().iterations = 100;
  EXPECT_EQ(setup.solve().stats.iterations, 100u);
  EXPECT_EQ(setup.strategy().name(), "ip");
  setup.setStrategy("tie");
  try {
    setup.setup();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "reach: delta must be > 0 and finite");
  }
}

TEST(PlanSetup, UsesTheCallersValidityCheckerAndStrategy) {
  struct Counting : StateValidityChecker {
    mutable std::atomic<long> calls{0};
    bool isValid(const Eigen::Ref<const Eigen::VectorXd>&) const override {
      ++calls;
      return true;
    }
  };
  const auto checker = std::make_shared<Counting>();
  PlanSetup setup(test::shippedProblem("toy2d"));
  int made = 0;
  setup.setStrategy(StrategyInfo{
      .name = "mine",
      .description = "uniform, counted",
      .uses_library = false,
      .options = {},
      .make = [&made](const Problem& p, const ReachLibrary* lib, const StrategyOptions&) {
        EXPECT_EQ(lib, nullptr);
        ++made;
        return makeStrategy("uniform", p, nullptr);
      }});
  setup.setValidityChecker(checker);
  setup.settings().iterations = 200;
  setup.solve();
  EXPECT_GT(checker->calls.load(), 200);
  EXPECT_EQ(made, 1);
  setup.clear();
  setup.solve();
  EXPECT_EQ(made, 2) << "every run gets a fresh strategy";
}

TEST(PlanSetup, RefusesAnInvalidStartAndBadSettingsWithTheValueNamed) {
  Problem p = test::shippedProblem("toy2d");
  p.start = p.state_bounds.upper + Eigen::VectorXd::Ones(p.dimension());
  PlanSetup setup(p);
  setup.settings().iterations = 10;
  try {
    setup.setup();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "planner: the start state is invalid");
  }
  PlanSetup bad(test::shippedProblem("toy2d"));
  bad.settings().iterations = 10;
  bad.settings().batch = 0;
  try {
    bad.setup();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "planner: the batch size must be from 1 to 65536, got 0");
  }
}

TEST(StrategyRegistry, NamesOptionsAndMessagesComeFromTheTable) {
  EXPECT_EQ(strategyNames(), (std::vector<std::string>{"uniform", "ip", "tie"}));
  EXPECT_EQ(strategyNameList(), "uniform, ip or tie");
  try {
    findStrategy("rrt");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown strategy 'rrt' (expected uniform, ip or tie)");
  }
  const StrategyOption& grid = findStrategyOption("tau_grid");
  EXPECT_EQ(grid.flag(), "--tau-grid");
  try {
    grid.parse("coarse");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "tau_grid: unknown value 'coarse' (expected sound or paper)");
  }
  // Every value of every option round-trips through the struct, and index 0 is the default.
  for (const StrategyOption& o : strategyOptionTable()) {
    EXPECT_EQ(o.get(StrategyOptions{}), 0) << o.key;
    for (std::size_t v = 0; v < o.values.size(); ++v) {
      StrategyOptions options;
      o.set(options, int(v));
      EXPECT_EQ(o.format(options), o.values[v]);
    }
  }
  // The options a strategy reads are rows of the option table; makeStrategy honours them.
  for (const StrategyInfo& s : strategyTable())
    for (const std::string& key : s.options) EXPECT_NO_THROW(findStrategyOption(key)) << key;
  const Problem p = test::shippedProblem("toy2d");
  const ReachLibrary lib = ReachLibrary::build(p);
  StrategyOptions options;
  findStrategyOption("tree_recheck").set(options, findStrategyOption("tree_recheck").parse("off"));
  EXPECT_FALSE(makeStrategy("tie", p, &lib, options)->recheckTreeOnImprovement());
  EXPECT_TRUE(makeStrategy("tie", p, &lib)->recheckTreeOnImprovement());
  try {
    makeStrategy("tie", p, nullptr);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "strategy 'tie' needs a reachability library");
  }
}

}  // namespace
}  // namespace tie
