#include "tie/engine/limits.hpp"

#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"

namespace tie {

std::string IntegerLimit::rangeText() const {
  return "from " + std::to_string(min) + " to " + std::to_string(max);
}

std::int64_t IntegerLimit::check(std::int64_t value, std::string_view name) const {
  if (!contains(value))
    throw InputError(std::string(name) + ": must be an integer " + rangeText() + ", got " +
                     std::to_string(value));
  return value;
}

std::string RealLimit::rangeText() const {
  const std::string low =
      min_open ? "> " + input::numberText(min) : "at least " + input::numberText(min);
  return low + " and at most " + input::numberText(max);
}

double RealLimit::check(double value, std::string_view name) const {
  if (!contains(value))
    throw InputError(std::string(name) + ": must be " + rangeText() + ", got " +
                     input::numberText(value));
  return value;
}

}  // namespace tie
