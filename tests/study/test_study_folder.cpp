// A study folder cannot lie: a record counts as a finished trial only if it
// is where its trial belongs, names that trial and matches the study's header (the problem file's
// SHA-256, the planner's configuration, the budget, the clock, the seed). Each way the old
// folder mixed trials silently is reproduced here and must now be refused with exit 2 naming
// the file and the field (or, with --rebuild, moved aside and rerun); bad names, `--out ""` and
// bad numbers are refused before anything is written; `--verify` checks a folder.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "study_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace tie_test;

const std::string kToy2d = std::string(TIE_SOURCE_DIR) + "/problems/toy2d.yaml";

fs::path trialFile(const fs::path& out, const std::string& label, int k) {
  return out / "trials" / "toy2d" / label / ("trial-" + std::to_string(k) + ".json");
}

// A copy of toy2d.yaml with its `name:` line replaced (or the file as is when name is empty).
fs::path problemCopy(const fs::path& dir, const std::string& file, const std::string& name) {
  std::string text = readFile(kToy2d);
  if (!name.empty()) {
    const auto at = text.find("\nname: toy2d\n");
    text.replace(at, 13, "\nname: " + name + "\n");
  }
  writeFile(dir / file, text);
  return dir / file;
}

// What the test expects to hold after a refusal: the same files with the same bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[e.path().lexically_relative(dir).string()] = readFile(e.path());
  return files;
}

TEST(StudyFolder, RecordsCarryTheSha256OfTheProblemFileTheyRanOn) {
  const fs::path out = freshDir("sha");
  const Result r = runTie(iterationStudy(out, 1));
  ASSERT_EQ(r.status, 0) << r.err;
  // What coreutils' sha256sum prints for the file.
  const fs::path sum = out / "sum.txt";
  ASSERT_EQ(std::system(("/usr/bin/sha256sum '" + kToy2d + "' > '" + sum.string() + "'").c_str()),
            0);
  const std::string expected = readFile(sum).substr(0, 64);
  const json record = json::parse(readFile(trialFile(out, "uniform", 1)));
  EXPECT_EQ(record["problem_sha256"], expected);
  const json header = json::parse(readFile(out / "study.json"));
  EXPECT_EQ(header["problems"]["toy2d"]["sha256"], expected);
  EXPECT_EQ(header["problems"]["toy2d"]["file"], fs::path(kToy2d).lexically_normal().string());
  EXPECT_EQ(header["planners"]["uniform"], record["planner_config"]);
}

TEST(StudyFolder, ACopiedRecordIsRefusedAndRebuildRerunsItsTrial) {
  const fs::path out = freshDir("copied");
  ASSERT_EQ(runTie(iterationStudy(out, 1)).status, 0);
  fs::copy_file(trialFile(out, "uniform", 1), trialFile(out, "uniform", 2));
  const auto before = snapshot(out);

  const Result r = runTie(iterationStudy(out, 2));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, refusal(out, {trialFile(out, "uniform", 2).string() +
                                 ": trial: the record is of trial 1, its path says trial 2"}));
  EXPECT_EQ(snapshot(out), before);  // nothing changed

  const Result v = runTie({"study", "--verify", out.string()});
  EXPECT_EQ(v.status, 2);
  EXPECT_TRUE(v.out.empty());
  EXPECT_EQ(v.err,
            verifyRefusal(out, {trialFile(out, "uniform", 2).string() +
                                ": trial: the record is of trial 1, its path says trial 2"}));

  // --rebuild: the copy goes to DIR/stale/<time>/, trial 2 runs, the folder verifies.
  std::vector<std::string> rebuild = iterationStudy(out, 2);
  rebuild.push_back("--rebuild");
  const Result b = runTie(rebuild);
  ASSERT_EQ(b.status, 0) << b.err;
  const json summary = json::parse(b.out);
  EXPECT_EQ(summary["ran"], 1);
  EXPECT_EQ(summary["skipped"], 1);
  EXPECT_EQ(summary["stale"], 1);
  ASSERT_TRUE(fs::is_directory(out / "stale"));
  const fs::path stamp = fs::directory_iterator(out / "stale")->path();
  EXPECT_EQ(readFile(stamp / "trials" / "toy2d" / "uniform" / "trial-2.json"),
            before.at("trials/toy2d/uniform/trial-2.json"));
  EXPECT_EQ(json::parse(readFile(trialFile(out, "uniform", 2)))["trial"], 2);
  EXPECT_EQ(json::parse(readFile(trialFile(out, "uniform", 2)))["seed"], 2);
  const Result ok = runTie({"study", "--verify", out.string()});
  EXPECT_EQ(ok.status, 0) << ok.err;
}

