// tie study: trials x planners x problems, run locally (each trial in its own child process, at
// most --jobs at once) or as a Slurm job array; every finished trial stored atomically and the
// CSV and OMPL logs rederived from the records; rerunning the same command resumes. Also
// `--verify DIR` (check a folder), `--collect` (rederive its outputs) and the internal
// `--run-task K` (one task of a job array). Progress on stderr, a summary JSON on stdout.
#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "cli_common.hpp"
#include "strategy_flags.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/frontend/option_values.hpp"
#include "tie/kernels/isa.hpp"
#include "tie/planners/batch_sst.hpp"
#include "tie/study/local_executor.hpp"
#include "tie/study/slurm_executor.hpp"
#include "tie/study/study_folder.hpp"
#include "tie/study/study_lock.hpp"
#include "tie/study/study_outputs.hpp"
#include "tie/study/study_problems.hpp"
#include "tie/study/study_store.hpp"

namespace tie::cli {
namespace {

namespace fs = std::filesystem;
using namespace study;

std::vector<std::string> withOmplSst(std::vector<std::string> names) {
  names.emplace_back(kOmplPlanners[0].name);
  return names;
}

// Limits of the numeric options (docs/cli.md, `tie study`).

// As given on the command line; every number still text, read strictly in run().
struct StudyArgs {
  std::vector<std::string> problems{"toy2d", "eightd", "moonlander", "quadrotor"};
  // Every registry strategy and OMPL's SST (the paper's comparison).
  std::vector<std::string> planners = withOmplSst(strategyNames());
  std::string trials, time, iterations, jobs, seed = "1";
  std::string out = "out/study", clock = "cpu", executor = "local";
  bool quick = false, rebuild = false, collect = false;
  std::string verify, run_task;
  std::vector<std::string> n_s, directions, batch, threads;
  StrategyOptionFlags option_flags;  // the registry options' axes, as given
  std::string slurm_partition, slurm_max_running, slurm_time, slurm_trials_per_task;
  std::vector<std::string> slurm_sbatch_args;
  bool dry_run = false, wait = false;
};

std::string cpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  int cores = 0;
  std::string model = "unknown CPU";
  while (std::getline(f, line)) {
    if (line.rfind("model name", 0) == 0) {
      ++cores;
      model = line.substr(line.find(':') + 2);
    }
  }
  return model + ", " + std::to_string(cores) + " logical cores";
}

std::string hostName() {
  char buf[256] = {};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

fs::path outDir(const std::string& out) {
  if (out.empty()) throw InputError("--out: empty (give the study folder)");
  return fs::absolute(out).lexically_normal();
}

// --verify DIR: every entry against the study's format and header, and results.csv against the
// records (the same rows in any order: a run appends them as its trials finish).
void verify(const std::string& dir_text) {
  if (dir_text.empty()) throw InputError("--verify: empty (give the study folder)");
  const StudyStore store = StudyStore::open(dir_text);
  std::vector<Defect> defects = store.check();
  std::map<std::string, int> problems, planners;
  int records = 0;
  if (defects.empty()) {
    const std::vector<TrialRecord> loaded = store.loadAll();
    for (const TrialRecord& r : loaded) {
      ++problems[r.problem];
      ++planners[r.label];
    }
    records = int(loaded.size());
    if (std::optional<Defect> csv = store.resultsDefect(loaded)) defects.push_back(*csv);
  }
  if (!defects.empty())
    throw InputError(defectList(store.dir().string() + " is not a consistent study:", defects));
  nlohmann::ordered_json j = {{"out", store.dir().string()},
                              {"consistent", true},
                              {"records", records},
                              {"problems", problems},
                              {"planners", planners}};
  const Budget& b = store.header().budget;
  if (b.seconds) {
    j["time_limit"] = *b.seconds;
  } else {
    j["iterations"] = b.iterations.value_or(0);
  }
  j["clock"] = store.header().clock;
  j["seed"] = store.header().seed;
  printJson(j);
}

// --collect: the outputs rederived from the records, and what the last submission left undone.
void collect(const fs::path& dir) {
  const StudyStore store = StudyStore::open(dir);
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const fs::path& f : store.writeDerived()) files.push_back(f.string());
  markSubmissionCollected(store);
  printJson({{"out", store.dir().string()},
             {"records", int(store.loadAll().size())},
             {"unfinished", unfinishedSubmittedTrials(store)},
             {"files", files}});
}

void runTask(const fs::path& dir, const std::string& task) {
  const StudyStore store = StudyStore::open(dir);
  const int k = parseInt("--run-task", task, limits::kSlurmTaskIndex);
  if (const int failed = runSlurmTask(store, k))
    throw EngineError("study: " + std::to_string(failed) + " trial(s) of task " + task + " failed");
}

// A budget ten times `budget`, within the limits of --time and --iterations, as the option.
std::string largerBudget(const Budget& budget) {
  if (budget.seconds)
    return "--time " + numberText(std::min(*budget.seconds * 10.0, limits::kSeconds.max));
  const auto n = std::int64_t(budget.iterations.value_or(1));
  return "--iterations " +
         std::to_string(n > limits::kIterations.max / 10 ? limits::kIterations.max : n * 10);
}

// One line on stderr per planner and problem of which no recorded trial solved the problem.
void warnUnsolved(const std::vector<SolvedCell>& cells, const Budget& budget) {
  for (const SolvedCell& c : cells) {
    if (c.trials == 0 || c.solved > 0) continue;
    std::fprintf(stderr,
                 "study: warning: %s / %s: no trial solved the problem (0 of %d) within %s; try a "
                 "larger budget, e.g. %s\n",
                 c.problem.c_str(), c.planner.c_str(), c.trials, budget.describe().c_str(),
                 largerBudget(budget).c_str());
  }
}

// A mode that takes only the options `allowed`.
void onlyOptions(const CLI::App& cmd, const std::string& mode,
                 std::initializer_list<const char*> allowed, const std::string& what) {
  for (const CLI::Option* o : cmd.get_options()) {
    if (!o->count()) continue;
    bool ok = false;
    for (const char* name : allowed) ok = ok || o->check_name(name);
    if (!ok)
      throw InputError(mode + ": " + what + " and takes no other option (got " +
                       o->get_name(false, true) + ")");
  }
}

// The options that only mean something for one mode, refused elsewhere.
void refuseUnless(bool allowed, const CLI::App& cmd, std::initializer_list<const char*> flags,
                  const std::string& why) {
  if (allowed) return;
  for (const char* flag : flags)
    if (cmd.count(flag)) throw InputError(std::string(flag) + ": " + why);
}

void run(const StudyArgs& a, const CLI::App& cmd) {
  // Modes that run no study of their own.
  const bool slurm = a.executor == "slurm";
  if (cmd.count("--verify")) {
    onlyOptions(cmd, "--verify", {"--verify"}, "checks a folder");
    return verify(a.verify);
  }
  if (a.collect) onlyOptions(cmd, "--collect", {"--collect", "--out"}, "works on --out");
  if (cmd.count("--run-task"))
    onlyOptions(cmd, "--run-task", {"--run-task", "--out"}, "works on --out");
  const fs::path dir = outDir(a.out);
  if (a.collect) return collect(dir);
  if (cmd.count("--run-task")) return runTask(dir, a.run_task);
  refuseUnless(slurm, cmd,
               {"--slurm-partition", "--slurm-max-running", "--slurm-time",
                "--slurm-trials-per-task", "--slurm-sbatch-arg", "--dry-run", "--wait"},
               "needs --executor slurm");
  if (slurm && cmd.count("--jobs") && cmd.count("--slurm-max-running"))
    throw InputError(
        "--jobs: with --executor slurm it is the array throttle; give it or --slurm-max-running, "
        "not both");

  // Inputs first: nothing is created before they are all known to be good.
  StudyAxes axes;
  axes.n_s = parseInts("--n-s", a.n_s, limits::kAttempts);
  axes.directions = parseInts("--directions", a.directions, limits::kDirections);
  axes.batch = parseInts("--batch", a.batch, limits::kBatch);
  axes.threads = parseInts("--threads", a.threads, limits::kThreads);
  for (const auto& [key, values] : a.option_flags.values) {
    const StrategyOption& option = findStrategyOption(key);
    for (const std::string& v : values) axes.options[key].push_back(option.parse(v));
  }
  const std::vector<PlannerConfig> planners = expandPlanners(a.planners, axes);
  const int trials =
      !a.trials.empty() ? parseInt("--trials", a.trials, limits::kTrials) : (a.quick ? 2 : 10);
  const std::vector<StudyProblemFile> problems = loadStudyProblems(
      a.problems, std::any_of(planners.begin(), planners.end(),
                              [](const PlannerConfig& c) { return c.usesReachLibrary(); }));
  for (const PlannerConfig& c : planners) {
    checkStudyName(c.label(), "--strategies: planner label '" + c.label() + "'");
    for (const StudyProblemFile& p : problems) checkStudyPaths(dir, p.name, c.label(), trials);
  }
  Budget budget;
  if (!a.iterations.empty()) {
    budget.iterations = parseUnsigned("--iterations", a.iterations, limits::kIterations);
  } else {
    budget.seconds =
        !a.time.empty() ? parseSeconds("--time", a.time, limits::kSeconds) : (a.quick ? 1.0 : 20.0);
  }
  const int jobs = !a.jobs.empty() ? parseInt("--jobs", a.jobs, limits::kJobs) : 2;
  const std::uint64_t seed = parseSeed("--seed", a.seed);
  if (seed > std::numeric_limits<std::uint64_t>::max() - std::uint64_t(trials - 1))
    throw InputError("--seed: " + a.seed + " + --trials " + std::to_string(trials) +
                     " - 1 exceeds 18446744073709551615 (trial k uses seed + k - 1)");
  SlurmOptions slurm_options;
  slurm_options.partition = a.slurm_partition;
  if (!a.slurm_max_running.empty())
    slurm_options.max_running =
        parseInt("--slurm-max-running", a.slurm_max_running, limits::kSlurmRunning);
  if (!a.jobs.empty()) slurm_options.max_running = jobs;  // at most J trials at once, also there
  if (!a.slurm_time.empty())
    slurm_options.time_seconds = parseSlurmTime("--slurm-time", a.slurm_time);
  if (!a.slurm_trials_per_task.empty())
    slurm_options.trials_per_task =
        parseInt("--slurm-trials-per-task", a.slurm_trials_per_task, limits::kTrials);
  slurm_options.sbatch_args = a.slurm_sbatch_args;
  slurm_options.dry_run = a.dry_run;
  slurm_options.wait = a.wait;
  if (slurm) checkSlurmOptions(dir, slurm_options);

  StudyHeader wanted;
  wanted.budget = budget;
  wanted.clock = a.clock;
  wanted.seed = seed;
  wanted.started = utcNow();
  wanted.host = hostName();
  wanted.cpu = cpuModel();
  wanted.isa = std::string(kernels::activeIsa());
  for (const StudyProblemFile& p : problems) wanted.problems[p.name] = {p.file, p.sha256};
  for (const PlannerConfig& c : planners) wanted.planners[c.label()] = toJson(c);

  // The folder: a study's or new (nothing of anyone else's is touched), created, locked, free of
  // an active submission, consistent (or rebuilt).
  claimStudyFolder(dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError(dir.string() + ": cannot create the study folder (" + ec.message() + ")");
  const StudyLock lock(dir);
  refuseActiveSubmission(dir);
  std::vector<fs::path> moved;
  const StudyStore store = StudyStore::openForRun(dir, wanted, a.rebuild, moved);
  if (!moved.empty())
    std::fprintf(
        stderr, "study: moved %zu file(s) that do not match this study to %s\n", moved.size(),
        (dir / "stale" / *moved.front().lexically_relative(dir / "stale").begin()).c_str());

  // Trial-major order: an interrupted study has balanced partial results.
  std::vector<TrialSpec> pending;
  int skipped = 0;
  for (const StudyProblemFile& p : problems)
    for (int k = 1; k <= trials; ++k)
      for (const PlannerConfig& c : planners) {
        TrialSpec s{p.file, p.name, p.sha256, c, k, store.header().seedOf(k)};
        if (store.finished(s)) {
          ++skipped;
        } else {
          pending.push_back(s);
        }
      }
  const int total = int(pending.size()) + skipped;

  RunSummary summary;
  summary.executor = a.executor;
  summary.out = store.dir().string();
  summary.trials = total;
  summary.skipped = skipped;
  summary.stale = int(moved.size());
  summary.budget = budget;
  summary.clock = a.clock;
  if (slurm) {
    const SlurmOutcome outcome = submitToSlurm(store, pending, skipped, slurm_options);
    if (outcome.line) return printJson(*outcome.line);
    summary.job = outcome.job;
    summary.ran = outcome.ran;
    summary.failed = outcome.failed;
  } else {
    TrialSettings settings;
    settings.budget = budget;
    settings.clock = a.clock == "cpu" ? ClockKind::process_cpu : ClockKind::wall;
    LocalRun local;
    local.jobs = jobs;
    local.total = total;
    local.skipped = skipped;
    const RunCounts counts = runLocally(store, pending, settings, local);
    summary.ran = counts.ran;
    summary.failed = counts.failed;
  }
  // The logs from every record (results.csv is up to date: appended per trial, or rederived by
  // the Slurm collection job, once more here).
  const std::vector<TrialRecord> records = store.loadAll();
  const std::vector<fs::path> files = slurm ? store.writeDerived() : store.writeLogs(records);
  for (const fs::path& f : files) summary.files.push_back(f.string());
  std::vector<std::string> names, labels;
  for (const StudyProblemFile& p : problems) names.push_back(p.name);
  for (const PlannerConfig& c : planners) labels.push_back(c.label());
  summary.solved = solvedCells(records, names, labels, trials);
  warnUnsolved(summary.solved, budget);
  printJson(toJson(summary));
  if (summary.failed)
    throw EngineError("study: " + std::to_string(summary.failed) + " trial(s) failed");
}

}  // namespace

void addStudyCommand(CLI::App& app) {
  auto a = std::make_shared<StudyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "study", "Run trials x planners x problems; write results.csv and OMPL benchmark logs");
  cmd->add_option("--problems", a->problems, "Problem files or shipped problem names")
      ->delimiter(',')
      ->capture_default_str();
  std::string planners_help =
      "Planners to compare: our SST with a strategy (" + strategyHelp() + ")";
  for (const OmplPlannerInfo& o : kOmplPlanners)
    planners_help += "; " + std::string(o.name) + ": " + o.description;
  cmd->add_option("--strategies,--planners", a->planners, planners_help)
      ->delimiter(',')
      ->check(CLI::IsMember(studyPlannerNames()))
      ->capture_default_str();
  cmd->add_option("--trials", a->trials,
                  "Trials per planner and problem, " + limits::kTrials.rangeText() +
                      " (default 10; 2 with --quick)");
  CLI::Option* time =
      cmd->add_option("--time", a->time,
                      "Planning budget per trial in seconds, " + limits::kSeconds.rangeText() +
                          " (default 20; 1 with --quick)");
  CLI::Option* iterations =
      cmd->add_option("--iterations", a->iterations,
                      "Budget per trial in iterations, " + limits::kIterations.rangeText() +
                          ", instead of --time: results depend only on problem, planner, seed "
                          "and budget");
  time->excludes(iterations);
  iterations->excludes(time);
  cmd->add_option("--jobs", a->jobs,
                  "Trials run at once, " + limits::kJobs.rangeText() +
                      " (default 2; each single-threaded unless --threads); with --executor "
                      "slurm, the array throttle if given");
  cmd->add_option("--seed", a->seed, "Seed of trial 1 (trial k uses seed + k - 1), 0 to 2^64 - 1")
      ->capture_default_str();
  cmd->add_option("--clock", a->clock,
                  "Budget clock: cpu = the trial's CPU time (robust on a shared machine), wall")
      ->check(CLI::IsMember({"cpu", "wall"}))
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Study folder (created; an existing study there resumes)")
      ->capture_default_str();
  cmd->add_flag("--quick", a->quick, "A seconds-long run (2 trials x 1 s unless given)");
  cmd->add_flag("--rebuild", a->rebuild,
                "Move records that do not match this study (other budget, seed, clock, problem "
                "file or planner; copied or edited) to DIR/stale/<time>/ and rerun their trials");
  cmd->add_option("--verify", a->verify,
                  "Check the study folder DIR without running anything (exit 2 naming every bad "
                  "file)");
  cmd->add_flag("--collect", a->collect,
                "Rederive results.csv and the OMPL logs of --out from its records");
  cmd->add_option("--n-s", a->n_s, "Vary Alg. 1 attempts n_s (tie, ompl-sst+tie-sampler)")
      ->delimiter(',');
  cmd->add_option("--directions", a->directions,
                  "Vary the direction-tight ellipsoids per grid point")
      ->delimiter(',');
  cmd->add_option("--batch", a->batch, "Vary the samples per round (our SST)")->delimiter(',');
  cmd->add_option("--threads", a->threads, "Vary the worker threads per trial (our SST)")
      ->delimiter(',');
  addStrategyOptionFlags(*cmd, a->option_flags, true);
  cmd->add_option("--executor", a->executor,
                  "local: child processes on this machine; slurm: one Slurm job array and a "
                  "collection job (docs/cluster.md)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  cmd->add_option("--slurm-partition", a->slurm_partition, "Partition of the Slurm jobs");
  cmd->add_option("--slurm-max-running", a->slurm_max_running,
                  "Array tasks running at once (the array throttle %K)");
  cmd->add_option("--slurm-time", a->slurm_time,
                  "A task's time limit: minutes, H:MM:SS or D-HH:MM:SS (default: from the "
                  "budget, 2 x --time + 5 min per trial, 1 h per trial for --iterations)");
  cmd->add_option("--slurm-trials-per-task", a->slurm_trials_per_task,
                  "Trials per array task, run one after another (default: as few as keep the "
                  "array at " +
                      std::to_string(limits::kSlurmTasks.max) + " tasks or fewer)");
  cmd->add_option("--slurm-sbatch-arg", a->slurm_sbatch_args,
                  "An sbatch option for both jobs, e.g. --slurm-sbatch-arg=--mem=4G (repeatable)");
  cmd->add_flag("--dry-run", a->dry_run,
                "Write the batch scripts into DIR/slurm/ and print their paths; submit nothing");
  cmd->add_flag("--wait", a->wait,
                "Follow the jobs (progress on stderr) and print the summary of a local run");
  cmd->add_option("--run-task", a->run_task, "Internal: run task K of DIR/slurm/tasks.json")
      ->group("");
  cmd->callback([a, cmd] { run(*a, *cmd); });
}

}  // namespace tie::cli
