// tie plan: batch-aware SST with a chosen exploration strategy on a problem file.
//
// Order of work: options, output paths, the problem, the set-up (the reachability library,
// timed and reported apart from the budget), planning (SIGINT / SIGTERM end it after the current
// round), then --save-tree, the plan on stdout and --plot. Whatever fails after planning is one
// line on stderr; the plan is printed all the same (docs/cli.md, `tie plan`).
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>

#include "cli_common.hpp"
#include "interrupt.hpp"
#include "plan_outputs.hpp"
#include "strategy_flags.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/frontend/option_values.hpp"
#include "tie/frontend/plan_request.hpp"
#include "tie/planners/plan_setup.hpp"

namespace tie::cli {
namespace {

// Numbers as given: read strictly (option_values.hpp) before anything else happens.
struct PlanArgs {
  std::string problem, strategy, plot, save_tree;
  std::string time, iterations, seed = "1", threads = "1", batch = "1", directions;
  StrategyOptionFlags options;
};

// A line on stderr at most once a second: the time, the iterations and the best cost so far
// (with the step's decimals, as the document has it). On a terminal it rewrites itself.
class ProgressLine {
 public:
  ProgressLine(const SstSettings& settings, double step)
      : step_(step), tty_(::isatty(STDERR_FILENO)) {
    if (settings.time_limit) of_ = " of " + std::to_string(int(*settings.time_limit));
  }
  ~ProgressLine() {
    if (tty_ && next_ > 1.0) std::fputc('\n', stderr);
  }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void setupTook(double seconds) const {
    // Only a build long enough to notice is worth a line; setup_seconds has every one.
    if (seconds >= 1.0)
      std::fprintf(stderr, "plan: library built in %.1f s (not part of the budget)\n", seconds);
  }
  void round(std::uint64_t iterations, double seconds, double best) {
    if (seconds < next_) return;
    next_ = seconds + 1.0;
    std::fprintf(stderr, "%splan: %.0f s%s, %llu iterations, best %s%s", tty_ ? "\r" : "", seconds,
                 of_.c_str(), static_cast<unsigned long long>(iterations),
                 costText(best, step_).c_str(), tty_ ? "" : "\n");
  }

 private:
  double step_;
  bool tty_;
  std::string of_;
  double next_ = 1.0;
};

PlanRequest planRequest(const PlanArgs& args, bool time_given, bool iterations_given,
                        bool directions_given) {
  PlanRequest request;
  request.strategy = args.strategy;
  request.options = strategyOptionsFrom(findStrategy(args.strategy), args.options);
  if (directions_given)
    request.parameters["directions"] =
        parseInt("--directions", args.directions, limits::kDirections);
  // --iterations or --time (exclusive); neither: kDefaultSeconds.
  if (iterations_given)
    request.iterations = parseUnsigned("--iterations", args.iterations, limits::kIterations);
  if (time_given) request.time = parseSeconds("--time", args.time, limits::kSeconds);
  request.seed = parseSeed("--seed", args.seed);
  request.threads = parseInt("--threads", args.threads, limits::kThreads);
  request.batch = parseInt("--batch", args.batch, limits::kBatch);
  return request;
}

void runPlanCommand(const PlanArgs& args, const PlanRequest& request) {
  if (!args.save_tree.empty()) checkOutputFile("--save-tree", args.save_tree);
  if (!args.plot.empty()) checkPlotFile(args.plot);
  const auto [problem, config] = loadProblemArgument(args.problem);
  if (!args.plot.empty() && problem.dimension() != 2) {
    throw InputError("--plot: only 2-D problems can be drawn; " + problem.name + " is " +
                     std::to_string(problem.dimension()) + "-D");
  }
  PlanSetup setup = makePlanSetup(problem, config, request);
  const Interrupt interrupt;
  setup.settings().stop = [&interrupt] { return interrupt.caught() != 0; };
  std::optional<ProgressLine> progress;
  progress.emplace(setup.settings(), setup.config().planner.step);
  PlanRun run = runPlan(setup, [&](BatchSST& sst, double setup_seconds) {
    progress->setupTook(setup_seconds);
    sst.onRound([&](std::uint64_t it, double s, double best) { progress->round(it, s, best); });
  });
  progress.reset();
  const int stopped_by = interrupt.caught();
  run.interrupted = stopped_by != 0;
  const nlohmann::ordered_json doc = planDocument(problem, args.strategy, request.seed, run);

  // The plan first where it is cheap to keep (the tree file), then on stdout, then the figure.
  bool side_failed = false;
  const auto report = [&](const std::optional<std::string>& failure) {
    if (!failure) return;
    std::fprintf(stderr, "tie: error: %s (the plan is on stdout)\n", failure->c_str());
    side_failed = true;
  };
  std::optional<nlohmann::ordered_json> plot_doc;
  if (!args.plot.empty() || !args.save_tree.empty())
    plot_doc = plotDocument(problem, setup.config().planner.step, doc, setup.planner());
  if (!args.save_tree.empty()) report(saveTree(args.save_tree, *plot_doc));
  printJson(doc);
  if (!args.plot.empty()) report(drawPlot(args.plot, *plot_doc));
  if (stopped_by != 0) {
    std::fprintf(stderr, "tie: plan: interrupted by %s; the best plan so far is on stdout\n",
                 stopped_by == SIGINT ? "SIGINT" : "SIGTERM");
    throw ExitWith(128 + stopped_by);
  }
  if (side_failed) throw ExitWith(kExitSideOutput);
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Plan with batch-aware SST and print the path as JSON");
  addProblemArgument(*cmd, args->problem);
  addStrategyFlag(*cmd, args->strategy)->required();
  addStrategyOptionFlags(*cmd, args->options, false);
  auto* time = cmd->add_option("--time", args->time,
                               "Planning time budget in seconds, " + limits::kSeconds.rangeText() +
                                   " (default 5; the library build is not part of it)");
  auto* iters = cmd->add_option("--iterations", args->iterations,
                                "Iteration (sample) budget, " + limits::kIterations.rangeText());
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
  cmd->add_option("--plot", args->plot,
                  "Draw the tree and the path to this image (2-D problems; .png, .pdf, .svg, ...)");
  cmd->add_option(
      "--save-tree", args->save_tree,
      "Write the plan with its tree (the plot document, for scripts/plot_plan.py) here");
  cmd->callback([args, time, iters, directions] {
    // Options first (cheap, and independent of the file), then the rest.
    runPlanCommand(
        *args, planRequest(*args, time->count() > 0, iters->count() > 0, directions->count() > 0));
  });
}

}  // namespace tie::cli
