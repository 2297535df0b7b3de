#include "tie/ompl/time_informed_sst.hpp"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>

#include "tie/engine/input_error.hpp"
#include "tie/planners/plan_setup.hpp"

namespace ob = ::ompl::base;
namespace oc = ::ompl::control;

// OMPL's logging macros name `ompl::msg` unqualified, which inside tie::ompl would mean this
// namespace: they are expanded here, at global scope.
namespace {
void omplError(const std::string& planner, const std::string& what) {
  OMPL_ERROR("%s: %s", planner.c_str(), what.c_str());
}
void omplWarn(const std::string& planner, const std::string& what) {
  OMPL_WARN("%s: %s", planner.c_str(), what.c_str());
}
}  // namespace

namespace tie::ompl {
namespace {

using RealState = ob::RealVectorStateSpace::StateType;
using RealControl = oc::RealVectorControlSpace::ControlType;

struct StateDeleter {
  const ob::SpaceInformation* si;
  void operator()(ob::State* s) const { si->freeState(s); }
};
using StatePtr = std::unique_ptr<ob::State, StateDeleter>;

struct ControlDeleter {
  const oc::SpaceInformation* si;
  void operator()(oc::Control* c) const { si->freeControl(c); }
};
using ControlPtr = std::unique_ptr<oc::Control, ControlDeleter>;

// OMPL's logs parse "inf" as a missing value; finite values keep every digit.
std::string realString(double v) {
  if (!std::isfinite(v)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The user's ompl::base::StateValidityChecker as the planner's tie::StateValidityChecker. Each
// thread writes the model coordinates into its own OMPL state (a time coordinate stays 0). OMPL
// checkers are not required to be thread-safe (FCL-based ones often share collision objects), so
// calls are serialised unless the user says otherwise.
class OmplValidity final : public StateValidityChecker {
 public:
  OmplValidity(ob::SpaceInformationPtr si, int n, bool thread_safe)
      : si_(std::move(si)), n_(n), thread_safe_(thread_safe), scratch_(zeroState(si_)) {}

  bool isValid(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    ob::State* s = scratch_.local().get();
    std::copy_n(x.data(), n_, s->as<RealState>()->values);
    if (thread_safe_) return si_->isValid(s);
    const std::lock_guard<std::mutex> lock(mutex_);
    return si_->isValid(s);
  }

 private:
  static ob::ScopedState<> zeroState(const ob::SpaceInformationPtr& si) {
    ob::ScopedState<> s(si->getStateSpace());
    for (unsigned i = 0; i < si->getStateDimension(); ++i) s[i] = 0.0;
    return s;
  }

  ob::SpaceInformationPtr si_;
  int n_;
  bool thread_safe_;
  mutable tbb::enumerable_thread_specific<ob::ScopedState<>> scratch_;
  mutable std::mutex mutex_;
};

}  // namespace

struct TimeInformedSST::Impl {
  TimeInformedSST& self;
  const oc::SpaceInformation* siC;

  // Configuration.
  struct Model {
    Eigen::MatrixXd A, B;
    Eigen::VectorXd c;
  };
  std::optional<Model> model;
  std::optional<Eigen::VectorXd> goal_center;
  std::optional<std::uint64_t> fixed_seed;
  std::uint64_t iteration_limit = 0;
  bool thread_safe = false;
  PlannerParams planner_params;  // step and durations are overwritten from the SpaceInformation
  TieParams tie_params;
  std::string strategy_name = "tie";
  StrategyOptions strategy_options;
  int batch = 1, threads = 1;
  ::ompl::RNG rng;  // per-run seeds when none is fixed

  // What every run is assembled by. It keeps the reachability library across runs while the
  // model, start, goal and library parameters stay the same (Benchmark's repeated runs pay once).
  std::optional<PlanSetup> setup;
  std::shared_ptr<const ReachLibrary> library;  // the "tie" strategy's, once built

  // The current run (its planner lives in `setup`).
  struct Run {
    std::uint64_t seed = 0;
    PlanResult result;
    bool objective_satisfied = false;
    double reported_cost = kNoSolution;        // best exact-or-not solution added to the pdef
    double reported_difference = kNoSolution;  // best approximate one (no solution yet)
  };
  std::unique_ptr<Run> run;
  const ob::PlannerTerminationCondition* ptc = nullptr;  // of the solve() in progress

  // Progress, read by ompl::tools::Benchmark's collector thread while solve() runs.
  std::atomic<double> best{kNoSolution};
  std::atomic<double> fallback_ratio{0.0};
  std::atomic<std::uint64_t> vertices{0};

  // States and controls getPlannerData handed out (they must outlive the PlannerData).
  mutable std::vector<StatePtr> data_states;
  mutable std::vector<ControlPtr> data_controls;

  Impl(TimeInformedSST& s, const oc::SpaceInformationPtr& si) : self(s), siC(si.get()) {}

  const std::string& name() const { return self.getName(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw ::ompl::Exception(name() + ": " + what);
  }
  int modelDimension() const { return static_cast<int>(model->A.rows()); }
  bool hasTimeCoordinate() const {
    return static_cast<int>(siC->getStateDimension()) == modelDimension() + 1;
  }

  StatePtr allocState() const { return StatePtr(siC->allocState(), StateDeleter{siC}); }
  ControlPtr allocControl() const { return ControlPtr(siC->allocControl(), ControlDeleter{siC}); }
  void writeState(const Eigen::Ref<const Eigen::VectorXd>& x, double t, ob::State* s) const {
    double* v = s->as<RealState>()->values;
    std::copy_n(x.data(), x.size(), v);
    if (hasTimeCoordinate()) v[x.size()] = t;
  }
  Eigen::VectorXd readState(const ob::State* s) const {
    return Eigen::Map<const Eigen::VectorXd>(s->as<RealState>()->values, modelDimension());
  }
  void writeControl(const Eigen::Ref<const Eigen::VectorXd>& u, oc::Control* c) const {
    std::copy_n(u.data(), u.size(), c->as<RealControl>()->values);
  }

  // The parts of the tie problem that come from the spaces and the model; throws ompl::Exception.
  Problem problemFromSpaces() const {
    if (!model) fail("no linear model: call setLinearModel(A, B, c)");
    const Model& md = *model;
    const int n = static_cast<int>(md.A.rows());
    if (n < 1 || md.A.cols() != n) fail("A must be square");
    if (md.B.rows() != n || md.B.cols() < 1) fail("B must have as many rows as A");
    if (md.c.size() != n) fail("c must have as many entries as A has rows");
    if (n > kMaxDimension) fail("at most " + std::to_string(kMaxDimension) + " model states");
    const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(siC->getStateSpace().get());
    if (!space) fail("the state space must be a RealVectorStateSpace");
    const int dim = static_cast<int>(space->getDimension());
    if (dim != n && dim != n + 1)
      fail("the state space has dimension " + std::to_string(dim) + "; the model has " +
           std::to_string(n) + " states (n, or n + 1 with a time coordinate)");
    const auto* cspace =
        dynamic_cast<const oc::RealVectorControlSpace*>(siC->getControlSpace().get());
    if (!cspace) fail("the control space must be a RealVectorControlSpace");
    const int m = static_cast<int>(md.B.cols());
    if (static_cast<int>(cspace->getDimension()) != m)
      fail("the control space has dimension " + std::to_string(cspace->getDimension()) +
           "; B has " + std::to_string(m) + " columns");

    Problem p;
    p.name = "ompl";
    p.description = "an OMPL control problem planned by " + name();
    p.system.A = md.A;
    p.system.B = md.B;
    p.system.c = md.c;
    const ob::RealVectorBounds& sb = space->getBounds();
    p.state_bounds.lower.resize(n);
    p.state_bounds.upper.resize(n);
    for (int i = 0; i < n; ++i) {
      p.state_bounds.lower[i] = sb.low[i];
      p.state_bounds.upper[i] = sb.high[i];
      if (!std::isfinite(sb.low[i]) || !std::isfinite(sb.high[i]) || !(sb.low[i] < sb.high[i]))
        fail("state bounds must be finite with low < high (coordinate " + std::to_string(i) + ")");
    }
    const ob::RealVectorBounds& cb = cspace->getBounds();
    Eigen::VectorXd lo(m), hi(m);
    for (int i = 0; i < m; ++i) {
      lo[i] = cb.low[i];
      hi[i] = cb.high[i];
      if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || !(lo[i] <= hi[i]))
        fail("control bounds must be finite with low <= high (control " + std::to_string(i) + ")");
    }
    p.system.controls = ControlSet::makeBox(lo, hi);
    p.planner = planner_params;
    p.planner.step = siC->getPropagationStepSize();
    p.planner.min_steps = static_cast<int>(siC->getMinControlDuration());
    p.planner.max_steps = static_cast<int>(siC->getMaxControlDuration());
    if (!(p.planner.step > 0.0)) fail("the propagation step size must be > 0");
    if (p.planner.min_steps < 1 || p.planner.max_steps < p.planner.min_steps)
      fail("control durations must satisfy 1 <= min <= max steps");
    p.tie = tie_params;
    return p;
  }

  // Start and goal from the problem definition; a status other than UNKNOWN is a failure.
  // `log`: report failures (solve() does; setup()'s early attempt stays quiet).
  ob::PlannerStatus addQuery(Problem& p, bool log) const {
    const ob::ProblemDefinitionPtr& pdef = self.getProblemDefinition();
    if (!pdef || pdef->getStartStateCount() == 0) {
      if (log) omplError(name(), "no start state");
      return ob::PlannerStatus::INVALID_START;
    }
    if (log && pdef->getStartStateCount() > 1)
      omplWarn(name(), std::to_string(pdef->getStartStateCount()) +
                           " start states; planning from the first");
    p.start = readState(pdef->getStartState(0));
    const auto* region = dynamic_cast<const ob::GoalRegion*>(pdef->getGoal().get());
    if (!region) {
      if (log) omplError(name(), "the goal must be an ompl::base::GoalRegion");
      return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    }
    if (goal_center) {
      if (goal_center->size() != p.dimension()) fail("the goal centre must have n coordinates");
      p.goal.center = *goal_center;
    } else if (const auto* gs = dynamic_cast<const ob::GoalState*>(region); gs && gs->getState()) {
      p.goal.center = readState(gs->getState());
    } else {
      if (log)
        omplError(name(), "the goal is not a GoalState: give its centre with setGoalCenter()");
      return ob::PlannerStatus::INVALID_GOAL;
    }
    p.goal.radius = region->getThreshold();
    return ob::PlannerStatus::UNKNOWN;
  }

  // The plan setup for `p` (kept from the previous run where it can be); builds the library
  // when the strategy needs one (ompl::Exception if that fails).
  PlanSetup& assemble(Problem p) {
    if (!setup) {
      setup.emplace(std::move(p));
    } else {
      setup->setProblem(std::move(p));
    }
    setup->setStrategy(strategy_name, strategy_options);
    if (setup->strategyInfo().uses_library) {
      try {
        library = setup->library();
      } catch (const std::exception& e) {
        fail(std::string("cannot build the reachability library: ") + e.what());
      }
    }
    return *setup;
  }

  // Starts a run; a status other than UNKNOWN is a failure.
  ob::PlannerStatus startRun() {
    auto r = std::make_unique<Run>();
    Problem problem = problemFromSpaces();
    if (const auto status = addQuery(problem, true); status != ob::PlannerStatus::UNKNOWN)
      return status;
    PlanSetup& ps = assemble(std::move(problem));
    ps.setValidityChecker(
        std::make_shared<OmplValidity>(self.getSpaceInformation(), modelDimension(), thread_safe));
    SstSettings& settings = ps.settings();
    settings.batch = batch;
    settings.threads = threads;
    // 31 random bits are plenty for a seed, and fit every log's INTEGER column.
    r->seed = fixed_seed ? *fixed_seed
                         : std::uint64_t(rng.uniformInt(0, std::numeric_limits<int>::max()));
    settings.seed = r->seed;
    settings.iterations.reset();
    if (iteration_limit > 0) settings.iterations = iteration_limit;
    Run* raw = r.get();
    settings.stop = [this, raw] { return raw->objective_satisfied || (ptc && (*ptc)()); };
    try {
      ps.setup();
    } catch (const InputError& e) {  // the start state is invalid
      omplError(name(), e.what());
      return ob::PlannerStatus::INVALID_START;
    }
    ps.planner().onImprovement([this, raw](const PlanResult& result) { improved(*raw, result); });
    ps.planner().onRound([this, raw](std::uint64_t, double, double) { publish(*raw); });
    run = std::move(r);
    return ob::PlannerStatus::UNKNOWN;
  }

  void publish(const Run&) {
    ExplorationStrategy& strategy = setup->strategy();
    const double calls = double(strategy.samplerCalls());
    fallback_ratio.store(calls > 0 ? double(strategy.fallbacks()) / calls : 0.0,
                         std::memory_order_relaxed);
    vertices.store(setup->planner().tree().size(), std::memory_order_relaxed);
  }

  // The states at the ends of the plan's controls (the start first), time = cost-to-come.
  std::vector<StatePtr> segmentStates(const PlanResult& result) const {
    std::vector<StatePtr> out;
    std::size_t k = 0;
    double t = 0.0;
    auto push = [&] {
      out.push_back(allocState());
      writeState(result.states[k], t, out.back().get());
    };
    push();
    for (const auto& c : result.controls) {
      k += std::size_t(c.steps);
      t += c.steps * result.step;
      push();
    }
    return out;
  }

  void improved(Run& r, const PlanResult& result) {
    r.result = result;
    best.store(result.cost, std::memory_order_relaxed);
    const ob::ProblemDefinitionPtr& pdef = self.getProblemDefinition();
    if (const auto& callback = pdef->getIntermediateSolutionCallback()) {
      // From the end back to the start, as OMPL's SST reports its solutions.
      const std::vector<StatePtr> states = segmentStates(result);
      std::vector<const ob::State*> view;
      for (auto it = states.rbegin(); it != states.rend(); ++it) view.push_back(it->get());
      callback(&self, view, ob::Cost(result.cost));
    }
    if (pdef->hasOptimizationObjective() &&
        pdef->getOptimizationObjective()->isSatisfied(ob::Cost(result.cost)))
      r.objective_satisfied = true;
  }

  std::shared_ptr<oc::PathControl> pathOf(const PlanResult& result) const {
    auto path = std::make_shared<oc::PathControl>(self.getSpaceInformation());
    const std::vector<StatePtr> states = segmentStates(result);
    const ControlPtr u = allocControl();
    for (std::size_t i = 0; i < result.controls.size(); ++i) {
      writeControl(result.controls[i].u, u.get());
      path->append(states[i].get(), u.get(), result.controls[i].steps * result.step);
    }
    path->append(states.back().get());
    return path;
  }

  // The tree path to vertex v as a plan (states at every step, re-simulated like the planner's).
  PlanResult planTo(VertexId v) const {
    const SearchTree& tree = setup->planner().tree();
    const Problem& problem = setup->problem();
    std::vector<VertexId> chain;
    for (VertexId u = v; tree.parent(u) != kNoVertex; u = tree.parent(u)) chain.push_back(u);
    PlanResult plan;
    plan.step = problem.planner.step;
    plan.states.push_back(problem.start);
    const LinearPropagator propagator(problem.system, plan.step);
    Eigen::VectorXd a = problem.start, b(a.size());
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      plan.controls.push_back({tree.control(*it), tree.steps(*it)});
      for (int s = 0; s < tree.steps(*it); ++s) {
        propagator.step(a, tree.control(*it), b);
        std::swap(a, b);
        plan.states.push_back(a);
      }
    }
    plan.cost = tree.cost(v);
    return plan;
  }

  void addSolution(const PlanResult& plan, bool approximate, double difference) const {
    const ob::ProblemDefinitionPtr& pdef = self.getProblemDefinition();
    ob::PlannerSolution solution(pathOf(plan));
    solution.setPlannerName(name());
    if (approximate) solution.setApproximate(difference);
    if (pdef->hasOptimizationObjective()) {
      const auto& objective = pdef->getOptimizationObjective();
      solution.setOptimized(objective, ob::Cost(plan.cost),
                            !approximate && objective->isSatisfied(ob::Cost(plan.cost)));
    }
    pdef->addSolutionPath(solution);
  }

  ob::PlannerStatus report(Run& r) {
    const ob::ProblemDefinitionPtr& pdef = self.getProblemDefinition();
    const ob::Goal* goal = pdef->getGoal().get();
    if (r.result.solved) {
      const StatePtr end = allocState();
      writeState(r.result.states.back(), r.result.cost, end.get());
      double difference = 0.0;
      const bool exact = goal->isSatisfied(end.get(), &difference);
      if (!exact) omplWarn(name(), "the path ends in the goal ball but the goal region rejects it");
      if (r.result.cost < r.reported_cost || pdef->getSolutionCount() == 0) {
        addSolution(r.result, !exact, difference);
        r.reported_cost = r.result.cost;
      }
      return {true, !exact};
    }
    // No solution yet: the tree vertex nearest the goal, as OMPL's SST reports.
    const SearchTree& tree = setup->planner().tree();
    const auto* region = dynamic_cast<const ob::GoalRegion*>(goal);  // checked by startRun
    const StatePtr s = allocState();
    VertexId nearest = kNoVertex;
    double nearest_distance = kNoSolution;
    for (VertexId v = 1; v < tree.capacity(); ++v) {
      if (!tree.alive(v)) continue;
      writeState(tree.state(v), tree.cost(v), s.get());
      const double d = region->distanceGoal(s.get());
      if (d < nearest_distance) nearest_distance = d, nearest = v;
    }
    if (nearest == kNoVertex) return ob::PlannerStatus::TIMEOUT;
    if (nearest_distance < r.reported_difference || pdef->getSolutionCount() == 0) {
      addSolution(planTo(nearest), true, nearest_distance);
      r.reported_difference = nearest_distance;
    }
    return {true, true};
  }
};

TimeInformedSST::TimeInformedSST(const oc::SpaceInformationPtr& si)
    : ob::Planner(si, "TimeInformedSST"), impl_(std::make_unique<Impl>(*this, si)) {
  specs_.recognizedGoal = ob::GOAL_REGION;
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  specs_.directed = true;
  specs_.multithreaded = true;
  specs_.canReportIntermediateSolutions = true;

  declareParam<double>("selection_radius", this, &TimeInformedSST::setSelectionRadius,
                       &TimeInformedSST::getSelectionRadius, "0.:.1:100");
  declareParam<double>("pruning_radius", this, &TimeInformedSST::setPruningRadius,
                       &TimeInformedSST::getPruningRadius, "0.:.1:100");
  declareParam<double>("goal_bias", this, &TimeInformedSST::setGoalBias,
                       &TimeInformedSST::getGoalBias, "0.:.05:1.");
  // The strategy and its options, with their values from the registry.
  std::string names;
  for (const std::string& n : strategyNames()) names += (names.empty() ? "" : ",") + n;
  declareParam<std::string>("strategy", this, &TimeInformedSST::setStrategy,
                            &TimeInformedSST::getStrategy, names);
  for (const StrategyOption& option : strategyOptionTable()) {
    const std::string key(option.key);
    std::string values;
    for (const std::string_view v : option.values)
      values += (values.empty() ? "" : ",") + std::string(v);
    params_.declareParam<std::string>(
        key, [this, key](const std::string& v) { setStrategyOption(key, v); },
        [this, key] { return getStrategyOption(key); });
    params_[key].setRangeSuggestion(values);
  }
  declareParam<int>("n_s", this, &TimeInformedSST::setNs, &TimeInformedSST::getNs, "1:1:1000");
  declareParam<double>("delta", this, &TimeInformedSST::setDelta, &TimeInformedSST::getDelta,
                       "0.:.01:10.");
  declareParam<int>("directions", this, &TimeInformedSST::setDirections,
                    &TimeInformedSST::getDirections, "0:1:64");
  declareParam<double>("horizon", this, &TimeInformedSST::setHorizon, &TimeInformedSST::getHorizon,
                       "0.:1.:1000.");
  declareParam<int>("batch", this, &TimeInformedSST::setBatch, &TimeInformedSST::getBatch,
                    "1:1:65536");
  declareParam<int>("threads", this, &TimeInformedSST::setThreads, &TimeInformedSST::getThreads,
                    "1:1:256");

  // Benchmark's collector thread calls these while solve() runs: atomics only.
  Impl* im = impl_.get();
  addPlannerProgressProperty("best cost REAL", [im] { return realString(im->best.load()); });
  addPlannerProgressProperty("fallback ratio REAL",
                             [im] { return realString(im->fallback_ratio.load()); });
  addPlannerProgressProperty("vertices INTEGER",
                             [im] { return std::to_string(im->vertices.load()); });
}

TimeInformedSST::TimeInformedSST(const oc::SpaceInformationPtr& si, Eigen::MatrixXd A,
                                 Eigen::MatrixXd B, Eigen::VectorXd c)
    : TimeInformedSST(si) {
  setLinearModel(std::move(A), std::move(B), std::move(c));
}

TimeInformedSST::~TimeInformedSST() = default;

void TimeInformedSST::setLinearModel(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::VectorXd c) {
  impl_->model = Impl::Model{std::move(A), std::move(B), std::move(c)};
}
void TimeInformedSST::setGoalCenter(Eigen::VectorXd center) {
  impl_->goal_center = std::move(center);
}
void TimeInformedSST::setSeed(std::uint64_t seed) {
  impl_->fixed_seed = seed;
}
void TimeInformedSST::clearSeed() {
  impl_->fixed_seed.reset();
}
void TimeInformedSST::setIterationLimit(std::uint64_t iterations) {
  impl_->iteration_limit = iterations;
}
void TimeInformedSST::setValidityCheckerThreadSafe(bool thread_safe) {
  impl_->thread_safe = thread_safe;
}

namespace {
void require(bool ok, const std::string& planner, const std::string& what) {
  if (!ok) throw ::ompl::Exception(planner + ": " + what);
}
}  // namespace

void TimeInformedSST::setSelectionRadius(double radius) {
  require(radius >= 0.0, getName(), "selection_radius must be >= 0");
  impl_->planner_params.selection_radius = radius;
}
double TimeInformedSST::getSelectionRadius() const {
  return impl_->planner_params.selection_radius;
}
void TimeInformedSST::setPruningRadius(double radius) {
  require(radius >= 0.0, getName(), "pruning_radius must be >= 0");
  impl_->planner_params.pruning_radius = radius;
}
double TimeInformedSST::getPruningRadius() const {
  return impl_->planner_params.pruning_radius;
}
void TimeInformedSST::setGoalBias(double bias) {
  require(bias >= 0.0 && bias <= 1.0, getName(), "goal_bias must be in [0, 1]");
  impl_->planner_params.goal_bias = bias;
}
double TimeInformedSST::getGoalBias() const {
  return impl_->planner_params.goal_bias;
}
void TimeInformedSST::setStrategy(std::string name) {
  try {
    findStrategy(name);
  } catch (const InputError& e) {
    require(false, getName(), e.what());
  }
  impl_->strategy_name = std::move(name);
}
std::string TimeInformedSST::getStrategy() const {
  return impl_->strategy_name;
}
void TimeInformedSST::setStrategyOption(const std::string& key, const std::string& value) {
  try {
    const StrategyOption& option = findStrategyOption(key);
    option.set(impl_->strategy_options, option.parse(value));
  } catch (const InputError& e) {
    require(false, getName(), e.what());
  }
}
std::string TimeInformedSST::getStrategyOption(const std::string& key) const {
  try {
    return std::string(findStrategyOption(key).format(impl_->strategy_options));
  } catch (const InputError& e) {
    require(false, getName(), e.what());
  }
  return {};
}
void TimeInformedSST::setNs(int n_s) {
  require(n_s >= 1, getName(), "n_s must be >= 1");
  impl_->tie_params.n_s = n_s;
}
int TimeInformedSST::getNs() const {
  return impl_->tie_params.n_s;
}
void TimeInformedSST::setDelta(double delta) {
  require(delta > 0.0, getName(), "delta must be > 0");
  impl_->tie_params.delta = delta;
}
double TimeInformedSST::getDelta() const {
  return impl_->tie_params.delta;
}
void TimeInformedSST::setDirections(int directions) {
  require(directions >= 0, getName(), "directions must be >= 0");
  impl_->tie_params.directions = directions;
}
int TimeInformedSST::getDirections() const {
  return impl_->tie_params.directions;
}
void TimeInformedSST::setHorizon(double horizon) {
  require(horizon > 0.0, getName(), "horizon must be > 0");
  impl_->tie_params.horizon = horizon;
}
double TimeInformedSST::getHorizon() const {
  return impl_->tie_params.horizon;
}
void TimeInformedSST::setBatch(int batch) {
  require(batch >= 1, getName(), "batch must be >= 1");
  impl_->batch = batch;
}
int TimeInformedSST::getBatch() const {
  return impl_->batch;
}
void TimeInformedSST::setThreads(int threads) {
  require(threads >= 1, getName(), "threads must be >= 1");
  impl_->threads = threads;
}
int TimeInformedSST::getThreads() const {
  return impl_->threads;
}

void TimeInformedSST::setup() {
  ob::Planner::setup();
  Problem p = impl_->problemFromSpaces();  // configuration errors surface here, as in OMPL
  // Build the library now when the query is known, so that solve()'s budget is spent planning
  // (tie plan builds it before its clock starts, too).
  // A run in progress keeps its setup (setup() may be called again between solve() calls).
  if (!impl_->run && pdef_ && pdef_->getGoal() &&
      impl_->addQuery(p, false) == ob::PlannerStatus::UNKNOWN)
    impl_->assemble(std::move(p));
}

ob::PlannerStatus TimeInformedSST::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  if (!impl_->run) {
    if (const auto status = impl_->startRun(); status != ob::PlannerStatus::UNKNOWN) return status;
  }
  Impl::Run& r = *impl_->run;
  impl_->ptc = &ptc;
  struct Reset {
    const ob::PlannerTerminationCondition*& p;
    ~Reset() { p = nullptr; }
  } reset{impl_->ptc};
  r.result = impl_->setup->solve();
  impl_->publish(r);
  return impl_->report(r);
}

void TimeInformedSST::clear() {
  ob::Planner::clear();
  if (impl_->setup) impl_->setup->clear();  // the planner first: its callbacks point into the run
  impl_->run.reset();
  impl_->data_states.clear();
  impl_->data_controls.clear();
  impl_->best.store(kNoSolution);
  impl_->fallback_ratio.store(0.0);
  impl_->vertices.store(0);
}

void TimeInformedSST::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (!impl_->run) return;
  const Impl::Run& r = *impl_->run;
  const BatchSST& sst = impl_->setup->planner();
  const SearchTree& tree = sst.tree();
  const ob::Goal* goal = pdef_ ? pdef_->getGoal().get() : nullptr;
  std::vector<unsigned> index(std::size_t(tree.capacity()), ob::PlannerData::INVALID_INDEX);
  for (VertexId v = 0; v < tree.capacity(); ++v) {
    if (!tree.alive(v)) continue;
    impl_->data_states.push_back(impl_->allocState());
    ob::State* s = impl_->data_states.back().get();
    impl_->writeState(tree.state(v), tree.cost(v), s);
    const ob::PlannerDataVertex vertex(s);
    if (v == 0) {
      index[v] = data.addStartVertex(vertex);
    } else if (goal && goal->isSatisfied(s)) {
      index[v] = data.addGoalVertex(vertex);
    } else {
      index[v] = data.addVertex(vertex);
    }
  }
  const double step = impl_->setup->problem().planner.step;
  for (VertexId v = 1; v < tree.capacity(); ++v) {
    if (!tree.alive(v)) continue;
    const unsigned from = index[tree.parent(v)], to = index[v];
    if (data.hasControls()) {
      impl_->data_controls.push_back(impl_->allocControl());
      impl_->writeControl(tree.control(v), impl_->data_controls.back().get());
      data.addEdge(
          from, to,
          oc::PlannerDataEdgeControl(impl_->data_controls.back().get(), tree.steps(v) * step));
    } else {
      data.addEdge(from, to);
    }
  }
  // Extra per-run columns of a Benchmark log.
  const PlanStats stats = sst.stats();
  data.properties["iterations INTEGER"] = std::to_string(stats.iterations);
  data.properties["candidates INTEGER"] = std::to_string(stats.candidates);
  data.properties["rejected by inclusion INTEGER"] = std::to_string(stats.rejected_by_inclusion);
  data.properties["sampler calls INTEGER"] = std::to_string(stats.sampler_calls);
  data.properties["fallbacks INTEGER"] = std::to_string(stats.fallbacks);
  data.properties["witnesses INTEGER"] = std::to_string(stats.witnesses);
  data.properties["seed INTEGER"] = std::to_string(r.seed);
}

