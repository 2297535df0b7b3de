#include "tie/ompl/time_informed_sst.hpp"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "solution_report.hpp"
#include "space_conversions.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"
#include "tie/engine/limits.hpp"
#include "tie/planners/plan_setup.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace tie::ompl_adapter {
namespace {

// OMPL's logs parse "inf" as a missing value; finite values keep every digit.
std::string realString(double v) {
  if (!std::isfinite(v)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

struct TimeInformedSST::Impl {
  TimeInformedSST& self;
  const oc::SpaceInformation* siC;

  // Configuration.
  ProblemConfig config;
  std::optional<std::uint64_t> fixed_seed;
  std::uint64_t iteration_limit = 0;
  bool thread_safe = false;
  std::string strategy_name = defaultStrategy();
  StrategyOptions strategy_options;
  int batch = 1, threads = 1;
  ompl::RNG rng;  // per-run seeds when none is fixed

  // What every run is assembled by. It keeps the reachability library across runs while the
  // model, start, goal and library parameters stay the same (Benchmark's repeated runs pay once).
  std::optional<PlanSetup> setup;
  std::shared_ptr<const ReachLibrary> library;  // the "tie" strategy's, once built

  // The current run (its planner lives in `setup`).
  struct Run {
    Run(const ob::Planner& planner, const SpaceConversion& s) : spaces(s), solutions(planner, s) {}
    SpaceConversion spaces;  // of the run's problem
    SolutionReport solutions;
    std::uint64_t seed = 0;
    PlanResult result;
    bool objective_satisfied = false;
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

  // space_conversions.hpp's problem readers for this planner's spaces and configuration.
  Problem problemFromSpaces() const {
    return ompl_adapter::problemFromSpaces(*siC, config, name());
  }
  ob::PlannerStatus addQuery(Problem& p, bool log) const {
    return ompl_adapter::addQuery(self.getProblemDefinition(), *siC, config, name(), log, p);
  }

  // The plan setup for `p` (kept from the previous run where it can be); builds the library
  // when the strategy needs one (ompl::Exception if that fails).
  PlanSetup& assemble(Problem p) {
    const PlanConfig plan = planConfigFromSpaces(*siC, config, name());
    if (!setup) {
      setup.emplace(std::move(p), plan);
    } else {
      setup->setProblem(std::move(p));
      setup->setConfig(plan);
    }
    // The options set for this strategy (options of other strategies may be set as well: every
    // option is a declared parameter).
    const StrategyInfo& strategy = findStrategy(strategy_name);
    StrategyOptions own;
    for (const auto& [key, value] : strategy_options.values())
      if (const StrategyOption* option = strategy.option(key)) own.set(*option, value);
    setup->setStrategy(strategy, own);
    if (setup->strategyInfo().uses_library) {
      try {
        library = setup->library();
      } catch (const std::exception& e) {
        throwPlannerError(name(),
                          std::string("cannot build the reachability library: ") + e.what());
      }
    }
    return *setup;
  }

  // Starts a run; a status other than UNKNOWN is a failure.
  ob::PlannerStatus startRun() {
    Problem problem = problemFromSpaces();
    if (const auto status = addQuery(problem, true); status != ob::PlannerStatus::UNKNOWN)
      return status;
    const int n = problem.dimension();
    PlanSetup& ps = assemble(std::move(problem));
    auto r = std::make_unique<Run>(self, SpaceConversion(*siC, n));
    ps.setValidityChecker(
        std::make_shared<OmplValidity>(self.getSpaceInformation(), n, thread_safe));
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
      OMPL_ERROR("%s: %s", name().c_str(), e.what());
      return ob::PlannerStatus::INVALID_START;
    }
    ps.planner().onImprovement([this, raw](const PlanResult& result) { improved(*raw, result); });
    ps.planner().onRound([this](std::uint64_t, double, double) { publish(); });
    run = std::move(r);
    return ob::PlannerStatus::UNKNOWN;
  }

  void publish() {
    PlanStats counters;
    counters.counters = setup->strategy().counters();
    const double calls = double(counters.counter("sampler_calls"));
    fallback_ratio.store(calls > 0 ? double(counters.counter("fallbacks")) / calls : 0.0,
                         std::memory_order_relaxed);
    vertices.store(setup->planner().tree().size(), std::memory_order_relaxed);
  }

  void improved(Run& r, const PlanResult& result) {
    r.result = result;
    best.store(result.cost, std::memory_order_relaxed);
    r.solutions.improved(result);
    const ob::ProblemDefinitionPtr& pdef = self.getProblemDefinition();
    if (pdef->hasOptimizationObjective() &&
        pdef->getOptimizationObjective()->isSatisfied(ob::Cost(result.cost)))
      r.objective_satisfied = true;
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

  // The configuration's parameters by name; the step and durations are the SpaceInformation's.
  for (const ConfigParameter& p : configParameters()) {
    if (p.section == "planner" && p.name != "selection_radius" && p.name != "pruning_radius" &&
        p.name != "goal_bias")
      continue;
    const std::string key(p.name);
    if (p.integer) {
      params_.declareParam<int>(
          key, [this, key](int v) { setPlanParameter(key, v); },
          [this, key] { return int(getPlanParameter(key)); });
    } else {
      params_.declareParam<double>(
          key, [this, key](double v) { setPlanParameter(key, v); },
          [this, key] { return getPlanParameter(key); });
    }
  }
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
  const auto range = [](const IntegerLimit& l) {
    return std::to_string(l.min) + ":1:" + std::to_string(l.max);
  };
  declareParam<int>("batch", this, &TimeInformedSST::setBatch, &TimeInformedSST::getBatch,
                    range(limits::kBatch));
  declareParam<int>("threads", this, &TimeInformedSST::setThreads, &TimeInformedSST::getThreads,
                    range(limits::kThreads));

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
  impl_->config.model = LinearModel{std::move(A), std::move(B), std::move(c)};
}
void TimeInformedSST::setGoalCenter(Eigen::VectorXd center) {
  impl_->config.goal_center = std::move(center);
}
void TimeInformedSST::setGoalIndices(std::vector<int> indices) {
  impl_->config.goal_indices = std::move(indices);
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
  if (!ok) throwPlannerError(planner, what);
}
}  // namespace

void TimeInformedSST::setPlanParameter(const std::string& name, double value) {
  try {
    const ConfigParameter& p = findConfigParameter(name);
    p.checkValue(input::Reporter(getName()), value);
    p.set(impl_->config.plan, value);
  } catch (const InputError& e) {
    throw ompl::Exception(e.what());
  }
}
double TimeInformedSST::getPlanParameter(const std::string& name) const {
  try {
    return findConfigParameter(name).get(impl_->config.plan);
  } catch (const InputError& e) {
    throw ompl::Exception(e.what());
  }
}
void TimeInformedSST::setPlanConfig(const PlanConfig& config) {
  impl_->config.plan = config;
}
const PlanConfig& TimeInformedSST::getPlanConfig() const {
  return impl_->config.plan;
}
void TimeInformedSST::setSelectionRadius(double radius) {
  setPlanParameter("selection_radius", radius);
}
double TimeInformedSST::getSelectionRadius() const {
  return impl_->config.plan.planner.selection_radius;
}
void TimeInformedSST::setPruningRadius(double radius) {
  setPlanParameter("pruning_radius", radius);
}
double TimeInformedSST::getPruningRadius() const {
  return impl_->config.plan.planner.pruning_radius;
}
void TimeInformedSST::setGoalBias(double bias) {
  setPlanParameter("goal_bias", bias);
}
double TimeInformedSST::getGoalBias() const {
  return impl_->config.plan.planner.goal_bias;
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
    impl_->strategy_options.set(findStrategyOption(key), value);
  } catch (const InputError& e) {
    require(false, getName(), e.what());
  }
}
std::string TimeInformedSST::getStrategyOption(const std::string& key) const {
  try {
    return impl_->strategy_options.value(findStrategyOption(key));
  } catch (const InputError& e) {
    require(false, getName(), e.what());
  }
  return {};
}
void TimeInformedSST::setNs(int n_s) {
  setPlanParameter("n_s", n_s);
}
int TimeInformedSST::getNs() const {
  return impl_->config.plan.tie.n_s;
}
void TimeInformedSST::setDelta(double delta) {
  setPlanParameter("delta", delta);
}
double TimeInformedSST::getDelta() const {
  return impl_->config.plan.tie.delta;
}
void TimeInformedSST::setDirections(int directions) {
  setPlanParameter("directions", directions);
}
int TimeInformedSST::getDirections() const {
  return impl_->config.plan.tie.directions;
}
void TimeInformedSST::setHorizon(double horizon) {
  setPlanParameter("horizon", horizon);
}
double TimeInformedSST::getHorizon() const {
  return impl_->config.plan.tie.horizon;
}
void TimeInformedSST::setBatch(int batch) {
  try {
    impl_->batch = int(limits::kBatch.check(batch, getName() + ": batch"));
  } catch (const InputError& e) {
    throw ompl::Exception(e.what());
  }
}
int TimeInformedSST::getBatch() const {
  return impl_->batch;
}
void TimeInformedSST::setThreads(int threads) {
  try {
    impl_->threads = int(limits::kThreads.check(threads, getName() + ": threads"));
  } catch (const InputError& e) {
    throw ompl::Exception(e.what());
  }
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
  impl_->publish();
  return r.solutions.report(r.result, impl_->setup->planner().tree(), impl_->setup->problem(),
                            impl_->setup->config().planner.step);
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
  addTree(sst.tree(), impl_->setup->config().planner.step, pdef_ ? pdef_->getGoal().get() : nullptr,
          r.spaces, data, impl_->data_states, impl_->data_controls);
  // Extra per-run columns of a Benchmark log.
  const PlanStats stats = sst.stats();
  data.properties["iterations INTEGER"] = std::to_string(stats.iterations);
  data.properties["candidates INTEGER"] = std::to_string(stats.candidates);
  data.properties["rejected by inclusion INTEGER"] = std::to_string(stats.rejected_by_inclusion);
  // The strategy's own counters, by their names ("sampler_calls" -> "sampler calls INTEGER").
  for (const auto& [key, value] : stats.counters) {
    std::string column = key;
    std::replace(column.begin(), column.end(), '_', ' ');
    data.properties[column + " INTEGER"] = std::to_string(value);
  }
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
                                                     const PlanConfig& config,
                                                     const std::string& strategy) {
  if (problem.system.controls.kind != ControlSet::Kind::box)
    throw ompl::Exception("makeTimeInformedSST: the control set must be a box");
  auto planner =
      std::make_shared<TimeInformedSST>(si, problem.system.A, problem.system.B, problem.system.c);
  planner->setGoalCenter(problem.goal.center);
  planner->setGoalIndices(problem.goal.indices);
  planner->setPlanConfig(config);
  if (!strategy.empty()) planner->setStrategy(strategy);
  return planner;
}

}  // namespace tie::ompl_adapter
