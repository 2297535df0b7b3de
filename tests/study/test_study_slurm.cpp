// `tie study --executor slurm`. On a reachable Slurm cluster (CI brings up a
// single-node one with tools/ci/slurm_up.sh): a study with an iteration budget through a job
// array ends with exactly the local executor's trials and results; a submission cancelled
// part-way with scancel and submitted again ends with every trial exactly once; a trial that
// fails in its task is reported with the task's output file and not recorded; --dry-run writes a
// script sbatch --test-only accepts. These tests skip, saying why, when no Slurm is reachable.
// Without Slurm still: the task entry point (--run-task) runs what a job array would, and bad
// input (no sbatch, sbatch refusing, an unwritable folder) exits 2 and submits nothing.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.hpp"
#include "study_test_support.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace tie_test;

// A program from PATH with its stdout and stderr (both into one file, read back).
struct Output {
  int status = -1;
  std::string text;
};
Output run(const std::vector<std::string>& argv) {
  const fs::path log = freshDir("program_output.txt");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> copies = argv;
  std::vector<char*> args;
  for (std::string& a : copies) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = 0;
  Output out;
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ) == 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    out.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  posix_spawn_file_actions_destroy(&actions);
  out.text = readFile(log);
  fs::remove(log);
  return out;
}

// Empty when a Slurm cluster with a node up answers; otherwise why not (asked once: sinfo takes
// seconds to give up on an unreachable controller).
std::string askSlurm() {
  for (const char* program : {"sbatch", "sinfo", "squeue", "scancel", "scontrol"})
    if (run({"which", program}).status != 0) return std::string(program) + " is not on PATH";
  const Output info = run({"sinfo", "-h", "-o", "%T"});
  if (info.status != 0) return "sinfo: " + info.text;
  for (const std::string state : {"idle", "mixed", "allocated", "completing"})
    if (info.text.find(state) != std::string::npos) return "";
  return "no node is up (sinfo: " + info.text + ")";
}
const std::string& slurmUnavailable() {
  static const std::string why = askSlurm();
  return why;
}

#define SKIP_WITHOUT_SLURM()                                     \
  if (const std::string& why = slurmUnavailable(); !why.empty()) \
  GTEST_SKIP() << "no Slurm reachable (" << why                  \
               << "); bring up a single-node cluster with sudo bash tools/ci/slurm_up.sh"

std::vector<std::string> slurmStudy(std::vector<std::string> args,
                                    std::vector<std::string> extra = {}) {
  args.insert(args.end(), {"--executor", "slurm"});
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// Jobs among `ids` still in the queue.
bool queued(const std::vector<std::uint64_t>& ids) {
  std::string list;
  for (const std::uint64_t id : ids) list += (list.empty() ? "" : ",") + std::to_string(id);
  const Output q = run({"squeue", "-h", "-j", list, "-o", "%i"});
  return q.status == 0 && q.text.find_first_not_of(" \n") != std::string::npos;
}

void waitUntilGone(const std::vector<std::uint64_t>& ids) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  while (queued(ids) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_FALSE(queued(ids)) << "the jobs did not leave the queue within 3 minutes";
}

// Every record's final snapshot and best cost, by path: what an iteration budget fixes.
std::map<std::string, std::string> finals(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& [path, r] : records(dir)) {
    json f = r["final"];
    f.erase(0);  // the time: CPU seconds of that run
    out[path] = f.dump() + " " + r["best_cost"].dump() + " " + r["solved"].dump();
  }
  return out;
}

bool hasTemporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return true;
  return false;
}

// With PATH set to `path` for the commands run meanwhile.
class PathOverride {
 public:
  explicit PathOverride(const std::string& path) : saved_(std::getenv("PATH")) {
    setenv("PATH", path.c_str(), 1);
  }
  ~PathOverride() { setenv("PATH", saved_.c_str(), 1); }

 private:
  std::string saved_;
};

