#include "tie/study/slurm_executor.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <set>
#include <thread>

#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/frontend/subprocess.hpp"
#include "tie/study/batch_scripts.hpp"
#include "tie/study/local_executor.hpp"
#include "tie/study/progress_line.hpp"
#include "tie/study/slurm_commands.hpp"
#include "tie/study/slurm_folder.hpp"

namespace tie::study {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// A job array has at most this many tasks by default (Slurm's MaxArraySize is 1001).
constexpr auto kMaxTasks = std::size_t(limits::kSlurmTasks.max);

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
      entries = queuedJobs(squeue, {sub.array, sub.collect});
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
      running_tasks += e.running();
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
                     " (its output: " + taskOutput(store.dir(), sub.array, int(k)).string() +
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

void checkSlurmOptions(const fs::path& dir, const SlurmOptions& o) {
  checkBatchText("--out", dir.string());
  checkBatchText("--slurm-partition", o.partition);
  for (const std::string& arg : o.sbatch_args) {
    checkBatchText("--slurm-sbatch-arg", arg);
    if (!arg.starts_with("-"))
      throw InputError("--slurm-sbatch-arg: '" + arg +
                       "' is not an sbatch option (write it as --slurm-sbatch-arg=--mem=4G)");
  }
  if (!o.dry_run) {
    slurmProgram("sbatch");
    if (o.wait) slurmProgram("squeue");
  }
}

void refuseActiveSubmission(const fs::path& dir) {
  const std::optional<Submission> sub = readSubmission(dir);
  if (!sub || sub->collected) return;
  const std::string jobs = std::to_string(sub->array) + " and " + std::to_string(sub->collect);
  const std::optional<std::string> squeue = frontend::findOnPath("squeue");
  if (!squeue)
    throw InputError(dir.string() + ": cannot tell whether the Slurm jobs " + jobs + " of " +
                     (slurmFolder(dir) / "submission.json").string() +
                     " have ended (squeue is not on PATH); if they have, delete that file");
  if (!queuedJobs(*squeue, {sub->array, sub->collect}).empty())
    throw InputError(dir.string() + ": the Slurm jobs " + jobs +
                     " of an earlier submission are still queued or running on this folder "
                     "(wait for them, or scancel " +
                     std::to_string(sub->array) + " " + std::to_string(sub->collect) + ")");
}

SlurmOutcome submitToSlurm(const StudyStore& store, const std::vector<TrialSpec>& pending,
                           int skipped, const SlurmOptions& o) {
  checkSlurmOptions(store.dir(), o);
  const fs::path& dir = store.dir();
  SlurmOutcome outcome;
  if (pending.empty()) {  // nothing to submit
    if (!o.wait)
      outcome.line = {{"executor", "slurm"}, {"job", nullptr},     {"collect_job", nullptr},
                      {"submitted", 0},      {"skipped", skipped}, {"out", dir.string()}};
    return outcome;
  }
  const std::size_t per_task =
      o.trials_per_task ? std::size_t(*o.trials_per_task)
                        : std::max<std::size_t>(1, (pending.size() + kMaxTasks - 1) / kMaxTasks);
  BatchOptions batch;
  batch.tasks = writeTasks(dir, pending, per_task);
  batch.max_running = o.max_running;
  batch.task_seconds = o.time_seconds.value_or(defaultTaskSeconds(store.header().budget, per_task));
  for (const TrialSpec& spec : pending)
    batch.cpus_per_task = std::max(batch.cpus_per_task, spec.planner.threads.value_or(1));
  batch.partition = o.partition;
  batch.sbatch_args = o.sbatch_args;
  const BatchScripts scripts = writeBatchScripts(dir, batch);
  if (o.dry_run) {
    outcome.line = {{"executor", "slurm"},
                    {"dry_run", true},
                    {"script", scripts.array.string()},
                    {"collect_script", scripts.collect.string()},
                    {"tasks", batch.tasks},
                    {"submitted", 0},
                    {"pending", pending.size()},
                    {"skipped", skipped},
                    {"out", dir.string()}};
    return outcome;
  }

  const std::string sbatch = slurmProgram("sbatch");
  const frontend::ProgramOutput a =
      frontend::runProgram(sbatch, {"--parsable", scripts.array.string()});
  if (a.status != 0)
    throw InputError("--executor slurm: sbatch refused the job array " + scripts.array.string() +
                     ": " + programMessage(a));
  Submission sub;
  sub.array = parsableJobId(a.out);
  const frontend::ProgramOutput c = frontend::runProgram(
      sbatch, {"--parsable", "--dependency=afterany:" + std::to_string(sub.array),
               scripts.collect.string()});
  if (c.status != 0) {
    // Nothing half-submitted: the array goes too.
    frontend::runProgram(slurmProgram("scancel"), {std::to_string(sub.array)});
    throw InputError("--executor slurm: sbatch refused the collection job " +
                     scripts.collect.string() + ": " + programMessage(c) + " (job array " +
                     std::to_string(sub.array) + " was cancelled)");
  }
  sub.collect = parsableJobId(c.out);
  writeSubmission(dir, sub);
  if (!o.wait) {
    outcome.line = {{"executor", "slurm"},        {"job", sub.array},
                    {"collect_job", sub.collect}, {"submitted", pending.size()},
                    {"skipped", skipped},         {"out", dir.string()}};
    return outcome;
  }
  outcome.job = sub.array;
  outcome.failed = follow(store, sub, readTasks(dir), skipped, int(pending.size()) + skipped);
  for (const TrialSpec& spec : pending) outcome.ran += store.finished(spec);
  return outcome;
}

int runSlurmTask(const StudyStore& store, int task) {
  const std::vector<std::vector<TrialSpec>> tasks = readTasks(store.dir());
  if (task < 0 || task >= int(tasks.size()))
    throw InputError("--run-task: " + std::to_string(task) + " is not a task of " +
                     tasksFile(store.dir()).string() + " (0 to " +
                     std::to_string(int(tasks.size()) - 1) + ")");
  std::vector<TrialSpec> pending;
  for (const TrialSpec& spec : tasks[std::size_t(task)])
    if (!store.finished(spec)) pending.push_back(spec);
  TrialSettings settings;
  settings.budget = store.header().budget;
  settings.clock = store.header().clock == "cpu" ? ClockKind::process_cpu : ClockKind::wall;
  LocalRun run;
  run.jobs = 1;
  run.append_results = false;  // the collection job rederives results.csv once
  run.total = int(tasks[std::size_t(task)].size());
  run.skipped = run.total - int(pending.size());
  return runLocally(store, pending, settings, run).failed;
}

ordered_json unfinishedSubmittedTrials(const StudyStore& store) {
  ordered_json out = ordered_json::array();
  const std::optional<Submission> sub = readSubmission(store.dir());
  if (!sub || !fs::exists(tasksFile(store.dir()))) return out;
  const std::vector<std::vector<TrialSpec>> tasks = readTasks(store.dir());
  for (int k = 0; k < int(tasks.size()); ++k)
    for (const TrialSpec& spec : tasks[std::size_t(k)])
      if (!store.finished(spec))
        out.push_back({{"trial", describe(spec)},
                       {"output", taskOutput(store.dir(), sub->array, k).string()}});
  return out;
}

void markSubmissionCollected(const StudyStore& store) {
  std::optional<Submission> sub = readSubmission(store.dir());
  const char* job = std::getenv("SLURM_JOB_ID");
  if (!sub || !job || std::to_string(sub->collect) != job) return;
  sub->collected = true;
  writeSubmission(store.dir(), *sub);
}

}  // namespace tie::study
