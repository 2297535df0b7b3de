#include "tie/study/batch_scripts.hpp"

#include <cmath>

#include "tie/engine/input_error.hpp"
#include "tie/frontend/atomic_file.hpp"
#include "tie/frontend/option_values.hpp"
#include "tie/study/slurm_folder.hpp"

namespace tie::study {
namespace fs = std::filesystem;

namespace {

constexpr long kCollectSeconds = 30 * 60;

// '...' for a POSIX shell (a batch script is one).
std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// An #SBATCH line; in double quotes when it has spaces (sbatch's parser removes them).
std::string directive(const std::string& option) {
  return "#SBATCH " +
         (option.find_first_of(" \t") == std::string::npos ? option : "\"" + option + "\"") + "\n";
}

// A folder in an --output pattern, where '%' starts a replacement and "%%" is a literal '%'.
std::string outputPattern(const fs::path& p) {
  std::string s;
  for (const char c : p.string()) s += c == '%' ? std::string("%%") : std::string(1, c);
  return s;
}

std::string tieExecutable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw EngineError("cannot find this tie executable (/proc/self/exe: " + ec.message() + ")");
  return exe.string();
}

// The lines both scripts end with: where they run, the user's options, the command.
std::string tail(const fs::path& dir, const BatchOptions& o, const std::string& mode) {
  std::string s = directive("--chdir=" + dir.string());
  if (!o.partition.empty()) s += directive("--partition=" + o.partition);
  for (const std::string& arg : o.sbatch_args) s += directive(arg);
  return s + "exec " + shellQuoted(tieExecutable()) + " study --out " + shellQuoted(dir.string()) +
         " " + mode + "\n";
}

}  // namespace

long defaultTaskSeconds(const Budget& budget, std::size_t trials_per_task) {
  const long per_trial = budget.seconds ? long(std::ceil(2.0 * *budget.seconds)) + 300 : 3600;
  return (long(trials_per_task) * per_trial + 59) / 60 * 60;
}

void checkBatchText(const std::string& what, const std::string& text) {
  if (text.find_first_of("\n\r\"\\") != std::string::npos)
    throw InputError(what + ": '" + text +
                     "' cannot go into a batch script (no newlines, double quotes or "
                     "backslashes)");
}

BatchScripts writeBatchScripts(const fs::path& dir, const BatchOptions& o) {
  const fs::path folder = slurmFolder(dir);
  BatchScripts s{folder / "array.sh", folder / "collect.sh"};
  std::string array = "#!/bin/sh\n# tie study: task K runs chunk K of " + tasksFile(dir).string() +
                      " (written by tie study --executor slurm)\n";
  array += directive("--job-name=tie-study");
  array += directive("--array=0-" + std::to_string(o.tasks - 1) +
                     (o.max_running ? "%" + std::to_string(*o.max_running) : ""));
  array += directive("--output=" + outputPattern(folder) + "/task-%A_%a.out");
  array += directive("--time=" + frontend::slurmTime(o.task_seconds));
  array += directive("--ntasks=1");
  array += directive("--cpus-per-task=" + std::to_string(o.cpus_per_task));
  array += tail(dir, o, "--run-task \"$SLURM_ARRAY_TASK_ID\"");
  frontend::writeFileAtomically(s.array, array);

  std::string collect = "#!/bin/sh\n# tie study: rederives results.csv and the OMPL logs of " +
                        dir.string() +
                        " from its records once the job array has ended (written by tie study "
                        "--executor slurm)\n";
  collect += directive("--job-name=tie-study-collect");
  collect += directive("--output=" + outputPattern(folder) + "/collect-%j.out");
  collect += directive("--time=" + frontend::slurmTime(kCollectSeconds));
  collect += directive("--ntasks=1");
  collect += directive("--cpus-per-task=1");
  collect += tail(dir, o, "--collect");
  frontend::writeFileAtomically(s.collect, collect);
  return s;
}

}  // namespace tie::study
