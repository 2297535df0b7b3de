// The strategy table: uniform, ip and tie as compositions of their parts. A new strategy is one
// more row (with its options, if it has any); nothing else names strategies.
#include "tie/planners/strategy_registry.hpp"

#include <algorithm>

#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"
#include "tie/planners/composed_strategy.hpp"
#include "tie/planners/kernel_library.hpp"
#include "tie/planners/time_informed_inclusion.hpp"
#include "tie/planners/time_informed_sampling.hpp"

namespace tie {
namespace {

// TIE's options.
const StrategyOption kTauGrid{
    .key = "tau_grid",
    .label = "grid",
    .description =
        "Alg. 2's horizon grid (paper: the paper's literal grid, which can drop "
        "improving vertices)",
    .values = {"sound", "paper"}};
const StrategyOption kTreeRecheck{
    .key = "tree_recheck",
    .label = "recheck",
    .description = "Re-decide the tree's active vertices with Alg. 2 after every improvement",
    .values = {"on", "off"}};
const StrategyOption kSampler{
    .key = "sampler",
    .label = "sampler",
    .description =
        "The time-informed sampler (paper: Alg. 1; uniform: exactly uniform over the "
        "support of Alg. 1)",
    .values = {"paper", "uniform"}};
const StrategyOption kProposal{
    .key = "proposal",
    .label = "proposal",
    .description =
        "What a sampler draws from per grid pair (member: the paper's least-volume "
        "member; fused: one region fused from all members and the bounds; if not given, the "
        "sampler's default: member for paper, fused for uniform)",
    .values = {"member", "fused"}};

// The planner's steering and extension features (PlannerFeatures), options of TIE: goal connection
// orders its attempts by Alg. 2's backward sets. Goal connection and refinement are on by default:
// the gap-to-optimum study (docs/results.md, study (h)) finds them best on every problem it ran;
// the paper's TIE is goal_connection=off refinement=off.
const StrategyOption kGoalConnection{
    .key = "goal_connection",
    .label = "connect",
    .description = "Steer promising new vertices into the goal set with the exact ZOH steering LP",
    .values = {"on", "off"}};
const StrategyOption kRefinement{
    .key = "refinement",
    .label = "refine",
    .description = "Shortcut the best path with steered segments after every improvement",
    .values = {"on", "off"}};
const StrategyOption kDirectedControls{
    .key = "directed_controls",
    .label = "directed",
    .description = "Controls drawn per extension; the valid end nearest the sample is kept",
    .values = {"1", "4", "16"}};

const StrategyOption kSteerEvery{
    .key = "steer_every",
    .label = "steer_every",
    .description = "The steering's LP budget: 64 LP solves plus one per this many iterations",
    .values = {"32", "128", "512"}};

PlannerFeatures tieFeatures(const StrategyOptions& o) {
  return {.goal_connection = o.value(kGoalConnection) == "on",
          .refinement = o.value(kRefinement) == "on",
          .directed_controls = std::stoi(o.value(kDirectedControls)),
          .iterations_per_lp = std::stoi(o.value(kSteerEvery))};
}

// TIE's parts from its options: Alg. 1 and Alg. 2 share one packing of the library.
std::unique_ptr<ExplorationStrategy> makeTie(const StrategyContext& c, const StrategyOptions& o) {
  const auto packed = c.kernel_library && &c.kernel_library->library() == c.library
                          ? c.kernel_library
                          : std::make_shared<const KernelLibrary>(*c.library);
  return std::make_unique<ComposedStrategy>(
      std::make_unique<TimeInformedSampling>(c.problem, packed,
                                             timeInformedSamplerOptions(o, c.config.tie.n_s)),
      std::make_unique<TimeInformedInclusion>(
          packed, o.value(kTauGrid) == "paper" ? TauGrid::paper : TauGrid::sound,
          o.value(kTreeRecheck) == "on"),
      std::make_unique<RemainingTime>(), tieFeatures(o));
}

const std::vector<StrategyInfo> kStrategies = {
    {.name = "uniform",
     .description = "uniform samples of the state bounds, every candidate kept (Uni)",
     .sampling = "uniform samples of the state bounds",
     .inclusion = "every candidate kept",
     .propagation = "unbounded",
     .uses_library = false,
     .options = {},
     .make = [](const StrategyContext& c,
                const StrategyOptions&) -> std::unique_ptr<ExplorationStrategy> {
       return std::make_unique<ComposedStrategy>(
           std::make_unique<UniformSampling>(c.problem.state_bounds), std::make_unique<KeepAll>(),
           std::make_unique<Unbounded>());
     }},
    {.name = "ip",
     .description = "informed propagation: no vertex with cost-to-come t > T is expanded, none "
                    "propagated beyond T - t",
     .sampling = "uniform samples of the state bounds",
     .inclusion = "every candidate kept",
     .propagation = "the time left, T - t (IP)",
     .uses_library = false,
     .options = {},
     .make = [](const StrategyContext& c,
                const StrategyOptions&) -> std::unique_ptr<ExplorationStrategy> {
       return std::make_unique<ComposedStrategy>(
           std::make_unique<UniformSampling>(c.problem.state_bounds), std::make_unique<KeepAll>(),
           std::make_unique<RemainingTime>());
     }},
    {.name = "tie",
     .description = "time-informed exploration: Alg. 1 samples, Alg. 2 decides every candidate, "
                    "IP's propagation bound",
     .sampling = "Alg. 1 (time-informed samples; uniform before the first solution)",
     .inclusion = "Alg. 2 (the sound tau grid)",
     .propagation = "the time left, T - t (IP)",
     .uses_library = true,
     .options = {kTauGrid, kTreeRecheck, kSampler, kProposal, kGoalConnection, kRefinement,
                 kDirectedControls, kSteerEvery},
     .make = makeTie},
};

const std::string kDefaultStrategy = "tie";

// Every option key once, in table order.
std::vector<StrategyOption> allOptions() {
  std::vector<StrategyOption> all;
  for (const StrategyInfo& s : kStrategies)
    for (const StrategyOption& o : s.options)
      if (std::none_of(all.begin(), all.end(), [&](const auto& a) { return a.key == o.key; }))
        all.push_back(o);
  return all;
}

}  // namespace

const StrategyOption* StrategyInfo::option(std::string_view key) const {
  for (const StrategyOption& o : options)
    if (o.key == key) return &o;
  return nullptr;
}

std::string StrategyInfo::lacksOption(const StrategyOption& option) const {
  const std::string readers = optionReaders(option);
  return "strategy '" + name + "' has no option " + option.key +
         (readers.empty() ? "" : " (it applies to " + readers + ")");
}

void StrategyInfo::checkOptions(const StrategyOptions& given) const {
  for (const auto& entry : given.values()) {
    // (Not a structured binding: clang 14, CI's sanitizer compiler, cannot capture one.)
    const std::string& key = entry.first;
    const std::string& value = entry.second;
    const StrategyOption* own = option(key);
    if (!own) {
      const auto& all = strategyOptionTable();
      const auto it =
          std::find_if(all.begin(), all.end(), [&](const auto& o) { return o.key == key; });
      throw InputError(it != all.end() ? lacksOption(*it)
                                       : "strategy '" + name + "' has no option " + key);
    }
    own->parse(value);
  }
}

std::span<const StrategyInfo> strategyTable() {
  return kStrategies;
}

const std::string& defaultStrategy() {
  return kDefaultStrategy;
}

std::span<const StrategyOption> strategyOptionTable() {
  static const std::vector<StrategyOption> all = allOptions();
  return all;
}

const StrategyInfo& findStrategy(std::string_view name) {
  for (const StrategyInfo& s : kStrategies)
    if (s.name == name) return s;
  throw InputError("unknown strategy '" + std::string(name) + "' (expected " + strategyNameList() +
                   ")");
}

const StrategyOption& findStrategyOption(std::string_view key) {
  for (const StrategyOption& o : strategyOptionTable())
    if (o.key == key) return o;
  throw InputError("unknown strategy option '" + std::string(key) + "'");
}

std::string optionReaders(const StrategyOption& option) {
  std::string s;
  for (const StrategyInfo& info : kStrategies) {
    if (!info.reads(option.key)) continue;
    s += (s.empty() ? "" : ", ") + info.name;
  }
  return s;
}

std::vector<std::string> strategyNames() {
  std::vector<std::string> names;
  for (const StrategyInfo& s : kStrategies) names.push_back(s.name);
  return names;
}

std::string strategyNameList() {
  return input::orList(strategyNames());
}

SamplerOptions timeInformedSamplerOptions(const StrategyOptions& options, int n_s) {
  return {
      .sampler = options.value(kSampler) == "uniform" ? SamplerKind::uniform : SamplerKind::paper,
      // Left out: the sampler's own default (resolveProposal), not the option's first value.
      .proposal = !options.has(kProposal.key)           ? ProposalKind::automatic
                  : options.value(kProposal) == "fused" ? ProposalKind::fused
                                                        : ProposalKind::member,
      .n_s = n_s};
}

std::unique_ptr<ExplorationStrategy> makeStrategy(const StrategyInfo& strategy,
                                                  const StrategyContext& context,
                                                  const StrategyOptions& options) {
  if (strategy.uses_library && !context.library)
    throw InputError("strategy '" + strategy.name + "' needs a reachability library");
  strategy.checkOptions(options);
  if (!strategy.uses_library)
    return strategy.make(StrategyContext{context.problem, context.config, nullptr}, options);
  return strategy.make(context, options);
}

}  // namespace tie
