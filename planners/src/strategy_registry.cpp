// The strategy and option tables. A new strategy is one more row of kStrategies (and, if it has
// options, a member of StrategyOptions and rows of kOptions); nothing else names strategies.
#include "tie/planners/strategy_registry.hpp"

#include <algorithm>

#include "tie/engine/input_error.hpp"
#include "tie/planners/informed_propagation.hpp"
#include "tie/planners/uniform_exploration.hpp"

namespace tie {
namespace {

// "a", "a or b", "a, b or c".
std::string orList(const auto& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += names[i];
  }
  return s;
}

const std::vector<StrategyOption> kOptions = {
    {.key = "tau_grid",
     .label = "grid",
     .description = "Alg. 2's horizon grid (paper: the paper's literal grid, which can drop "
                    "improving vertices)",
     .values = {"sound", "paper"},
     .get = [](const StrategyOptions& o) { return o.tie.grid == TauGrid::paper ? 1 : 0; },
     .set = [](StrategyOptions& o,
               int v) { o.tie.grid = v == 1 ? TauGrid::paper : TauGrid::sound; }},
    {.key = "tree_recheck",
     .label = "recheck",
     .description = "Re-decide the tree's active vertices with Alg. 2 after every improvement",
     .values = {"on", "off"},
     .get = [](const StrategyOptions& o) { return o.tie.recheck_tree ? 0 : 1; },
     .set = [](StrategyOptions& o, int v) { o.tie.recheck_tree = v == 0; }},
    {.key = "sampler",
     .label = "sampler",
     .description = "The time-informed sampler (paper: Alg. 1; uniform: exactly uniform over the "
                    "support of Alg. 1)",
     .values = {"paper", "uniform"},
     .get = [](const StrategyOptions& o) { return o.tie.sampler == SamplerKind::uniform ? 1 : 0; },
     .set = [](StrategyOptions& o,
               int v) { o.tie.sampler = v == 1 ? SamplerKind::uniform : SamplerKind::paper; }},
    {.key = "proposal",
     .label = "proposal",
     .description = "What a sampler draws from per grid pair (member: the paper's least-volume "
                    "member; fused: one region fused from all members and the bounds; if not "
                    "given, the sampler's default: member for paper, fused for uniform)",
     .values = {"member", "fused"},
     .get =
         [](const StrategyOptions& o) {
           return resolveProposal(o.tie.sampler, o.tie.proposal) == ProposalKind::fused ? 1 : 0;
         },
     .set = [](StrategyOptions& o,
               int v) { o.tie.proposal = v == 1 ? ProposalKind::fused : ProposalKind::member; }},
};

const std::vector<StrategyInfo> kStrategies = {
    {.name = "uniform",
     .description = "uniform samples of the state bounds, every candidate kept (Uni)",
     .uses_library = false,
     .options = {},
     .make = [](const Problem& p, const ReachLibrary*,
                const StrategyOptions&) -> std::unique_ptr<ExplorationStrategy> {
       return std::make_unique<UniformExploration>(p);
     }},
    {.name = "ip",
     .description = "informed propagation: no vertex with cost-to-come t > T is expanded, none "
                    "propagated beyond T - t",
     .uses_library = false,
     .options = {},
     .make = [](const Problem& p, const ReachLibrary*,
                const StrategyOptions&) -> std::unique_ptr<ExplorationStrategy> {
       return std::make_unique<InformedPropagation>(p);
     }},
    {.name = "tie",
     .description = "time-informed exploration: Alg. 1 samples, Alg. 2 decides every candidate, "
                    "IP's propagation bound",
     .uses_library = true,
     .options = {"tau_grid", "tree_recheck", "sampler", "proposal"},
     .make = [](const Problem& p, const ReachLibrary* library,
                const StrategyOptions& o) -> std::unique_ptr<ExplorationStrategy> {
       return std::make_unique<TimeInformedExploration>(p, *library, o.tie);
     }},
};

}  // namespace

std::string StrategyOption::flag() const {
  std::string s = "--" + std::string(key);
  std::replace(s.begin(), s.end(), '_', '-');
  return s;
}

int StrategyOption::parse(std::string_view value) const {
  if (const std::string problem = check(value); !problem.empty())
    throw InputError(std::string(key) + ": " + problem);
  return static_cast<int>(std::find(values.begin(), values.end(), value) - values.begin());
}

std::string StrategyOption::check(std::string_view value) const {
  if (std::find(values.begin(), values.end(), value) != values.end()) return "";
  return "unknown value '" + std::string(value) + "' (expected " + valueList() + ")";
}

std::string StrategyOption::valueList() const {
  return orList(values);
}

bool StrategyInfo::reads(std::string_view option_key) const {
  return std::find(options.begin(), options.end(), option_key) != options.end();
}

std::string StrategyOption::readers() const {
  std::string s;
  for (const StrategyInfo& info : kStrategies) {
    if (!info.reads(key)) continue;
    s += (s.empty() ? "" : ", ") + info.name;
  }
  return s;
}

std::string StrategyInfo::lacksOption(const StrategyOption& option) const {
  return "strategy '" + name + "' has no option " + std::string(option.key) + " (it applies to " +
         option.readers() + ")";
}

std::span<const StrategyInfo> strategyTable() {
  return kStrategies;
}

std::span<const StrategyOption> strategyOptionTable() {
  return kOptions;
}

const StrategyInfo& findStrategy(std::string_view name) {
  for (const StrategyInfo& s : kStrategies)
    if (s.name == name) return s;
  throw InputError("unknown strategy '" + std::string(name) + "' (expected " + strategyNameList() +
                   ")");
}

const StrategyOption& findStrategyOption(std::string_view key) {
  for (const StrategyOption& o : kOptions)
    if (o.key == key) return o;
  throw InputError("unknown strategy option '" + std::string(key) + "'");
}

std::vector<std::string> strategyNames() {
  std::vector<std::string> names;
  for (const StrategyInfo& s : kStrategies) names.push_back(s.name);
  return names;
}

std::string strategyNameList() {
  return orList(strategyNames());
}

std::unique_ptr<ExplorationStrategy> makeStrategy(std::string_view name, const Problem& problem,
                                                  const ReachLibrary* library,
                                                  const StrategyOptions& options) {
  const StrategyInfo& info = findStrategy(name);
  if (info.uses_library && !library)
    throw InputError("strategy '" + info.name + "' needs a reachability library");
  return info.make(problem, info.uses_library ? library : nullptr, options);
}

}  // namespace tie
