#include "tie/study/slurm_commands.hpp"

#include <charconv>
#include <cstdlib>
#include <sstream>

#include "tie/engine/input_error.hpp"

namespace tie::study {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

}  // namespace

std::string slurmProgram(const std::string& name) {
  if (auto path = frontend::findOnPath(name)) return *path;
  const char* path = std::getenv("PATH");
  throw InputError("--executor slurm: " + name + " not found on PATH (" +
                   std::string(path ? path : "") + "); is this a Slurm login node?");
}

std::string programMessage(const frontend::ProgramOutput& r) {
  std::istringstream lines(r.err.empty() ? r.out : r.err);
  std::string m;
  for (std::string line; std::getline(lines, line);)
    if (!trimmed(line).empty()) m += (m.empty() ? "" : "; ") + trimmed(line);
  return m.empty() ? "exit status " + std::to_string(r.status) : m;
}

std::uint64_t parsableJobId(const std::string& out) {
  const std::string text = trimmed(out.substr(0, out.find(';')));
  std::uint64_t id = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc() || end != text.data() + text.size() || id == 0)
    throw EngineError("sbatch printed no job id ('" + trimmed(out) + "')");
  return id;
}

bool QueueEntry::running() const {
  return state == "RUNNING" || state == "COMPLETING" || state == "CONFIGURING";
}

std::vector<QueueEntry> queuedJobs(const std::string& squeue,
                                   const std::vector<std::uint64_t>& jobs) {
  std::string ids;
  for (const std::uint64_t j : jobs) ids += (ids.empty() ? "" : ",") + std::to_string(j);
  const frontend::ProgramOutput r =
      frontend::runProgram(squeue, {"-h", "-r", "-j", ids, "-o", "%i %T"});
  if (r.status != 0) {
    // squeue -j with ids the controller has forgotten (all of them) fails with this message.
    if (r.err.find("Invalid job id") != std::string::npos) return {};
    throw EngineError("squeue failed: " + programMessage(r));
  }
  std::vector<QueueEntry> entries;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const auto space = line.find(' ');
    if (space == std::string::npos) continue;
    QueueEntry e;
    e.state = trimmed(line.substr(space + 1));
    const std::string id = line.substr(0, space);  // "123" or "123_4"
    const auto underscore = id.find('_');
    const std::string job = id.substr(0, underscore);
    if (std::from_chars(job.data(), job.data() + job.size(), e.job).ec != std::errc()) continue;
    if (underscore != std::string::npos) {
      int task = -1;
      const std::string t = id.substr(underscore + 1);
      if (std::from_chars(t.data(), t.data() + t.size(), task).ec == std::errc() && task >= 0)
        e.task = task;
    }
    entries.push_back(e);
  }
  return entries;
}

}  // namespace tie::study