TEST(StudySlurm, WaitEndsWithExactlyTheLocalExecutorsTrialsAndResults) {
  SKIP_WITHOUT_SLURM();
  const fs::path local = freshDir("slurm_vs_local_local"), slurm = freshDir("slurm_vs_local");
  const Result l = runTie(iterationStudy(local, 2, "uniform,ip,tie", 3000));
  ASSERT_EQ(l.status, 0) << l.err;
  const Result s = runTie(slurmStudy(iterationStudy(slurm, 2, "uniform,ip,tie", 3000),
                                     {"--wait", "--slurm-trials-per-task", "2"}));
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_NE(s.err.find("study: 6/6 trials done (0 from before), 0 running, 0 queued, 0 failed"),
            std::string::npos)
      << s.err;

  // The summary of a local run, from the other executor.
  json a = json::parse(l.out), b = json::parse(s.out);
  EXPECT_EQ(a["executor"], "local");
  EXPECT_EQ(b["executor"], "slurm");
  EXPECT_TRUE(b["job"].is_number_unsigned());
  for (json* j : {&a, &b})
    for (const char* key : {"executor", "job", "out", "files"}) j->erase(key);
  EXPECT_EQ(a, b);

  // The same trials with the same final results, and the same rows but for CPU times.
  EXPECT_EQ(finals(slurm), finals(local));
  EXPECT_EQ(finals(slurm).size(), 6u);
  EXPECT_EQ(rowsWithoutTime(readCsv(slurm / "results.csv")),
            rowsWithoutTime(readCsv(local / "results.csv")));
  const Result v = runTie({"study", "--verify", slurm.string()});
  EXPECT_EQ(v.status, 0) << v.err;
  // 3 tasks of 2 trials, each with its output file, and the collection job's.
  const json sub = json::parse(readFile(slurm / "slurm" / "submission.json"));
  EXPECT_TRUE(sub["collected"].get<bool>());
  for (int k = 0; k < 3; ++k)
    EXPECT_TRUE(fs::exists(slurm / "slurm" /
                           ("task-" + std::to_string(sub["array"].get<std::uint64_t>()) + "_" +
                            std::to_string(k) + ".out")))
        << k;
  EXPECT_TRUE(
      fs::exists(slurm / "slurm" /
                 ("collect-" + std::to_string(sub["collect"].get<std::uint64_t>()) + ".out")));
  // The log converts for Planner Arena.
  const std::string convert = "/usr/bin/ompl_benchmark_statistics '" +
                              (slurm / "toy2d.log").string() + "' -d '" +
                              (slurm / "toy2d.db").string() + "' > /dev/null";
  EXPECT_EQ(std::system(convert.c_str()), 0) << convert;
}

TEST(StudySlurm, ACancelledSubmissionSubmittedAgainEndsWithEveryTrialOnce) {
  SKIP_WITHOUT_SLURM();
  const fs::path dir = freshDir("slurm_cancel"), local = freshDir("slurm_cancel_local");
  const std::vector<std::string> args =
      slurmStudy(iterationStudy(dir, 4, "uniform,tie", 60000), {"--slurm-max-running", "1"});
  const Result first = runTie(args);
  ASSERT_EQ(first.status, 0) << first.err;
  const json submitted = json::parse(first.out);
  EXPECT_EQ(submitted["executor"], "slurm");
  EXPECT_EQ(submitted["submitted"], 8);
  EXPECT_EQ(submitted["skipped"], 0);
  const std::uint64_t array = submitted["job"], collect = submitted["collect_job"];

  // A second submission (or a local run) while the jobs are queued is refused.
  const Result second = runTie(args);
  EXPECT_EQ(second.status, 2);
  EXPECT_TRUE(second.out.empty());
  EXPECT_EQ(second.err, "tie: error: " + dir.string() + ": the Slurm jobs " +
                            std::to_string(array) + " and " + std::to_string(collect) +
                            " of an earlier submission are still queued or running on this "
                            "folder (wait for them, or scancel " +
                            std::to_string(array) + " " + std::to_string(collect) + ")\n");

  // Cancel the array once a trial is stored; the collection job runs afterwards (afterany).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (records(dir).empty() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_EQ(run({"scancel", std::to_string(array)}).status, 0);
  waitUntilGone({array, collect});
  const std::size_t before = records(dir).size();
  ASSERT_GE(before, 1u);
  ASSERT_LT(before, 8u) << "the array finished before it could be cancelled";
  EXPECT_FALSE(hasTemporaries(dir));
  EXPECT_EQ(runTie({"study", "--verify", dir.string()}).status, 0);

  // Submitted again: only the missing trials run, and the study ends with each trial once.
  std::vector<std::string> again = args;
  again.push_back("--wait");
  const Result resumed = runTie(again);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const json summary = json::parse(resumed.out);
  EXPECT_EQ(summary["skipped"], before);
  EXPECT_EQ(summary["ran"], 8 - before);
  EXPECT_EQ(summary["failed"], 0);
  const Csv csv = readCsv(dir / "results.csv");
  const std::multiset<RowKey> keys = rowKeys(csv);
  EXPECT_EQ(std::set<RowKey>(keys.begin(), keys.end()).size(), keys.size());  // no duplicates
  ASSERT_EQ(runTie(iterationStudy(local, 4, "uniform,tie", 60000)).status, 0);
  EXPECT_EQ(finals(dir), finals(local));
  EXPECT_EQ(rowsWithoutTime(csv), rowsWithoutTime(readCsv(local / "results.csv")));
}

