#include "slurm_executor.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "../atomic_file.hpp"
#include "../cli_common.hpp"
#include "json_fields.hpp"
#include "local_executor.hpp"
#include "option_values.hpp"
#include "progress_line.hpp"
#include "study_outputs.hpp"
#include "subprocess.hpp"
#include "tie/engine/input_error.hpp"

namespace tie::cli::study {
namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

// A job array has at most this many tasks by default (Slurm's MaxArraySize is 1001).
constexpr std::size_t kMaxTasks = 1000;
// A task's default time limit per trial: twice a time budget plus set-up, or an hour for an
// iteration budget (whose duration is not known in advance; give --slurm-time for long ones).
long defaultSecondsPerTrial(const Budget& b) {
  return b.seconds ? long(std::ceil(2.0 * *b.seconds)) + 300 : 3600;
}
constexpr long kCollectSeconds = 30 * 60;

fs::path slurmDir(const StudyStore& store) {
  return store.dir() / "slurm";
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  std::size_t start = 0;
  while (start < s.size() && (s[start] == '\n' || s[start] == ' ')) ++start;
  return s.substr(start);
}

// The program's stderr (or stdout if it printed nothing there), its lines joined by "; ".
std::string programMessage(const ProgramOutput& r) {
  std::istringstream lines(r.err.empty() ? r.out : r.err);
  std::string m;
  for (std::string line; std::getline(lines, line);)
    if (!trimmed(line).empty()) m += (m.empty() ? "" : "; ") + trimmed(line);
  return m.empty() ? "exit status " + std::to_string(r.status) : m;
}

// A program a submission needs; InputError naming it and PATH otherwise.
std::string slurmProgram(const std::string& name) {
  if (auto path = findOnPath(name)) return *path;
  const char* path = std::getenv("PATH");
  throw InputError("--executor slurm: " + name + " not found on PATH (" +
                   std::string(path ? path : "") + "); is this a Slurm login node?");
}

// '...' for a POSIX shell (the batch script is one).
std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// An #SBATCH line's value: in double quotes when it has spaces (sbatch's parser removes them).
std::string directive(const std::string& option) {
  return "#SBATCH " +
         (option.find_first_of(" \t") == std::string::npos ? option : "\"" + option + "\"");
}

// A folder in an --output pattern, where '%' starts a replacement and "%%" is a literal '%'.
std::string outputPattern(const fs::path& p) {
  std::string s;
  for (const char c : p.string()) s += c == '%' ? std::string("%%") : std::string(1, c);
  return s;
}

// Text that can go into an #SBATCH line (no newline, no double quote, no backslash).
void checkDirectiveText(const std::string& what, const std::string& text) {
  if (text.find_first_of("\n\r\"\\") != std::string::npos)
    throw InputError(what + ": '" + text +
                     "' cannot go into a batch script (no newlines, double quotes or "
                     "backslashes)");
}

// The job id sbatch --parsable prints ("123" or "123;cluster").
std::uint64_t jobId(const std::string& out) {
  const std::string text = trimmed(out.substr(0, out.find(';')));
  std::uint64_t id = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc() || end != text.data() + text.size() || id == 0)
    throw EngineError("sbatch printed no job id ('" + trimmed(out) + "')");
  return id;
}

struct Submission {
  std::uint64_t array = 0, collect = 0;
  bool collected = false;
};

fs::path submissionFile(const fs::path& dir) {
  return dir / "slurm" / "submission.json";
}

std::optional<Submission> readSubmission(const fs::path& dir) {
  const fs::path file = submissionFile(dir);
  if (!fs::exists(file)) return std::nullopt;
  try {
    const json j = json::parse(readTextFile(file.string()));
    return Submission{unsignedValue(field(j, "array"), fieldName("array")),
                      unsignedValue(field(j, "collect"), fieldName("collect")),
                      boolValue(field(j, "collected"), fieldName("collected"))};
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not a Slurm submission record (" + e.what() + ")");
  }
}

void writeSubmission(const fs::path& dir, const Submission& s) {
  writeFileAtomically(
      submissionFile(dir),
      ordered_json{{"array", s.array}, {"collect", s.collect}, {"collected", s.collected}}.dump(2) +
          "\n");
}

