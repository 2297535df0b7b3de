#include "tie/planners/strategy_options.hpp"

#include <algorithm>

#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"

namespace tie {
std::string StrategyOption::flag() const {
  std::string s = "--" + key;
  std::replace(s.begin(), s.end(), '_', '-');
  return s;
}

std::string StrategyOption::check(std::string_view value) const {
  if (std::find(values.begin(), values.end(), value) != values.end()) return "";
  return "unknown value '" + std::string(value) + "' (expected " + valueList() + ")";
}

const std::string& StrategyOption::parse(std::string_view value) const {
  if (const std::string problem = check(value); !problem.empty())
    throw InputError(key + ": " + problem);
  return *std::find(values.begin(), values.end(), value);
}

std::string StrategyOption::valueList() const {
  return input::orList(values);
}

void StrategyOptions::set(const StrategyOption& option, std::string_view value) {
  values_[option.key] = option.parse(value);
}

const std::string& StrategyOptions::value(const StrategyOption& option) const {
  const auto it = values_.find(option.key);
  return it == values_.end() ? option.defaultValue() : it->second;
}

}  // namespace tie
