#include "tie/study/slurm_folder.hpp"

#include <nlohmann/json.hpp>

#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/frontend/atomic_file.hpp"
#include "tie/study/json_fields.hpp"
#include "tie/study/study_folder.hpp"

namespace tie::study {
namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

fs::path submissionFile(const fs::path& dir) {
  return slurmFolder(dir) / "submission.json";
}

}  // namespace

fs::path slurmFolder(const fs::path& dir) {
  return dir / "slurm";
}

std::optional<Submission> readSubmission(const fs::path& dir) {
  const fs::path file = submissionFile(dir);
  std::error_code ec;
  if (fs::symlink_status(file, ec).type() == fs::file_type::not_found) return std::nullopt;
  try {
    const json j = parseDocument(readStudyFile(file));
    return Submission{unsignedValue(field(j, "array"), fieldName("array")),
                      unsignedValue(field(j, "collect"), fieldName("collect")),
                      boolValue(field(j, "collected"), fieldName("collected"))};
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not a Slurm submission record (" + e.what() + ")");
  }
}

void writeSubmission(const fs::path& dir, const Submission& s) {
  const ordered_json j = {{"array", s.array}, {"collect", s.collect}, {"collected", s.collected}};
  frontend::writeFileAtomically(submissionFile(dir), j.dump(2) + "\n");
}

fs::path tasksFile(const fs::path& dir) {
  return slurmFolder(dir) / "tasks.json";
}

std::size_t writeTasks(const fs::path& dir, const std::vector<TrialSpec>& pending,
                       std::size_t per_task) {
  ordered_json tasks = ordered_json::array();
  for (std::size_t i = 0; i < pending.size(); i += per_task) {
    ordered_json chunk = ordered_json::array();
    for (std::size_t k = i; k < std::min(pending.size(), i + per_task); ++k)
      chunk.push_back(toJson(pending[k]));
    tasks.push_back(chunk);
  }
  makeStudyFolders(dir, slurmFolder(dir).lexically_relative(dir));
  const std::string text = ordered_json{{"tasks", tasks}}.dump() + "\n";
  // Every task reads the list back, which it could not do past the limit of a study's files.
  if (std::int64_t(text.size()) > limits::kStudyFileBytes)
    throw InputError(tasksFile(dir).string() + ": the task list of " +
                     std::to_string(pending.size()) + " trials would be larger than " +
                     std::to_string(limits::kStudyFileBytes) +
                     " bytes; submit the study in parts (fewer problems or planners at a time)");
  frontend::writeFileAtomically(tasksFile(dir), text);
  return tasks.size();
}

std::vector<std::vector<TrialSpec>> readTasks(const fs::path& dir) {
  const fs::path file = tasksFile(dir);
  try {
    const json j = parseDocument(readStudyFile(file));
    std::vector<std::vector<TrialSpec>> tasks;
    for (const json& chunk : arrayValue(field(j, "tasks"), fieldName("tasks"))) {
      tasks.emplace_back();
      for (const json& spec : arrayValue(chunk, "task"))
        tasks.back().push_back(trialSpecFromJson(spec));
    }
    return tasks;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not a task list (" + e.what() + ")");
  }
}

fs::path taskOutput(const fs::path& dir, std::uint64_t array, int task) {
  return slurmFolder(dir) / ("task-" + std::to_string(array) + "_" + std::to_string(task) + ".out");
}

}  // namespace tie::study