TEST(StudySlurm, AFailedTrialIsReportedWithItsTaskOutputAndNotRecorded) {
  SKIP_WITHOUT_SLURM();
  const fs::path dir = freshDir("slurm_failed"), files = freshDir("slurm_failed_files");
  writeFile(files / "mine.yaml", readFile(std::string(TIE_SOURCE_DIR) + "/problems/toy2d.yaml"));
  const std::vector<std::string> args = {"study",
                                         "--problems",
                                         (files / "mine.yaml").string(),
                                         "--strategies",
                                         "uniform",
                                         "--trials",
                                         "1",
                                         "--iterations",
                                         "500",
                                         "--out",
                                         dir.string(),
                                         "--executor",
                                         "slurm",
                                         "--wait",
                                         "--slurm-sbatch-arg=--hold"};
  // Submitted held; the problem file changes before the task runs, so the task refuses it.
  Result r;
  std::thread submission([&] { r = runTie(args); });
  const fs::path sub_file = dir / "slurm" / "submission.json";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (!fs::exists(sub_file) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(sub_file));
  const json sub = json::parse(readFile(sub_file));
  writeFile(files / "mine.yaml", readFile(files / "mine.yaml") + "# edited\n");
  EXPECT_EQ(run({"scontrol", "release", std::to_string(sub["array"].get<std::uint64_t>())}).status,
            0);
  EXPECT_EQ(
      run({"scontrol", "release", std::to_string(sub["collect"].get<std::uint64_t>())}).status, 0);
  submission.join();

  const std::string output =
      (dir / "slurm" / ("task-" + std::to_string(sub["array"].get<std::uint64_t>()) + "_0.out"))
          .string();
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("study: toy2d / uniform / trial 1 failed in Slurm task 0 of job " +
                       std::to_string(sub["array"].get<std::uint64_t>()) +
                       " (its output: " + output + "); rerun the command to retry it"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(json::parse(r.out)["failed"], 1);
  EXPECT_EQ(json::parse(r.out)["ran"], 0);
  EXPECT_TRUE(records(dir).empty());
  EXPECT_NE(readFile(output).find((files / "mine.yaml").string() +
                                  ": changed since the study was set up"),
            std::string::npos)
      << readFile(output);
  const Result c = runTie({"study", "--out", dir.string(), "--collect"});
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(
      json::parse(c.out)["unfinished"],
      json::parse(R"([{"trial": "toy2d / uniform / trial 1", "output": ")" + output + R"("}])"));
}

TEST(StudySlurm, DryRunWritesAScriptSbatchTestOnlyAccepts) {
  SKIP_WITHOUT_SLURM();
  const fs::path dir = freshDir("slurm dry run");  // a space: quoted in the script
  const Result r = runTie(slurmStudy(iterationStudy(dir, 2, "uniform,tie"),
                                     {"--dry-run", "--slurm-time", "0:10:00", "--slurm-max-running",
                                      "2", "--slurm-sbatch-arg=--comment=tie study test"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["script"], (dir / "slurm" / "array.sh").string());
  EXPECT_EQ(j["tasks"], 4);
  EXPECT_EQ(j["submitted"], 0);
  const std::string script = readFile(j["script"].get<std::string>());
  EXPECT_NE(script.find("#SBATCH --array=0-3%2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=0-00:10:00\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH \"--comment=tie study test\"\n"), std::string::npos) << script;
  for (const char* key : {"script", "collect_script"}) {
    const Output test = run({"sbatch", "--test-only", j[key].get<std::string>()});
    EXPECT_EQ(test.status, 0) << test.text;
    EXPECT_NE(test.text.find("to start at"), std::string::npos) << test.text;
  }
  EXPECT_FALSE(fs::exists(dir / "slurm" / "submission.json"));  // nothing submitted
}

TEST(StudySlurm, AnUnknownPartitionExitsTwoWithSbatchsMessage) {
  SKIP_WITHOUT_SLURM();
  const fs::path dir = freshDir("slurm_partition");
  const Result r =
      runTie(slurmStudy(iterationStudy(dir, 1), {"--slurm-partition", "no_such_partition"}));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err.rfind("tie: error: --executor slurm: sbatch refused the job array " +
                            (dir / "slurm" / "array.sh").string() + ": sbatch: error: ",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("no_such_partition"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "slurm" / "submission.json"));
}

// What a job array does, without Slurm: each task's chunk through --run-task, then --collect.
TEST(StudySlurm, TasksRunTheirChunksLikeTheLocalExecutor) {
  const fs::path dir = freshDir("run_task"), local = freshDir("run_task_local");
  ASSERT_EQ(runTie(iterationStudy(local, 2, "uniform,ip,tie", 2000)).status, 0);
  const Result dry = runTie(slurmStudy(iterationStudy(dir, 2, "uniform,ip,tie", 2000),
                                       {"--dry-run", "--slurm-trials-per-task", "4"}));
  ASSERT_EQ(dry.status, 0) << dry.err;
  ASSERT_EQ(json::parse(dry.out)["tasks"], 2);
  const Result bad = runTie({"study", "--out", dir.string(), "--run-task", "2"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "tie: error: --run-task: 2 is not a task of " +
                         (dir / "slurm" / "tasks.json").string() + " (0 to 1)\n");
  for (const char* k : {"1", "0"}) {
    const Result t = runTie({"study", "--out", dir.string(), "--run-task", k});
    ASSERT_EQ(t.status, 0) << t.err;
  }
  EXPECT_EQ(records(dir).size(), 6u);
  const Result c = runTie({"study", "--out", dir.string(), "--collect"});
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(json::parse(c.out)["records"], 6);
  EXPECT_EQ(finals(dir), finals(local));
  EXPECT_EQ(rowsWithoutTime(readCsv(dir / "results.csv")),
            rowsWithoutTime(readCsv(local / "results.csv")));
  // A task whose trials are all recorded runs nothing.
  const Result again = runTie({"study", "--out", dir.string(), "--run-task", "0"});
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(records(dir).size(), 6u);
}

TEST(StudySlurm, BadInputExitsTwoAndSubmitsNothing) {
  const fs::path dir = freshDir("slurm_bad");
  {  // no sbatch on PATH
    const PathOverride path("/nonexistent");
    const Result r = runTie(slurmStudy(iterationStudy(dir, 1)));
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err,
              "tie: error: --executor slurm: sbatch not found on PATH (/nonexistent); is this a "
              "Slurm login node?\n");
    EXPECT_FALSE(fs::exists(dir));
  }
  {  // sbatch refusing the job (an sbatch of our own that says no)
    const fs::path bin = freshDir("slurm_bad_bin");
    writeFile(bin / "sbatch",
              "#!/bin/sh\necho 'sbatch: error: Batch job submission failed: Invalid account' "
              ">&2\nexit 1\n");
    fs::permissions(bin / "sbatch", fs::perms::owner_all);
    const PathOverride path(bin.string() + ":/usr/bin:/bin");
    const Result r = runTie(slurmStudy(iterationStudy(dir, 1)));
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err, "tie: error: --executor slurm: sbatch refused the job array " +
                         (dir / "slurm" / "array.sh").string() +
                         ": sbatch: error: Batch job submission failed: Invalid account\n");
    EXPECT_FALSE(fs::exists(dir / "slurm" / "submission.json"));
  }
  {  // a folder that cannot be created
    const fs::path file = freshDir("slurm_bad_file");
    writeFile(file, "not a folder\n");
    const Result r = runTie(slurmStudy(iterationStudy(file / "study", 1), {"--dry-run"}));
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err, "tie: error: " + (file / "study").string() +
                         ": cannot create the study folder (Not a directory)\n");
  }
  {  // an sbatch argument that is not an option
    const Result r = runTie(slurmStudy(iterationStudy(dir, 1), {"--slurm-sbatch-arg", "mem=4G"}));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err,
              "tie: error: --slurm-sbatch-arg: 'mem=4G' is not an sbatch option (write it as "
              "--slurm-sbatch-arg=--mem=4G)\n");
  }
}

}  // namespace
