// What the `tie` executable writes and when: output paths refused before any work, a plot that
// fails after planning (the plan printed, one line, exit 3), a full stdout (exit 2 for every
// subcommand), `tie plan` stopped by SIGINT / SIGTERM with its best plan, --version, the value
// names of --help, "did you mean" for mistyped options, and costs with the step's decimals.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cli_files.hpp"
#include "cli_runner.hpp"
#include "tie/frontend/json_document.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using tie_test::problemPath;
using tie_test::readFile;
using tie_test::Result;
using tie_test::runTie;
using tie_test::startTie;
using tie_test::waitFor;
using tie_test::withoutProgress;

fs::path tempFolder(const std::string& name) {
  return tie_test::freshFolder("cli_outputs", name);
}

Result runTo(const std::vector<std::string>& args, const std::string& out,
             const std::vector<std::pair<std::string, std::string>>& env = {}) {
  const fs::path err = tempFolder("err") / "stderr";
  Result r;
  r.status = waitFor(startTie(args, out, err, env));
  r.err = readFile(err);
  if (out != "/dev/full") r.out = readFile(out);
  return r;
}

// Refused before any work (a budget of ten minutes ends in seconds): exit 2, nothing on stdout,
// exactly this message.
void expectRefusedUpFront(std::vector<std::string> args, const std::string& message) {
  for (const char* a : {"--strategy", "uniform", "--time", "600"}) args.emplace_back(a);
  const auto start = std::chrono::steady_clock::now();
  const Result r = runTie(args);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "tie: error: " + message + "\n");
  EXPECT_LT(seconds, 30.0) << "a refusal must come before the planning";
}

TEST(CliOutputs, PlanOutputPathsAreCheckedBeforePlanning) {
  const std::string toy = problemPath("toy2d");
  const fs::path dir = tempFolder("paths");
  expectRefusedUpFront({"plan", toy, "--save-tree", "/nonexistent/dir/t.json"},
                       "--save-tree: /nonexistent/dir/t.json: the folder /nonexistent/dir does "
                       "not exist");
  expectRefusedUpFront({"plan", toy, "--plot", "/nonexistent/dir/x.png"},
                       "--plot: /nonexistent/dir/x.png: the folder /nonexistent/dir does not "
                       "exist");
  expectRefusedUpFront({"plan", toy, "--plot", dir.string()},
                       "--plot: " + dir.string() + ": is a folder");
  expectRefusedUpFront({"plan", toy, "--save-tree", dir.string()},
                       "--save-tree: " + dir.string() + ": is a folder");
  const std::string text = (dir / "x.txt").string();
  expectRefusedUpFront({"plan", toy, "--plot", text},
                       "--plot: " + text +
                           ": not an image type the plot can be written as (eps, jpeg, jpg, pdf, "
                           "pgf, png, ps, svg, svgz, tif, tiff, webp)");
  // The paths before the problem: nothing is read either.
  expectRefusedUpFront({"plan", "no/such.yaml", "--plot", "/nonexistent/dir/x.png"},
                       "--plot: /nonexistent/dir/x.png: the folder /nonexistent/dir does not "
                       "exist");
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(CliOutputs, PlotFailingAfterPlanningStillPrintsThePlan) {
  // A plotting script that fails as a broken matplotlib would (TIE_SCRIPTS_DIR points at it).
  const fs::path scripts = tempFolder("scripts");
  std::ofstream(scripts / "plot_plan.py")
      << "import sys\nprint('Traceback (most recent call last):', file=sys.stderr)\n"
         "print('RuntimeError: no figure today', file=sys.stderr)\nsys.exit(4)\n";
  const fs::path dir = tempFolder("plot");
  const std::string png = (dir / "x.png").string(), tree = (dir / "t.json").string();
  const Result r = runTo({"plan", problemPath("toy2d"), "--strategy", "uniform", "--iterations",
                          "300", "--plot", png, "--save-tree", tree},
                         (dir / "stdout").string(), {{"TIE_SCRIPTS_DIR", scripts.string()}});
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(withoutProgress(r.err), "tie: error: --plot: " + png +
                                        " not drawn: " + (scripts / "plot_plan.py").string() +
                                        " exited with status 4: RuntimeError: no figure today "
                                        "(the plan is on stdout)\n");
  const json plan = json::parse(r.out);
  EXPECT_EQ(plan["problem"], "toy2d");
  EXPECT_EQ(plan["interrupted"], false);
  EXPECT_EQ(json::parse(readFile(tree))["stats"], plan["stats"]);  // the tree was kept
  EXPECT_FALSE(fs::exists(png));
}

TEST(CliOutputs, AFullStdoutIsExitTwoForEverySubcommand) {
  const std::string toy = problemPath("toy2d");
  const fs::path dir = tempFolder("full");
  std::ofstream(dir / "points.csv") << "0.5,0,0\n1,0.1,0.2\n";
  const std::vector<std::vector<std::string>> commands = {
      {"--version"},
      {"--help"},
      {"plan", "--help"},
      {"reach", toy},
      {"sample", toy, "--cost", "6", "--count", "20"},
      {"inside", toy, "--cost", "6", "--points", (dir / "points.csv").string()},
      {"tightness", toy, "--times", "0.5"},
      {"plan", toy, "--strategy", "uniform", "--iterations", "200"},
      {"bound", toy},
      {"study", "--problems", "toy2d", "--strategies", "uniform", "--trials", "1", "--iterations",
       "100", "--out", (dir / "study").string()},
  };
  for (const auto& args : commands) {
    std::string command;
    for (const std::string& a : args) command += " " + a;
    const Result r = runTo(args, "/dev/full");
    EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
    EXPECT_EQ(withoutProgress(r.err),
              "tie: error: stdout: cannot write (No space left on device)\n")
        << command;
  }
}

TEST(CliOutputs, SignalsEndAPlanWithTheBestPlanSoFar) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const fs::path dir = tempFolder("signal");
    const fs::path out = dir / "stdout", err = dir / "stderr";
    const pid_t pid = startTie(
        {"plan", problemPath("toy2d"), "--strategy", "uniform", "--time", "120", "--batch", "16"},
        out.string(), err);
    // Planning has started once the first progress line is out (after a second of planning).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (readFile(err).find(" iterations, best ") == std::string::npos &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto sent = std::chrono::steady_clock::now();
    ASSERT_EQ(::kill(pid, signal), 0);
    const int status = waitFor(pid);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    EXPECT_EQ(status, 128 + signal) << readFile(err);
    EXPECT_LT(seconds, 10.0) << "a round of 16 samples, then the plan";
    EXPECT_EQ(withoutProgress(readFile(err)), std::string("tie: plan: interrupted by ") +
                                                  (signal == SIGINT ? "SIGINT" : "SIGTERM") +
                                                  "; the best plan so far is on stdout\n");
    const json plan = json::parse(readFile(out));
    EXPECT_EQ(plan["interrupted"], true);
    EXPECT_GT(plan["stats"]["iterations"].get<double>(), 0.0);
    EXPECT_EQ(plan["solved"], !plan["cost"].is_null());
  }
}

