#pragma once
// The one table of exploration strategies: name, one-line description, whether it needs the
// reachability library, which options it reads, and how to make one. `tie plan --strategy`, the
// labels and axes of `tie study`, the OMPL adapter's parameters, the --help texts and the message
// for an unknown name are all generated from it, so a strategy added here appears everywhere.
//
// Options are values of one struct (StrategyOptions, one member per strategy that has options).
// The option table describes each as a named choice ("tau_grid": sound | paper) so that front ends
// can parse and print them; code that runs a strategy only ever sees the struct.
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/planners/exploration_strategy.hpp"
#include "tie/planners/time_informed_exploration.hpp"

namespace tie {

// Every shipped strategy's options; defaults are each strategy's defaults.
struct StrategyOptions {
  TimeInformedExploration::Options tie;
};

// One option as a named choice. `key` names it in trial records and OMPL parameters ("tau_grid";
// on a command line "--tau-grid"), `label` in study labels ("tie grid=paper").
struct StrategyOption {
  std::string_view key, label, description;
  std::vector<std::string_view> values;  // the default first
  // The index into `values` of the option's value in `options`, and the inverse.
  int (*get)(const StrategyOptions& options);
  void (*set)(StrategyOptions& options, int value);

  std::string flag() const;  // "--tau-grid"
  // The index of `value` in `values`; InputError "tau_grid: unknown value 'x' (expected sound or
  // paper)" otherwise.
  int parse(std::string_view value) const;
  // "" if `value` is one of `values`, else "unknown value 'x' (expected sound or paper)" (for a
  // front end that names the option itself).
  std::string check(std::string_view value) const;
  std::string_view format(const StrategyOptions& options) const { return values[get(options)]; }
  std::string valueList() const;  // "sound or paper"
  std::string readers() const;    // the strategies that read it: "tie", "a, b"
};

struct StrategyInfo {
  std::string name, description;
  bool uses_library = false;         // it must be given a ReachLibrary
  std::vector<std::string> options;  // keys of the StrategyOption rows it reads
  // `library` is non-null iff uses_library; it outlives the strategy.
  std::function<std::unique_ptr<ExplorationStrategy>(const Problem&, const ReachLibrary*,
                                                     const StrategyOptions&)>
      make;

  bool reads(std::string_view option_key) const;
  // Why `option` cannot be given to this strategy: "strategy 'uniform' has no option tau_grid (it
  // applies to tie)", for front ends' messages.
  std::string lacksOption(const StrategyOption& option) const;
};

// The shipped strategies (uniform, ip, tie) and their options, in a fixed order.
std::span<const StrategyInfo> strategyTable();
std::span<const StrategyOption> strategyOptionTable();

// The row of `name`; InputError "unknown strategy 'x' (expected uniform, ip or tie)" otherwise.
const StrategyInfo& findStrategy(std::string_view name);
const StrategyOption& findStrategyOption(std::string_view key);
std::vector<std::string> strategyNames();
std::string strategyNameList();  // "uniform, ip or tie"

// findStrategy(name).make(...), with the library checked against uses_library.
std::unique_ptr<ExplorationStrategy> makeStrategy(std::string_view name, const Problem& problem,
                                                  const ReachLibrary* library,
                                                  const StrategyOptions& options = {});

}  // namespace tie
