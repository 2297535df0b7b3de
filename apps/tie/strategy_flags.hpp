#pragma once
// The command-line face of the strategy registry (tie/planners/strategy_registry.hpp): --strategy
// and one flag per strategy option (--tau-grid, --tree-recheck, ...), with help texts, accepted
// values and error messages all taken from the registry's tables.
#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

#include "tie/planners/strategy_registry.hpp"

namespace tie::cli {

// "--strategy NAME": checked against the registry; the help lists every strategy.
CLI::Option* addStrategyFlag(CLI::App& cmd, std::string& name);
// "uniform: ...; ip: ...; tie: ..." for help texts.
std::string strategyHelp();
// A CLI11 check of a value of `option` (the registry's message).
CLI::Validator optionValidator(const StrategyOption& option);

// One flag per registry option, each taking one value (`tie plan`) or a comma list (`tie study`
// axes). values[key] holds what was given.
struct StrategyOptionFlags {
  std::map<std::string, std::vector<std::string>> values;
};
void addStrategyOptionFlags(CLI::App& cmd, StrategyOptionFlags& flags, bool lists);

// The options of `strategy` with the given flags applied (each a single value); InputError naming
// the flag for one the strategy does not read.
StrategyOptions strategyOptionsFrom(const StrategyInfo& strategy, const StrategyOptionFlags& flags);

}  // namespace tie::cli