double TimeInformedSST::bestCost() const {
  return impl_->best.load();
}
PlanResult TimeInformedSST::lastResult() const {
  if (!impl_->run) return {};
  PlanResult result = impl_->run->result;
  result.stats = impl_->setup->planner().stats();
  return result;
}
std::shared_ptr<const ReachLibrary> TimeInformedSST::library() const {
  return impl_->library;
}
const Problem* TimeInformedSST::problem() const {
  return impl_->run ? &impl_->setup->problem() : nullptr;
}

std::shared_ptr<TimeInformedSST> makeTimeInformedSST(const oc::SpaceInformationPtr& si,
                                                     const Problem& problem,
                                                     const std::string& strategy) {
  if (problem.system.controls.kind != ControlSet::Kind::box)
    throw ::ompl::Exception("makeTimeInformedSST: the control set must be a box");
  auto planner =
      std::make_shared<TimeInformedSST>(si, problem.system.A, problem.system.B, problem.system.c);
  planner->setGoalCenter(problem.goal.center);
  planner->setSelectionRadius(problem.planner.selection_radius);
  planner->setPruningRadius(problem.planner.pruning_radius);
  planner->setGoalBias(problem.planner.goal_bias);
  planner->setNs(problem.tie.n_s);
  planner->setDelta(problem.tie.delta);
  planner->setDirections(problem.tie.directions);
  planner->setHorizon(problem.tie.horizon);
  planner->setStrategy(strategy);
  return planner;
}

}  // namespace tie::ompl
