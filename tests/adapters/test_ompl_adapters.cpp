// tie::ompl_adapter::TimeInformedSST on a user's own OMPL control problem: it plans exactly what
// the native BatchSST plans (same cost, path and validity calls), the PathControl it returns
// re-simulates validly into the goal with the reported duration, the user's validity checker sees
// every propagation step (serialised when it is not thread-safe), parameters and progress
// properties are declared, clear() gives a reproducible fresh run, the intermediate-solution
// callback reports every improvement, and the termination condition stops it.
#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PlannerData.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <set>
#include <thread>
#include <unordered_set>

#include "planner_support.hpp"
#include "tie/ompl/ompl_problem.hpp"
#include "tie/ompl/time_informed_sst.hpp"
#include "tie/planners/problem_validity_checker.hpp"

namespace tie {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;

std::uint64_t hashState(const double* x, int n) {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int i = 0; i < n; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &x[i], sizeof bits);
    h = (h ^ bits) * 0x100000001b3ULL;
    h ^= h >> 29;
  }
  return h;
}

// The user's validity checker: the FCL-free oracle of planner_support.hpp on the model
// coordinates, counting its calls, the most calls in flight at once, and (optionally) the exact
// states it was asked about.
class UserChecker : public ob::StateValidityChecker {
 public:
  UserChecker(const ob::SpaceInformationPtr& si, const Problem& p, bool record)
      : ob::StateValidityChecker(si), p_(p), record_(record) {}
  bool isValid(const ob::State* state) const override {
    const int now = ++in_flight_;
    for (int seen = max_in_flight_.load();
         now > seen && !max_in_flight_.compare_exchange_weak(seen, now);) {
    }
    ++calls_;
    const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    if (record_) {
      const std::lock_guard<std::mutex> lock(mutex_);
      seen_.insert(hashState(v, p_.dimension()));
    }
    const bool ok =
        test::independentlyValid(p_, Eigen::Map<const Eigen::VectorXd>(v, p_.dimension()));
    --in_flight_;
    return ok;
  }
  bool saw(const Eigen::VectorXd& x) const {
    return seen_.count(hashState(x.data(), int(x.size()))) > 0;
  }
  std::uint64_t calls() const { return calls_; }
  int maxInFlight() const { return max_in_flight_; }

 private:
  const Problem& p_;
  bool record_;
  mutable std::atomic<std::uint64_t> calls_{0};
  mutable std::atomic<int> in_flight_{0}, max_in_flight_{0};
  mutable std::mutex mutex_;
  mutable std::unordered_set<std::uint64_t> seen_;
};

// The user's propagator: the exact zero-order hold of the model for any duration.
class UserPropagator : public oc::StatePropagator {
 public:
  UserPropagator(const oc::SpaceInformationPtr& si, const Problem& p)
      : oc::StatePropagator(si), p_(p), step_(p.system, test::shippedConfig(p.name).planner.step) {}
  void propagate(const ob::State* state, const oc::Control* control, double duration,
                 ob::State* result) const override {
    const int n = p_.dimension(), m = p_.system.controlDimension();
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(
        state->as<ob::RealVectorStateSpace::StateType>()->values, n);
    const Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(
        control->as<oc::RealVectorControlSpace::ControlType>()->values, m);
    const Eigen::VectorXd y = std::abs(duration - step_.dt) < 1e-12
                                  ? step_.apply(x, u)
                                  : ZeroOrderHold(p_.system, duration).apply(x, u);
    std::copy_n(y.data(), n, result->as<ob::RealVectorStateSpace::StateType>()->values);
  }

 private:
  const Problem& p_;
  ZeroOrderHold step_;
};

// A user's own SimpleSetup of problem p on plain R^n: their propagator, checker and a GoalState
// with threshold = the goal radius.
struct UserSetup {
  std::shared_ptr<oc::SimpleSetup> ss;
  std::shared_ptr<UserChecker> checker;
  std::shared_ptr<tie::ompl_adapter::TimeInformedSST> planner;
};

