// tie inside PROBLEM --cost T --points FILE: Algorithm 2 (vertex inclusion, sound tau grid) for
// every row of a CSV file (or stdin for "-"). A row is "t,x1,...,xn": the cost-to-come t, then
// the state. Blank lines and lines starting with '#' are skipped; any other bad row is an error
// naming the file and line.
//
//   {"problem", "cost", "inside": [bool, ...]}
#include <CLI/CLI.hpp>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "cli_common.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/text_file.hpp"
#include "tie/engine/vertex_inclusion.hpp"

namespace tie::cli {
namespace {

constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;  // 1 GiB
// Rows of a points file (memory: the points and the answers are held until the document is
// printed).
constexpr std::size_t kMaxPoints = 10'000'000;

struct InsideArgs {
  std::string problem;
  std::string cost;
  std::string points;
};

struct Point {
  double t = 0.0;
  Eigen::VectorXd x;
};

// User text made safe to quote in a one-line message: control characters escaped, long text cut.
std::string quote(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out;
  for (const char ch : s) {
    if (out.size() >= kMax) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return "'" + out + "'";
}

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

// The whole file (or stdin for "-"); `name` is how messages refer to it.
std::string readAll(const std::string& path, const std::string& name) {
  const auto fail = [&](const char* what, int err) {
    throw InputError(name + ": " + what + ": " + std::strerror(err));
  };
  std::FILE* file = stdin;
  if (path != "-") {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail("cannot open", EISDIR);
    file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) fail("cannot open", errno);
  }
  const FileText in = tie::readAll(file, kMaxFileBytes);
  if (file != stdin) std::fclose(file);
  if (in.read_errno != 0) fail("cannot read", in.read_errno);
  if (in.too_large) throw InputError(name + ": larger than 1 GiB; not a points file");
  std::string text = in.text;
  return text;
}

// Parses the rows of a points file for an n-dimensional problem.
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

void runInside(const InsideArgs& args) {
  const double cost = parseCost(args.cost);
  const Problem problem = loadProblemArgument(args.problem);
  const std::string name = args.points == "-" ? "<stdin>" : args.points;
  const std::vector<Point> points =
      parsePoints(readAll(args.points, name), name, problem.dimension());

  const ReachLibrary library = ReachLibrary::build(problem, ReachOptions::fromProblem(problem));
  const VertexInclusion inclusion(library);
  nlohmann::ordered_json inside = nlohmann::ordered_json::array();
  for (const Point& p : points) inside.push_back(inclusion.include(p.x, p.t, cost));

  nlohmann::ordered_json document;
  document["problem"] = problem.name;
  document["cost"] = cost;
  document["inside"] = std::move(inside);
  printJson(document);
}

}  // namespace

void addInsideCommand(CLI::App& app) {
  auto args = std::make_shared<InsideArgs>();
  CLI::App* cmd = app.add_subcommand(
      "inside", "Algorithm 2 (vertex inclusion) for each row t,x1..xn of a CSV file, as JSON");
  cmd->add_option("problem", args->problem, "Problem file (YAML)")->required();
  cmd->add_option("--cost", args->cost, "Current best cost T (> 0, finite)")->required();
  cmd->add_option("--points", args->points,
                  "CSV file of rows t,x1,...,xn ('-' for stdin); '#' lines and blank lines "
                  "are skipped")
      ->required();
  cmd->callback([args] { runInside(*args); });
}

}  // namespace tie::cli
