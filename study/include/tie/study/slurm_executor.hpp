#pragma once
// The Slurm executor. A submission writes the unfinished trials and the batch scripts into
// DIR/slurm/ (slurm_folder.hpp, batch_scripts.hpp), submits one job array (task K runs
// `tie study --out DIR --run-task K`) and a collection job (afterany the array:
// `tie study --out DIR --collect`) with sbatch (posix_spawn, no shell), and records their ids.
// Tasks write the same atomic records as the local executor, through the same code
// (local_executor.hpp, one trial per child process), so a study folder means the same whoever ran
// it. While a submission's jobs are queued or running, no other run or submission may write the
// folder.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tie/study/study_config.hpp"
#include "tie/study/study_store.hpp"

namespace tie::study {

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

// What a submission ended with: the line to print instead of a run's summary (without --wait,
// and with --dry-run: {"executor", "job", "collect_job", "submitted", "skipped", "out"}, or the
// scripts' paths), or, with --wait, what the summary needs.
struct SlurmOutcome {
  std::optional<nlohmann::ordered_json> line;
  std::optional<std::uint64_t> job;  // the array
  int ran = 0, failed = 0;
};

// Submits `pending` (the study's unfinished trials; `skipped` are finished). Bad input (no
// sbatch, sbatch refusing, an unwritable folder) is an InputError and nothing is submitted.
// With --wait, follows the jobs and reports every failed trial with its task's output file.
SlurmOutcome submitToSlurm(const StudyStore& store, const std::vector<TrialSpec>& pending,
                           int skipped, const SlurmOptions& options);

// `tie study --out DIR --run-task K`: runs the unfinished trials of chunk K of DIR/slurm/tasks.json
// one after another; returns how many failed.
int runSlurmTask(const StudyStore& store, int task);

// The trials of the folder's last submission that have no record, each with the Slurm output file
// of its task ({"trial", "output"}); empty if there was no submission.
nlohmann::ordered_json unfinishedSubmittedTrials(const StudyStore& store);

// Called by `--collect`: inside the submission's own collection job ($SLURM_JOB_ID), marks the
// submission as ended, so that later runs need not ask squeue.
void markSubmissionCollected(const StudyStore& store);

}  // namespace tie::study
