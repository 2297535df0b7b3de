#include "cli_common.hpp"

#include <charconv>
#include <cmath>
#include <iostream>

#include "tie/engine/input_error.hpp"

namespace tie::cli {

double parseCost(const std::string& text) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || ptr != last) {
    throw InputError("--cost: '" + text + "' is not a number");
  }
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw InputError("--cost: must be > 0 and finite, got '" + text + "'");
  }
  return value;
}

void printJson(const nlohmann::ordered_json& document) {
  const std::string text = document.dump() + "\n";
  std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
  std::cout.flush();
}

}  // namespace tie::cli
