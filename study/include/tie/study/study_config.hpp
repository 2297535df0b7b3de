#pragma once
// What a study runs: planner configurations (a base planner plus the study axes it varies), and
// the trial list (problem x planner x trial). A configuration's label names it everywhere: the
// `strategy` column of results.csv, the planner name in the OMPL logs, the record file names.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tie/engine/input_reporter.hpp"
#include "tie/planners/plan_clock.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie::study {

// The planners a study can run: our batch-aware SST with each strategy of the registry
// (tie/planners/strategy_registry.hpp), OMPL 1.5.2's control::SST, and OMPL's SST drawing its
// samples from tie's TimeInformedStateSampler.
struct OmplPlannerInfo {
  const char* name;
  const char* description;
  bool uses_library;
};
inline constexpr OmplPlannerInfo kOmplPlanners[] = {
    {"ompl-sst", "OMPL 1.5.2's control::SST on the same propagation, validity and time cost",
     false},
    {"ompl-sst+tie-sampler", "the same OMPL SST drawing its samples from tie's Alg. 1", true},
};
// The registry's strategies, then the OMPL planners.
std::vector<std::string> studyPlannerNames();

struct PlannerConfig {
  std::string base;                 // one of studyPlannerNames()
  std::optional<int> n_s;           // Alg. 1 attempts (planners that sample with Alg. 1)
  std::optional<int> directions;    // direction-tight ellipsoids per grid point (idem)
  std::optional<int> batch;         // samples per round (our SST only)
  std::optional<int> threads;       // worker threads (our SST only)
  StrategyOptions options;          // the strategy's options (its defaults where not varied)
  std::vector<std::string> varied;  // keys of the registry options this configuration varies

  bool isOmpl() const { return base.rfind("ompl-", 0) == 0; }
  bool usesReachLibrary() const;
  // "tie", or "tie n_s=5 batch=64 grid=paper": the base and every axis the study varies.
  std::string label() const;
};

// Everything that makes a configuration what it is (the options the planner reads, not only the
// varied ones), as stored in the study header and in every trial record: two trials are of the
// same planner iff these documents are equal.
nlohmann::ordered_json toJson(const PlannerConfig& c);
// Throws std::runtime_error naming what is missing or unknown.
PlannerConfig plannerConfigFromJson(const nlohmann::json& j);

// The study axes given on the command line; an unset axis is not varied (and not in labels).
struct StudyAxes {
  std::vector<int> n_s, directions, batch, threads;
  // Registry option key -> the values to vary it over (indices into StrategyOption::values).
  std::map<std::string, std::vector<std::string>> options;
};

// Every planner x every applicable combination of the axes, in command-line order.
std::vector<PlannerConfig> expandPlanners(const std::vector<std::string>& bases,
                                          const StudyAxes& axes);

// A file-name-safe form of a label ("tie n_s=5" -> "tie_n_s=5").
std::string fileSafe(const std::string& label);

struct TrialSpec {
  std::string problem_file;    // path of the problem file
  std::string problem;         // its name
  std::string problem_sha256;  // of the file's bytes when the study was set up
  PlannerConfig planner;
  int trial = 0;
  std::uint64_t seed = 0;  // the same for every planner of one trial number (paired trials)
};
nlohmann::ordered_json toJson(const TrialSpec& s);
TrialSpec trialSpecFromJson(const nlohmann::json& j);  // std::runtime_error if malformed

// A trial's budget: seconds on the study's clock, or an exact number of iterations (a trial's
// results then depend only on problem, planner, seed and budget, not on the machine's load).
struct Budget {
  std::optional<double> seconds;
  std::optional<std::uint64_t> iterations;

  bool operator==(const Budget&) const = default;
  std::string describe() const;  // "--time 20" or "--iterations 30000", as given
  // Where a trial records its snapshot: every 0.5 s and at the limit (seconds), or at
  // ceil(k N / 20) iterations for k = 1..20 (iterations).
  std::vector<double> recordPoints() const;
};

struct TrialSettings {
  Budget budget;
  ClockKind clock = ClockKind::process_cpu;
};

const char* clockName(ClockKind clock);  // "cpu" or "wall"

// The number as the study writes it ("0.5", "20"): the shortest text that reads back the same.
using input::numberText;

}  // namespace tie::study
