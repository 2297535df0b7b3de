// tie sample PROBLEM --cost T --count N [--seed S] [--n-s K]: N samples of Algorithm 1 (the
// time-informed sampler) for best cost T. Sample i is TimeInformedSampler::sample(T, S, i), so
// any i can be reproduced alone.
//
//   {"problem", "cost", "calls", "fallbacks",
//    "samples": [{"x": [...], "t": t, "fallback": bool}, ...]}
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

#include "cli_common.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/time_informed_sampler.hpp"

namespace tie::cli {
namespace {

// Upper bound on --count: the whole document is built in memory before it is printed.
constexpr std::int64_t kMaxCount = 10'000'000;

struct SampleArgs {
  std::string problem;
  std::string cost;
  std::string count;
  std::string seed = "1";
  std::string n_s;
};

// The whole string as an integer of type T, or an InputError naming the option.
template <typename T>
T parseInteger(const std::string& option, const std::string& text, const char* expected) {
  T value{};
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || ptr != last) {
    throw InputError(option + ": must be " + expected + ", got '" + text + "'");
  }
  return value;
}

void runSample(const SampleArgs& args, bool n_s_given) {
  const double cost = parseCost(args.cost);
  const auto count = parseInteger<std::int64_t>("--count", args.count, "an integer >= 1");
  if (count < 1 || count > kMaxCount) {
    throw InputError("--count: must be an integer in [1, " + std::to_string(kMaxCount) +
                     "], got '" + args.count + "'");
  }
  const auto seed =
      parseInteger<std::uint64_t>("--seed", args.seed, "a non-negative 64-bit integer");
  int n_s = 0;
  if (n_s_given) {
    n_s = parseInteger<int>("--n-s", args.n_s, "an integer >= 1");
    if (n_s < 1) throw InputError("--n-s: must be an integer >= 1, got '" + args.n_s + "'");
  }

  const Problem problem = loadProblemArgument(args.problem);
  if (!n_s_given) n_s = problem.tie.n_s;
  const ReachLibrary library = ReachLibrary::build(problem, ReachOptions::fromProblem(problem));
  TimeInformedSampler sampler(library, problem.state_bounds, n_s);

  nlohmann::ordered_json samples = nlohmann::ordered_json::array();
  for (std::int64_t i = 0; i < count; ++i) {
    const InformedSample s = sampler.sample(cost, seed, static_cast<std::uint64_t>(i));
    samples.push_back({{"x", toJson(s.x)}, {"t", s.t}, {"fallback", s.fallback}});
  }
  nlohmann::ordered_json document;
  document["problem"] = problem.name;
  document["cost"] = cost;
  document["calls"] = sampler.calls();
  document["fallbacks"] = sampler.fallbacks();
  document["samples"] = std::move(samples);
  printJson(document);
}

}  // namespace

void addSampleCommand(CLI::App& app) {
  auto args = std::make_shared<SampleArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sample", "Draw samples of the time-informed set with Algorithm 1, as JSON");
  cmd->add_option("problem", args->problem, "Problem file (YAML)")->required();
  cmd->add_option("--cost", args->cost, "Current best cost T (> 0, finite)")->required();
  cmd->add_option("--count", args->count, "Number of samples N (>= 1)")->required();
  cmd->add_option("--seed", args->seed, "Seed S; sample i uses stream (S, i)")
      ->capture_default_str();
  CLI::Option* n_s = cmd->add_option(
      "--n-s", args->n_s, "Attempts before the uniform fallback (default: the problem's tie.n_s)");
  cmd->callback([args, n_s] { runSample(*args, n_s->count() > 0); });
}

}  // namespace tie::cli