// squeue's view of jobs: "<id>[_<task>] <STATE>" per line, one per array task (-r). A job that
// has left the controller is absent (squeue calls an unknown id invalid).
struct QueueEntry {
  std::uint64_t job = 0;
  std::optional<int> task;
  std::string state;
};
std::vector<QueueEntry> queued(const std::string& squeue, const std::vector<std::uint64_t>& jobs) {
  std::string ids;
  for (const std::uint64_t j : jobs) ids += (ids.empty() ? "" : ",") + std::to_string(j);
  const ProgramOutput r = runProgram(squeue, {"-h", "-r", "-j", ids, "-o", "%i %T"});
  if (r.status != 0) {
    if (r.err.find("Invalid job id") != std::string::npos) return {};
    throw EngineError("squeue failed: " + programMessage(r));
  }
  std::vector<QueueEntry> entries;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const auto space = line.find(' ');
    if (space == std::string::npos) continue;
    QueueEntry e;
    const std::string id = line.substr(0, space);
    e.state = trimmed(line.substr(space + 1));
    const auto underscore = id.find('_');
    const std::string job = id.substr(0, underscore);
    std::from_chars(job.data(), job.data() + job.size(), e.job);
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

// DIR/slurm/tasks.json: {"tasks": [[trial, ...], ...]}.
fs::path tasksFile(const StudyStore& store) {
  return slurmDir(store) / "tasks.json";
}

std::vector<std::vector<TrialSpec>> readTasks(const StudyStore& store) {
  const fs::path file = tasksFile(store);
  try {
    const json j = json::parse(readTextFile(file.string()));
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

fs::path taskOutput(const StudyStore& store, std::uint64_t array, int task) {
  return slurmDir(store) / ("task-" + std::to_string(array) + "_" + std::to_string(task) + ".out");
}

// The batch scripts' common #SBATCH lines.
std::string commonDirectives(const StudyStore& store, const SlurmOptions& o) {
  std::string s;
  s += directive("--chdir=" + store.dir().string()) + "\n";
  if (!o.partition.empty()) s += directive("--partition=" + o.partition) + "\n";
  for (const std::string& arg : o.sbatch_args) s += directive(arg) + "\n";
  return s;
}

std::string tieBinary() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw EngineError("cannot find this tie executable (/proc/self/exe: " + ec.message() + ")");
  return exe.string();
}

struct Scripts {
  fs::path array, collect;
  std::size_t tasks = 0;
};

// Writes tasks.json, array.sh and collect.sh (InputError naming a file that cannot be written).
Scripts writeScripts(const StudyStore& store, const std::vector<TrialSpec>& pending,
                     const SlurmOptions& o) {
  const std::size_t per_task =
      o.trials_per_task ? std::size_t(*o.trials_per_task)
                        : std::max<std::size_t>(1, (pending.size() + kMaxTasks - 1) / kMaxTasks);
  ordered_json tasks = ordered_json::array();
  int threads = 1;
  for (std::size_t i = 0; i < pending.size(); i += per_task) {
    ordered_json chunk = ordered_json::array();
    for (std::size_t k = i; k < std::min(pending.size(), i + per_task); ++k) {
      chunk.push_back(toJson(pending[k]));
      threads = std::max(threads, pending[k].planner.threads.value_or(1));
    }
    tasks.push_back(chunk);
  }
  Scripts s;
  s.tasks = tasks.size();
  const fs::path dir = slurmDir(store);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create it (" + ec.message() + ")");
  writeFileAtomically(tasksFile(store), ordered_json{{"tasks", tasks}}.dump() + "\n");

  const long per_trial = defaultSecondsPerTrial(store.header().budget);
  const long task_seconds = o.time_seconds.value_or((long(per_task) * per_trial + 59) / 60 * 60);
  const std::string tie = shellQuoted(tieBinary()), out = shellQuoted(store.dir().string());
  std::string array = "#!/bin/sh\n";
  array += "# tie study: " + std::to_string(pending.size()) + " trials of " + store.dir().string() +
           " in " + std::to_string(s.tasks) +
           " tasks; task K runs chunk K of slurm/tasks.json (written by tie study --executor "
           "slurm)\n";
  array += directive("--job-name=tie-study") + "\n";
  array += directive("--array=0-" + std::to_string(s.tasks - 1) +
                     (o.max_running ? "%" + std::to_string(*o.max_running) : "")) +
           "\n";
  array += directive("--output=" + outputPattern(dir) + "/task-%A_%a.out") + "\n";
  array += directive("--time=" + slurmTime(task_seconds)) + "\n";
  array += directive("--ntasks=1") + "\n";
  array += directive("--cpus-per-task=" + std::to_string(threads)) + "\n";
  array += commonDirectives(store, o);
  array += "exec " + tie + " study --out " + out + " --run-task \"$SLURM_ARRAY_TASK_ID\"\n";
  s.array = dir / "array.sh";
  writeFileAtomically(s.array, array);

  std::string collect = "#!/bin/sh\n";
  collect += "# tie study: rederives results.csv and the OMPL logs of " + store.dir().string() +
             " from its records once the job array has ended (written by tie study --executor "
             "slurm)\n";
  collect += directive("--job-name=tie-study-collect") + "\n";
  collect += directive("--output=" + outputPattern(dir) + "/collect-%j.out") + "\n";
  collect += directive("--time=" + slurmTime(kCollectSeconds)) + "\n";
  collect += directive("--ntasks=1") + "\n";
  collect += directive("--cpus-per-task=1") + "\n";
  collect += commonDirectives(store, o);
  collect += "exec " + tie + " study --out " + out + " --collect\n";
  s.collect = dir / "collect.sh";
  writeFileAtomically(s.collect, collect);
  return s;
}

// Follows the array and the collection job with squeue until both have left the queue; returns
// the number of failed trials (each reported on stderr with its task's output file).
int follow(const StudyStore& store, const Submission& sub,
           const std::vector<std::vector<TrialSpec>>& tasks, int skipped, int total) {
  const std::string squeue = slurmProgram("squeue");
  ProgressLine line(total, skipped);
  std::vector<bool> over(tasks.size(), false);  // left the queue, its failures reported
  int trials = 0, failed = 0, squeue_failures = 0, last_done = -1;
  for (const auto& t : tasks) trials += int(t.size());
  // Before a trial has ended, one is guessed at its time budget (or a second).
  const double guess = store.header().budget.seconds.value_or(1.0) + 0.5;
  for (;;) {
    std::vector<QueueEntry> entries;
    try {
      entries = queued(squeue, {sub.array, sub.collect});
      squeue_failures = 0;
    } catch (const EngineError&) {
      // The controller may be restarting: give it a minute before giving up.
      if (++squeue_failures > 30) throw;
      std::this_thread::sleep_for(std::chrono::seconds(2));
      continue;
    }
    std::set<int> active;
    int running_tasks = 0;
    bool collect_active = false;
    for (const QueueEntry& e : entries) {
      if (e.job == sub.collect) collect_active = true;
      if (e.job != sub.array || !e.task) continue;
      active.insert(*e.task);
      if (e.state == "RUNNING" || e.state == "COMPLETING" || e.state == "CONFIGURING")
        ++running_tasks;
    }
    int done = 0;
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      for (const TrialSpec& spec : tasks[k]) done += fs::exists(store.recordPath(spec));
      if (over[k] || active.count(int(k))) continue;
      // A task that has left the queue is over: its trials without a record failed.
      over[k] = true;
      for (const TrialSpec& spec : tasks[k]) {
        if (store.finished(spec)) continue;
        ++failed;
        line.message("study: " + describe(spec) + " failed in Slurm task " + std::to_string(k) +
                     " of job " + std::to_string(sub.array) +
                     " (its output: " + taskOutput(store, sub.array, int(k)).string() +
                     "); rerun the command to retry it");
      }
    }
    const int running = std::max(0, std::min(running_tasks, trials - done - failed));
    const int waiting = std::max(0, trials - done - failed - running);
    const double per_trial = done ? line.elapsedSeconds() * std::max(1, running) / done : guess;
    line.show({skipped + done, running, waiting, failed,
               double(running + waiting) * per_trial / std::max(1, running)},
              done != last_done);
    last_done = done;
    if (active.empty() && !collect_active) break;
    std::this_thread::sleep_for(std::chrono::seconds(2));
  }
  line.finish();
  return failed;
}

}  // namespace

