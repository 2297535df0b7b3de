#pragma once
// The local executor: every trial in its own child process (a fresh process per trial: OMPL's
// global random seed is set per trial, and a crash costs one trial only), at most `jobs` at once,
// each storing its record atomically. Used by `tie study` itself and by each task of a Slurm job
// array (`--run-task`), so both executors run a trial the same way.
#include <string>
#include <vector>

#include "tie/study/progress_line.hpp"
#include "tie/study/study_config.hpp"
#include "tie/study/study_store.hpp"

namespace tie::study {

struct LocalRun {
  int jobs = 1;
  // Append each finished trial's rows to results.csv (the tasks of a Slurm array do not: the
  // collection job rederives it once). A failed append removes that trial's record, so that
  // results.csv stays exactly the records' rows, starts no more trials, and ends the run with an
  // InputError naming results.csv once the running trials have ended.
  bool append_results = true;
  int total = 0, skipped = 0;  // for the progress line: the study's trials, finished before
};

struct RunCounts {
  int ran = 0, failed = 0;
};

RunCounts runLocally(const StudyStore& store, const std::vector<TrialSpec>& pending,
                     const TrialSettings& settings, const LocalRun& run);

// "toy2d / tie / trial 3".
std::string describe(const TrialSpec& spec);

}  // namespace tie::study
