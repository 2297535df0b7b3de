#pragma once
// The outputs a study derives from its trial records:
//   * results.csv: one row per trial per recorded time point, the rows of each record appended as
//     its trial finishes (resultsRows) and the whole file rederived, sorted, by --collect
//     (resultsCsv);
//   * <problem>.log: an OMPL benchmark log (the format ompl::tools::Benchmark writes, which
//     ompl_benchmark_statistics turns into the SQLite database Planner Arena opens), written from
//     all records at the end of a run and by --collect.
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

// One record's rows, in time order; best_cost empty before the first solution, counters a planner
// cannot report empty.
std::string resultsRows(const TrialRecord& record);
// The header, then every record's rows, sorted by problem, strategy (label) and trial.
std::string resultsCsv(std::vector<const TrialRecord*> records);

// How many trials of one planner on one problem solved it.
struct SolvedCell {
  std::string problem, planner;
  int solved = 0, trials = 0;  // trials: those with a record
};
// Every problem x label (in the given orders), counting the records of trials 1..trials.
std::vector<SolvedCell> solvedCells(const std::vector<TrialRecord>& records,
                                    const std::vector<std::string>& problems,
                                    const std::vector<std::string>& labels, int trials);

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
// "iterations", "clock", "solved": [{"problem", "planner", "solved", "trials"}, ...], "files"}.
struct RunSummary {
  std::string executor, out;
  std::optional<std::uint64_t> job;  // the Slurm job array
  int trials = 0, ran = 0, skipped = 0, failed = 0, stale = 0;
  Budget budget;
  std::string clock;
  std::vector<SolvedCell> solved;
  std::vector<std::string> files;
};
nlohmann::ordered_json toJson(const RunSummary& s);

// One log for one problem: every planner (label) found in `records`, its runs by trial number.
std::string omplLog(const std::string& problem, std::vector<const TrialRecord*> records,
                    const LogContext& context);

}  // namespace tie::study
