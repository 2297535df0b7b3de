#pragma once
// What a study runs: planner configurations (a base planner plus the study axes it varies), and
// the trial list (problem x planner x trial). A configuration's label names it everywhere: the
// `strategy` column of results.csv, the planner name in the OMPL logs, the record file names.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tie/planners/plan_clock.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie::cli::study {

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

// The study axes given on the command line; an unset axis is not varied (and not in labels).
struct StudyAxes {
  std::vector<int> n_s, directions, batch, threads;
  // Registry option key -> the values to vary it over (indices into StrategyOption::values).
  std::map<std::string, std::vector<int>> options;
};

// Every planner x every applicable combination of the axes, in command-line order.
std::vector<PlannerConfig> expandPlanners(const std::vector<std::string>& bases,
                                          const StudyAxes& axes);

// A file-name-safe form of a label ("tie n_s=5" -> "tie_n_s=5").
std::string fileSafe(const std::string& label);

struct TrialSpec {
  std::string problem_file;  // path of the problem file
  std::string problem;       // its name
  PlannerConfig planner;
  int trial = 0;
  std::uint64_t seed = 0;  // the same for every planner of one trial number (paired trials)
};

struct TrialSettings {
  double time_limit = 20.0;   // seconds per trial on `clock`
  double record_every = 0.5;  // seconds between recorded time points
  ClockKind clock = ClockKind::process_cpu;
};

}  // namespace tie::cli::study
