// The study folder as a format with an owner (docs/cli.md): `--out` writes only into a new
// or empty folder or a tie study; links, FIFOs and devices inside a study are refused by every
// reader and writer alike, never followed or opened; problem files and names are checked before
// anything is written; a problem whose start or goal no plan can use is refused before any trial.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "study_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace tie_test;

const std::string kProblems = std::string(TIE_SOURCE_DIR) + "/problems/";

const std::string kOwnFolders =
    " (tie study writes only into a new or empty folder or into a study folder of its own; "
    "nothing was changed: give another --out)\n";
const std::string kLink =
    "a symbolic link (a study keeps its own files only: what it points to is neither read nor "
    "written)";

// Every entry under dir (links not followed) with its kind and, for regular files, its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> entries;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().lexically_relative(dir).string();
    if (e.is_symlink())
      entries[name] = "link to " + fs::read_symlink(e.path()).string();
    else if (e.is_regular_file())
      entries[name] = readFile(e.path());
    else
      entries[name] = "other";
  }
  return entries;
}

// A copy of a shipped problem with one piece of text replaced.
fs::path problemWith(const fs::path& dir, const std::string& problem, const std::string& from,
                     const std::string& to) {
  std::string text = readFile(kProblems + problem + ".yaml");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  writeFile(dir / (problem + ".yaml"), text);
  return dir / (problem + ".yaml");
}

std::vector<std::string> studyOf(const fs::path& problem, const std::string& planners,
                                 const fs::path& out) {
  return {"study",        "--problems", problem.string(), "--strategies", planners, "--trials", "1",
          "--iterations", "100",        "--out",          out.string()};
}

TEST(StudyFormat, AFolderThatIsNotAStudyIsRefusedAndUntouched) {
  const fs::path d = freshDir("foreign");
  writeFile(d / "results.csv", "data\n");
  const auto before = snapshot(d);
  const Result r = runTie(iterationStudy(d, 1));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "tie: error: " + d.string() +
                       ": not empty and not a tie study (it has no study.json)" + kOwnFolders);
  EXPECT_EQ(snapshot(d), before);  // no lock, no header, the user's results.csv as it was

  writeFile(d / "study.json", "{\"mine\": true}\n");
  const auto with_json = snapshot(d);
  const Result j = runTie(iterationStudy(d, 1));
  EXPECT_EQ(j.status, 2);
  EXPECT_EQ(j.err, "tie: error: " + d.string() +
                       ": not a tie study: its study.json is not a study header of tie" +
                       kOwnFolders);
  EXPECT_EQ(snapshot(d), with_json);

  // An empty folder is a new study's, and a study is its own again.
  const fs::path empty = freshDir("empty");
  fs::create_directories(empty);
  ASSERT_EQ(runTie(iterationStudy(empty, 1)).status, 0);
  const Result again = runTie(iterationStudy(empty, 2));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(json::parse(again.out)["skipped"], 1);
}

TEST(StudyFormat, ALinkedTrialsFolderIsRefusedByTheRunAndByVerify) {
  const fs::path out = freshDir("linked"), elsewhere = freshDir("linked_elsewhere");
  ASSERT_EQ(runTie(iterationStudy(out, 2)).status, 0);
  fs::create_directories(elsewhere);
  fs::rename(out / "trials" / "toy2d", elsewhere / "toy2d");
  fs::create_directory_symlink(elsewhere / "toy2d", out / "trials" / "toy2d");
  const auto before = snapshot(out), outside = snapshot(elsewhere);
  const std::string defect = (out / "trials" / "toy2d").string() + ": " + kLink;

  const Result r = runTie(iterationStudy(out, 2));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, refusal(out, {defect}));
  const Result v = runTie({"study", "--verify", out.string()});
  EXPECT_EQ(v.status, 2);
  EXPECT_EQ(v.out, "");
  EXPECT_EQ(v.err, verifyRefusal(out, {defect}));
  const Result c = runTie({"study", "--out", out.string(), "--collect"});
  EXPECT_EQ(c.status, 2);
  EXPECT_EQ(c.err, verifyRefusal(out, {defect}));
  EXPECT_EQ(snapshot(out), before);
  EXPECT_EQ(snapshot(elsewhere), outside);  // nothing written behind the link
}