TEST(CliOutputs, VersionNamesTheKernelsIsa) {
  const fs::path dir = tempFolder("version");
  Result r = runTo({"--version"}, (dir / "stdout").string(), {{"TIE_ISA", "baseline"}});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(std::regex_match(
      r.out,
      std::regex(R"(tie \d+\.\d+\.\d+; SIMD: baseline \(carries ([a-z0-9]+, )*baseline\)\n)")))
      << r.out;
  r = runTo({"--version"}, (dir / "stdout").string(), {{"TIE_ISA", "sse9"}});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("tie: error: TIE_ISA=sse9: unknown ISA 'sse9' (expected ", 0), 0) << r.err;
}

TEST(CliOutputs, HelpNamesTheKindOfEveryValue) {
  const Result plan = runTie({"plan", "--help"});
  ASSERT_EQ(plan.status, 0);
  for (const char* shown : {"PROBLEM", "--time SECONDS", "--iterations N", "--plot PATH",
                            "--save-tree PATH", "--threads N", "--seed S"})
    EXPECT_NE(plan.out.find(shown), std::string::npos) << shown << "\n" << plan.out;
  for (const char* sub : {"reach", "sample", "inside", "tightness", "plan", "study", "bound"}) {
    const Result r = runTie({sub, "--help"});
    ASSERT_EQ(r.status, 0) << sub;
    for (const char* generic : {" TEXT", " INT", " UINT", " FLOAT"})
      EXPECT_EQ(r.out.find(generic), std::string::npos) << sub << ": " << generic << "\n" << r.out;
  }
}

TEST(CliOutputs, MistypedNamesGetASuggestion) {
  const std::string toy = problemPath("toy2d");
  Result r = runTie({"plan", toy, "--strategy", "tie", "--iteration", "100"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "tie: plan: unknown option '--iteration' (did you mean '--iterations'?)\n");
  r = runTie({"sample", toy, "--cost", "6", "--count=5", "--sed=3"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "tie: sample: unknown option '--sed' (did you mean '--seed'?)\n");
  r = runTie({"reach", toy, "--frobnicate"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "tie: reach: unknown option '--frobnicate' (see tie reach --help)\n");
  r = runTie({"plna", toy});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "tie: unknown subcommand 'plna' (did you mean 'plan'?)\n");
}

TEST(CliOutputs, CostsHaveTheStepsDecimals) {
  const Result r = runTie({"plan", problemPath("toy2d"), "--strategy", "tie", "--iterations",
                           "30000", "--seed", "3", "--batch", "8"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json plan = json::parse(r.out);
  ASSERT_EQ(plan["step"], 0.05);
  ASSERT_TRUE(plan["solved"].get<bool>());
  const std::regex two_decimals(R"(\d+(\.\d{1,2})?)");
  EXPECT_TRUE(std::regex_match(plan["cost"].dump(), two_decimals)) << plan["cost"].dump();
  for (const json& row : plan["progress"])
    EXPECT_TRUE(std::regex_match(row[1].dump(), two_decimals)) << row.dump();
}

TEST(PlanCost, AWholeNumberOfStepsWithTheStepsDecimals) {
  using tie::frontend::costText;
  using tie::frontend::planCost;
  EXPECT_EQ(planCost(171 * 0.05, 0.05), 8.55);  // 171 * 0.05 is 8.549999999999999
  EXPECT_EQ(planCost(0.1 + 0.2, 0.1), 0.3);
  EXPECT_EQ(planCost(365 * 0.05, 0.05), 18.25);
  EXPECT_EQ(planCost(3 * 1e-5, 1e-5), 3e-5);
  EXPECT_EQ(planCost(0.123, 0.05), 0.123);  // not a whole number of steps: as it is
  EXPECT_EQ(costText(9.0, 0.05), "9.00");
  EXPECT_EQ(costText(171 * 0.05, 0.05), "8.55");
  EXPECT_EQ(costText(std::numeric_limits<double>::infinity(), 0.05), "none");
}

}  // namespace
