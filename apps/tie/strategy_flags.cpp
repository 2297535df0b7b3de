#include "strategy_flags.hpp"

#include "tie/engine/input_error.hpp"

namespace tie::cli {
namespace {

// A CLI11 validator from a registry lookup: the registry's own message when it throws. Its help
// text is empty: --help shows the value's name (STRATEGY, nameOptionValues) and the help lists
// the values.
template <class Lookup>
CLI::Validator registryValidator(std::string name, Lookup lookup) {
  return CLI::Validator(
      [lookup](std::string& value) {
        try {
          lookup(value);
          return std::string();
        } catch (const InputError& e) {
          return std::string(e.what());
        }
      },
      "", std::move(name));
}

}  // namespace

CLI::Validator optionValidator(const StrategyOption& option) {
  return CLI::Validator([&option](std::string& v) { return option.check(v); }, "",
                        std::string(option.key));
}

std::string strategyHelp() {
  std::string s;
  for (const StrategyInfo& info : strategyTable())
    s += (s.empty() ? "" : "; ") + info.name + ": " + info.description;
  return s;
}

CLI::Option* addStrategyFlag(CLI::App& cmd, std::string& name) {
  return cmd.add_option("--strategy", name, "Exploration strategy (" + strategyHelp() + ")")
      ->check(registryValidator("STRATEGY", [](const std::string& v) { findStrategy(v); }));
}

void addStrategyOptionFlags(CLI::App& cmd, StrategyOptionFlags& flags, bool lists) {
  for (const StrategyOption& option : strategyOptionTable()) {
    std::string help = option.description + ": " + option.valueList() + " (for " +
                       optionReaders(option) + "; default " + option.defaultValue() + ")";
    if (lists) help = "Vary: " + help + ", a comma list";
    CLI::Option* o = cmd.add_option(option.flag(), flags.values[std::string(option.key)], help)
                         ->check(optionValidator(option));
    if (lists) {
      o->delimiter(',');
    } else {
      o->expected(1);
    }
  }
}

StrategyOptions strategyOptionsFrom(const StrategyInfo& strategy,
                                    const StrategyOptionFlags& flags) {
  StrategyOptions options;
  for (const StrategyOption& option : strategyOptionTable()) {
    const auto it = flags.values.find(std::string(option.key));
    if (it == flags.values.end() || it->second.empty()) continue;
    if (!strategy.reads(option.key)) {
      throw InputError(option.flag() + ": " + strategy.lacksOption(option));
    }
    options.set(option, it->second.back());
  }
  return options;
}

}  // namespace tie::cli
