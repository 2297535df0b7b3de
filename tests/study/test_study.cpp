// `tie study` end to end: the quick study's CSV has every trial at every recorded time, its OMPL
// log converts with ompl_benchmark_statistics into a database holding every run, a study killed
// with SIGKILL and rerun ends with exactly the trials of an uninterrupted one, and bad input
// leaves nothing behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "cli_runner.hpp"
#include "sanitizer_build.hpp"
#include "study_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace tie_test;

const char* kHeader =
    "problem,strategy,trial,seed,time,best_cost,iterations,vertices,candidates,"
    "rejected_by_inclusion,sampler_calls,fallbacks";

std::vector<std::string> studyArgs(const fs::path& out, const std::string& planners, int trials,
                                   int jobs) {
  return {"study",  "--quick",   "--problems",           "toy2d",  "--strategies",
          planners, "--trials",  std::to_string(trials), "--jobs", std::to_string(jobs),
          "--out",  out.string()};
}

// The quick study's budget in the test below: --quick's 1 s, or 3 s in a sanitizer build. There a
// single steering search of a few hundred LPs (toy2d's first goal connection, before any budget
// has accrued) lasts over 0.5 CPU-s at -O1, so a 1 s trial can record no round between its two
// times; the Release job checks the 1 s study itself.
constexpr int kQuickHalfSeconds = tie_test::kSanitized ? 6 : 2;