// (p is a shipped problem, planned with its file's configuration.)
UserSetup userSetup(const Problem& p, const std::string& strategy, bool record = false) {
  const PlanConfig c = test::shippedConfig(p.name);
  const int n = p.dimension(), m = p.system.controlDimension();
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds sb(n);
  for (int i = 0; i < n; ++i)
    sb.setLow(i, p.state_bounds.lower[i]), sb.setHigh(i, p.state_bounds.upper[i]);
  space->setBounds(sb);
  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, m);
  ob::RealVectorBounds cb(m);
  for (int i = 0; i < m; ++i)
    cb.setLow(i, p.system.controls.lower[i]), cb.setHigh(i, p.system.controls.upper[i]);
  cspace->setBounds(cb);
  UserSetup u;
  u.ss = std::make_shared<oc::SimpleSetup>(cspace);
  const oc::SpaceInformationPtr& si = u.ss->getSpaceInformation();
  u.checker = std::make_shared<UserChecker>(si, p, record);
  si->setStateValidityChecker(u.checker);
  si->setStatePropagator(std::make_shared<UserPropagator>(si, p));
  si->setPropagationStepSize(c.planner.step);
  si->setMinMaxControlDuration(c.planner.min_steps, c.planner.max_steps);
  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i < n; ++i) start[i] = p.start[i], goal[i] = p.goal.center[i];
  u.ss->setStartState(start);
  auto g = std::make_shared<ob::GoalState>(si);
  g->setState(goal);
  g->setThreshold(p.goal.radius);
  u.ss->setGoal(g);
  u.planner =
      std::make_shared<tie::ompl_adapter::TimeInformedSST>(si, p.system.A, p.system.B, p.system.c);
  u.planner->setSelectionRadius(c.planner.selection_radius);
  u.planner->setPruningRadius(c.planner.pruning_radius);
  u.planner->setGoalBias(c.planner.goal_bias);
  u.planner->setNs(c.tie.n_s);
  u.planner->setDelta(c.tie.delta);
  u.planner->setDirections(c.tie.directions);
  u.planner->setHorizon(c.tie.horizon);
  u.planner->setStrategy(strategy);
  u.ss->setPlanner(u.planner);
  u.ss->setup();
  return u;
}

// The native planner on the same problem and the same validity function.
class CountingValidity : public StateValidityChecker {
 public:
  explicit CountingValidity(const Problem& p) : p_(p) {}
  bool isValid(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    ++calls;
    return test::independentlyValid(p_, x);
  }
  mutable std::atomic<std::uint64_t> calls{0};

 private:
  const Problem& p_;
};

struct NativeRun {
  PlanResult result;
  std::uint64_t calls = 0;
};

NativeRun nativePlan(const Problem& p, const std::string& strategy, std::uint64_t iterations,
                     std::uint64_t seed, int batch = 1, int threads = 1) {
  const CountingValidity validity(p);
  NativeRun run;
  run.result = test::planWith(p, test::shippedConfig(p.name), validity, strategy, iterations, seed,
                              batch, threads);
  run.calls = validity.calls;
  return run;
}

Eigen::VectorXd modelOf(const ob::State* s, int n) {
  return Eigen::Map<const Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, n);
}
Eigen::VectorXd controlOf(const oc::Control* c, int m) {
  return Eigen::Map<const Eigen::VectorXd>(c->as<oc::RealVectorControlSpace::ControlType>()->values,
                                           m);
}

