// tie bound PROBLEM [--from x1,...,xn] [--step s] [--max-steps N]: the minimum time from a state
// to the problem's goal set for its dynamics, control set and state bounds, obstacles ignored,
// under zero-order-hold controls at step s (ZohSteering, docs/steering.md):
//
//   {"problem", "from", "step", "max_steps", "lower", "upper", "steps", "steps_upper", "exact",
//    "library_lower"}
//
// lower is a lower bound on the time of every such control sequence (so on every plan's cost),
// upper the time of a sequence found and verified (null if none within --max-steps), steps and
// steps_upper their step counts (null when none), exact whether the two are known to be equal,
// library_lower the reachability library's bound for the same start (ReachLibrary::lowerBound;
// null when no backward set holds the start).
#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/zoh_steering.hpp"

namespace tie::cli {
namespace {

struct BoundArgs {
  std::string problem, from, step, max_steps;
};

// "x1,...,xn": n finite numbers.
Eigen::VectorXd parseState(const std::string& text, int n) {
  std::vector<double> values;
  // Every field between commas, empty ones included (they are refused as numbers).
  for (std::size_t begin = 0;;) {
    const std::size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma - begin);
    values.push_back(parseReal("--from", item, -kMaxMagnitude, kMaxMagnitude, "a coordinate"));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (static_cast<int>(values.size()) != n)
    throw InputError("--from: " + std::to_string(values.size()) + " coordinates, expected " +
                     std::to_string(n) + " (the problem's state dimension)");
  return Eigen::Map<const Eigen::VectorXd>(values.data(), n);
}

nlohmann::ordered_json orNull(bool known, double value) {
  return known ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

void runBound(const BoundArgs& args, bool from_given, bool step_given, bool max_given) {
  // Options that need no file first.
  double step = 0.0;
  if (step_given) step = parseSeconds("--step", args.step, limits::kSeconds);
  int max_steps = -1;
  if (max_given) max_steps = parseInt("--max-steps", args.max_steps, limits::kSteerSteps);
  const auto [problem, config] = loadProblemArgument(args.problem);
  if (!step_given) step = config.planner.step;
  const Eigen::VectorXd from =
      from_given ? parseState(args.from, problem.dimension()) : problem.start;
  // Default: the library's horizon in steps (as far as the planner's informed sets look).
  if (!max_given)
    max_steps =
        static_cast<int>(std::min<double>(kMaxSteerSteps, std::ceil(config.tie.horizon / step)));

  ZohSteering steering(problem.system, step, problem.state_bounds);
  const MinimumTime bound = steering.minimumTime(from, SteerTarget::goal(problem.goal), max_steps);
  const ReachLibrary library = ReachLibrary::build(problem, ReachOptions::fromParams(config.tie));
  const double library_lower = library.lowerBound(from);

  nlohmann::ordered_json doc;
  doc["problem"] = problem.name;
  doc["from"] = toJson(from);
  doc["step"] = step;
  doc["max_steps"] = max_steps;
  // Whole numbers of steps (of the library's delta for library_lower), with their decimals as
  // `tie plan`'s costs: 5.3, not 5.300000000000001.
  doc["lower"] = planCost(bound.lower, step);
  doc["upper"] = orNull(std::isfinite(bound.upper), planCost(bound.upper, step));
  doc["steps"] = bound.steps_lower >= 0 ? nlohmann::ordered_json(bound.steps_lower) : nullptr;
  doc["steps_upper"] = bound.steps_upper >= 0 ? nlohmann::ordered_json(bound.steps_upper) : nullptr;
  doc["exact"] = bound.exact;
  doc["library_lower"] = orNull(library_lower >= 0.0, planCost(library_lower, library.delta()));
  printJson(doc);
}

}  // namespace

void addBoundCommand(CLI::App& app) {
  auto args = std::make_shared<BoundArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bound",
      "Lower and upper bounds on the minimum time to the goal (ZOH controls, obstacles ignored)");
  addProblemArgument(*cmd, args->problem);
  CLI::Option* from =
      cmd->add_option("--from", args->from, "Start state x1,...,xn (default: the problem's start)");
  CLI::Option* step = cmd->add_option("--step", args->step,
                                      "ZOH step in seconds (default: the problem's planner.step)");
  CLI::Option* max_steps =
      cmd->add_option("--max-steps", args->max_steps,
                      "Steps searched, " + limits::kSteerSteps.rangeText() +
                          " (default: the library horizon tie.horizon in steps)");
  cmd->callback([args, from, step, max_steps] {
    runBound(*args, from->count() > 0, step->count() > 0, max_steps->count() > 0);
  });
}

}  // namespace tie::cli
