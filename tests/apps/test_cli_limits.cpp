// The limits of every input of the `tie` executable (docs/cli.md, docs/problem-files.md
// "Limits"): each numeric option refuses NaN, infinities, negative values, fractions and exponents
// where an integer is meant, and values out of range, before any work (exit 2, nothing on stdout,
// one exact message); problem files beyond the limits are refused at validation naming the field;
// `tie plan --plot` starts its script without a shell.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "cli_files.hpp"
#include "cli_runner.hpp"
#include "sanitizer_build.hpp"

namespace {

using tie_test::problemPath;
using tie_test::readFile;
using tie_test::Result;
using tie_test::runTie;

// A file in the test's temporary directory, unique per process and name.
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "tie_test_cli_limits_" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// A shipped problem with the first match of `pattern` replaced.
std::string problemWith(const std::string& problem, const std::string& name,
                        const std::string& pattern, const std::string& replacement) {
  const std::string text = readFile(problemPath(problem));
  const std::string edited = std::regex_replace(text, std::regex(pattern), replacement,
                                                std::regex_constants::format_first_only);
  EXPECT_NE(edited, text) << pattern;
  return writeTemp(name + ".yaml", edited);
}

// Refused before any work: exit 2, nothing on stdout, exactly this message.
void expectRefused(const std::vector<std::string>& args, const std::string& message) {
  const auto start = std::chrono::steady_clock::now();
  const Result r = runTie(args);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string command;
  for (const std::string& a : args) command += " " + a;
  EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
  EXPECT_EQ(r.out, "") << command;
  EXPECT_EQ(r.err, "tie: error: " + message + "\n") << command;
  EXPECT_LT(seconds, 10.0) << command << ": a refusal must come before the work";
}

TEST(CliLimits, PlanNumbersAreStrict) {
  const std::string p = problemPath("toy2d");
  const std::vector<std::string> plan = {"plan", p, "--strategy", "uniform"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = plan;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  const std::string seconds = "is not a number of seconds greater than 0 and at most 1e+06";
  for (const char* t : {"nan", "inf", "-inf", "1e300", "-1", "0", "1e6x", ""})
    expectRefused(with({"--time", t}), "--time: '" + std::string(t) + "' " + seconds);
  const std::string iterations = "is not an integer from 1 to 1000000000000";
  for (const char* n : {"99999999999999999999", "1000000000001", "0", "-1", "1e3", "1.5", "+5"})
    expectRefused(with({"--iterations", n}),
                  "--iterations: '" + std::string(n) + "' " + iterations);
  const std::string seed = "is not an integer from 0 to 18446744073709551615";
  for (const char* s : {"-1", "18446744073709551616", "1e3", "nan", "x"})
    expectRefused(with({"--seed", s}), "--seed: '" + std::string(s) + "' " + seed);
  expectRefused(with({"--threads", "257"}), "--threads: '257' is not an integer from 1 to 256");
  expectRefused(with({"--threads", "0"}), "--threads: '0' is not an integer from 1 to 256");
  expectRefused(with({"--batch", "65537"}), "--batch: '65537' is not an integer from 1 to 65536");
  expectRefused(with({"--batch", "-8"}), "--batch: '-8' is not an integer from 1 to 65536");
  expectRefused(with({"--directions", "100000"}),
                "--directions: '100000' is not an integer from 0 to 1000");
  expectRefused(with({"--directions", "-2"}),
                "--directions: '-2' is not an integer from 0 to 1000");
}

TEST(CliLimits, BoundOptionsAreStrict) {
  const std::string toy = problemPath("toy2d");
  expectRefused({"bound", toy, "--from", "1,2,3"},
                "--from: 3 coordinates, expected 2 (the problem's state dimension)");
  expectRefused({"bound", toy, "--from", "1,x"},
                "--from: 'x' is not a coordinate from -1e+15 to 1e+15");
  expectRefused({"bound", toy, "--from", "1,"},
                "--from: '' is not a coordinate from -1e+15 to 1e+15");
  expectRefused({"bound", toy, "--max-steps", "5001"},
                "--max-steps: '5001' is not an integer from 0 to 5000");
  expectRefused({"bound", toy, "--step", "0"},
                "--step: '0' is not a number of seconds greater than 0 and at most 1e+06");
}

TEST(CliLimits, ReachSampleTightnessNumbersAreStrict) {
  const std::string p = problemPath("toy2d");
  expectRefused({"reach", p, "--directions", "100000"},
                "--directions: '100000' is not an integer from 0 to 1000");
  expectRefused({"reach", p, "--directions", "-1"},
                "--directions: '-1' is not an integer from 0 to 1000");
  expectRefused({"reach", p, "--substeps", "100000000"},
                "--substeps: '100000000' is not an integer from 1 to 10000");
  expectRefused({"reach", p, "--substeps", "0"},
                "--substeps: '0' is not an integer from 1 to 10000");
  expectRefused({"sample", p, "--cost", "10", "--count", "10000001"},
                "--count: '10000001' is not an integer from 1 to 10000000");
  expectRefused({"sample", p, "--cost", "10", "--count", "5", "--seed", "-1"},
                "--seed: '-1' is not an integer from 0 to 18446744073709551615");
  expectRefused({"sample", p, "--cost", "10", "--count", "5", "--n-s", "100001"},
                "--n-s: '100001' is not an integer from 1 to 100000");
  expectRefused({"tightness", p, "--times", "2,1e308"},
                "--times: '1e308' is not a time of the library (tie.horizon of the problem) from "
                "0 to 30");
  expectRefused({"tightness", p, "--times", "nan"},
                "--times: 'nan' is not a time of the library (tie.horizon of the problem) from 0 "
                "to 30");
  expectRefused({"tightness", p, "--directions", "4,-1"},
                "--directions: '-1' is not an integer from 0 to 1000");
  expectRefused({"tightness", p, "--substeps", "1e9"},
                "--substeps: '1e9' is not an integer from 1 to 10000");
}

// Combinations beyond the library's size: refused by the library before it allocates anything.
TEST(CliLimits, LibraryTooLargeForItsOptions) {
  expectRefused({"reach", problemPath("eightd"), "--directions", "1000"},
                "reach: 301 grid points x 1001 ellipsoids x 8^2 = 19283264 stored entries is "
                "above the maximum of 16777216");
  expectRefused({"reach", problemPath("toy2d"), "--substeps", "10000"},
                "reach: 301 grid points x 10000 substeps x 9 ellipsoids = 27090000 recursion "
                "steps is above the maximum of 10000000");
}

TEST(CliLimits, ProblemFilesBeyondTheLimits) {
  struct Case {
    const char* name;
    const char* pattern;
    const char* replacement;
    std::string message;  // after "<file>:<line>: "
  };
  const std::vector<Case> cases = {
      {"grid", "horizon: 30", "horizon: 1e9",
       "tie.horizon: 1e+09 / tie.delta = 0.1 makes more than 100000 grid points (the "
       "maximum)"},
      {"grid_fine", "delta: 0.1 ", "delta: 1e-6 ",
       "tie.horizon: 30 / tie.delta = 1e-06 makes more than 100000 grid points (the maximum)"},
      {"entry", R"(A: \[\[0.0, 0.5\])", "A: [[0.0, 1e308]",
       "dynamics.A[0][1]: 1e+308 is above the maximum magnitude of 1e+15"},
      {"radius", "radius: 0.5", "radius: 1e308",
       "goal.radius: 1e+308 is above the maximum magnitude of 1e+15"},
      {"growth", R"(A: \[\[0.0, 0.5\])", "A: [[0.0, 20]",
       "tie.horizon: the reachable sets over 30 s may reach a radius of "},
      {"max_steps", "max_steps: 20", "max_steps: 1000000",
       "planner.max_steps: 1000000 is above the maximum of 100000"},
      {"n_s", "n_s: 10 ", "n_s: 1000000 ", "tie.n_s: 1000000 is above the maximum of 100000"},
      {"directions", "horizon: 30", "horizon: 30\n  directions: 1001",
       "tie.directions: 1001 is above the maximum of 1000"},
  };
  for (const Case& c : cases) {
    const std::string path = problemWith("toy2d", c.name, c.pattern, c.replacement);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"reach", path},
          {"plan", path, "--strategy", "tie", "--iterations", "10"},
          {"sample", path, "--cost", "10", "--count", "5"}}) {
      const Result r = runTie(args);
      EXPECT_EQ(r.status, 2) << c.name << ": " << r.err;
      EXPECT_EQ(r.out, "") << c.name;
      const std::string prefix = "tie: error: " + path + ":";
      ASSERT_EQ(r.err.substr(0, prefix.size()), prefix) << r.err;
      EXPECT_NE(r.err.find(": " + c.message), std::string::npos) << c.name << ": " << r.err;
    }
  }
}

