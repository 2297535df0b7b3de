#include "tie/planners/plan_setup.hpp"

#include <optional>

#include "tie/engine/input_error.hpp"
#include "tie/planners/kernel_library.hpp"
#include "tie/planners/problem_preflight.hpp"
#include "tie/planners/problem_validity_checker.hpp"

namespace tie {
namespace {

bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
}

// Everything ReachLibrary::build(problem, options) reads: a library built from one is valid for
// the other iff they agree here.
bool sameLibraryInputs(const Problem& p, const ReachOptions& po, const Problem& q,
                       const ReachOptions& qo) {
  const ControlSet &a = p.system.controls, &b = q.system.controls;
  const bool controls =
      a.kind == b.kind &&
      (a.kind == ControlSet::Kind::box ? same(a.lower, b.lower) && same(a.upper, b.upper)
                                       : same(a.center, b.center) && same(a.shape, b.shape));
  return controls && same(p.system.A, q.system.A) && same(p.system.B, q.system.B) &&
         same(p.system.c, q.system.c) && same(p.start, q.start) &&
         same(p.goal.center, q.goal.center) && p.goal.radius == q.goal.radius &&
         p.goal.indices == q.goal.indices &&
         // A goal on some coordinates starts the backward sets from the bounds too.
         (!p.goal.partial() || (same(p.state_bounds.lower, q.state_bounds.lower) &&
                                same(p.state_bounds.upper, q.state_bounds.upper))) &&
         po.method == qo.method && po.delta == qo.delta && po.horizon == qo.horizon &&
         po.directions == qo.directions && po.substeps == qo.substeps &&
         po.inflate_goal == qo.inflate_goal && po.start_radius == qo.start_radius &&
         po.weight_floor == qo.weight_floor;
}

}  // namespace

struct PlanSetup::Impl {
  Problem problem;
  PlanConfig config;
  StrategyInfo strategy_info = findStrategy(defaultStrategy());
  StrategyOptions strategy_options;
  std::optional<ReachOptions> reach_options;  // unset: ReachOptions::fromParams(config.tie)
  SstSettings settings;

  // The caller's checker, or the problem's own (built at setup, dropped with the problem).
  std::shared_ptr<const StateValidityChecker> user_validity, own_validity;

  // The library and what it was built from, and the library packed for the kernels (kept
  // across runs with it: clear() and a new strategy do not repack it).
  std::shared_ptr<const ReachLibrary> library;
  std::shared_ptr<const KernelLibrary> kernel_library;
  Problem library_problem;
  ReachOptions library_options;

  // The current run; the planner refers to the strategy, so it is destroyed first.
  std::unique_ptr<ExplorationStrategy> strategy;
  std::unique_ptr<BatchSST> sst;

  Impl(Problem p, PlanConfig c) : problem(std::move(p)), config(std::move(c)) {}

  ReachOptions reachOptions() const {
    return reach_options ? *reach_options : ReachOptions::fromParams(config.tie);
  }

  const std::shared_ptr<const ReachLibrary>& ensureLibrary() {
    const ReachOptions options = reachOptions();
    if (library && sameLibraryInputs(problem, options, library_problem, library_options))
      return library;
    kernel_library.reset();  // it refers to the library
    library.reset();
    library = std::make_shared<const ReachLibrary>(ReachLibrary::build(problem, options));
    library_problem = problem;
    library_options = options;
    return library;
  }

  const StateValidityChecker& validity() {
    if (user_validity) return *user_validity;
    if (!own_validity) own_validity = std::make_shared<const ProblemValidityChecker>(problem);
    return *own_validity;
  }

  void endRun() {
    sst.reset();
    strategy.reset();
  }

