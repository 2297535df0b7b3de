#pragma once
// The Slurm executor. A submission writes, into DIR/slurm/,
//   tasks.json     the unfinished trials, in chunks: task K of the array runs chunk K
//   array.sh       the job array's batch script: each task runs `tie study --out DIR --run-task K`
//   collect.sh     the collection job (afterany the array): `tie study --out DIR --collect`
//   submission.json   the two job ids, once both are submitted
// and submits both with sbatch (posix_spawn, no shell). Tasks write the same atomic records as
// the local executor, through the same code (local_executor.hpp, one trial per child process),
// so a study folder means the same whoever ran it. While a submission's jobs are queued or
// running, no other run or submission may write the folder.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study_config.hpp"
#include "study_store.hpp"

namespace tie::cli::study {

struct SlurmOptions {
  std::string partition;                 // empty: the cluster's default
  std::optional<int> max_running;        // the array throttle %K
  std::optional<long> time_seconds;      // a task's limit; derived from the budget if unset
  std::optional<int> trials_per_task;    // default: as few tasks as possible, <= 1000
  std::vector<std::string> sbatch_args;  // extra #SBATCH options, as given
  bool dry_run = false, wait = false;
};

// InputError for options that cannot work: text that cannot go into a batch script, an sbatch
// argument that is not an option, sbatch (or, with --wait, squeue) not on PATH. Before anything
// is written.
void checkSlurmOptions(const std::filesystem::path& dir, const SlurmOptions& options);

// InputError naming the jobs when the folder's last submission still has jobs queued or running
// (or when that cannot be told because squeue is missing).
void refuseActiveSubmission(const std::filesystem::path& dir);

// Submits `pending` (the study's unfinished trials; `skipped` are finished) and returns the JSON
// the command prints: without --wait {"executor", "job", "collect_job", "submitted", "skipped",
// "out"}; with --dry-run the scripts' paths; with --wait the local run's summary. Bad input
// (no sbatch, sbatch refusing, an unwritable folder) is an InputError and nothing is submitted.
// `failed` is set to the trials that failed (with --wait).
nlohmann::ordered_json submitToSlurm(const StudyStore& store, const std::vector<TrialSpec>& pending,
                                     int skipped, const SlurmOptions& options, int& failed);

// `tie study --out DIR --run-task K`: runs the unfinished trials of chunk K of DIR/slurm/tasks.json
// one after another; returns how many failed.
int runSlurmTask(const StudyStore& store, int task);

// The trials of the folder's last submission that have no record, each with the Slurm output file
// of its task ({"trial", "output"}); empty if there was no submission.
nlohmann::ordered_json unfinishedSubmittedTrials(const StudyStore& store);

// Called by `--collect`: inside the submission's own collection job ($SLURM_JOB_ID), marks the
// submission as ended, so that later runs need not ask squeue.
void markSubmissionCollected(const StudyStore& store);

}  // namespace tie::cli::study