void refuseActiveSubmission(const fs::path& dir) {
  const std::optional<Submission> sub = readSubmission(dir);
  if (!sub || sub->collected) return;
  const std::string jobs = std::to_string(sub->array) + " and " + std::to_string(sub->collect);
  const std::optional<std::string> squeue = findOnPath("squeue");
  if (!squeue)
    throw InputError(dir.string() + ": cannot tell whether the Slurm jobs " + jobs + " of " +
                     submissionFile(dir).string() +
                     " have ended (squeue is not on PATH); if they have, delete that file");
  if (!queued(*squeue, {sub->array, sub->collect}).empty())
    throw InputError(dir.string() + ": the Slurm jobs " + jobs +
                     " of an earlier submission are still queued or running on this folder "
                     "(wait for them, or scancel " +
                     std::to_string(sub->array) + " " + std::to_string(sub->collect) + ")");
}

void checkSlurmOptions(const fs::path& dir, const SlurmOptions& o) {
  checkDirectiveText("--out", dir.string());
  checkDirectiveText("--slurm-partition", o.partition);
  for (const std::string& arg : o.sbatch_args) {
    checkDirectiveText("--slurm-sbatch-arg", arg);
    if (!arg.starts_with("-"))
      throw InputError("--slurm-sbatch-arg: '" + arg +
                       "' is not an sbatch option (write it as --slurm-sbatch-arg=--mem=4G)");
  }
  if (!o.dry_run) {
    slurmProgram("sbatch");
    if (o.wait) slurmProgram("squeue");
  }
}