  void setup() {
    if (sst) return;
    SstSettings run_settings = settings;
    run_settings.planner = config.planner;
    BatchSST::checkInputs(problem, run_settings);  // before anything is built from the problem
    config.validate(problem);
    const StateValidityChecker& checker = validity();
    // Before the library: a problem that cannot be solved is refused before the costly part.
    checkProblemUpFront(problem, checker,
                        strategy_info.uses_library ? std::optional(reachOptions()) : std::nullopt);
    const ReachLibrary* lib = strategy_info.uses_library ? ensureLibrary().get() : nullptr;
    if (lib && !kernel_library) kernel_library = std::make_shared<const KernelLibrary>(*lib);
    auto s = makeStrategy(strategy_info, StrategyContext{problem, config, lib, kernel_library},
                          strategy_options);
    sst = std::make_unique<BatchSST>(problem, checker, *s, run_settings);
    strategy = std::move(s);
  }
};

PlanSetup::PlanSetup(Problem problem, PlanConfig config)
    : impl_(std::make_unique<Impl>(std::move(problem), std::move(config))) {}
PlanSetup::~PlanSetup() = default;
PlanSetup::PlanSetup(PlanSetup&&) noexcept = default;
PlanSetup& PlanSetup::operator=(PlanSetup&&) noexcept = default;

void PlanSetup::setProblem(Problem problem) {
  impl_->endRun();
  impl_->own_validity.reset();
  impl_->problem = std::move(problem);
}
const Problem& PlanSetup::problem() const {
  return impl_->problem;
}

PlanConfig& PlanSetup::config() {
  return impl_->config;
}
const PlanConfig& PlanSetup::config() const {
  return impl_->config;
}
void PlanSetup::setConfig(const PlanConfig& config) {
  impl_->endRun();
  impl_->config = config;
}
void PlanSetup::setParameter(std::string_view name, double value) {
  findConfigParameter(name).set(config(), value);
}
double PlanSetup::parameter(std::string_view name) const {
  return findConfigParameter(name).get(impl_->config);
}

void PlanSetup::setStrategy(std::string_view name, const StrategyOptions& options) {
  setStrategy(findStrategy(name), options);
}
void PlanSetup::setStrategy(StrategyInfo strategy, const StrategyOptions& options) {
  if (!strategy.make) throw InputError("strategy '" + strategy.name + "' has no factory");
  strategy.checkOptions(options);
  impl_->endRun();
  impl_->strategy_info = std::move(strategy);
  impl_->strategy_options = options;
}
const StrategyInfo& PlanSetup::strategyInfo() const {
  return impl_->strategy_info;
}
const StrategyOptions& PlanSetup::strategyOptions() const {
  return impl_->strategy_options;
}

void PlanSetup::setReachOptions(const ReachOptions& options) {
  impl_->endRun();
  impl_->reach_options = options;
}
ReachOptions PlanSetup::reachOptions() const {
  return impl_->reachOptions();
}
std::shared_ptr<const ReachLibrary> PlanSetup::library() {
  return impl_->ensureLibrary();
}

void PlanSetup::setValidityChecker(std::shared_ptr<const StateValidityChecker> checker) {
  impl_->endRun();
  impl_->user_validity = std::move(checker);
}
const StateValidityChecker& PlanSetup::validityChecker() const {
  if (!impl_->sst) throw std::logic_error("PlanSetup::validityChecker: call setup() first");
  return impl_->user_validity ? *impl_->user_validity : *impl_->own_validity;
}

SstSettings& PlanSetup::settings() {
  return impl_->settings;
}
const SstSettings& PlanSetup::settings() const {
  return impl_->settings;
}

void PlanSetup::setup() {
  impl_->setup();
}
bool PlanSetup::isSetup() const {
  return impl_->sst != nullptr;
}
PlanResult PlanSetup::solve() {
  impl_->setup();
  return impl_->sst->solve();
}
void PlanSetup::clear() {
  impl_->endRun();
}

BatchSST& PlanSetup::planner() {
  if (!impl_->sst) throw std::logic_error("PlanSetup::planner: call setup() first");
  return *impl_->sst;
}
const BatchSST& PlanSetup::planner() const {
  if (!impl_->sst) throw std::logic_error("PlanSetup::planner: call setup() first");
  return *impl_->sst;
}
ExplorationStrategy& PlanSetup::strategy() {
  if (!impl_->strategy) throw std::logic_error("PlanSetup::strategy: call setup() first");
  return *impl_->strategy;
}

}  // namespace tie
