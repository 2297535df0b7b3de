// PlanSetup assembles exactly the run one would wire by hand, keeps the library while its inputs
// stay the same, and the strategy registry is the one source of names, options and messages.
#include <gtest/gtest.h>

#include "planner_support.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/planners/kernel_library.hpp"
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
  EXPECT_EQ(a.stats.counters, b.stats.counters);
}

// The run PlanSetup assembles, wired by hand.
PlanResult handWired(const Problem& p, const PlanConfig& config, const std::string& strategy,
                     const StrategyOptions& options, std::uint64_t iterations, int batch) {
  const ReachLibrary library = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  auto s = test::makeStrategy(strategy, p, config, &library, options);
  const ProblemValidityChecker validity(p);
  SstSettings settings;
  settings.planner = config.planner;
  settings.iterations = iterations;
  settings.batch = batch;
  settings.seed = 7;
  BatchSST sst(p, validity, *s, settings);
  return sst.solve();
}

TEST(PlanSetup, PlansExactlyWhatAHandWiredRunPlans) {
  const auto [p, config] = test::shippedFile("quadrotor");
  for (const std::string& name : strategyNames()) {
    SCOPED_TRACE(name);
    const StrategyOptions options = findStrategy(name).reads("tree_recheck")
                                        ? StrategyOptions{{"tree_recheck", "off"}}
                                        : StrategyOptions{};
    PlanSetup setup(p, config);
    setup.setStrategy(name, options);
    setup.settings().iterations = 8000;
    setup.settings().batch = 16;
    setup.settings().seed = 7;
    expectSamePlan(setup.solve(), handWired(p, config, name, options, 8000, 16));
  }
}

// The configuration is the setup's, not the problem's: one problem planned with two
// configurations, parameters set by name as OMPL's ParamSet does, each checked with the problem
// file's message.
TEST(PlanSetup, PlansOneProblemWithTwoConfigurations) {
  const auto [p, config] = test::shippedFile("toy2d");
  PlanSetup a(p, config), b(p, config);
  b.setParameter("step", 0.1);
  b.setParameter("max_steps", 10);
  EXPECT_EQ(b.parameter("step"), 0.1);
  EXPECT_EQ(b.config().planner.max_steps, 10);
  EXPECT_EQ(a.config().planner.step, config.planner.step);
  for (PlanSetup* s : {&a, &b}) {
    s->setStrategy("uniform");
    s->settings().iterations = 20000;
  }
  const PlanResult ra = a.solve(), rb = b.solve();
  EXPECT_EQ(ra.step, config.planner.step);
  EXPECT_EQ(rb.step, 0.1);
  ASSERT_TRUE(rb.solved);
  for (const PlanControl& c : rb.controls) EXPECT_LE(c.steps, 10);
  try {
    b.setParameter("stepp", 1.0);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown parameter 'stepp' (did you mean 'step'?)");
  }
  b.setParameter("goal_bias", 1.5);  // read when the next run starts
  b.clear();
  try {
    b.setup();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "config: planner.goal_bias: must be in [0, 1], got 1.5");
  }
}

// Every parameter of the table reads and writes the field of its name, and its own range is the
// problem file's.
TEST(PlanSetup, ConfigParametersAreTheFieldsOfTheirNames) {
  PlanConfig c;
  for (const ConfigParameter& p : configParameters()) {
    const double v = p.get(c) + 1;
    p.set(c, v);
    EXPECT_EQ(p.get(c), v) << p.name;
  }
  EXPECT_EQ(c.planner.step, PlannerParams{}.step + 1);
  EXPECT_EQ(c.tie.n_s, TieParams{}.n_s + 1);
  EXPECT_EQ(findConfigParameter("directions").path(), "tie.directions");
  try {
    findConfigParameter("n_s").checkValue(input::Reporter("x"), 2.5);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "x: tie.n_s: must be an integer, got 2.5");
  }
  try {
    findConfigParameter("directions").checkValue(input::Reporter("x"), 1001);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "x: tie.directions: 1001 is above the maximum of 1000");
  }
}

TEST(PlanSetup, ANewRunAfterClearPlansTheSameAndKeepsTheLibrary) {
  const ProblemFile f = test::shippedFile("eightd");
  PlanSetup setup(f.problem, f.config);
  setup.setStrategy("tie");
  setup.settings().iterations = 5000;
  const PlanResult first = setup.solve();
  const auto library = setup.library();
  setup.clear();
  expectSamePlan(setup.solve(), first);
  EXPECT_EQ(setup.library(), library) << "the library was rebuilt for an unchanged problem";
}

TEST(PlanSetup, TheLibraryIsRebuiltExactlyWhenItsInputsChange) {
  auto [p, config] = test::shippedFile("toy2d");
  PlanSetup setup(p, config);
  setup.setStrategy("tie");
  const auto library = setup.library();
  setup.config().planner.selection_radius *= 2;  // the planner's parameters are not its input
  p.obstacles.state_boxes.clear();               // nor are the obstacles
  setup.setProblem(p);
  EXPECT_EQ(setup.library(), library);
  p.goal.radius *= 1.5;
  setup.setProblem(p);
  const auto other = setup.library();
  EXPECT_NE(other, library);
  EXPECT_EQ(other->inflatedGoal().axes,
            ReachLibrary::build(p, ReachOptions::fromParams(config.tie)).inflatedGoal().axes);
  setup.setParameter("directions", 3);  // the configuration's tie part is
  EXPECT_NE(setup.library(), other);
  EXPECT_EQ(setup.library()->options().directions, 3);
  ReachOptions o = setup.reachOptions();
  o.directions = 2;
  setup.setReachOptions(o);
  EXPECT_NE(setup.library(), other);
  EXPECT_EQ(setup.library()->options().directions, 2);
}

