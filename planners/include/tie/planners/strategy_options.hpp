#pragma once
// A strategy's options as named choices ("tau_grid": sound | paper), so that every front end can
// parse, print and document them from the strategy's registry row (strategy_registry.hpp), and
// the values a run is given (StrategyOptions: key -> value). A strategy turns the values it reads
// into its own options struct in its factory; nothing else knows its options.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace tie {

// One option. `key` names it in trial records, OMPL parameters and Python keywords ("tau_grid";
// on a command line "--tau-grid"), `label` in study labels ("tie grid=paper").
struct StrategyOption {
  std::string key, label, description;
  std::vector<std::string> values;  // the default first

  const std::string& defaultValue() const { return values.front(); }
  std::string flag() const;  // "--tau-grid"
  // "" if `value` is one of `values`, else "unknown value 'x' (expected sound or paper)" (for a
  // front end that names the option itself).
  std::string check(std::string_view value) const;
  // `value` if it is one of `values`; InputError "tau_grid: unknown value 'x' (expected sound or
  // paper)" otherwise.
  const std::string& parse(std::string_view value) const;
  std::string valueList() const;  // "sound or paper"
};

// The options a run is given: key -> value. An option left out takes its default.
class StrategyOptions {
 public:
  StrategyOptions() = default;
  StrategyOptions(std::initializer_list<std::pair<const std::string, std::string>> values)
      : values_(values) {}

  // Sets `option` to `value` (InputError unless it is one of the option's values).
  void set(const StrategyOption& option, std::string_view value);
  // The value of `option`: the one set, or its default.
  const std::string& value(const StrategyOption& option) const;
  bool has(std::string_view key) const { return values_.count(std::string(key)) != 0; }
  const std::map<std::string, std::string>& values() const { return values_; }
  bool operator==(const StrategyOptions&) const = default;

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace tie
