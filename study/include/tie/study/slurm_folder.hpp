#pragma once
// What the Slurm executor keeps in a study folder, DIR/slurm/:
//   tasks.json         the trials the last submission (or --dry-run) handed out, in chunks:
//                      {"tasks": [[trial, ...], ...]}, task K of the array runs chunk K
//   submission.json    {"array", "collect", "collected"}: the two job ids of the last
//                      submission, and whether its collection job has run
//   array.sh, collect.sh   the batch scripts (batch_scripts.hpp)
//   task-<array>_<K>.out, collect-<job>.out   what the jobs printed
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "tie/study/study_config.hpp"

namespace tie::study {

std::filesystem::path slurmFolder(const std::filesystem::path& dir);

struct Submission {
  std::uint64_t array = 0, collect = 0;
  bool collected = false;
};
// Nullopt when the folder has never been submitted; InputError if the file is malformed.
std::optional<Submission> readSubmission(const std::filesystem::path& dir);
void writeSubmission(const std::filesystem::path& dir, const Submission& s);

// Writes `pending` as tasks of `per_task` trials each (the last may have fewer); returns the
// number of tasks.
std::size_t writeTasks(const std::filesystem::path& dir, const std::vector<TrialSpec>& pending,
                       std::size_t per_task);
// InputError naming the file if it is missing or malformed.
std::vector<std::vector<TrialSpec>> readTasks(const std::filesystem::path& dir);
std::filesystem::path tasksFile(const std::filesystem::path& dir);

// Where task K of array job `array` writes its output (the array script's --output pattern).
std::filesystem::path taskOutput(const std::filesystem::path& dir, std::uint64_t array, int task);

}  // namespace tie::study
