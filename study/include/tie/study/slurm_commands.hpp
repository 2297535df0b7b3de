#pragma once
// Slurm's command-line tools as the Slurm executor uses them: found on PATH, started without a
// shell (subprocess.hpp), their answers read.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tie/frontend/subprocess.hpp"

namespace tie::study {

// The path of `name` (sbatch, squeue, scancel) on PATH; InputError naming it and PATH otherwise.
std::string slurmProgram(const std::string& name);

// What a program said: its stderr (or stdout if it printed nothing there), lines joined by "; ".
std::string programMessage(const frontend::ProgramOutput& r);

// The job id `sbatch --parsable` prints ("123" or "123;cluster"); EngineError if there is none.
std::uint64_t parsableJobId(const std::string& out);

// One line of `squeue -h -r -o "%i %T"`: a job, or one task of an array job, and its state.
struct QueueEntry {
  std::uint64_t job = 0;
  std::optional<int> task;  // the array index
  std::string state;        // PENDING, RUNNING, COMPLETING, ...

  bool running() const;  // holds a node (running, completing, configuring)
};

// The queued or running jobs (and array tasks) among `jobs`; a job that has left the controller
// is simply absent. EngineError when squeue fails otherwise.
std::vector<QueueEntry> queuedJobs(const std::string& squeue,
                                   const std::vector<std::uint64_t>& jobs);

}  // namespace tie::study
