#pragma once
// The Slurm executor's batch scripts, DIR/slurm/array.sh and DIR/slurm/collect.sh: #SBATCH
// lines for every option (so that `sbatch --test-only` and a hand-made `sbatch` see exactly
// what a submission submits), then one `exec` of this very tie executable with quoted arguments.
//   array.sh     --array=0-(T-1)[%K], one task per chunk of tasks.json:
//                tie study --out DIR --run-task $SLURM_ARRAY_TASK_ID
//   collect.sh   tie study --out DIR --collect (submitted with --dependency=afterany:<array>)
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tie/study/study_config.hpp"

namespace tie::study {

struct BatchOptions {
  std::size_t tasks = 0;
  std::optional<int> max_running;  // the array throttle
  long task_seconds = 0;           // a task's time limit
  int cpus_per_task = 1;
  std::string partition;                 // empty: the cluster's default
  std::vector<std::string> sbatch_args;  // extra #SBATCH options for both scripts
};

// A task's default time limit: twice a time budget plus 5 minutes of set-up per trial, or an
// hour per trial for an iteration budget (whose duration is not known in advance); seconds, in
// whole minutes.
long defaultTaskSeconds(const Budget& budget, std::size_t trials_per_task);

// InputError when `text` cannot go into an #SBATCH line (a newline, double quote or backslash).
void checkBatchText(const std::string& what, const std::string& text);

struct BatchScripts {
  std::filesystem::path array, collect;
};
// Writes both scripts for the study folder `dir` (absolute); InputError naming a file that
// cannot be written.
BatchScripts writeBatchScripts(const std::filesystem::path& dir, const BatchOptions& o);

}  // namespace tie::study
