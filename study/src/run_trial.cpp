#include "tie/study/run_trial.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <sstream>

#include "tie/engine/input_error.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/kernels/isa.hpp"
#include "tie/ompl/ompl_problem.hpp"
#include "tie/ompl/time_informed_state_sampler.hpp"
#include "tie/planners/plan_setup.hpp"
#include "tie/planners/problem_preflight.hpp"
#include "tie/planners/problem_validity_checker.hpp"
#include "tie/study/sha256.hpp"
#include "tie/study/study_problems.hpp"

namespace tie::study {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;

// Records a snapshot at each of the budget's record points (Budget::recordPoints), measured in
// seconds (time budgets) or iterations. A snapshot's time is the point itself for time budgets
// (the grid every trial shares) and the trial's seconds so far for iteration budgets.
class SnapshotRecorder {
 public:
  explicit SnapshotRecorder(const Budget& budget)
      : points_(budget.recordPoints()), by_time_(budget.seconds.has_value()) {}
  // Called with the progress so far (seconds on the study's clock, and iterations); `make` builds
  // the snapshot of now (only when one is due).
  template <class Make>
  void observe(double seconds, std::uint64_t iterations, Make&& make) {
    const double x = by_time_ ? seconds : double(iterations);
    while (next_ < points_.size() && x >= points_[next_]) push(make(), seconds);
  }
  // The run has ended: the remaining points all see the final counters.
  void finish(const Snapshot& final, double seconds) {
    while (next_ < points_.size()) push(final, seconds);
  }
  std::vector<Snapshot> take() { return std::move(snapshots_); }

