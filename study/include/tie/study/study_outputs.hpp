#pragma once
// The outputs a study derives from its trial records (always regenerated from all of them, so
// they are complete and consistent after any interruption):
//   * results.csv: one row per trial per recorded time point;
//   * <problem>.log: an OMPL benchmark log (the format ompl::tools::Benchmark writes, which
//     ompl_benchmark_statistics turns into the SQLite database Planner Arena opens).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tie/study/study_config.hpp"
#include "tie/study/trial_record.hpp"

namespace tie::study {

inline constexpr const char* kResultsCsvHeader =
    "problem,strategy,trial,seed,time,best_cost,iterations,vertices,candidates,"
    "rejected_by_inclusion,sampler_calls,fallbacks";

// Rows sorted by problem, strategy (label), trial and time; best_cost empty before the first
// solution, counters a planner cannot report empty.
std::string resultsCsv(std::vector<const TrialRecord*> records);

struct LogContext {
  std::string host, cpu, started;  // machine name, CPU model, study start (UTC)
  std::string problem_text;        // the problem file, for the log's setup block
  std::uint64_t seed = 0;
  Budget budget;
  double total_seconds = 0.0;
  std::string clock;
  int trials = 0;
};

// What `tie study` prints at the end of a run, the same for both executors:
// {"executor", ["job",] "out", "trials", "ran", "skipped", "failed", "stale", "time_limit" or
// "iterations", "clock", "files"}.
struct RunSummary {
  std::string executor, out;
  std::optional<std::uint64_t> job;  // the Slurm job array
  int trials = 0, ran = 0, skipped = 0, failed = 0, stale = 0;
  Budget budget;
  std::string clock;
  std::vector<std::string> files;
};
nlohmann::ordered_json toJson(const RunSummary& s);

// One log for one problem: every planner (label) found in `records`, its runs by trial number.
std::string omplLog(const std::string& problem, std::vector<const TrialRecord*> records,
                    const LogContext& context);

}  // namespace tie::study
