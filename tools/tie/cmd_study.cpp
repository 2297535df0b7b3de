// tie study: trials x planners x problems, each trial in its own child process (at most --jobs at
// once), every finished trial stored atomically and the CSV and OMPL logs rederived from the
// records; rerunning the same command resumes. Progress on stderr, a summary JSON on stdout.
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "cli_common.hpp"
#include "strategy_flags.hpp"
#include "study/run_trial.hpp"
#include "study/study_store.hpp"
#include "tie/engine/input_error.hpp"

namespace tie::cli {
namespace {

namespace fs = std::filesystem;
using namespace study;

struct StudyArgs {
  std::vector<std::string> problems{"toy2d", "eightd", "moonlander", "quadrotor"};
  std::vector<std::string> planners{"uniform", "ip", "tie", "ompl-sst"};
  int trials = 10;
  double time = 20.0;
  int jobs = 2;
  std::uint64_t seed = 1;
  std::string out = "out/study", clock = "cpu";
  bool quick = false;
  StudyAxes axes;
  StrategyOptionFlags option_flags;  // the registry options' axes, as given
};

// The shipped problems: $TIE_PROBLEMS_DIR, the installed share/tie/problems, or the source tree.
std::string problemsDir() {
  return dataDir("TIE_PROBLEMS_DIR", TIE_INSTALLED_PROBLEMS_DIR, "toy2d.yaml", TIE_PROBLEMS_DIR);
}

// A path to a problem file, or the name of a shipped problem.
std::string resolveProblem(const std::string& arg) {
  if (fs::is_regular_file(arg)) return arg;
  const fs::path shipped = fs::path(problemsDir()) / (arg + ".yaml");
  if (fs::is_regular_file(shipped)) return shipped.string();
  std::string names;
  if (fs::is_directory(problemsDir())) {
    std::set<std::string> sorted;
    for (const auto& e : fs::directory_iterator(problemsDir()))
      if (e.path().extension() == ".yaml") sorted.insert(e.path().stem().string());
    for (const auto& n : sorted) names += (names.empty() ? "" : ", ") + n;
  }
  throw InputError("--problems: '" + arg + "' is neither a problem file nor a shipped problem (" +
                   names + ")");
}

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

std::string duration(double s) {
  const long v = long(s + 0.5);
  char buf[32];
  if (v >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", v / 3600, v / 60 % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", v / 60, v % 60);
  return buf;
}

std::string describe(const TrialSpec& s) {
  return s.problem + " / " + s.planner.label() + " / trial " + std::to_string(s.trial);
}

// The child: one trial, its record, exit. It dies with the parent (kill -9 of the study kills
// its trials too), and never returns into the parent's code.
[[noreturn]] void runChild(const StudyStore& store, const TrialSpec& spec,
                           const TrialSettings& settings, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(3);
  try {
    const TrialRecord record = runTrial(spec, settings);
    store.write(spec, record);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study: %s: %s\n", describe(spec).c_str(), e.what());
    std::fflush(stderr);
    ::_exit(3);
  }
  ::_exit(0);
}

void run(const StudyArgs& a, const CLI::App& cmd) {
  // Inputs first: nothing is created before they are all known to be good.
  std::vector<std::pair<std::string, std::string>> problems;  // (file, name)
  std::map<std::string, std::string> texts;                   // name -> file text
  for (const std::string& arg : a.problems) {
    const std::string file = resolveProblem(arg);
    const Problem p = loadProblemArgument(file);
    problems.emplace_back(file, p.name);
    texts[p.name] = readTextFile(file);
  }
  StudyAxes axes = a.axes;
  for (const auto& [key, values] : a.option_flags.values) {
    const StrategyOption& option = findStrategyOption(key);
    for (const std::string& v : values) axes.options[key].push_back(option.parse(v));
  }
  const std::vector<PlannerConfig> planners = expandPlanners(a.planners, axes);
  const bool quick = a.quick;
  const int trials = cmd.count("--trials") || !quick ? a.trials : 2;
  const double time = cmd.count("--time") || !quick ? a.time : 1.0;

  StudyHeader header;
  header.time_limit = time;
  header.clock = a.clock;
  header.seed = a.seed;
  header.started = utcNow();
  header.host = hostName();
  header.cpu = cpuModel();
  const StudyStore store(a.out, header);
  TrialSettings settings;
  settings.time_limit = time;
  settings.clock = a.clock == "cpu" ? ClockKind::process_cpu : ClockKind::wall;

  // Trial-major order: an interrupted study has balanced partial results.
  std::vector<TrialSpec> pending;
  int skipped = 0;
  for (const auto& [file, name] : problems)
    for (int k = 1; k <= trials; ++k)
      for (const PlannerConfig& c : planners) {
        TrialSpec s{file, name, c, k, a.seed + std::uint64_t(k - 1)};
        if (store.finished(s)) {
          ++skipped;
        } else {
          pending.push_back(s);
        }
      }
  const int total = int(pending.size()) + skipped;
  store.writeDerived(texts);  // a previous run may have been killed between a record and these

  const bool tty = ::isatty(STDERR_FILENO);
  const pid_t self = ::getpid();
  std::map<pid_t, TrialSpec> running;
  std::size_t next = 0;
  int done = 0, failed = 0;
  double finished_wall = 0.0;
  using Wall = std::chrono::steady_clock;
  const auto start = Wall::now();
  auto last_line = Wall::now() - std::chrono::hours(1);
  auto progress = [&](bool force) {
    const auto now = Wall::now();
    if (!force && now - last_line < std::chrono::seconds(tty ? 1 : 30)) return;
    last_line = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double per_trial = done ? finished_wall / done : time + 0.5;
    const double left = double(pending.size() - next + running.size()) * per_trial / a.jobs;
    std::fprintf(
        stderr,
        "%sstudy: %d/%d trials done (%d from before), %zu running, %d failed, %s elapsed, ETA %s%s",
        tty ? "\r\033[K" : "", done + skipped, total, skipped, running.size(), failed,
        duration(elapsed).c_str(), duration(left).c_str(), tty ? "" : "\n");
    std::fflush(stderr);
  };
  std::map<pid_t, Wall::time_point> started;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && int(running.size()) < a.jobs) {
      std::fflush(nullptr);
      const pid_t pid = ::fork();
      if (pid < 0) throw EngineError("study: fork failed");
      if (pid == 0) runChild(store, pending[next], settings, self);
      running.emplace(pid, pending[next]);
      started[pid] = Wall::now();
      ++next;
    }
    progress(false);
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const TrialSpec spec = it->second;
    running.erase(it);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && store.finished(spec)) {
      ++done;
      finished_wall += std::chrono::duration<double>(Wall::now() - started[pid]).count();
      store.writeDerived(texts);
    } else {
      ++failed;
      if (tty) std::fputc('\n', stderr);
      std::fprintf(stderr, "study: %s failed (%s %d); rerun the command to retry it\n",
                   describe(spec).c_str(), WIFSIGNALED(status) ? "signal" : "exit status",
                   WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
    }
    started.erase(pid);
    progress(true);
  }
  if (tty) std::fputc('\n', stderr);
  const std::vector<fs::path> files = store.writeDerived(texts);
  nlohmann::ordered_json outputs = nlohmann::ordered_json::array();
  for (const fs::path& f : files) outputs.push_back(f.string());
  printJson({{"out", a.out},
             {"trials", total},
             {"ran", done},
             {"skipped", skipped},
             {"failed", failed},
             {"time_limit", time},
             {"clock", a.clock},
             {"files", outputs}});
  if (failed) throw EngineError("study: " + std::to_string(failed) + " trial(s) failed");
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
                  "Trials per planner and problem (default 10; 2 with --quick)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--time", a->time,
                  "Planning budget per trial in seconds (default 20; 1 with --quick)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--jobs", a->jobs, "Trials run at once (each single-threaded unless --threads)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of trial 1 (trial k uses seed + k - 1)")
      ->capture_default_str();
  cmd->add_option("--clock", a->clock,
                  "Budget clock: cpu = the trial's CPU time (robust on a shared machine), wall")
      ->check(CLI::IsMember({"cpu", "wall"}))
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Study folder (created; an existing study there resumes)")
      ->capture_default_str();
  cmd->add_flag("--quick", a->quick, "A seconds-long run (2 trials x 1 s unless given)");
  cmd->add_option("--n-s", a->axes.n_s, "Vary Alg. 1 attempts n_s (tie, ompl-sst+tie-sampler)")
      ->delimiter(',')
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--directions", a->axes.directions,
                  "Vary the direction-tight ellipsoids per grid point")
      ->delimiter(',')
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--batch", a->axes.batch, "Vary the samples per round (our SST)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1 << 16));
  cmd->add_option("--threads", a->axes.threads, "Vary the worker threads per trial (our SST)")
      ->delimiter(',')
      ->check(CLI::Range(1, 256));
  addStrategyOptionFlags(*cmd, a->option_flags, true);
  cmd->callback([a, cmd] { run(*a, *cmd); });
}

}  // namespace tie::cli
