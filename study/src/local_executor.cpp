#include "tie/study/local_executor.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <map>
#include <optional>
#include <thread>

#include "tie/engine/input_error.hpp"
#include "tie/study/run_trial.hpp"
#include "tie/study/study_folder.hpp"

namespace tie::study {
namespace {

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

}  // namespace

std::string describe(const TrialSpec& s) {
  return s.problem + " / " + s.planner.label() + " / trial " + std::to_string(s.trial);
}

RunCounts runLocally(const StudyStore& store, const std::vector<TrialSpec>& pending,
                     const TrialSettings& settings, const LocalRun& run) {
  using Wall = std::chrono::steady_clock;
  ProgressLine line(run.total, run.skipped);
  const pid_t self = ::getpid();
  std::map<pid_t, std::pair<TrialSpec, Wall::time_point>> running;
  std::size_t next = 0;
  RunCounts counts;
  double finished_wall = 0.0;
  auto progress = [&](bool force) {
    // Before the first trial ends, a time budget's trial is guessed at its budget.
    const double per_trial =
        counts.ran ? finished_wall / counts.ran : settings.budget.seconds.value_or(1.0) + 0.5;
    const double left = double(pending.size() - next + running.size()) * per_trial / run.jobs;
    line.show({run.skipped + counts.ran, int(running.size()), int(pending.size() - next),
               counts.failed, left},
              force);
  };
  bool changed = true;  // a trial ended: show the line once the next ones have started
  std::optional<std::string> write_error;  // results.csv could not be appended to
  while ((next < pending.size() && !write_error) || !running.empty()) {
    while (next < pending.size() && !write_error && int(running.size()) < run.jobs) {
      std::fflush(nullptr);
      const pid_t pid = ::fork();
      if (pid < 0) throw EngineError("study: fork failed");
      if (pid == 0) runChild(store, pending[next], settings, self);
      running.emplace(pid, std::make_pair(pending[next], Wall::now()));
      ++next;
    }
    progress(changed);
    changed = false;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto [spec, started] = it->second;
    running.erase(it);
    const std::optional<TrialRecord> record =
        WIFEXITED(status) && WEXITSTATUS(status) == 0 ? store.load(spec) : std::nullopt;
    if (record && run.append_results) {
      try {
        store.appendResults(*record);
      } catch (const InputError& e) {
        store.remove(spec);
        ++counts.failed;
        write_error = e.what();
        line.message("study: " + describe(spec) + ": its rows could not be added to " +
                     kResultsFile + ", so its record was removed; rerun the command to retry it");
        changed = true;
        continue;
      }
    }
    if (record) {
      ++counts.ran;
      finished_wall += std::chrono::duration<double>(Wall::now() - started).count();
    } else {
      ++counts.failed;
      line.message("study: " + describe(spec) + " failed (" +
                   (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                        : "exit status " + std::to_string(WEXITSTATUS(status))) +
                   "); rerun the command to retry it");
    }
    changed = true;
  }
  progress(true);
  line.finish();
  if (write_error)
    throw InputError(*write_error + " (" + std::to_string(counts.failed) +
                     " trial(s) not recorded; rerun the command once it can be written)");
  return counts;
}

}  // namespace tie::study
