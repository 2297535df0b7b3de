#pragma once
// The one table of exploration strategies: name, one-line description, the parts it is composed
// of, whether it needs the reachability library, its options, and how to make one. `tie plan
// --strategy`, the labels and axes of `tie study`, the OMPL adapter's parameters, the Python
// module's `tie.strategies()`, the --help texts and the message for an unknown name are all
// generated from it, so a strategy added here appears everywhere. A strategy of a user's own is a
// StrategyInfo given to PlanSetup::setStrategy (examples/api/custom_strategy.cpp): no header of
// tie changes for it.
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/sampler_options.hpp"
#include "tie/planners/exploration_strategy.hpp"
#include "tie/planners/strategy_options.hpp"

namespace tie {

class KernelLibrary;

// What a strategy is made from.
struct StrategyContext {
  const Problem& problem;
  const PlanConfig& config;
  const ReachLibrary* library;  // non-null iff the strategy uses one; outlives the strategy
  // `library` packed for the kernels, when the caller keeps one across runs (PlanSetup does: the
  // packing is a serial pass over every set, about a tenth of a 20000-iteration plan on
  // quadrotor); else, or when it was packed from another library, the strategy packs its own.
  std::shared_ptr<const KernelLibrary> kernel_library = nullptr;
};

struct StrategyInfo {
  std::string name, description;
  // Its parts in words ("Alg. 1 (time-informed samples)"), for the help texts and the docs.
  std::string sampling, inclusion, propagation;
  bool uses_library = false;
  std::vector<StrategyOption> options;  // the options it reads
  std::function<std::unique_ptr<ExplorationStrategy>(const StrategyContext&,
                                                     const StrategyOptions&)>
      make;

  // Its option of that key, or null.
  const StrategyOption* option(std::string_view key) const;
  bool reads(std::string_view key) const { return option(key) != nullptr; }
  // Why `option` cannot be given to this strategy: "strategy 'uniform' has no option tau_grid (it
  // applies to tie)", for front ends' messages.
  std::string lacksOption(const StrategyOption& option) const;
  // InputError for a key of `options` this strategy does not read (lacksOption) or a value not
  // among its option's values.
  void checkOptions(const StrategyOptions& options) const;
};

// The shipped strategies (uniform, ip, tie), in a fixed order.
std::span<const StrategyInfo> strategyTable();
// The strategy a front end plans with when none is named.
const std::string& defaultStrategy();
// Every option of the shipped strategies, each key once (a key names the same option, with the
// same values, in every strategy that reads it), in table order.
std::span<const StrategyOption> strategyOptionTable();

// The row of `name`; InputError "unknown strategy 'x' (expected uniform, ip or tie)" otherwise.
const StrategyInfo& findStrategy(std::string_view name);
// The option of `key` in strategyOptionTable(); InputError "unknown strategy option 'x'".
const StrategyOption& findStrategyOption(std::string_view key);
// The shipped strategies that read `option`: "tie", "a, b".
std::string optionReaders(const StrategyOption& option);
std::vector<std::string> strategyNames();
std::string strategyNameList();  // "uniform, ip or tie"

// TIE's sampler from its option values (sampler, proposal) and Alg. 1's attempts: what `tie plan
// --strategy tie`, `tie sample` and the Python module's sample() draw with.
SamplerOptions timeInformedSamplerOptions(const StrategyOptions& options, int n_s);

// findStrategy(name).make(context, options), with the library checked against uses_library and
// the options against the strategy.
std::unique_ptr<ExplorationStrategy> makeStrategy(const StrategyInfo& strategy,
                                                  const StrategyContext& context,
                                                  const StrategyOptions& options = {});

}  // namespace tie