// PlanSetup keeps the library packed for the kernels across runs (which no plan shows: BM_Plan
// measures it). What a plan shows is that a packing never outlives its library: a run after the
// library changed plans with the new one, and a strategy given a packing of another library
// packs its own.
TEST(PlanSetup, APackingOfAnotherLibraryIsNeverUsed) {
  auto [p, config] = test::shippedFile("toy2d");
  PlanSetup setup(p, config);
  setup.setStrategy("tie");
  setup.settings().iterations = 3000;
  setup.settings().batch = 16;
  setup.settings().seed = 7;
  const PlanResult before = setup.solve();
  SCOPED_TRACE("before");
  expectSamePlan(before, handWired(p, config, "tie", {}, 3000, 16));
  setup.setParameter("directions", 3);  // read when the next run starts
  setup.setParameter("horizon", 4);
  setup.clear();
  PlanConfig changed = config;
  changed.tie.directions = 3;
  changed.tie.horizon = 4;
  const PlanResult after = setup.solve();
  SCOPED_TRACE("after");
  expectSamePlan(after, handWired(p, changed, "tie", {}, 3000, 16));
  EXPECT_NE(after.stats.counters, before.stats.counters) << "the change did not reach the plan";

  const ReachLibrary a = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const ReachLibrary b = ReachLibrary::build(p, ReachOptions::fromParams(changed.tie));
  const auto packed_a = std::make_shared<const KernelLibrary>(a);
  auto mismatched = makeStrategy(findStrategy("tie"), StrategyContext{p, changed, &b, packed_a});
  const ProblemValidityChecker validity(p);
  SstSettings settings;
  settings.planner = changed.planner;
  settings.iterations = 3000;
  settings.batch = 16;
  settings.seed = 7;
  expectSamePlan(BatchSST(p, validity, *mismatched, settings).solve(), after);
}

TEST(PlanSetup, BuildsNoLibraryForAStrategyThatNeedsNone) {
  // Options no library can be built with: a strategy without one must not try.
  const ProblemFile f = test::shippedFile("toy2d");
  PlanSetup setup(f.problem, f.config);
  ReachOptions o = setup.reachOptions();
  o.delta = -1.0;
  setup.setReachOptions(o);
  setup.setStrategy("ip");
  setup.settings().iterations = 100;
  EXPECT_EQ(setup.solve().stats.iterations, 100u);
  EXPECT_EQ(setup.strategyInfo().name, "ip");
  setup.setStrategy("tie");
  try {
    setup.setup();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "reach: delta: must be positive, got -1");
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
  const ProblemFile f = test::shippedFile("toy2d");
  PlanSetup setup(f.problem, f.config);
  int made = 0;
  setup.setStrategy(StrategyInfo{.name = "mine",
                                 .description = "uniform, counted",
                                 .sampling = "uniform",
                                 .inclusion = "every candidate",
                                 .propagation = "unbounded",
                                 .uses_library = false,
                                 .options = {},
                                 .make = [&made](const StrategyContext& c, const StrategyOptions&) {
                                   EXPECT_EQ(c.library, nullptr);
                                   ++made;
                                   return test::makeStrategy("uniform", c.problem, c.config,
                                                             nullptr);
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
  auto [p, config] = test::shippedFile("toy2d");
  p.start = p.state_bounds.upper + Eigen::VectorXd::Ones(p.dimension());
  PlanSetup setup(p, config);
  setup.settings().iterations = 10;
  try {
    setup.setup();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.what(),
              test::problemPath("toy2d") + ": start[0]: 6 is outside the state bounds [-5, 5]");
  }
  PlanSetup bad(test::shippedProblem("toy2d"), config);
  bad.settings().iterations = 10;
  bad.settings().batch = 0;
  try {
    bad.setup();
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "batch: must be an integer from 1 to 65536, got 0");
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
  // Every option of a strategy is in the option table with the same values, its first value the
  // default; StrategyOptions holds what is set and gives the default otherwise.
  for (const StrategyInfo& s : strategyTable())
    for (const StrategyOption& o : s.options) {
      EXPECT_EQ(findStrategyOption(o.key).values, o.values) << o.key;
      StrategyOptions options;
      EXPECT_EQ(options.value(o), o.values.front());
      for (const std::string& v : o.values) {
        options.set(o, v);
        EXPECT_EQ(options.value(o), v);
      }
    }
  // makeStrategy honours the options and refuses what a strategy does not read.
  const auto [p, config] = test::shippedFile("toy2d");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  EXPECT_FALSE(test::makeStrategy("tie", p, config, &lib, {{"tree_recheck", "off"}})
                   ->recheckTreeOnImprovement());
  EXPECT_TRUE(test::makeStrategy("tie", p, config, &lib)->recheckTreeOnImprovement());
  try {
    test::makeStrategy("tie", p, config, nullptr);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "strategy 'tie' needs a reachability library");
  }
  try {
    test::makeStrategy("uniform", p, config, nullptr, {{"tau_grid", "paper"}});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "strategy 'uniform' has no option tau_grid (it applies to tie)");
  }
  EXPECT_EQ(defaultStrategy(), "tie");
  EXPECT_EQ(PlanSetup(p, config).strategyInfo().name, defaultStrategy());
}

}  // namespace
}  // namespace tie