TEST(StudyFormat, FifosAndDeviceLinksAreNeverOpened) {
  const fs::path out = freshDir("fifo");
  ASSERT_EQ(runTie(iterationStudy(out, 1)).status, 0);
  const fs::path fifo = out / "trials" / "toy2d" / "uniform" / "trial-2.json";
  const fs::path zero = out / "trials" / "toy2d" / "uniform" / "trial-3.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  fs::create_symlink("/dev/zero", zero);
  // Opened, either would hang the reader or fill its memory.
  const Result v = runTie({"study", "--verify", out.string()});
  EXPECT_EQ(v.status, 2);
  EXPECT_EQ(v.err, verifyRefusal(out, {fifo.string() + ": a FIFO, not a regular file",
                                       zero.string() + ": " + kLink}));
  const Result r = runTie(iterationStudy(out, 3));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, refusal(out, {fifo.string() + ": a FIFO, not a regular file",
                                 zero.string() + ": " + kLink}));

  // At the study's own names: refused too, and left for the user to remove.
  fs::remove(fifo);
  fs::remove(zero);
  fs::remove(out / "results.csv");
  ASSERT_EQ(::mkfifo((out / "results.csv").c_str(), 0644), 0);
  const Result own = runTie(iterationStudy(out, 1));
  EXPECT_EQ(own.status, 2);
  EXPECT_EQ(own.err, "tie: error: " + out.string() +
                         " has entries a study cannot use at the names of its own files (remove "
                         "or rename them):\n  " +
                         (out / "results.csv").string() +
                         ": a FIFO, not a regular file; it stands where the study keeps its own\n");
  EXPECT_EQ(fs::symlink_status(out / "results.csv").type(), fs::file_type::fifo);
}

