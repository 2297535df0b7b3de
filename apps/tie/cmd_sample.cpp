// tie sample PROBLEM --cost T --count N [--seed S] [--n-s K] [--sampler paper|uniform]
// [--proposal member|fused]: N samples of a time-informed sampler for best cost T. Sample i is
// TimeInformedSampler / UniformTimeInformedSampler::sample(T, S, i), drawn by the batched kernels
// (which give the same bits, on any number of threads), so any i can be reproduced alone.
//
//   {"problem", "cost", "sampler", "proposal",
//    "samples": [{"x": [...], "t": t, "fallback": bool}, ...],
//    "calls", "fallbacks"[, "candidates"]}
//
// Every option is checked and the library is built before the first byte is written; the samples
// are then drawn in chunks and streamed, so memory does not grow with --count.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "strategy_flags.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/sampler_options.hpp"
#include "tie/frontend/option_values.hpp"
#include "tie/kernels/batched_sampler.hpp"
#include "tie/kernels/packed_library.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie::cli {
namespace {

// Upper bound on --count (the output is streamed; this bounds the run time).
// Samples drawn (in parallel) per chunk before they are written.
constexpr std::int64_t kChunk = 4096;

struct SampleArgs {
  std::string problem;
  std::string cost;
  std::string count;
  std::string seed = "1";
  std::string n_s;
  std::string sampler = "paper", proposal;  // proposal: the sampler's default if not given
};

// "key": value pairs of the document, written as they come (the document is one JSON object),
// through writeStdout in pieces of about kFlushBytes: every write is checked.
class StreamedObject {
 public:
  StreamedObject() { text_ = "{"; }
  void field(const char* key, const nlohmann::ordered_json& value) {
    begin(key);
    text_ += value.dump();
  }
  void beginArray(const char* key) {
    begin(key);
    text_ += '[';
    first_item_ = true;
  }
  void item(const nlohmann::ordered_json& value) {
    if (!first_item_) text_ += ',';
    first_item_ = false;
    text_ += value.dump();
    if (text_.size() >= kFlushBytes) flush();
  }
  void endArray() { text_ += ']'; }
  void close() {
    text_ += "}\n";
    flush();
  }

 private:
  static constexpr std::size_t kFlushBytes = std::size_t(1) << 16;
  void begin(const char* key) {
    if (!first_) text_ += ',';
    first_ = false;
    text_ += nlohmann::ordered_json(key).dump();
    text_ += ':';
  }
  void flush() {
    writeStdout(text_);
    text_.clear();
  }
  std::string text_;
  bool first_ = true, first_item_ = true;
};

void runSample(const SampleArgs& args, bool n_s_given) {
  const double cost = parseCost(args.cost);
  const auto count =
      static_cast<std::int64_t>(parseUnsigned("--count", args.count, limits::kSamples));
  const std::uint64_t seed = parseSeed("--seed", args.seed);
  int n_s = 0;
  if (n_s_given) n_s = parseInt("--n-s", args.n_s, limits::kAttempts);
  // The registry's options are the sampler's (their values, names and messages come from it).
  StrategyOptions choice;
  for (const auto& [key, text] :
       {std::pair{"sampler", &args.sampler}, {"proposal", &args.proposal}}) {
    if (!text->empty()) choice.set(findStrategyOption(key), *text);
  }

  const auto [problem, config] = loadProblemArgument(args.problem);
  if (!n_s_given) n_s = config.tie.n_s;
  const ReachLibrary library = ReachLibrary::build(problem, ReachOptions::fromParams(config.tie));
  const SamplerOptions options = timeInformedSamplerOptions(choice, n_s);
  const kernels::PackedLibrary packed(library);
  const kernels::BatchedSampler sampler(packed, problem.state_bounds, options);

  StreamedObject doc;
  doc.field("problem", problem.name);
  doc.field("cost", cost);
  doc.field("sampler", toString(options.sampler));
  doc.field("proposal", toString(options.resolvedProposal()));
  doc.beginArray("samples");
  const int n = library.dimension();
  const auto chunk = static_cast<std::size_t>(std::min(count, kChunk));
  std::vector<double> x(chunk * std::size_t(n)), t(chunk);
  std::vector<std::uint8_t> fallback(chunk);
  std::vector<std::int32_t> attempts(chunk), candidates(chunk);
  std::uint64_t fallbacks = 0, candidates_total = 0;
  Eigen::VectorXd state(n);
  for (std::int64_t first = 0; first < count; first += kChunk) {
    const auto size = static_cast<std::size_t>(std::min(kChunk, count - first));
    const kernels::SampleOutputView out{std::span(x).first(size * std::size_t(n)),
                                        n,
                                        std::span(t).first(size),
                                        std::span(fallback).first(size),
                                        std::span(attempts).first(size),
                                        std::span(candidates).first(size)};
    fallbacks += sampler.sampleParallel(cost, seed, static_cast<std::uint64_t>(first), out);
    for (std::size_t j = 0; j < size; ++j) {
      candidates_total += std::uint64_t(candidates[j]);
      state = Eigen::Map<const Eigen::VectorXd>(out.x().state(j), n);
      doc.item({{"x", toJson(state)}, {"t", t[j]}, {"fallback", fallback[j] != 0}});
    }
  }
  doc.endArray();
  doc.field("calls", std::uint64_t(count));
  doc.field("fallbacks", fallbacks);
  if (options.sampler == SamplerKind::uniform) doc.field("candidates", candidates_total);
  doc.close();
}

}  // namespace

void addSampleCommand(CLI::App& app) {
  auto args = std::make_shared<SampleArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sample",
      "Draw samples of the time-informed set (Algorithm 1 or the uniform sampler), as JSON");
  addProblemArgument(*cmd, args->problem);
  cmd->add_option("--cost", args->cost, "Current best cost T (> 0, finite)")->required();
  cmd->add_option("--count", args->count, "Number of samples N, " + limits::kSamples.rangeText())
      ->required();
  cmd->add_option("--seed", args->seed, "Seed S, 0 to 2^64 - 1; sample i uses stream (S, i)")
      ->capture_default_str();
  CLI::Option* n_s =
      cmd->add_option("--n-s", args->n_s,
                      "Attempts before the uniform fallback, " + limits::kAttempts.rangeText() +
                          " (default: the problem's tie.n_s)");
  for (const auto& [key, target] :
       {std::pair{"sampler", &args->sampler}, {"proposal", &args->proposal}}) {
    const StrategyOption& option = findStrategyOption(key);
    cmd->add_option(option.flag(), *target,
                    std::string(option.description) + ": " + option.valueList())
        ->capture_default_str()
        ->check(optionValidator(option));
  }
  cmd->callback([args, n_s] { runSample(*args, n_s->count() > 0); });
}

}  // namespace tie::cli