// Re-simulates the OMPL path with an independent zero-order hold: valid (oracle) at every step,
// ends in the goal, its duration is the reported cost; every step state was shown to the checker.
void expectValidOmplPath(const Problem& p, UserSetup& u) {
  ASSERT_TRUE(u.ss->haveExactSolutionPath());
  oc::PathControl& path = u.ss->getSolutionPath();
  const int n = p.dimension(), m = p.system.controlDimension();
  const PlannerParams c = test::shippedConfig(p.name).planner;
  const ZeroOrderHold zoh(p.system, c.step);
  const LinearPropagator planner_step(p.system, c.step);
  ASSERT_GE(path.getStateCount(), 2u);
  ASSERT_EQ(path.getControlCount() + 1, path.getStateCount());
  EXPECT_LT((modelOf(path.getState(0), n) - p.start).norm(), 1e-12);
  Eigen::VectorXd x = p.start, exact = p.start, next(n);
  double duration = 0.0;
  for (std::size_t i = 0; i < path.getControlCount(); ++i) {
    const Eigen::VectorXd uc = controlOf(path.getControl(i), m);
    EXPECT_TRUE(p.system.controls.contains(uc, 1e-12)) << "control outside U";
    const double d = path.getControlDuration(i);
    const int steps = static_cast<int>(std::lround(d / c.step));
    EXPECT_NEAR(d, steps * c.step, 1e-12);
    EXPECT_GE(steps, c.min_steps);
    EXPECT_LE(steps, c.max_steps);
    for (int s = 0; s < steps; ++s) {
      x = zoh.apply(x, uc);
      EXPECT_TRUE(test::independentlyValid(p, x)) << "invalid state in segment " << i;
      // The planner's own arithmetic gives the exact states the checker was asked about.
      planner_step.step(exact, uc, next);
      std::swap(exact, next);
      EXPECT_TRUE(u.checker->saw(exact)) << "a step the checker never saw, segment " << i;
    }
    EXPECT_LT((modelOf(path.getState(i + 1), n) - x).norm(), 1e-9 * (1 + x.norm()));
    duration += d;
  }
  EXPECT_TRUE(p.goal.contains(x)) << "the path ends outside the goal ball";
  EXPECT_NEAR(duration, u.planner->bestCost(), 1e-9);
  EXPECT_NEAR(path.length(), u.planner->bestCost(), 1e-9);
  EXPECT_TRUE(path.check()) << "PathControl::check with the user's propagator";
}

TEST(TimeInformedSST, SolvesTheQuadrotorWithAValidPathTheCheckerSawStepByStep) {
  const Problem p = test::shippedProblem("quadrotor");
  UserSetup u = userSetup(p, "tie", /*record=*/true);
  u.planner->setSeed(3);
  u.planner->setIterationLimit(30000);
  const ob::PlannerStatus status = u.ss->solve(60.0);
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  expectValidOmplPath(p, u);
  EXPECT_TRUE(std::isfinite(u.planner->bestCost()));
}

// The adapter adds nothing and loses nothing: identical cost, path and validity calls to the
// native planner with the same seed and budget.
TEST(TimeInformedSST, PlansExactlyWhatTheNativePlannerPlans) {
  for (const std::string name : {"toy2d", "quadrotor"}) {
    for (const std::string strategy : {"uniform", "tie"}) {
      SCOPED_TRACE(name + " " + strategy);
      const Problem p = test::shippedProblem(name);
      const NativeRun native = nativePlan(p, strategy, 15000, 11);
      UserSetup u = userSetup(p, strategy);
      u.planner->setSeed(11);
      u.planner->setIterationLimit(15000);
      u.ss->solve(60.0);
      const PlanResult r = u.planner->lastResult();
      EXPECT_EQ(r.solved, native.result.solved);
      EXPECT_EQ(r.cost, native.result.cost);
      ASSERT_EQ(r.states.size(), native.result.states.size());
      for (std::size_t i = 0; i < r.states.size(); ++i)
        EXPECT_EQ(r.states[i], native.result.states[i]);
      EXPECT_EQ(r.stats.vertices, native.result.stats.vertices);
      EXPECT_EQ(r.stats.candidates, native.result.stats.candidates);
      EXPECT_EQ(u.checker->calls(), native.calls) << "the checker is called once per step";
      EXPECT_GT(u.checker->calls(), r.stats.iterations) << "several steps per extension";
    }
  }
}