TEST(StudyFolder, AnEditedTrialFieldIsRefused) {
  const fs::path out = freshDir("edited");
  ASSERT_EQ(runTie(iterationStudy(out, 2)).status, 0);
  json record = json::parse(readFile(trialFile(out, "uniform", 1)));
  record["trial"] = 2;
  writeFile(trialFile(out, "uniform", 1), record.dump());
  const Result r = runTie(iterationStudy(out, 2));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, refusal(out, {trialFile(out, "uniform", 1).string() +
                                 ": trial: the record is of trial 2, its path says trial 1"}));
  // A record of another label in this label's folder is refused the same way.
  record["trial"] = 1;
  record["label"] = "ip";
  writeFile(trialFile(out, "uniform", 1), record.dump());
  EXPECT_EQ(runTie(iterationStudy(out, 2)).err,
            refusal(out, {trialFile(out, "uniform", 1).string() +
                          ": label: the record is of planner 'ip', its path says 'uniform'"}));
}

TEST(StudyFolder, ADeletedHeaderRerunWithAnotherBudgetOrSeedIsRefused) {
  const fs::path out = freshDir("header");
  ASSERT_EQ(runTie(iterationStudy(out, 2)).status, 0);
  fs::remove(out / "study.json");
  const auto before = snapshot(out);

  const Result budget = runTie(iterationStudy(out, 2, "uniform", 600));
  EXPECT_EQ(budget.status, 2);
  EXPECT_TRUE(budget.out.empty());
  std::vector<std::string> defects;
  for (int k = 1; k <= 2; ++k)
    defects.push_back(trialFile(out, "uniform", k).string() +
                      ": iteration_limit: the trial ran with --iterations 500, the study's budget "
                      "is --iterations 600");
  EXPECT_EQ(budget.err, refusal(out, defects));

  std::vector<std::string> seed = iterationStudy(out, 2);
  seed.insert(seed.end(), {"--seed", "7"});
  const Result s = runTie(seed);
  EXPECT_EQ(s.status, 2);
  EXPECT_EQ(s.err, refusal(out, {trialFile(out, "uniform", 1).string() +
                                     ": seed: the trial ran with seed 1, trial 1 of the study has "
                                     "seed 7 (--seed 7)",
                                 trialFile(out, "uniform", 2).string() +
                                     ": seed: the trial ran with seed 2, trial 2 of the study has "
                                     "seed 8 (--seed 7)"}));

  std::vector<std::string> time = {"study",   "--problems", "toy2d",     "--strategies",
                                   "uniform", "--trials",   "2",         "--time",
                                   "1",       "--out",      out.string()};
  const Result t = runTie(time);
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find(trialFile(out, "uniform", 1).string() +
                       ": time_limit: the trial ran with --iterations 500, the study's budget is "
                       "--time 1"),
            std::string::npos)
      << t.err;
  EXPECT_EQ(snapshot(out), before);

  // The same options as the records: they are the study's trials, and all of them are kept.
  const Result same = runTie(iterationStudy(out, 2));
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(json::parse(same.out)["ran"], 0);
  EXPECT_EQ(json::parse(same.out)["skipped"], 2);
}