ordered_json submitToSlurm(const StudyStore& store, const std::vector<TrialSpec>& pending,
                           int skipped, const SlurmOptions& o, int& failed) {
  failed = 0;
  checkSlurmOptions(store.dir(), o);
  const std::string sbatch = o.dry_run ? "" : slurmProgram("sbatch");
  const int total = int(pending.size()) + skipped;
  RunSummary summary;
  summary.executor = "slurm";
  summary.out = store.dir().string();
  summary.trials = total;
  summary.skipped = skipped;
  summary.budget = store.header().budget;
  summary.clock = store.header().clock;
  if (pending.empty()) {  // nothing to submit
    for (const fs::path& f : store.writeDerived()) summary.files.push_back(f.string());
    if (o.wait) return toJson(summary);
    return {{"executor", "slurm"}, {"job", nullptr},     {"collect_job", nullptr},
            {"submitted", 0},      {"skipped", skipped}, {"out", store.dir().string()}};
  }
  const Scripts scripts = writeScripts(store, pending, o);
  if (o.dry_run)
    return {{"executor", "slurm"},
            {"dry_run", true},
            {"script", scripts.array.string()},
            {"collect_script", scripts.collect.string()},
            {"tasks", scripts.tasks},
            {"submitted", 0},
            {"pending", pending.size()},
            {"skipped", skipped},
            {"out", store.dir().string()}};

  const ProgramOutput a = runProgram(sbatch, {"--parsable", scripts.array.string()});
  if (a.status != 0)
    throw InputError("--executor slurm: sbatch refused the job array " + scripts.array.string() +
                     ": " + programMessage(a));
  Submission sub;
  sub.array = jobId(a.out);
  const ProgramOutput c =
      runProgram(sbatch, {"--parsable", "--dependency=afterany:" + std::to_string(sub.array),
                          scripts.collect.string()});
  if (c.status != 0) {
    // Nothing half-submitted: the array goes too.
    runProgram(slurmProgram("scancel"), {std::to_string(sub.array)});
    throw InputError("--executor slurm: sbatch refused the collection job " +
                     scripts.collect.string() + ": " + programMessage(c) + " (job array " +
                     std::to_string(sub.array) + " was cancelled)");
  }
  sub.collect = jobId(c.out);
  writeSubmission(store.dir(), sub);
  if (!o.wait)
    return {{"executor", "slurm"},         {"job", sub.array},   {"collect_job", sub.collect},
            {"submitted", pending.size()}, {"skipped", skipped}, {"out", store.dir().string()}};

  failed = follow(store, sub, readTasks(store), skipped, total);
  int ran = 0;
  for (const TrialSpec& spec : pending) ran += store.finished(spec);
  summary.job = sub.array;
  summary.ran = ran;
  summary.failed = failed;
  for (const fs::path& f : store.writeDerived()) summary.files.push_back(f.string());
  return toJson(summary);
}

int runSlurmTask(const StudyStore& store, int task) {
  const std::vector<std::vector<TrialSpec>> tasks = readTasks(store);
  if (task < 0 || task >= int(tasks.size()))
    throw InputError("--run-task: " + std::to_string(task) + " is not a task of " +
                     tasksFile(store).string() + " (0 to " + std::to_string(int(tasks.size()) - 1) +
                     ")");
  std::vector<TrialSpec> pending;
  for (const TrialSpec& spec : tasks[std::size_t(task)])
    if (!store.finished(spec)) pending.push_back(spec);
  TrialSettings settings;
  settings.budget = store.header().budget;
  settings.clock = store.header().clock == "cpu" ? ClockKind::process_cpu : ClockKind::wall;
  LocalRun run;
  run.jobs = 1;
  run.derive_outputs = false;  // the collection job does it once
  run.total = int(tasks[std::size_t(task)].size());
  run.skipped = run.total - int(pending.size());
  return runLocally(store, pending, settings, run).failed;
}

ordered_json unfinishedSubmittedTrials(const StudyStore& store) {
  ordered_json out = ordered_json::array();
  const std::optional<Submission> sub = readSubmission(store.dir());
  if (!sub || !fs::exists(tasksFile(store))) return out;
  const std::vector<std::vector<TrialSpec>> tasks = readTasks(store);
  for (int k = 0; k < int(tasks.size()); ++k)
    for (const TrialSpec& spec : tasks[std::size_t(k)])
      if (!store.finished(spec))
        out.push_back(
            {{"trial", describe(spec)}, {"output", taskOutput(store, sub->array, k).string()}});
  return out;
}

void markSubmissionCollected(const StudyStore& store) {
  std::optional<Submission> sub = readSubmission(store.dir());
  const char* job = std::getenv("SLURM_JOB_ID");
  if (!sub || !job || std::to_string(sub->collect) != job) return;
  sub->collected = true;
  writeSubmission(store.dir(), *sub);
}

}  // namespace tie::cli::study