// `tie sample` streams its document: a million samples (about 80 MB of JSON) run in a small,
// count-independent footprint (before streaming, 10^7 samples took 5.9 GB).
TEST(CliLimits, SampleMemoryDoesNotGrowWithCount) {
  const auto peakKiB = [](const std::string& count) {
    const pid_t pid = fork();
    if (pid == 0) {
      if (!std::freopen("/dev/null", "w", stdout)) _exit(126);
      if (tie_test::kAddressSanitizer) {
        // ASan's quarantine keeps freed blocks (256 MB by default) out of reuse, so a streaming
        // loop's peak would grow with the count for the sanitizer's sake; without it the
        // measurement is the program's again.
        const char* options = std::getenv("ASAN_OPTIONS");
        const std::string value = std::string(options ? options : "") +
                                  ":quarantine_size_mb=0:thread_local_quarantine_size_kb=0";
        ::setenv("ASAN_OPTIONS", value.c_str(), 1);
      }
      tie_test::execTie({"sample", problemPath("toy2d"), "--cost", "10", "--count", count});
    }
    int status = 0;
    rusage usage{};
    EXPECT_EQ(wait4(pid, &status, 0, &usage), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << count;
    return usage.ru_maxrss;
  };
  const long small = peakKiB("1000"), large = peakKiB("1000000");
  EXPECT_LT(large, small + 16 * 1024)
      << "peak RSS " << small << " KiB for 10^3 samples, " << large << " KiB for 10^6";
}

// Found by tests/apps/mutation_check.py: a workspace box at -1e308 crashed the collision checker
// (signal 11 in `tie plan`); it is refused at validation now.
TEST(CliLimits, HugeWorkspaceBoxIsRefused) {
  const std::string path = problemWith("moonlander", "workspace_box", R"(center: \[2.0, -3.0\])",
                                       "center: [-1e308, -3.0]");
  const Result r =
      runTie({"plan", path, "--strategy", "ip", "--iterations", "300", "--batch", "8"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(": obstacles.workspace.boxes[1].center[0]: -1e+308 is above the maximum "
                       "magnitude of 1e+15\n"),
            std::string::npos)
      << r.err;
}

// The same for the spatial workspace (the 2-D crash's counterpart: FCL boxes from 1e308).
TEST(CliLimits, HugeSpatialWorkspaceBoxIsRefused) {
  const std::string path = problemWith("quadrotor3d", "workspace3d_box",
                                       R"(center: \[0, -1.125, 0\])", "center: [0, -1e308, 0]");
  const Result r = runTie({"plan", path, "--strategy", "ip", "--iterations", "10"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(": obstacles.workspace3d.boxes[0].center[1]: -1e+308 is above the "
                       "maximum magnitude of 1e+15\n"),
            std::string::npos)
      << r.err;
}

TEST(CliLimits, PlanPlotRunsNoShell) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / ("tie_plot_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  // The issue's injection: with a shell, `touch INJECTED` would run in the working directory.
  const std::string out = (dir / "x'; touch INJECTED; echo '.png").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    tie_test::execTie({"plan", problemPath("toy2d"), "--strategy", "uniform", "--iterations", "200",
                       "--plot", out});
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_FALSE(std::filesystem::exists(dir / "INJECTED"));
  EXPECT_FALSE(std::filesystem::exists("INJECTED"));
  // The file name is an ordinary argument: the script writes exactly that file.
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

// The plot's temporary file is never written through a link planted in the shared temporary
// folder: before, the document went to $TMPDIR/tie-plot-<pid>.json.tmp.<pid> opened with O_TRUNC,
// so a link planted there replaced the file it pointed to.
TEST(CliLimits, PlanPlotTemporaryIsNotWrittenThroughAPlantedLink) {
  namespace fs = std::filesystem;
  const fs::path tmp =
      fs::path(::testing::TempDir()) / ("tie_plot_tmp_" + std::to_string(getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  const fs::path victim = tmp / "victim.txt";
  std::ofstream(victim) << "precious\n";
  const std::string out = (tmp / "plan.png").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // exec keeps the pid: the links stand at the names the old code used for this process.
    const std::string me = std::to_string(getpid());
    for (const std::string& name :
         {"tie-plot-" + me + ".json", "tie-plot-" + me + ".json.tmp." + me}) {
      std::error_code ec;
      fs::create_symlink(victim, tmp / name, ec);
      if (ec) _exit(125);
    }
    if (setenv("TMPDIR", tmp.c_str(), 1) != 0) _exit(126);
    tie_test::execTie({"plan", problemPath("toy2d"), "--strategy", "uniform", "--iterations", "200",
                       "--plot", out});
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(readFile(victim.string()), "precious\n");
  EXPECT_TRUE(fs::exists(out));
  int links = 0, left = 0;  // the planted links stay; the private folder is removed
  for (const auto& e : fs::directory_iterator(tmp)) {
    const std::string name = e.path().filename().string();
    if (e.is_symlink())
      ++links;
    else if (name.starts_with("tie-plot-"))
      ++left;
  }
  EXPECT_EQ(links, 2);
  EXPECT_EQ(left, 0);
  fs::remove_all(tmp);
}

}  // namespace
