// tie plan: batch-aware SST with a chosen exploration strategy on a problem file.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "strategy_flags.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/frontend/atomic_file.hpp"
#include "tie/frontend/option_values.hpp"
#include "tie/frontend/plan_request.hpp"
#include "tie/frontend/subprocess.hpp"
#include "tie/planners/plan_setup.hpp"

namespace tie::cli {
namespace {

// Numbers as given: read strictly (option_values.hpp) before anything else happens.
struct PlanArgs {
  std::string problem, strategy, plot, save_tree;
  std::string time, iterations, seed = "1", threads = "1", batch = "1", directions;
  StrategyOptionFlags options;
};

// The tree for the plot: every live vertex's edge from its parent as a re-simulated polyline.
nlohmann::ordered_json treeJson(const Problem& p, double step, const BatchSST& sst) {
  const SearchTree& tree = sst.tree();
  const LinearPropagator prop(p.system, step);
  nlohmann::ordered_json edges = nlohmann::ordered_json::array();
  Eigen::VectorXd a(p.dimension()), b(p.dimension());
  for (VertexId v = 0; v < tree.capacity(); ++v) {
    if (!tree.alive(v) || tree.parent(v) == kNoVertex) continue;
    a = tree.state(tree.parent(v));
    nlohmann::ordered_json line = nlohmann::ordered_json::array({toJson(a)});
    for (int s = 0; s < tree.steps(v); ++s) {
      prop.step(a, tree.control(v), b);
      std::swap(a, b);
      line.push_back(toJson(a));
    }
    edges.push_back({{"active", tree.active(v)}, {"points", line}});
  }
  return edges;
}

nlohmann::ordered_json plotDocument(const Problem& p, double step,
                                    const nlohmann::ordered_json& plan, const BatchSST& sst) {
  nlohmann::ordered_json doc = plan;
  doc["tree"] = treeJson(p, step, sst);
  nlohmann::ordered_json boxes = nlohmann::ordered_json::array();
  for (const auto& b : p.obstacles.state_boxes) boxes.push_back({toJson(b.lower), toJson(b.upper)});
  doc["problem_geometry"] = {
      {"state_bounds", {toJson(p.state_bounds.lower), toJson(p.state_bounds.upper)}},
      {"state_boxes", boxes},
      {"start", toJson(p.start)},
      {"goal", {{"center", toJson(p.goal.center)}, {"radius", p.goal.radius}}}};
  return doc;
}

// The plotting script runs without a shell (an argument vector, so no character of the paths is
// interpreted); its own output goes to stderr, never to stdout. The plan's document goes to a
// private folder (mkdtemp: created with mode 0700 under a fresh name), so nothing planted in the
// shared temporary folder is written through or read by the script.
void writePlot(const nlohmann::ordered_json& doc, const std::string& out) {
  std::string pattern = (std::filesystem::temp_directory_path() / "tie-plot-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw InputError("--plot: cannot create a temporary folder " + pattern + " (" +
                     std::strerror(errno) + ")");
  const std::filesystem::path folder = pattern;
  const std::filesystem::path tmp = folder / "plan.json";
  const std::string script = scriptsDir() + "/plot_plan.py";
  ProgramOutput r;
  try {
    writeFileAtomically(tmp, doc.dump());
    r = runProgram("/usr/bin/python3", {script, tmp.string(), "--out", out});
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove_all(folder, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::remove_all(folder, ec);
  std::fputs(r.out.c_str(), stderr);
  std::fputs(r.err.c_str(), stderr);
  if (r.status != 0)
    throw EngineError("--plot: the plotting script " + script + " failed with exit status " +
                      std::to_string(r.status));
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Plan with batch-aware SST and print the path as JSON");
  cmd->add_option("problem", args->problem, "Problem file (YAML)")->required();
  addStrategyFlag(*cmd, args->strategy)->required();
  addStrategyOptionFlags(*cmd, args->options, false);
  auto* time = cmd->add_option("--time", args->time,
                               "Planning time budget in seconds (> 0, at most 1e6; default 5)");
  auto* iters =
      cmd->add_option("--iterations", args->iterations, "Iteration (sample) budget, 1 to 10^12");
  time->excludes(iters);
  cmd->add_option("--seed", args->seed, "Random seed, 0 to 2^64 - 1 (default 1)");
  cmd->add_option("--threads", args->threads,
                  "Worker threads, " + limits::kThreads.rangeText() + " (default 1)");
  cmd->add_option(
      "--batch", args->batch,
      "Samples per round, " + limits::kBatch.rangeText() + " (default 1 = classic SST)");
  auto* directions =
      cmd->add_option("--directions", args->directions,
                      "Direction-tight ellipsoids per grid point, " +
                          limits::kDirections.rangeText() + " (tie; default from the problem)");
  cmd->add_option("--plot", args->plot, "Draw the tree and the path to this PNG (2-D problems)");
  cmd->add_option(
      "--save-tree", args->save_tree,
      "Write the plan with its tree (the plot document, for scripts/plot_plan.py) here");
  cmd->callback([args, time, iters, directions] {
    // Options first (cheap, and independent of the file), then the problem.
    PlanRequest request;
    request.strategy = args->strategy;
    request.options = strategyOptionsFrom(findStrategy(args->strategy), args->options);
    if (directions->count())
      request.parameters["directions"] =
          parseInt("--directions", args->directions, limits::kDirections);
    // --iterations or --time (exclusive); neither: kDefaultSeconds.
    if (iters->count())
      request.iterations = parseUnsigned("--iterations", args->iterations, limits::kIterations);
    if (time->count()) request.time = parseSeconds("--time", args->time, limits::kSeconds);
    request.seed = parseSeed("--seed", args->seed);
    request.threads = parseInt("--threads", args->threads, limits::kThreads);
    request.batch = parseInt("--batch", args->batch, limits::kBatch);
    const auto [problem, config] = loadProblemArgument(args->problem);
    if (!args->plot.empty() && problem.dimension() != 2) {
      throw InputError("--plot: only 2-D problems can be drawn; " + problem.name + " is " +
                       std::to_string(problem.dimension()) + "-D");
    }
    PlanSetup setup = makePlanSetup(problem, config, request);
    const SstSettings& settings = setup.settings();
    setup.setup();  // the library is built here, before the planning clock starts
    BatchSST& sst = setup.planner();
    const bool tty = ::isatty(STDERR_FILENO);
    double next_report = 1.0;
    sst.onRound([&](std::uint64_t it, double s, double best) {
      if (s < next_report) return;
      next_report = s + 1.0;
      std::fprintf(
          stderr, "%splan: %.0f s%s, %llu iterations, best %s%s", tty ? "\r" : "", s,
          settings.time_limit ? (" of " + std::to_string(int(*settings.time_limit))).c_str() : "",
          static_cast<unsigned long long>(it),
          std::isfinite(best) ? std::to_string(best).c_str() : "none", tty ? "" : "\n");
    });
    const PlanResult result = setup.solve();
    if (tty && next_report > 1.0) std::fputc('\n', stderr);
    const nlohmann::ordered_json doc = planDocument(problem, args->strategy, request.seed, result);
    if (!args->plot.empty() || !args->save_tree.empty()) {
      const nlohmann::ordered_json plot_doc =
          plotDocument(problem, setup.config().planner.step, doc, sst);
      if (!args->save_tree.empty()) writeFileAtomically(args->save_tree, plot_doc.dump());
      if (!args->plot.empty()) writePlot(plot_doc, args->plot);
    }
    printJson(doc);
  });
}

}  // namespace tie::cli