TEST(Study, QuickStudyRecordsEveryTrialAndItsLogConvertsForPlannerArena) {
  const fs::path out = freshDir("quick");
  const std::string planners = "uniform,ip,tie,ompl-sst,ompl-sst+tie-sampler";
  std::vector<std::string> args = studyArgs(out, planners, 2, 2);
  if (kQuickHalfSeconds != 2) {
    args.push_back("--time");
    args.push_back(std::to_string(kQuickHalfSeconds / 2.0));
  }
  const Result r = runTie(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const json summary = json::parse(r.out);
  EXPECT_EQ(summary["trials"], 10);
  EXPECT_EQ(summary["ran"], 10);
  EXPECT_EQ(summary["failed"], 0);
  EXPECT_NE(r.err.find("study: 10/10 trials done"), std::string::npos) << r.err;

  // CSV: exactly the documented header; every planner x trial at t = 0.5, 1.0, ... up to the end.
  const Csv csv = readCsv(out / "results.csv");
  EXPECT_EQ(csv.header, kHeader);
  std::map<std::pair<std::string, std::string>, std::vector<std::vector<std::string>>> runs;
  for (const auto& row : csv.rows) {
    ASSERT_EQ(row.size(), 12u);
    EXPECT_EQ(row[0], "toy2d");
    runs[{row[1], row[2]}].push_back(row);
  }
  ASSERT_EQ(runs.size(), 10u);
  for (const auto& [key, rows] : runs) {
    SCOPED_TRACE(key.first + " trial " + key.second);
    ASSERT_EQ(rows.size(), std::size_t(kQuickHalfSeconds));
    // Best cost never increases; iterations never decrease, and grow from the first time to
    // the end; empty best cost only before a solution.
    auto cost = [](const std::vector<std::string>& row) {
      return row[5].empty() ? INFINITY : std::stod(row[5]);
    };
    for (std::size_t k = 0; k < rows.size(); ++k) {
      std::ostringstream t;
      t << 0.5 * double(k + 1);
      EXPECT_EQ(rows[k][4], t.str());
      EXPECT_EQ(rows[k][3], key.second);  // seed = 1 + trial - 1
      if (k == 0) continue;
      EXPECT_LE(cost(rows[k]), cost(rows[k - 1]));
      EXPECT_LE(std::stoull(rows[k - 1][6]), std::stoull(rows[k][6]));
    }
    const std::vector<std::string>& end = rows.back();
    EXPECT_LT(std::stoull(rows[0][6]), std::stoull(end[6]));
    const bool ompl = key.first.rfind("ompl-", 0) == 0;
    EXPECT_EQ(end[8].empty(), ompl);  // OMPL's SST reports no candidate vertices
    if (key.first == "tie" || key.first == "ompl-sst+tie-sampler") {
      ASSERT_FALSE(end[10].empty());
      EXPECT_LE(std::stoull(end[11]), std::stoull(end[10]));
    }
  }

  // The log converts; the database has every run of every planner, with our properties.
  const fs::path db = out / "toy2d.db";
  const std::string convert = "/usr/bin/ompl_benchmark_statistics '" +
                              (out / "toy2d.log").string() + "' -d '" + db.string() +
                              "' > /dev/null";
  ASSERT_EQ(std::system(convert.c_str()), 0) << convert;
  const fs::path query = out / "query.py";
  std::ofstream(query)
      << "import sqlite3, json, sys\n"
         "c = sqlite3.connect(sys.argv[1])\n"
         "runs = dict(c.execute('SELECT p.name, COUNT(*) FROM runs r JOIN plannerConfigs p "
         "ON r.plannerid = p.id GROUP BY p.name').fetchall())\n"
         "cols = [r[1] for r in c.execute('PRAGMA table_info(runs)')]\n"
         "prog = [r[1] for r in c.execute('PRAGMA table_info(progress)')]\n"
         "n = c.execute('SELECT COUNT(*) FROM progress').fetchone()[0]\n"
         "print(json.dumps({'runs': runs, 'cols': cols, 'prog': prog, 'progress': n}))\n";
  const fs::path answer = out / "answer.json";
  const std::string ask =
      "/usr/bin/python3 '" + query.string() + "' '" + db.string() + "' > '" + answer.string() + "'";
  ASSERT_EQ(std::system(ask.c_str()), 0);
  const json a = json::parse(readFile(answer));
  for (const std::string p : {"uniform", "ip", "tie", "ompl-sst", "ompl-sst+tie-sampler"}) {
    EXPECT_EQ(a["runs"][p], 2) << p;
  }
  std::set<std::string> cols(a["cols"].begin(), a["cols"].end()),
      prog(a["prog"].begin(), a["prog"].end());
  for (const std::string c :
       {"best_cost", "fallback_ratio", "iterations", "graph_states", "candidates",
        "rejected_by_inclusion", "sampler_calls", "fallbacks", "status", "solved"}) {
    EXPECT_TRUE(cols.count(c)) << c;
  }
  EXPECT_TRUE(prog.count("time") && prog.count("best_cost"));
  EXPECT_EQ(a["progress"], 10 * kQuickHalfSeconds);  // 10 runs x every time point
}

TEST(Study, KilledStudyResumesWithoutLossOrDuplicates) {
  const fs::path whole = freshDir("whole"), cut = freshDir("cut");
  const std::string planners = "uniform,tie";
  const Result full = runTie(studyArgs(whole, planners, 3, 1));
  ASSERT_EQ(full.status, 0) << full.err;

  // Kill the study (SIGKILL, no clean-up) once its first trial is stored.
  const pid_t pid = tie_test::spawnTie(studyArgs(cut, planners, 3, 1));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  auto stored = [&] {
    int n = 0;
    if (fs::exists(cut / "trials"))
      for (const auto& e : fs::recursive_directory_iterator(cut / "trials"))
        n += e.is_regular_file() && e.path().extension() == ".json";
    return n;
  };
  while (stored() < 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const int before = stored();
  ASSERT_GE(before, 1);
  ASSERT_LT(before, 6) << "the study finished before it could be interrupted";

  const Result resumed = runTie(studyArgs(cut, planners, 3, 1));
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const json summary = json::parse(resumed.out);
  EXPECT_EQ(summary["skipped"].get<int>(), before);
  EXPECT_EQ(summary["ran"].get<int>(), 6 - before);

  const std::multiset<RowKey> a = rowKeys(readCsv(whole / "results.csv"));
  const std::multiset<RowKey> b = rowKeys(readCsv(cut / "results.csv"));
  EXPECT_EQ(a, b);
  EXPECT_EQ(std::set<RowKey>(b.begin(), b.end()).size(), b.size());  // no duplicates
  for (const auto& e : fs::recursive_directory_iterator(cut))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();

  // A third run finds everything done and changes nothing.
  const std::string csv = readFile(cut / "results.csv");
  const Result again = runTie(studyArgs(cut, planners, 3, 1));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(json::parse(again.out)["ran"], 0);
  EXPECT_EQ(readFile(cut / "results.csv"), csv);
}

// OMPL 1.5.2's SST reports no intermediate solutions; the study must still see its best cost
// over time (an easy problem, which it solves well inside the budget).
TEST(Study, OmplPlannersReportTheirBestCostOverTime) {
  const fs::path out = freshDir("ompl");
  const Result r = runTie({"study", "--problems", "quadrotor_free", "--strategies",
                           "ompl-sst,ompl-sst+tie-sampler", "--trials", "1", "--time", "2", "--out",
                           out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const std::string label : {"ompl-sst", "ompl-sst+tie-sampler"}) {
    const json rec =
        json::parse(readFile(out / "trials" / "quadrotor_free" / label / "trial-1.json"));
    ASSERT_TRUE(rec["solved"].get<bool>()) << label;
    ASSERT_FALSE(rec["improvements"].empty()) << label;
    // The improvements decrease, the last is the final best cost, and the snapshots agree.
    double prev = INFINITY;
    for (const auto& tc : rec["improvements"]) {
      EXPECT_LT(tc[1].get<double>(), prev);
      prev = tc[1].get<double>();
    }
    EXPECT_EQ(prev, rec["best_cost"].get<double>());
    EXPECT_EQ(rec["snapshots"].back()[1].get<double>(), prev);
  }
}

// --iterations N: every trial plans exactly N iterations, with a snapshot at ceil(k N / 20) for
// k = 1..20; the results (all but the CPU-time column) depend only on problem, planner, seed and
// N, not on how many trials run at once.
TEST(Study, IterationBudgetsGiveTheSameResultsWhateverRunsAlongside) {
  const fs::path one = freshDir("iter_one"), two = freshDir("iter_two");
  const std::string planners = "uniform,ip,tie,ompl-sst";
  std::vector<std::string> args = iterationStudy(one, 2, planners, 1010);
  args.insert(args.end(), {"--jobs", "1"});
  ASSERT_EQ(runTie(args).status, 0);
  args = iterationStudy(two, 2, planners, 1010);
  args.insert(args.end(), {"--jobs", "2"});
  const Result r = runTie(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const json summary = json::parse(r.out);
  EXPECT_EQ(summary["iterations"], 1010);
  EXPECT_FALSE(summary.contains("time_limit"));

  // The same rows; their order is the order the trials finished in (appended as each one does).
  const Csv a = readCsv(one / "results.csv"), b = readCsv(two / "results.csv");
  auto rows_a = rowsWithoutTime(a), rows_b = rowsWithoutTime(b);
  std::sort(rows_a.begin(), rows_a.end());
  std::sort(rows_b.begin(), rows_b.end());
  EXPECT_EQ(rows_a, rows_b);
  std::map<std::pair<std::string, std::string>, std::vector<std::uint64_t>> iterations;
  for (const auto& row : b.rows) iterations[{row[1], row[2]}].push_back(std::stoull(row[6]));
  ASSERT_EQ(iterations.size(), 8u);
  std::vector<std::uint64_t> expected;
  for (std::uint64_t k = 1; k <= 20; ++k) expected.push_back((k * 1010 + 19) / 20);
  for (const auto& [key, its] : iterations) EXPECT_EQ(its, expected) << key.first;
  // The log says what the budget was; the records too.
  EXPECT_NE(readFile(two / "toy2d.log").find("\niterations INTEGER = 1010\n"), std::string::npos);
  const json record = json::parse(readFile(two / "trials" / "toy2d" / "tie" / "trial-2.json"));
  EXPECT_EQ(record["iteration_limit"], 1010);
  EXPECT_TRUE(record["time_limit"].is_null());
  EXPECT_EQ(record["final"][2], 1010);
}

TEST(Study, StudyAxesBecomeLabels) {
  const fs::path out = freshDir("axes");
  const Result r =
      runTie({"study", "--problems", "toy2d", "--strategies", "tie,uniform", "--n-s", "1,5",
              "--tree-recheck", "on,off", "--trials", "1", "--time", "0.5", "--out", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::string> labels;
  for (const auto& row : readCsv(out / "results.csv").rows) labels.insert(row[1]);
  EXPECT_EQ(labels,
            (std::set<std::string>{"tie n_s=1 recheck=on", "tie n_s=1 recheck=off",
                                   "tie n_s=5 recheck=on", "tie n_s=5 recheck=off", "uniform"}));
  const json record =
      json::parse(readFile(out / "trials" / "toy2d" / "tie_n_s=5_recheck=off" / "trial-1.json"));
  const auto has = [&](const char* key, const char* value) {
    for (const auto& kv : record["settings"])
      if (kv[0] == key && kv[1] == value) return true;
    return false;
  };
  EXPECT_TRUE(has("n_s", "5")) << record["settings"].dump();
  EXPECT_TRUE(has("tree_recheck", "off")) << record["settings"].dump();
}

TEST(Study, ADifferentBudgetInTheSameFolderIsRefusedAndChangesNothing) {
  const fs::path out = freshDir("budget");
  ASSERT_EQ(runTie(studyArgs(out, "uniform", 1, 1)).status, 0);
  const std::string csv = readFile(out / "results.csv");
  std::vector<std::string> args = studyArgs(out, "uniform", 1, 1);
  args.insert(args.end(), {"--time", "2"});
  const Result r = runTie(args);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "tie: error: " + (out / "study.json").string() +
                       ": budget: this folder holds a study run with --time 1, not --time 2 (use "
                       "another --out, the same options, or --rebuild to move the trials that do "
                       "not match aside and rerun them)\n");
  EXPECT_EQ(readFile(out / "results.csv"), csv);
}

TEST(Study, AnUnknownProblemExitsTwoAndCreatesNothing) {
  const fs::path out = freshDir("unknown");
  const Result r = runTie({"study", "--problems", "toy2d,nosuch", "--out", out.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(
      r.err,
      "tie: error: --problems: 'nosuch' is neither a problem file nor a shipped problem "
      "(chain10, chain12, chain4, chain6, chain8, eightd, moonlander, quadrotor, quadrotor3d, "
      "quadrotor_free, toy2d)\n");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