TEST(StudyFormat, LongProblemNamesAreRefusedBeforeAnythingIsWritten) {
  const fs::path out = freshDir("long_name"), files = freshDir("long_name_files");
  const std::string name(300, 'a');
  const fs::path p = problemWith(files, "toy2d", "\nname: toy2d\n", "\nname: " + name + "\n");
  const Result r = runTie(studyOf(p, "uniform", out));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "tie: error: " + p.string() + ": name \"" + name +
                       "\": 300 bytes, a study allows at most 200 (it names a folder and a file "
                       "of the study)\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(StudyFormat, ProblemFilesHaveThePlanLimit) {
  const fs::path out = freshDir("big"), files = freshDir("big_files");
  const fs::path p = files / "big.yaml";
  writeFile(p, readFile(kProblems + "toy2d.yaml"));
  fs::resize_file(p, (std::uintmax_t{16} << 20) + 1);  // sparse: nothing is really written
  const Result r = runTie(studyOf(p, "uniform", out));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  const Result plan = runTie({"plan", p.string(), "--strategy", "uniform", "--iterations", "10"});
  EXPECT_EQ(plan.status, 2);
  EXPECT_EQ(r.err, plan.err);
  EXPECT_EQ(r.err.rfind("tie: error: " + p.string() + ": ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(out));

  const fs::path fifo = files / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const Result f = runTie(studyOf(fifo, "uniform", out));
  EXPECT_EQ(f.status, 2);
  EXPECT_EQ(f.err, "tie: error: " + fifo.string() +
                       ": not a regular file (a study reads a problem file again in every "
                       "trial)\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(StudyFormat, AStartInAWorkspaceObstacleIsRefusedBeforeAnyTrial) {
  const fs::path out = freshDir("start"), files = freshDir("start_files");
  const fs::path p =
      problemWith(files, "quadrotor", "start: [-2.5, 0, 0, 0, 0, 0]", "start: [0, 0, 0, 0, 0, 0]");
  const std::string message =
      "tie: error: quadrotor: start [0, 0, 0, 0, 0, 0] lies in obstacles.workspace.boxes[0]\n";
  for (const char* planners : {"uniform", "ompl-sst", "tie"}) {
    SCOPED_TRACE(planners);
    const Result r = runTie(studyOf(p, planners, out));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, message);
    EXPECT_FALSE(fs::exists(out));
  }
  const Result plan = runTie({"plan", p.string(), "--strategy", "uniform", "--iterations", "10"});
  EXPECT_EQ(plan.status, 2);
  EXPECT_EQ(plan.out, "");
  EXPECT_EQ(plan.err, message);
}

TEST(StudyFormat, AGoalInsideObstaclesIsRefused) {
  const fs::path out = freshDir("goal"), files = freshDir("goal_files");
  const fs::path p = problemWith(files, "toy2d", "goal: {center: [3, 0], radius: 0.5}",
                                 "goal: {center: [0, 1.5], radius: 0.4}");
  const std::string message =
      "tie: error: toy2d: goal ball (centre [0, 1.5], radius 0.4) lies in obstacles: its centre "
      "lies in obstacles.state_boxes[0], and none of the 73 points of the ball tested (its "
      "centre, points on its axes, 64 points spread over it) is valid, so no plan can reach it\n";
  const Result r = runTie(studyOf(p, "uniform,ompl-sst", out));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, message);
  EXPECT_FALSE(fs::exists(out));
  const Result plan = runTie({"plan", p.string(), "--strategy", "tie", "--iterations", "10"});
  EXPECT_EQ(plan.status, 2);
  EXPECT_EQ(plan.err, message);

  // Partly inside: a plan can still reach its free part.
  const fs::path partly = problemWith(files, "toy2d", "goal: {center: [3, 0], radius: 0.5}",
                                      "goal: {center: [1, 1.5], radius: 0.5}");
  const Result ok =
      runTie({"plan", partly.string(), "--strategy", "uniform", "--iterations", "10"});
  EXPECT_EQ(ok.status, 0) << ok.err;
}

// A stiff system (A = diag(-100, -0.01)) inflates the goal by one library step past the state
// bounds: the time-informed set then prunes nothing, which is said once, up front.
TEST(StudyFormat, AGoalInflatedOverTheBoundsIsWarnedAboutOnce) {
  const fs::path out = freshDir("stiff"), files = freshDir("stiff_files");
  const fs::path p =
      problemWith(files, "toy2d", "A: [[0.0, 0.5], [-0.1, 0.2]]", "A: [[-100, 0], [0, -0.01]]");
  std::string text = readFile(p);
  text.replace(text.find("horizon: 30 "), 12, "horizon: 2 ");  // a small library
  writeFile(p, text);
  const std::string head =
      "tie: warning: toy2d: the goal inflation of one library step (delta 0.1) is ";
  const std::string tail =
      ") contains the state bounds: the time-informed set covers them and prunes nothing (a "
      "smaller tie.delta inflates less)\n";
  const auto count = [&](const std::string& err) {
    int n = 0;
    for (auto at = err.find(head); at != std::string::npos; at = err.find(head, at + 1)) {
      ++n;
      const auto end = err.find('\n', at);
      EXPECT_EQ(err.substr(end + 1 - tail.size(), tail.size()), tail) << err;
    }
    return n;
  };
  const Result plan = runTie({"plan", p.string(), "--strategy", "tie", "--iterations", "10"});
  EXPECT_EQ(plan.status, 0) << plan.err;
  EXPECT_EQ(count(plan.err), 1) << plan.err;
  const Result uniform =
      runTie({"plan", p.string(), "--strategy", "uniform", "--iterations", "10"});
  EXPECT_EQ(uniform.status, 0) << uniform.err;
  EXPECT_EQ(count(uniform.err), 0) << uniform.err;  // no library, no inflation
  std::vector<std::string> study = studyOf(p, "tie,ompl-sst+tie-sampler", out);
  study[6] = "2";  // --trials
  const Result s = runTie(study);
  EXPECT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(count(s.err), 1) << s.err;
}

// results.csv grows by each finished trial's rows instead of being rebuilt from every record
// after every trial (which made a study's bookkeeping quadratic): a later run's rows follow the
// earlier ones, and only --collect rewrites the file, sorted.
TEST(StudyFormat, ResultsAreAppendedPerTrialAndSortedOnlyByCollect) {
  const fs::path out = freshDir("append");
  ASSERT_EQ(runTie(iterationStudy(out, 2, "uniform", 100)).status, 0);
  const std::string first = readFile(out / "results.csv");
  const Result r = runTie(iterationStudy(out, 2, "uniform,ip", 100));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["ran"], 2);
  const std::string both = readFile(out / "results.csv");
  ASSERT_GT(both.size(), first.size());
  EXPECT_EQ(both.substr(0, first.size()), first);  // the uniform rows first, as they were
  EXPECT_EQ(both.substr(first.size(), 9), "toy2d,ip,");
  ASSERT_EQ(runTie({"study", "--verify", out.string()}).status, 0);

  ASSERT_EQ(runTie({"study", "--out", out.string(), "--collect"}).status, 0);
  const Csv sorted = readCsv(out / "results.csv");
  ASSERT_FALSE(sorted.rows.empty());
  EXPECT_EQ(sorted.rows.front()[1], "ip");  // by problem, label, trial
  const auto lines = [](const std::string& text) {
    std::multiset<std::string> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) rows.insert(line);
    return rows;
  };
  EXPECT_EQ(lines(readFile(out / "results.csv")), lines(both));  // the same rows
}

