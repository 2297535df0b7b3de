// The points file of `tie inside` (points_file.hpp).
#include "points_file.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <system_error>

#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"

namespace tie::cli {
namespace {

// User text made safe to quote in a one-line message (input::printable: control characters
// escaped, long text cut).
std::string quote(std::string_view s) {
  return "'" + input::printable(std::string(s)) + "'";
}

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

std::vector<Point> parsePoints(const std::string& text, const std::string& name, int n) {
  std::vector<Point> points;
  const std::size_t expected = static_cast<std::size_t>(n) + 1;
  const std::string state_columns = n == 1 ? "x1" : "x1..x" + std::to_string(n);
  std::string_view rest(text);
  int line_number = 0;
  std::vector<std::string_view> fields;
  while (!rest.empty()) {
    ++line_number;
    const std::size_t end = rest.find('\n');
    const std::string_view line = rest.substr(0, end);
    rest.remove_prefix(end == std::string_view::npos ? rest.size() : end + 1);

    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    const std::string where = name + ":" + std::to_string(line_number) + ": ";
    if (points.size() == kMaxPoints)
      throw InputError(where + "more than " + std::to_string(kMaxPoints) +
                       " points (the maximum of a points file)");

    fields.clear();
    std::string_view row = content;
    for (;;) {
      const std::size_t comma = row.find(',');
      fields.push_back(trim(row.substr(0, comma)));
      if (comma == std::string_view::npos) break;
      row.remove_prefix(comma + 1);
    }
    if (fields.size() != expected) {
      throw InputError(where + "expected 1 + " + std::to_string(n) + " = " +
                       std::to_string(expected) + " comma-separated numbers (t, " + state_columns +
                       "), got " + std::to_string(fields.size()));
    }
    Point p;
    p.x.resize(n);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      std::string_view field = fields[i];
      const std::string column = "column " + std::to_string(i + 1) + ": ";
      std::string_view digits = field;
      if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-') digits.remove_prefix(1);
      double value = 0.0;
      const char* last = digits.data() + digits.size();
      const auto [ptr, ec] = std::from_chars(digits.data(), last, value);
      if (digits.empty() || ptr != last ||
          (ec != std::errc() && ec != std::errc::result_out_of_range)) {
        throw InputError(where + column + quote(field) + " is not a number");
      }
      if (ec == std::errc::result_out_of_range) {
        // Overflow, or underflow to a subnormal / zero (which is fine): strtod tells them apart.
        value = std::strtod(std::string(digits).c_str(), nullptr);
      }
      if (!std::isfinite(value)) {
        throw InputError(where + column + quote(field) + " is not a finite number");
      }
      if (i == 0) {
        if (value < 0.0) {
          throw InputError(where + column + "the cost-to-come t must be >= 0, got " + quote(field));
        }
        p.t = value;
      } else {
        p.x[static_cast<Eigen::Index>(i - 1)] = value;
      }
    }
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace tie::cli
