// tie tightness PROBLEM: area of the stored forward sets divided by the area of the exact forward
// sets (docs/reachability.md, "Tightness"), for a 2-D problem, at a few times and for several
// library configurations. JSON by default, a Markdown table with --table.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "tie/engine/exact_reach.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/frontend/option_values.hpp"

namespace tie::cli {
namespace {

struct TightnessArgs {
  std::string problem;
  // As given; read strictly (option_values.hpp).
  std::vector<std::string> times{"2", "5", "8"};
  std::vector<std::string> directions;
  std::string method;
  std::string substeps;
  bool table = false;
};

struct RowSpec {
  ReachMethod method = ReachMethod::ellipsoid;
  int directions = 0;  // 0 for the sphere (it has no directions)
};

std::string formatNumber(double value, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// Grid times are k * delta; print them without the rounding noise of the product.
double cleanTime(double t) {
  return std::round(t * 1e9) / 1e9;
}

std::vector<RowSpec> rowSpecs(const TightnessArgs& args, bool method_given, bool directions_given) {
  const std::vector<int> directions =
      parseInts("--directions", args.directions, limits::kDirections);
  std::vector<RowSpec> rows;
  if (!method_given && !directions_given) {
    rows.push_back({ReachMethod::sphere, 0});
    for (int k : {0, 4, kDefaultDirections, 16}) rows.push_back({ReachMethod::ellipsoid, k});
    return rows;
  }
  const ReachMethod method =
      method_given ? parseReachMethod(args.method, "--method") : ReachMethod::ellipsoid;
  if (method == ReachMethod::sphere) {
    if (directions_given) {
      throw InputError("--directions applies to --method ellipsoid only (the sphere has none)");
    }
    rows.push_back({ReachMethod::sphere, 0});
    return rows;
  }
  if (!directions_given) {
    for (int k : {0, 4, kDefaultDirections, 16}) rows.push_back({ReachMethod::ellipsoid, k});
    return rows;
  }
  for (int k : directions) rows.push_back({ReachMethod::ellipsoid, k});
  return rows;
}

std::string markdownTable(const std::vector<double>& times, const std::vector<RowSpec>& specs,
                          const std::vector<std::vector<TightnessRow>>& results) {
  std::ostringstream out;
  out << "| method | directions |";
  for (double t : times) out << " t = " << formatNumber(t, "%g") << " |";
  out << "\n|---|---|";
  for (std::size_t i = 0; i < times.size(); ++i) out << "---|";
  out << "\n";
  for (std::size_t r = 0; r < specs.size(); ++r) {
    const bool sphere = specs[r].method == ReachMethod::sphere;
    out << "| "
        << (sphere                     ? "sphere"
            : specs[r].directions == 0 ? "ellipsoid, trace only"
                                       : "ellipsoid, intersected")
        << " | " << (sphere ? std::string("-") : std::to_string(specs[r].directions)) << " |";
    for (const TightnessRow& row : results[r]) {
      out << " " << formatNumber(row.ratio, row.ratio < 100.0 ? "%.3f" : "%.1f") << " |";
    }
    out << "\n";
  }
  return out.str();
}

void runTightness(const TightnessArgs& args, bool method_given, bool directions_given,
                  bool substeps_given) {
  const int substeps =
      substeps_given ? parseInt("--substeps", args.substeps, limits::kSubsteps) : 0;
  if (args.times.empty()) throw InputError("--times: no times given");
  const std::vector<RowSpec> specs = rowSpecs(args, method_given, directions_given);
  const auto [problem, config] = loadProblemArgument(args.problem);
  if (problem.dimension() != 2) {
    throw InputError(args.problem + ": tightness needs a 2-D problem, this one is " +
                     std::to_string(problem.dimension()) + "-D");
  }
  // The stored sets exist up to the library's horizon only.
  std::vector<double> times;
  for (const std::string& t : args.times)
    times.push_back(parseReal("--times", t, 0.0, config.tie.horizon,
                              "a time of the library (tie.horizon of the problem)"));

  std::vector<std::vector<TightnessRow>> results;
  for (const RowSpec& spec : specs) {
    ReachOptions options = ReachOptions::fromParams(config.tie);
    options.method = spec.method;
    options.directions = spec.directions;
    if (substeps_given) options.substeps = substeps;
    results.push_back(measureTightness(problem, options, times));
  }
  std::vector<double> grid_times;
  for (const TightnessRow& row : results.front()) grid_times.push_back(cleanTime(row.t));

  if (args.table) {
    writeStdout(markdownTable(grid_times, specs, results));
    return;
  }
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < specs.size(); ++r) {
    nlohmann::ordered_json ratios = nlohmann::ordered_json::array();
    for (const TightnessRow& row : results[r]) ratios.push_back(row.ratio);
    rows.push_back({{"method", toString(specs[r].method)},
                    {"directions", specs[r].directions},
                    {"ratios", ratios}});
  }
  nlohmann::ordered_json document;
  document["problem"] = problem.name.empty() ? args.problem : problem.name;
  document["times"] = grid_times;
  document["rows"] = rows;
  printJson(document);
}

}  // namespace

void addTightnessCommand(CLI::App& app) {
  auto args = std::make_shared<TightnessArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tightness",
      "Area of the stored forward sets over the exact forward sets (2-D problems only)");
  addProblemArgument(*cmd, args->problem);
  cmd->add_option("--times", args->times, "Times at which to compare, comma separated")
      ->delimiter(',')
      ->capture_default_str();
  CLI::Option* directions =
      cmd->add_option("--directions", args->directions,
                      "Direction-tight ellipsoids per set; several values give several rows "
                      "(default: 0, 4, 8 and 16, plus the sphere)")
          ->delimiter(',');
  CLI::Option* method =
      cmd->add_option("--method", args->method, "Library method: ellipsoid or sphere");
  CLI::Option* substeps =
      cmd->add_option("--substeps", args->substeps, "Recursion steps per grid interval");
  cmd->add_flag("--table", args->table, "Print a Markdown table instead of JSON");
  cmd->callback([args, directions, method, substeps] {
    runTightness(*args, method->count() > 0, directions->count() > 0, substeps->count() > 0);
  });
}

}  // namespace tie::cli