TEST(TimeInformedSST, ParametersAndProgressPropertiesAreDeclared) {
  const Problem p = test::shippedProblem("toy2d");
  UserSetup u = userSetup(p, "tie");
  const ob::ParamSet& params = u.planner->params();
  for (const char* name : {"selection_radius", "pruning_radius", "goal_bias", "strategy", "n_s",
                           "delta", "directions", "batch", "threads", "horizon"})
    EXPECT_TRUE(params.hasParam(name)) << name;
  // Plus one string parameter per strategy option of the registry, its values as the range.
  for (const StrategyOption& option : strategyOptionTable()) {
    const std::string key(option.key);
    ASSERT_TRUE(params.hasParam(key)) << key;
    EXPECT_EQ(params.getParam(key)->getValue(), std::string(option.values.front()));
    EXPECT_EQ(params.getParam(key)->getRangeSuggestion().find(std::string(option.values.back())) !=
                  std::string::npos,
              true);
  }
  EXPECT_EQ(params.getParams().size(), 10u + strategyOptionTable().size());
  EXPECT_TRUE(u.planner->params().setParam("tau_grid", "paper"));
  EXPECT_EQ(u.planner->getStrategyOption("tau_grid"), "paper");
  EXPECT_THROW(u.planner->params().setParam("tau_grid", "bogus"), ompl::Exception);
  EXPECT_EQ(u.planner->getStrategyOption("tau_grid"), "paper");
  EXPECT_EQ(params.getParam("strategy")->getRangeSuggestion(), "uniform,ip,tie");
  EXPECT_TRUE(u.planner->params().setParam("strategy", "ip"));
  EXPECT_EQ(u.planner->getStrategy(), "ip");
  EXPECT_TRUE(u.planner->params().setParam("batch", "16"));
  EXPECT_EQ(u.planner->getBatch(), 16);
  EXPECT_TRUE(u.planner->params().setParam("selection_radius", "0.3"));
  EXPECT_DOUBLE_EQ(u.planner->getSelectionRadius(), 0.3);
  std::map<std::string, std::string> values;
  params.getParams(values);
  EXPECT_EQ(values.at("strategy"), "ip");
  EXPECT_EQ(values.at("n_s"), "10");
  EXPECT_THROW(u.planner->setStrategy("bogus"), ompl::Exception);
  EXPECT_THROW(u.planner->setBatch(0), ompl::Exception);

  const auto& props = u.planner->getPlannerProgressProperties();
  ASSERT_EQ(props.count("best cost REAL"), 1u);
  ASSERT_EQ(props.count("fallback ratio REAL"), 1u);
  ASSERT_EQ(props.count("vertices INTEGER"), 1u);
  EXPECT_EQ(props.at("best cost REAL")(), "inf");
  u.planner->setStrategy("tie");
  u.planner->setSeed(1);
  u.planner->setIterationLimit(30000);
  u.planner->clear();
  ASSERT_EQ(u.ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_DOUBLE_EQ(std::stod(props.at("best cost REAL")()), u.planner->bestCost());
  const PlanResult r = u.planner->lastResult();
  EXPECT_EQ(props.at("vertices INTEGER")(), std::to_string(r.stats.vertices));
  const double ratio = std::stod(props.at("fallback ratio REAL")());
  EXPECT_GT(r.stats.counter("sampler_calls"), 0u);
  EXPECT_DOUBLE_EQ(ratio,
                   double(r.stats.counter("fallbacks")) / double(r.stats.counter("sampler_calls")));
  u.planner->clear();
  EXPECT_EQ(props.at("best cost REAL")(), "inf");
  EXPECT_EQ(props.at("vertices INTEGER")(), "0");
}

// Benchmark's collector reads the properties from another thread while solve() runs.
TEST(TimeInformedSST, ProgressPropertiesCanBeReadWhilePlanning) {
  const Problem p = test::shippedProblem("toy2d");
  UserSetup u = userSetup(p, "tie");
  u.planner->setSeed(2);
  const auto& props = u.planner->getPlannerProgressProperties();
  std::atomic<bool> done{false};
  std::vector<double> costs;
  std::thread reader([&] {
    while (!done) {
      const std::string c = props.at("best cost REAL")();
      costs.push_back(c == "inf" ? kNoSolution : std::stod(c));
      (void)props.at("vertices INTEGER")();
      (void)props.at("fallback ratio REAL")();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  u.ss->solve(1.0);
  done = true;
  reader.join();
  ASSERT_FALSE(costs.empty());
  for (std::size_t i = 1; i < costs.size(); ++i) EXPECT_LE(costs[i], costs[i - 1]);
}

TEST(TimeInformedSST, ClearThenSolveRepeatsTheRunForAFixedSeed) {
  const Problem p = test::shippedProblem("quadrotor");
  UserSetup u = userSetup(p, "tie");
  u.planner->setSeed(5);
  u.planner->setIterationLimit(12000);
  ASSERT_TRUE(u.ss->solve(60.0));
  const PlanResult a = u.planner->lastResult();
  const std::size_t states_a = u.ss->getSolutionPath().getStateCount();
  const auto library = u.planner->library();
  u.planner->clear();
  u.ss->getProblemDefinition()->clearSolutionPaths();
  EXPECT_EQ(u.planner->lastResult().states.size(), 0u) << "clear() ends the run";
  ASSERT_TRUE(u.ss->solve(60.0));
  const PlanResult b = u.planner->lastResult();
  EXPECT_EQ(a.cost, b.cost);
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t i = 0; i < a.states.size(); ++i) EXPECT_EQ(a.states[i], b.states[i]);
  EXPECT_EQ(a.stats.vertices, b.stats.vertices);
  EXPECT_EQ(states_a, u.ss->getSolutionPath().getStateCount());
  EXPECT_EQ(library, u.planner->library()) << "an unchanged problem keeps its library";
  // A changed library parameter rebuilds it.
  u.planner->setDirections(4);
  u.planner->clear();
  ASSERT_TRUE(u.ss->solve(60.0));
  EXPECT_NE(library, u.planner->library());
  EXPECT_EQ(u.planner->library()->backward(1).members().size(), 5u);
}

TEST(TimeInformedSST, RunsWithoutAFixedSeedDrawDifferentSeeds) {
  const Problem p = test::shippedProblem("toy2d");
  UserSetup u = userSetup(p, "uniform");
  u.planner->setIterationLimit(200);
  std::set<std::string> seeds;
  for (int run = 0; run < 3; ++run) {
    u.planner->clear();
    u.ss->solve(10.0);
    oc::PlannerData data(u.ss->getSpaceInformation());
    u.planner->getPlannerData(data);
    seeds.insert(data.properties.at("seed INTEGER"));
  }
  EXPECT_EQ(seeds.size(), 3u);
}

TEST(TimeInformedSST, TheIntermediateCallbackReportsEveryImprovement) {
  const Problem p = test::shippedProblem("toy2d");
  UserSetup u = userSetup(p, "tie");
  u.planner->setSeed(4);
  u.planner->setIterationLimit(30000);
  std::vector<double> costs;
  const int n = p.dimension();
  u.ss->getProblemDefinition()->setIntermediateSolutionCallback(
      [&](const ob::Planner* planner, const std::vector<const ob::State*>& states,
          const ob::Cost cost) {
        EXPECT_EQ(planner, u.planner.get());
        ASSERT_GE(states.size(), 2u);
        EXPECT_TRUE(p.goal.contains(modelOf(states.front(), n))) << "the end state comes first";
        EXPECT_LT((modelOf(states.back(), n) - p.start).norm(), 1e-12) << "the start comes last";
        costs.push_back(cost.value());
      });
  ASSERT_EQ(u.ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
  const PlanResult r = u.planner->lastResult();
  ASSERT_GE(costs.size(), 2u) << "toy2d improves its first solution";
  EXPECT_EQ(costs.size(), r.progress.size());
  for (std::size_t i = 1; i < costs.size(); ++i) EXPECT_LT(costs[i], costs[i - 1]);
  EXPECT_DOUBLE_EQ(costs.back(), u.planner->bestCost());
}

TEST(TimeInformedSST, TheTerminationConditionStopsItAndSolveContinues) {
  const Problem p = test::shippedProblem("toy2d");
  UserSetup u = userSetup(p, "tie");
  u.planner->setSeed(6);
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus first = u.ss->solve(0.5);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(took, 1.5) << "the PTC stops the run";
  const PlanResult a = u.planner->lastResult();
  EXPECT_GT(a.stats.iterations, 0u);
  // A second solve() continues the same tree.
  bool stop = false;
  int checks = 0;
  const ob::PlannerTerminationCondition ptc([&] { return stop || ++checks > 2000; });
  u.planner->solve(ptc);
  const PlanResult b = u.planner->lastResult();
  EXPECT_GT(b.stats.iterations, a.stats.iterations);
  EXPECT_LE(b.cost, a.cost);
  if (first == ob::PlannerStatus::EXACT_SOLUTION) {
    EXPECT_TRUE(b.solved);
  }
  // An objective whose threshold the best time meets stops the run at once.
  UserSetup v = userSetup(p, "uniform");
  auto objective =
      std::make_shared<ob::PathLengthOptimizationObjective>(v.ss->getSpaceInformation());
  objective->setCostThreshold(ob::Cost(1e9));
  v.ss->getProblemDefinition()->setOptimizationObjective(objective);
  v.planner->setSeed(6);
  ASSERT_EQ(v.ss->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
  const PlanResult c = v.planner->lastResult();
  EXPECT_EQ(c.progress.size(), 1u) << "the first solution satisfies the objective";
}

// threads = 2: the parallel rounds plan what one thread plans, and a checker not declared
// thread-safe is never entered by two threads at once.
TEST(TimeInformedSST, ANonThreadSafeCheckerIsSerialised) {
  const Problem p = test::shippedProblem("quadrotor");
  UserSetup one = userSetup(p, "tie"), two = userSetup(p, "tie");
  for (UserSetup* u : {&one, &two}) {
    u->planner->setSeed(8);
    u->planner->setBatch(32);
    u->planner->setIterationLimit(12000);
  }
  two.planner->setThreads(2);
  one.ss->solve(60.0);
  two.ss->solve(60.0);
  EXPECT_EQ(one.planner->lastResult().cost, two.planner->lastResult().cost);
  EXPECT_EQ(one.planner->lastResult().states, two.planner->lastResult().states);
  EXPECT_EQ(one.checker->calls(), two.checker->calls());
  EXPECT_EQ(two.checker->maxInFlight(), 1);
}

TEST(TimeInformedSST, PlannerDataHoldsTheTreeWithControlEdges) {
  const Problem p = test::shippedProblem("toy2d");
  const PlanConfig config = test::shippedConfig("toy2d");
  // Uniform exploration keeps worse solutions' goal vertices (TIE's tree recheck removes them), so
  // the tree has goal vertices to label.
  UserSetup u = userSetup(p, "uniform");
  u.planner->setSeed(9);
  u.planner->setIterationLimit(20000);
  u.ss->solve(60.0);
  oc::PlannerData data(u.ss->getSpaceInformation());
  u.planner->getPlannerData(data);
  const PlanResult r = u.planner->lastResult();
  EXPECT_EQ(data.numVertices(), r.stats.vertices);
  EXPECT_EQ(data.numEdges(), r.stats.vertices - 1) << "a tree";
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_LT((modelOf(data.getStartVertex(0).getState(), 2) - p.start).norm(), 1e-15);
  const ZeroOrderHold zoh(p.system, config.planner.step);
  std::size_t checked = 0;
  for (unsigned v = 0; v < data.numVertices(); ++v) {
    std::vector<unsigned> children;
    data.getEdges(v, children);
    for (unsigned c : children) {
      const auto& edge = static_cast<const oc::PlannerDataEdgeControl&>(data.getEdge(v, c));
      const int steps = static_cast<int>(std::lround(edge.getDuration() / config.planner.step));
      Eigen::VectorXd x = modelOf(data.getVertex(v).getState(), 2);
      for (int s = 0; s < steps; ++s) x = zoh.apply(x, controlOf(edge.getControl(), 1));
      EXPECT_LT((x - modelOf(data.getVertex(c).getState(), 2)).norm(), 1e-9);
      ++checked;
    }
  }
  EXPECT_EQ(checked, data.numEdges());
  // Goal vertices are exactly the tree's vertices inside the goal ball (SST may have pruned the
  // best solution's own vertex: a dominated or, with TIE's recheck, a worse solution leaves).
  std::size_t in_goal = 0;
  for (unsigned v = 0; v < data.numVertices(); ++v)
    in_goal += !data.isStartVertex(v) && p.goal.contains(modelOf(data.getVertex(v).getState(), 2));
  EXPECT_EQ(data.numGoalVertices(), in_goal);
  EXPECT_GT(data.numGoalVertices(), 0u);
  EXPECT_EQ(data.properties.count("iterations INTEGER"), 1u);
}

// tie's own makeSimpleSetup space has a time coordinate (n + 1): the path carries elapsed time.
TEST(TimeInformedSST, WorksOnASpaceWithATimeCoordinate) {
  const ProblemFile f = test::shippedFile("toy2d");
  auto ss = tie::ompl_adapter::makeSimpleSetup(f.problem, f.config.planner);
  auto planner =
      tie::ompl_adapter::makeTimeInformedSST(ss->getSpaceInformation(), f.problem, f.config, "tie");
  planner->setSeed(1);
  planner->setIterationLimit(30000);
  ss->setPlanner(planner);
  ASSERT_EQ(ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
  oc::PathControl& path = ss->getSolutionPath();
  double t = 0.0;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    EXPECT_NEAR(path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values[2], t, 1e-12);
    if (i < path.getControlCount()) t += path.getControlDuration(i);
  }
  EXPECT_NEAR(t, planner->bestCost(), 1e-9);
  EXPECT_TRUE(path.check());
  EXPECT_EQ(ss->getProblemDefinition()->getSolutionDifference(), 0.0);
}

// A goal on some coordinates (Kino-PAX's position goal) through OMPL: tie's setup gives the goal
// region that measures the distance in those coordinates, makeTimeInformedSST passes the indices
// on, and the plan is the native planner's, ending in the exact set.
TEST(TimeInformedSST, PlansAGoalOnSomeCoordinatesAsTheNativePlannerDoes) {
  const ProblemFile f = test::shippedFile("benchmarks/kinopax_empty");
  ASSERT_TRUE(f.problem.goal.partial());
  auto ss = tie::ompl_adapter::makeSimpleSetup(f.problem, f.config.planner);
  auto planner =
      tie::ompl_adapter::makeTimeInformedSST(ss->getSpaceInformation(), f.problem, f.config, "tie");
  planner->setSeed(5);
  planner->setIterationLimit(8000);
  ss->setPlanner(planner);
  ASSERT_EQ(ss->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
  const oc::PathControl& path = ss->getSolutionPath();
  const Eigen::VectorXd end = modelOf(path.getState(path.getStateCount() - 1), 6);
  EXPECT_TRUE(f.problem.goal.contains(end)) << end.transpose();
  const ProblemValidityChecker validity(f.problem);
  const PlanResult native =
      test::planWith(f.problem, f.config, validity, "tie", 8000, 5, planner->getBatch(), 1);
  EXPECT_EQ(planner->lastResult().cost, native.cost);
  EXPECT_EQ(planner->lastResult().states.back(), native.states.back());
}

TEST(TimeInformedSST, ReportsConfigurationAndQueryErrors) {
  const Problem p = test::shippedProblem("toy2d");
  {  // no model
    UserSetup u = userSetup(p, "uniform");
    auto bare = std::make_shared<tie::ompl_adapter::TimeInformedSST>(u.ss->getSpaceInformation());
    bare->setProblemDefinition(u.ss->getProblemDefinition());
    EXPECT_THROW(bare->setup(), ompl::Exception);
    bare->setLinearModel(Eigen::MatrixXd::Zero(3, 3), Eigen::MatrixXd::Zero(3, 1),
                         Eigen::VectorXd::Zero(3));
    EXPECT_THROW(bare->setup(), ompl::Exception) << "a 3-state model on a 2-D space";
  }
  {  // a goal region that is not a GoalState, without a centre
    UserSetup u = userSetup(p, "uniform");
    struct Band : ob::GoalRegion {
      using ob::GoalRegion::GoalRegion;
      double distanceGoal(const ob::State* s) const override {
        return std::abs(s->as<ob::RealVectorStateSpace::StateType>()->values[0] - 3.0);
      }
    };
    auto band = std::make_shared<Band>(u.ss->getSpaceInformation());
    band->setThreshold(0.5);
    u.ss->setGoal(band);
    u.planner->setIterationLimit(100);
    EXPECT_EQ(u.planner->solve(ob::timedPlannerTerminationCondition(1.0)),
              ob::PlannerStatus::INVALID_GOAL);
    u.planner->setGoalCenter(p.goal.center);
    u.planner->clear();
    u.planner->setIterationLimit(20000);
    u.planner->setSeed(1);
    EXPECT_EQ(u.planner->solve(ob::timedPlannerTerminationCondition(60.0)),
              ob::PlannerStatus::EXACT_SOLUTION);
  }
  {  // the start inside the obstacle
    Problem q = p;
    q.start = Eigen::Vector2d(0.0, 1.5);
    UserSetup u = userSetup(q, "uniform");
    EXPECT_EQ(u.planner->solve(ob::timedPlannerTerminationCondition(1.0)),
              ob::PlannerStatus::INVALID_START);
  }
}

}  // namespace
}  // namespace tie