TEST(StudyFolder, AHeaderOfAnEarlierTieIsRefusedAndRebuilt) {
  const fs::path out = freshDir("old_header");
  ASSERT_EQ(runTie(iterationStudy(out, 1)).status, 0);
  // What study.json held before it named problem files and planners.
  writeFile(out / "study.json",
            R"({"time_limit": 1.0, "clock": "cpu", "seed": 1, "started": "then", "host": "h",
                "cpu": "c"})");
  const auto before = snapshot(out);
  const Result r = runTie(iterationStudy(out, 1));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "tie: error: " + (out / "study.json").string() +
                       ": not a study header (field 'format': missing (a study of an earlier "
                       "tie, whose records cannot be checked)) (use --rebuild to move it and the "
                       "records aside and rerun their trials, or another --out)\n");
  EXPECT_EQ(snapshot(out), before);
  std::vector<std::string> rebuild = iterationStudy(out, 1);
  rebuild.push_back("--rebuild");
  const Result b = runTie(rebuild);
  ASSERT_EQ(b.status, 0) << b.err;
  // The old header goes aside; the record matches the new one and is kept.
  EXPECT_EQ(json::parse(b.out)["stale"], 1);
  EXPECT_EQ(json::parse(b.out)["skipped"], 1);
  const fs::path stamp = fs::directory_iterator(out / "stale")->path();
  EXPECT_EQ(readFile(stamp / "study.json"), before.at("study.json"));
  EXPECT_EQ(json::parse(readFile(out / "study.json"))["format"], "tie study 2");
}

TEST(StudyFolder, AProblemFileEditedUnderTheSameNameIsRefusedAndRebuilt) {
  const fs::path out = freshDir("edited_problem"), files = freshDir("edited_problem_files");
  const fs::path problem = problemCopy(files, "mine.yaml", "");
  std::vector<std::string> args = {
      "study",        "--problems", problem.string(), "--strategies", "uniform", "--trials", "1",
      "--iterations", "500",        "--out",          out.string()};
  ASSERT_EQ(runTie(args).status, 0);
  const std::string old_sha =
      json::parse(readFile(out / "study.json"))["problems"]["toy2d"]["sha256"];
  writeFile(problem, readFile(problem) + "# edited\n");
  const auto before = snapshot(out);

  const Result r = runTie(args);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  const json header = json::parse(readFile(out / "study.json"));
  ASSERT_EQ(std::system(("/usr/bin/sha256sum '" + problem.string() + "' > '" +
                         (files / "sum").string() + "'")
                            .c_str()),
            0);
  const std::string new_sha = readFile(files / "sum").substr(0, 64);
  EXPECT_EQ(r.err, "tie: error: " + (out / "study.json").string() +
                       ": problems.toy2d: this folder's trials of toy2d ran on a problem file "
                       "with SHA-256 " +
                       old_sha + " (" + problem.string() + "), " + problem.string() +
                       " has SHA-256 " + new_sha +
                       " (use another --out, the same options, or --rebuild to move the trials "
                       "that do not match aside and rerun them)\n");
  EXPECT_EQ(snapshot(out), before);

  args.push_back("--rebuild");
  const Result b = runTie(args);
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(json::parse(b.out)["ran"], 1);
  EXPECT_EQ(json::parse(b.out)["stale"], 1);
  EXPECT_EQ(json::parse(readFile(trialFile(out, "uniform", 1)))["problem_sha256"], new_sha);
}