// The summary says per problem and planner how many recorded trials solved it, with a warning
// for each that solved nothing; a record has its library's build time apart from its setup.
TEST(StudyFormat, TheSummaryCountsSolvedTrialsAndRecordsKeepTheLibraryTimeApart) {
  const fs::path out = freshDir("solved");
  const Result r = runTie(iterationStudy(out, 1, "uniform,tie", 100));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["solved"],
            json::parse(R"([{"problem": "toy2d", "planner": "uniform", "solved": 0, "trials": 1},
                            {"problem": "toy2d", "planner": "tie", "solved": 0, "trials": 1}])"));
  for (const char* label : {"uniform", "tie"})
    EXPECT_NE(r.err.find(std::string("\nstudy: warning: toy2d / ") + label +
                         ": no trial solved the problem (0 of 1) within --iterations 100; try a "
                         "larger budget, e.g. --iterations 1000\n"),
              std::string::npos)
        << r.err;
  const json uniform = json::parse(readFile(out / "trials/toy2d/uniform/trial-1.json"));
  const json tie = json::parse(readFile(out / "trials/toy2d/tie/trial-1.json"));
  EXPECT_EQ(uniform["library_seconds"], 0.0);
  ASSERT_TRUE(tie["library_seconds"].is_number());
  EXPECT_GT(tie["library_seconds"].get<double>(), 0.0);
  EXPECT_LE(tie["library_seconds"].get<double>(), tie["setup_seconds"].get<double>());
}

// A record names the kernels' ISA of the process that ran it (the header, that of the first run)
// and keeps the planner's named counters: the steering's of `tie` are those `tie plan` reports
// for the same seed and iteration budget.
TEST(StudyFormat, RecordsNameTheirIsaAndKeepThePlannersCounters) {
  const fs::path out = freshDir("counters");
  ::setenv("TIE_ISA", "baseline", 1);
  const Result r =
      runTie({"study", "--problems", "toy2d", "--strategies", "tie,ompl-sst+tie-sampler",
              "--trials", "1", "--iterations", "6000", "--out", out.string()});
  const Result plan = runTie({"plan", kProblems + "toy2d.yaml", "--strategy", "tie", "--iterations",
                              "6000", "--seed", "1"});
  ::unsetenv("TIE_ISA");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(plan.status, 0) << plan.err;
  EXPECT_EQ(json::parse(readFile(out / "study.json"))["isa"], "baseline");
  const json tie = json::parse(readFile(out / "trials/toy2d/tie/trial-1.json"));
  EXPECT_EQ(tie["isa"], "baseline");
  const json stats = json::parse(plan.out)["stats"];
  ASSERT_TRUE(tie["counters"].contains("steer_attempts")) << tie["counters"].dump();
  for (const auto& [name, value] : tie["counters"].items()) EXPECT_EQ(value, stats[name]) << name;
  const json sampler =
      json::parse(readFile(out / "trials/toy2d/ompl-sst+tie-sampler/trial-1.json"));
  EXPECT_EQ(sampler["isa"], "baseline");
  EXPECT_EQ(sampler["counters"]["sampler_calls"], sampler["final"][6]);
  EXPECT_EQ(sampler["counters"]["fallbacks"], sampler["final"][7]);
}

}  // namespace