 private:
  void push(Snapshot s, double seconds) {
    s.time = by_time_ ? points_[next_] : seconds;
    snapshots_.push_back(s);
    ++next_;
  }
  std::vector<double> points_;
  bool by_time_;
  std::size_t next_ = 0;
  std::vector<Snapshot> snapshots_;
};

Snapshot snapshotOf(const PlanStats& s, double best) {
  Snapshot out;
  out.best_cost = best;
  out.iterations = s.iterations;
  out.vertices = s.vertices;
  out.candidates = s.candidates;
  out.rejected_by_inclusion = s.rejected_by_inclusion;
  out.sampler_calls = s.counter("sampler_calls");
  out.fallbacks = s.counter("fallbacks");
  return out;
}

std::string str(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

void commonSettings(const PlannerParams& p, TrialRecord& r) {
  r.settings = {{"selection_radius", str(p.selection_radius)},
                {"pruning_radius", str(p.pruning_radius)},
                {"goal_bias", str(p.goal_bias)},
                {"step", str(p.step)},
                {"min_steps", std::to_string(p.min_steps)},
                {"max_steps", std::to_string(p.max_steps)}};
}

void reachSettings(const TieParams& t, TrialRecord& r) {
  r.settings.emplace_back("n_s", std::to_string(t.n_s));
  r.settings.emplace_back("delta", str(t.delta));
  r.settings.emplace_back("directions", std::to_string(t.directions));
}

using Wall = std::chrono::steady_clock;

double secondsSince(Wall::time_point start) {
  return std::chrono::duration<double>(Wall::now() - start).count();
}

// Our SST through PlanSetup; the library (if the strategy needs one) is built before the budget
// starts, timed on its own (library_seconds) and counted in the trial's setup time, not in its
// budget.
void runOurs(const Problem& p, const PlanConfig& config, const TrialSpec& spec,
             const TrialSettings& settings, TrialRecord& r, const std::function<void()>& set_up) {
  const PlannerConfig& c = spec.planner;
  PlanSetup setup(p, config);
  setup.setStrategy(c.base, c.options);
  SstSettings& s = setup.settings();
  s.batch = c.batch.value_or(1);
  s.threads = c.threads.value_or(1);
  s.seed = spec.seed;
  s.time_limit = settings.budget.seconds;
  s.iterations = settings.budget.iterations;
  s.clock = settings.clock;
  r.settings.emplace_back("strategy", c.base);
  r.settings.emplace_back("batch", std::to_string(s.batch));
  r.settings.emplace_back("threads", std::to_string(s.threads));
  for (const StrategyOption& o : setup.strategyInfo().options)
    r.settings.emplace_back(o.key, c.options.value(o));
  if (setup.strategyInfo().uses_library) {
    // setup() checks the problem before it builds the library: so does this, in the same order.
    checkProblemUpFront(p, ProblemValidityChecker(p), setup.reachOptions());
    const auto start = Wall::now();
    setup.library();  // kept by setup() below: the inputs are the same
    r.library_seconds = secondsSince(start);
  }
  setup.setup();
  set_up();
  BatchSST& sst = setup.planner();
  SnapshotRecorder recorder(settings.budget);
  sst.onRound([&](std::uint64_t iterations, double t, double best) {
    r.planning_seconds = t;
    recorder.observe(t, iterations, [&] { return snapshotOf(sst.stats(), best); });
  });
  const PlanResult result = setup.solve();
  r.final = snapshotOf(result.stats, result.cost);
  r.final.time = settings.budget.seconds.value_or(r.planning_seconds);
  recorder.finish(r.final, r.planning_seconds);
  r.snapshots = recorder.take();
  r.improvements = result.progress;
  r.solved = result.solved;
  r.best_cost = result.solved ? result.cost : kNoSolution;
  r.first_solution = result.progress.empty() ? kNoSolution : result.progress.front().first;
  r.counters = result.stats.counters;
}

// OMPL's control::SST with read access to what a study records. OMPL 1.5.2's SST does not call
// the problem definition's intermediate-solution callback (later versions do), so the best cost
// is read from its own record of the last exact solution.
class ObservedSst : public oc::SST {
 public:
  using oc::SST::SST;
  std::uint64_t vertexCount() const { return nn_ ? nn_->size() : 0; }
  double bestCost() const {
    const double c = prevSolutionCost_.value();
    return !prevSolution_.empty() && std::isfinite(c) ? c : kNoSolution;
  }
};

void runOmpl(const Problem& p, const PlanConfig& config,
             const std::shared_ptr<const ReachLibrary>& library, const TrialSpec& spec,
             const TrialSettings& settings, TrialRecord& r) {
  // OMPL draws every seed from one global generator: seeded before the first OMPL object exists.
  ompl::RNG::setSeed(spec.seed);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto setup = tie::ompl_adapter::makeSimpleSetup(p, config.planner);
  const oc::SpaceInformationPtr& si = setup->getSpaceInformation();
  double best = kNoSolution;
  std::shared_ptr<tie::ompl_adapter::SamplerCounters> counters;
  if (spec.planner.base == "ompl-sst+tie-sampler") {
    counters = std::make_shared<tie::ompl_adapter::SamplerCounters>();
    si->getStateSpace()->setStateSamplerAllocator(tie::ompl_adapter::timeInformedSamplerAllocator(
        library, p.state_bounds, config.tie.n_s, [&best] { return best; }, spec.seed, counters));
  }
  auto sst = std::make_shared<ObservedSst>(si);
  tie::ompl_adapter::configureOmplSst(*sst, config.planner);
  setup->setPlanner(sst);
  setup->setup();

  PlanClock clock(settings.clock);
  std::uint64_t iterations = 0;
  SnapshotRecorder recorder(settings.budget);
  auto snapshot = [&] {
    Snapshot s;
    s.best_cost = best;
    s.iterations = iterations;
    s.vertices = sst->vertexCount();
    if (counters) {
      s.sampler_calls = counters->calls.load();
      s.fallbacks = counters->fallbacks.load();
    }
    return s;
  };
  // SST evaluates the condition once per iteration, in its own thread: the snapshots are taken
  // there, between iterations. An iteration budget counts these evaluations, as BM_OmplSst does.
  const ob::PlannerTerminationCondition ptc([&] {
    const double t = clock.seconds();
    if (const double c = sst->bestCost(); c < best) {
      best = c;
      r.improvements.emplace_back(t, best);
    }
    recorder.observe(t, iterations, snapshot);
    if (settings.budget.seconds && t >= *settings.budget.seconds) return true;
    if (settings.budget.iterations && iterations >= *settings.budget.iterations) return true;
    ++iterations;
    return false;
  });
  sst->solve(ptc);
  r.planning_seconds = clock.seconds();
  if (const double c = sst->bestCost(); c < best) {  // found in the last iteration
    best = c;
    r.improvements.emplace_back(r.planning_seconds, best);
  }
  r.final = snapshot();
  r.final.time = settings.budget.seconds.value_or(r.planning_seconds);
  recorder.finish(r.final, r.planning_seconds);
  r.snapshots = recorder.take();
  r.solved = std::isfinite(best);
  r.best_cost = best;
  r.first_solution = r.improvements.empty() ? kNoSolution : r.improvements.front().first;
  r.settings.emplace_back("strategy", spec.planner.base == "ompl-sst" ? "uniform" : "tie-sampler");
  if (counters)
    r.counters = {{"sampler_calls", counters->calls.load()},
                  {"fallbacks", counters->fallbacks.load()}};
}

}  // namespace

TrialRecord runTrial(const TrialSpec& spec, const TrialSettings& settings) {
  const auto start = Wall::now();
  TrialRecord r;
  r.problem_file = spec.problem_file;
  r.planner = spec.planner.base;
  r.label = spec.planner.label();
  r.planner_config = toJson(spec.planner);
  r.trial = spec.trial;
  r.seed = spec.seed;
  r.time_limit = settings.budget.seconds;
  r.iteration_limit = settings.budget.iterations;
  r.clock = clockName(settings.clock);
  r.isa = std::string(kernels::activeIsa());

  // The record names the bytes the trial ran on: hashed and parsed from one read of the file.
  const std::string text = readProblemText(spec.problem_file);
  r.problem_sha256 = sha256Hex(text);
  if (r.problem_sha256 != spec.problem_sha256)
    throw InputError(spec.problem_file + ": changed since the study was set up (SHA-256 " +
                     r.problem_sha256 + ", the study's is " + spec.problem_sha256 + ")");
  ProblemFile file = parseProblemFile(text, spec.problem_file);
  const Problem& p = file.problem;
  PlanConfig& config = file.config;
  if (p.name != spec.problem)
    throw InputError(spec.problem_file + ": names its problem '" + p.name + "', not '" +
                     spec.problem + "'");
  r.problem = p.name;
  if (spec.planner.n_s) config.tie.n_s = *spec.planner.n_s;
  if (spec.planner.directions) config.tie.directions = *spec.planner.directions;
  commonSettings(config.planner, r);
  if (spec.planner.usesReachLibrary()) reachSettings(config.tie, r);
  if (spec.planner.isOmpl()) {
    // The problem's own check, as our planners' setup() makes it, before the library: OMPL would
    // plan a start inside an obstacle for the whole budget ("There are no valid initial states!").
    const ReachOptions options = ReachOptions::fromParams(config.tie);
    const bool library_needed = spec.planner.usesReachLibrary();
    checkProblemUpFront(p, ProblemValidityChecker(p),
                        library_needed ? std::optional(options) : std::nullopt);
    std::shared_ptr<const ReachLibrary> library;
    if (library_needed) {
      const auto built = Wall::now();
      library = std::make_shared<const ReachLibrary>(ReachLibrary::build(p, options));
      r.library_seconds = secondsSince(built);
    }
    r.setup_seconds = secondsSince(start);
    runOmpl(p, config, library, spec, settings, r);
  } else {
    runOurs(p, config, spec, settings, r, [&] { r.setup_seconds = secondsSince(start); });
  }
  r.wall_seconds = secondsSince(start);
  return r;
}

}  // namespace tie::study