TEST(StudyFolder, TwoProblemFilesWithTheSameNameAreRefusedBeforeAnythingIsWritten) {
  const fs::path out = freshDir("same_name"), files = freshDir("same_name_files");
  const fs::path a = problemCopy(files, "a.yaml", ""), b = problemCopy(files, "b.yaml", "");
  const Result r =
      runTie({"study", "--problems", a.string() + "," + b.string(), "--strategies", "uniform",
              "--trials", "1", "--iterations", "500", "--out", out.string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "tie: error: --problems: " + a.string() + " and " + b.string() +
                       " both name their problem 'toy2d' (a study keeps one folder per "
                       "problem)\n");
  EXPECT_FALSE(fs::exists(out));
  // Names that differ but map to the same folder are refused too.
  const fs::path c = problemCopy(files, "c.yaml", "\"a b\""),
                 d = problemCopy(files, "d.yaml", "a_b");
  const Result s = runTie({"study", "--problems", c.string() + "," + d.string(), "--strategies",
                           "uniform", "--out", out.string()});
  EXPECT_EQ(s.status, 2);
  EXPECT_EQ(s.err, "tie: error: --problems: " + c.string() + " and " + d.string() +
                       " name their problems 'a b' and 'a_b', which would share the folder "
                       "trials/a_b\n");
  EXPECT_FALSE(fs::exists(out));
  // ... also when one of them is already in the folder.
  ASSERT_EQ(runTie({"study", "--problems", c.string(), "--strategies", "uniform", "--trials", "1",
                    "--iterations", "500", "--out", out.string()})
                .status,
            0);
  const Result later = runTie({"study", "--problems", d.string(), "--strategies", "uniform",
                               "--trials", "1", "--iterations", "500", "--out", out.string()});
  EXPECT_EQ(later.status, 2);
  EXPECT_EQ(later.err, "tie: error: " + (out / "study.json").string() + ": problems.a_b: 'a_b' (" +
                           d.string() +
                           ") would share the folder trials/a_b with this folder's problem 'a b' "
                           "(" +
                           c.string() +
                           ") (use another --out, the same options, or --rebuild to move the "
                           "trials that do not match aside and rerun them)\n");
}

TEST(StudyFolder, ProblemNamesThatAreNotFolderNamesAreRefused) {
  const fs::path out = freshDir("names"), files = freshDir("names_files");
  const std::vector<std::pair<std::string, std::string>> names = {
      {"\"..\"", "\"..\""}, {"\".\"", "\".\""}, {"\"a/b\"", "\"a/b\""}, {"\"\\tx\"", "\"\\tx\""}};
  for (const auto& [yaml, shown] : names) {
    SCOPED_TRACE(yaml);
    const fs::path p = problemCopy(files, "bad.yaml", yaml);
    const Result r = runTie({"study", "--problems", p.string(), "--strategies", "uniform",
                             "--trials", "1", "--iterations", "500", "--out", out.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err, "tie: error: " + p.string() + ": name " + shown +
                         ": not usable as a study folder name (it must be non-empty, not . or "
                         ".., without / or control characters)\n");
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(StudyFolder, AnEmptyOutIsRefused) {
  const fs::path cwd = freshDir("empty_out_cwd");
  fs::create_directories(cwd);
  const fs::path here = fs::current_path();
  fs::current_path(cwd);
  const Result r = runTie({"study", "--problems", "toy2d", "--strategies", "uniform", "--out", ""});
  fs::current_path(here);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "tie: error: --out: empty (give the study folder)\n");
  EXPECT_TRUE(fs::is_empty(cwd));
  const Result v = runTie({"study", "--verify", ""});
  EXPECT_EQ(v.status, 2);
  EXPECT_EQ(v.err, "tie: error: --verify: empty (give the study folder)\n");
}

TEST(StudyFolder, NumericOptionsAreReadStrictly) {
  const fs::path out = freshDir("numbers");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--seed", "-1"}, "--seed: '-1' is not an integer from 0 to 18446744073709551615"},
      {{"--seed", "18446744073709551616"},
       "--seed: '18446744073709551616' is not an integer from 0 to 18446744073709551615"},
      {{"--seed", "18446744073709551615", "--trials", "2"},
       "--seed: 18446744073709551615 + --trials 2 - 1 exceeds 18446744073709551615 (trial k "
       "uses seed + k - 1)"},
      {{"--trials", "1e30"}, "--trials: '1e30' is not an integer from 1 to 100000"},
      {{"--trials", "0"}, "--trials: '0' is not an integer from 1 to 100000"},
      {{"--trials", "+3"}, "--trials: '+3' is not an integer from 1 to 100000"},
      {{"--time", "nan"},
       "--time: 'nan' is not a number of seconds greater than 0 and at most 1e+06"},
      {{"--time", "inf"},
       "--time: 'inf' is not a number of seconds greater than 0 and at most 1e+06"},
      {{"--time", "-1"},
       "--time: '-1' is not a number of seconds greater than 0 and at most 1e+06"},
      {{"--time", "1e300"},
       "--time: '1e300' is not a number of seconds greater than 0 and at most 1e+06"},
      {{"--time", "0"}, "--time: '0' is not a number of seconds greater than 0 and at most 1e+06"},
      {{"--iterations", "99999999999999999999"},
       "--iterations: '99999999999999999999' is not an integer from 1 to 1000000000000"},
      {{"--iterations", "0"}, "--iterations: '0' is not an integer from 1 to 1000000000000"},
      {{"--iterations", "1.5"}, "--iterations: '1.5' is not an integer from 1 to 1000000000000"},
      {{"--jobs", "0"}, "--jobs: '0' is not an integer from 1 to 256"},
      {{"--jobs", "-2"}, "--jobs: '-2' is not an integer from 1 to 256"},
      {{"--n-s", "1,0"}, "--n-s: '0' is not an integer from 1 to 100000"},
      {{"--directions", "-1"}, "--directions: '-1' is not an integer from 0 to 1000"},
      {{"--batch", "1e3"}, "--batch: '1e3' is not an integer from 1 to 65536"},
      {{"--threads", "257"}, "--threads: '257' is not an integer from 1 to 256"},
      {{"--executor", "slurm", "--slurm-max-running", "0"},
       "--slurm-max-running: '0' is not an integer from 1 to 100000"},
      {{"--executor", "slurm", "--slurm-trials-per-task", "nan"},
       "--slurm-trials-per-task: 'nan' is not an integer from 1 to 100000"},
      {{"--executor", "slurm", "--slurm-time", "0"},
       "--slurm-time: '0' is not a time limit of minutes, H:MM:SS or D-HH:MM:SS from 1 minute to "
       "365 days"},
      {{"--executor", "slurm", "--slurm-time", "1:5:00"},
       "--slurm-time: '1:5:00' is not a time limit of minutes, H:MM:SS or D-HH:MM:SS from 1 "
       "minute to 365 days"},
      {{"--executor", "slurm", "--slurm-time", "366-00:00:00"},
       "--slurm-time: '366-00:00:00' is not a time limit of minutes, H:MM:SS or D-HH:MM:SS from 1 "
       "minute to 365 days"},
      {{"--slurm-time", "10"}, "--slurm-time: needs --executor slurm"},
      {{"--executor", "slurm", "--jobs", "2", "--slurm-max-running", "2"},
       "--jobs: with --executor slurm it is the array throttle; give it or --slurm-max-running, "
       "not both"},
  };
  for (const auto& [extra, message] : cases) {
    std::vector<std::string> args = {"study",   "--problems", "toy2d",     "--strategies",
                                     "uniform", "--out",      out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    SCOPED_TRACE(extra.front() + " " + extra.back());
    const Result r = runTie(args);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err, "tie: error: " + message + "\n");
    EXPECT_FALSE(fs::exists(out));
  }
  // --time and --iterations exclude each other (CLI11's message).
  const Result both = runTie({"study", "--time", "1", "--iterations", "5", "--out", out.string()});
  EXPECT_EQ(both.status, 2);
  EXPECT_EQ(both.err, "tie: --time excludes --iterations\n");
  EXPECT_FALSE(fs::exists(out));
}

TEST(StudyFolder, VerifyNamesEveryBadFileAndChangesNothing) {
  const fs::path out = freshDir("verify");
  ASSERT_EQ(runTie(iterationStudy(out, 2, "uniform,ip")).status, 0);
  const Result ok = runTie({"study", "--verify", out.string()});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(json::parse(ok.out),
            json::parse(R"({"out": ")" + out.string() +
                        R"(", "consistent": true, "records": 4, "problems": {"toy2d": 4},
                        "planners": {"ip": 2, "uniform": 2}, "iterations": 500,
                        "clock": "cpu", "seed": 1})"));

  writeFile(out / "trials" / "toy2d" / "uniform" / "notes.txt", "mine\n");
  writeFile(trialFile(out, "ip", 2), "{\"problem\": \"toy2d\"");
  json r = json::parse(readFile(trialFile(out, "uniform", 2)));
  r["clock"] = "wall";
  writeFile(trialFile(out, "uniform", 2), r.dump());
  const auto before = snapshot(out);
  const Result bad = runTie({"study", "--verify", out.string()});
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(bad.out.empty());
  const std::string parse_error =
      "[json.exception.parse_error.101] parse error at line 1, column 20: syntax error while "
      "parsing object - unexpected end of input; expected '}'";
  EXPECT_EQ(
      bad.err,
      verifyRefusal(
          out, {trialFile(out, "ip", 2).string() + ": not a trial record (" + parse_error + ")",
                (out / "trials" / "toy2d" / "uniform" / "notes.txt").string() +
                    ": path: not where a trial record is kept "
                    "(trials/<problem>/<label>/trial-<k>.json)",
                trialFile(out, "uniform", 2).string() +
                    ": clock: the trial ran on the wall clock, the study's is cpu"}));
  EXPECT_EQ(snapshot(out), before);

  // A results.csv that is not what the records give is a lie too.
  fs::remove(out / "trials" / "toy2d" / "uniform" / "notes.txt");
  fs::remove(trialFile(out, "ip", 2));
  fs::remove(trialFile(out, "uniform", 2));
  const Result stale = runTie({"study", "--verify", out.string()});
  EXPECT_EQ(stale.status, 2);
  EXPECT_EQ(stale.err, verifyRefusal(out, {(out / "results.csv").string() +
                                           ": not derived from the current records (rederive it "
                                           "with tie study --out " +
                                           out.string() + " --collect)"}));
  const Result collect = runTie({"study", "--out", out.string(), "--collect"});
  ASSERT_EQ(collect.status, 0) << collect.err;
  EXPECT_EQ(json::parse(collect.out)["records"], 2);
  EXPECT_EQ(runTie({"study", "--verify", out.string()}).status, 0);

  const Result missing = runTie({"study", "--verify", (out / "nosuch").string()});
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "tie: error: " + (out / "nosuch" / "study.json").string() +
                             ": no study header here (is " + (out / "nosuch").string() +
                             " a study folder?)\n");
}

TEST(StudyFolder, VerifyCollectAndRunTaskTakeOnlyTheirOptions) {
  const fs::path out = freshDir("modes");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--verify", out.string(), "--out", out.string()},
       "--verify: checks a folder and takes no other option (got --out)"},
      {{"--out", out.string(), "--collect", "--problems", "toy2d"},
       "--collect: works on --out and takes no other option (got --problems)"},
      {{"--out", out.string(), "--run-task", "0", "--trials", "3"},
       "--run-task: works on --out and takes no other option (got --trials)"}};
  for (const auto& [args, message] : cases) {
    std::vector<std::string> all = {"study"};
    all.insert(all.end(), args.begin(), args.end());
    const Result r = runTie(all);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err, "tie: error: " + message + "\n");
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(StudyFolder, AFolderInUseIsRefused) {
  const fs::path out = freshDir("locked");
  fs::create_directories(out);
  const int fd = ::open((out / "study.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const Result r = runTie(iterationStudy(out, 1));
  ::close(fd);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "tie: error: " + out.string() +
                       ": another tie study is running in this folder or submitting it to Slurm "
                       "(it holds " +
                       (out / "study.lock").string() + ")\n");
  EXPECT_FALSE(fs::exists(out / "study.json"));
}

}  // namespace
