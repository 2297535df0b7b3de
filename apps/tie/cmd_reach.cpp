// tie reach PROBLEM: the reachability library of a problem as JSON, every member ellipsoid of
// every forward set F(t_k) and backward set B(h_k) on the grid k = 0 .. K (K delta = horizon).
//
//   {"problem", "dimension", "delta", "method", "goal_inflation",
//    "forward":  [{"t": t_k, "ellipsoids": [{"center": [...], "shape": [[...]]}, ...]}, ...],
//    "backward": [{"h": h_k, "ellipsoids": [...]}, ...]}
#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/frontend/option_values.hpp"

namespace tie::cli {
namespace {

struct ReachArgs {
  std::string problem;
  std::string method;
  std::string directions;
  std::string substeps;
};

// Grid times are k * delta; print them without the rounding noise of the product.
double gridTime(int k, double delta) {
  return std::round(k * delta * 1e9) / 1e9;
}

nlohmann::ordered_json setJson(const ReachSet& set) {
  nlohmann::ordered_json members = nlohmann::ordered_json::array();
  for (const Ellipsoid& e : set.members()) {
    // L L^T is symmetric up to rounding; print it exactly symmetric.
    const Eigen::MatrixXd shape = e.shape();
    const Eigen::MatrixXd symmetric = 0.5 * (shape + shape.transpose());
    members.push_back({{"center", toJson(e.center())}, {"shape", toJson(symmetric)}});
  }
  return members;
}

void runReach(const ReachArgs& args, bool method_given, bool directions_given,
              bool substeps_given) {
  // Options first (cheap, and independent of the file), then the problem.
  const ReachMethod method =
      method_given ? parseReachMethod(args.method, "--method") : ReachMethod::ellipsoid;
  int directions = 0, substeps = 0;
  if (directions_given) {
    if (method == ReachMethod::sphere) {
      throw InputError("--directions applies to --method ellipsoid only (the sphere has none)");
    }
    directions = parseInt("--directions", args.directions, limits::kDirections);
  }
  if (substeps_given) {
    substeps = parseInt("--substeps", args.substeps, limits::kSubsteps);
  }

  const auto [problem, config] = loadProblemArgument(args.problem);
  ReachOptions options = ReachOptions::fromParams(config.tie);
  options.method = method;
  if (directions_given) options.directions = directions;
  if (substeps_given) options.substeps = substeps;
  const ReachLibrary library = ReachLibrary::build(problem, options);

  nlohmann::ordered_json forward = nlohmann::ordered_json::array(),
                         backward = nlohmann::ordered_json::array();
  for (int k = 0; k <= library.lastIndex(); ++k) {
    const double t = gridTime(k, library.delta());
    forward.push_back({{"t", t}, {"ellipsoids", setJson(library.forward(k))}});
    backward.push_back({{"h", t}, {"ellipsoids", setJson(library.backward(k))}});
  }
  nlohmann::ordered_json document;
  document["problem"] = problem.name;
  document["dimension"] = library.dimension();
  document["delta"] = library.delta();
  document["method"] = toString(method);
  document["goal_inflation"] = library.goalInflation();
  document["forward"] = std::move(forward);
  document["backward"] = std::move(backward);
  printJson(document);
}

}  // namespace

void addReachCommand(CLI::App& app) {
  auto args = std::make_shared<ReachArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reach", "Print the reachability library (forward and backward ellipsoids) as JSON");
  addProblemArgument(*cmd, args->problem);
  CLI::Option* method =
      cmd->add_option("--method", args->method, "Library method: ellipsoid (default) or sphere");
  CLI::Option* directions =
      cmd->add_option("--directions", args->directions,
                      "Direction-tight ellipsoids per set, " + limits::kDirections.rangeText() +
                          " (default: the problem's tie.directions); ellipsoid method only");
  CLI::Option* substeps = cmd->add_option(
      "--substeps", args->substeps,
      "Recursion steps per grid interval, " + limits::kSubsteps.rangeText() + " (default 10)");
  cmd->callback([args, method, directions, substeps] {
    runReach(*args, method->count() > 0, directions->count() > 0, substeps->count() > 0);
  });
}

}  // namespace tie::cli
