// The `tie` executable end to end: run it as a child process, capture stdout, stderr and the exit
// status separately, and check the documented JSON shapes, determinism, the meaning of the
// numbers (samples inside the printed sets) and the error contract (exit 2, nothing on stdout,
// one exact message on stderr).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_files.hpp"
#include "cli_runner.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/uniform_time_informed_sampler.hpp"

namespace {

using nlohmann::json;
using tie_test::problemPath;
using tie_test::Result;
using tie_test::runTie;

// A file in the test's temporary directory, unique per process and name.
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "tie_test_cli_" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// stderr of a successful command: nothing but `tie plan`'s progress lines, which appear once a
// plan has run for a second (a slow, e.g. sanitizer, build gets there on budgets that are
// instant otherwise).
bool onlyProgressLines(const std::string& err) {
  static const std::regex progress(
      R"(plan: \d+ s( of \d+)?, \d+ iterations, best (none|[0-9]+\.[0-9]+))");
  std::istringstream lines(err);
  for (std::string line; std::getline(lines, line);) {
    if (!std::regex_match(line, progress)) return false;
  }
  return true;
}

json parseStdout(const Result& r) {
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(onlyProgressLines(r.err)) << r.err;
  EXPECT_FALSE(r.out.empty());
  EXPECT_EQ(r.out.back(), '\n');
  return json::parse(r.out);  // throws (test failure) if not valid JSON
}

std::set<std::string> keysOf(const json& object) {
  std::set<std::string> keys;
  for (const auto& [key, value] : object.items()) keys.insert(key);
  return keys;
}

Eigen::VectorXd toVector(const json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return v;
}

Eigen::MatrixXd toMatrix(const json& j) {
  const auto rows = static_cast<Eigen::Index>(j.size());
  const auto cols = rows > 0 ? static_cast<Eigen::Index>(j[0].size()) : 0;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    EXPECT_EQ(static_cast<Eigen::Index>(j[r].size()), cols);
    for (Eigen::Index c = 0; c < cols; ++c) m(r, c) = j[r][c].get<double>();
  }
  return m;
}

// (x - q)^T Q^-1 (x - q) for one printed ellipsoid.
double normalizedDistance2(const json& ellipsoid, const Eigen::VectorXd& x) {
  const Eigen::VectorXd d = x - toVector(ellipsoid["center"]);
  const Eigen::MatrixXd Q = toMatrix(ellipsoid["shape"]);
  return d.dot(Q.ldlt().solve(d));
}

// Checks one "forward" / "backward" list: length, grid times, keys, dimensions, symmetry and the
// number of members per set.
void checkSetList(const json& list, const char* time_key, int grid_points, double delta, int n,
                  std::size_t members) {
  ASSERT_TRUE(list.is_array());
  ASSERT_EQ(static_cast<int>(list.size()), grid_points);
  for (int k = 0; k < grid_points; ++k) {
    const json& entry = list[k];
    ASSERT_EQ(keysOf(entry), (std::set<std::string>{time_key, "ellipsoids"})) << "entry " << k;
    EXPECT_NEAR(entry[time_key].get<double>(), k * delta, 1e-9) << time_key << " " << k;
    ASSERT_EQ(entry["ellipsoids"].size(), members) << time_key << " entry " << k;
    for (const json& e : entry["ellipsoids"]) {
      ASSERT_EQ(keysOf(e), (std::set<std::string>{"center", "shape"}));
      ASSERT_EQ(static_cast<int>(e["center"].size()), n);
      const Eigen::MatrixXd Q = toMatrix(e["shape"]);
      ASSERT_EQ(Q.rows(), n);
      ASSERT_EQ(Q.cols(), n);
      EXPECT_TRUE(Q == Q.transpose()) << time_key << " entry " << k << " shape not symmetric";
      EXPECT_TRUE(Q.allFinite());
      EXPECT_GT(Q.diagonal().minCoeff(), 0.0);
    }
  }
}

std::string expectedError(const std::string& message) {
  return "tie: error: " + message + "\n";
}

// Bad input: exit 2, nothing on stdout, something on stderr.
void expectUsageError(const Result& r) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
  EXPECT_FALSE(r.err.empty());
}

// ---------------------------------------------------------------------------------------------
// tie reach

TEST(CliReach, Toy2dDocumentShape) {
  const tie::ProblemFile file = tie::loadProblemFile(problemPath("toy2d"));
  const tie::Problem& problem = file.problem;
  const json doc = parseStdout(runTie({"reach", problemPath("toy2d")}));
  EXPECT_EQ(keysOf(doc), (std::set<std::string>{"problem", "dimension", "delta", "method",
                                                "goal_inflation", "forward", "backward"}));
  EXPECT_EQ(doc["problem"], problem.name);
  EXPECT_EQ(doc["dimension"], 2);
  EXPECT_EQ(doc["delta"].get<double>(), file.config.tie.delta);
  EXPECT_EQ(doc["method"], "ellipsoid");
  EXPECT_GT(doc["goal_inflation"].get<double>(), 0.0);

  const int grid_points =
      static_cast<int>(std::lround(file.config.tie.horizon / file.config.tie.delta)) + 1;
  const std::size_t members = 1 + static_cast<std::size_t>(file.config.tie.directions);
  checkSetList(doc["forward"], "t", grid_points, file.config.tie.delta, 2, members);
  checkSetList(doc["backward"], "h", grid_points, file.config.tie.delta, 2, members);

  // F(0) is about the start and B(0) about the goal centre, whose radius is inflated.
  EXPECT_TRUE(toVector(doc["forward"][0]["ellipsoids"][0]["center"]).isApprox(problem.start));
  const json& goal_set = doc["backward"][0]["ellipsoids"][0];
  EXPECT_TRUE(toVector(goal_set["center"]).isApprox(problem.goal.center));
  const double inflated = problem.goal.radius + doc["goal_inflation"].get<double>();
  EXPECT_NEAR(toMatrix(goal_set["shape"])(0, 0), inflated * inflated, 1e-9);
}

TEST(CliReach, DirectionsOptionSetsMemberCount) {
  const tie::ProblemFile file = tie::loadProblemFile(problemPath("toy2d"));
  const int grid_points =
      static_cast<int>(std::lround(file.config.tie.horizon / file.config.tie.delta)) + 1;
  for (int directions : {0, 3}) {
    const json doc = parseStdout(
        runTie({"reach", problemPath("toy2d"), "--directions", std::to_string(directions)}));
    checkSetList(doc["forward"], "t", grid_points, file.config.tie.delta, 2, 1 + directions);
    checkSetList(doc["backward"], "h", grid_points, file.config.tie.delta, 2, 1 + directions);
  }
}

TEST(CliReach, SphereHasOneBallPerGridPoint) {
  const tie::ProblemFile file = tie::loadProblemFile(problemPath("toy2d"));
  const json doc = parseStdout(runTie({"reach", problemPath("toy2d"), "--method", "sphere"}));
  EXPECT_EQ(doc["method"], "sphere");
  const int grid_points =
      static_cast<int>(std::lround(file.config.tie.horizon / file.config.tie.delta)) + 1;
  checkSetList(doc["forward"], "t", grid_points, file.config.tie.delta, 2, 1);
  checkSetList(doc["backward"], "h", grid_points, file.config.tie.delta, 2, 1);
  const Eigen::MatrixXd Q = toMatrix(doc["forward"][10]["ellipsoids"][0]["shape"]);
  EXPECT_EQ(Q(0, 1), 0.0);
  EXPECT_EQ(Q(0, 0), Q(1, 1));
}

TEST(CliReach, BadOptionsExitTwo) {
  const std::string toy = problemPath("toy2d");
  Result r = runTie({"reach", toy, "--directions", "-1"});
  expectUsageError(r);
  EXPECT_EQ(r.err, expectedError("--directions: '-1' is not an integer from 0 to 1000"));
  r = runTie({"reach", toy, "--directions", "two"});
  expectUsageError(r);
  EXPECT_EQ(r.err, expectedError("--directions: 'two' is not an integer from 0 to 1000"));
  r = runTie({"reach", toy, "--method", "foo"});
  expectUsageError(r);
  EXPECT_EQ(r.err, expectedError("--method: unknown method 'foo' (expected ellipsoid or sphere)"));
  expectUsageError(runTie({"reach", toy, "--substeps", "0"}));
  expectUsageError(runTie({"reach"}));  // no problem file
}

TEST(CliReach, MissingProblemFile) {
  const std::string path = std::string(TIE_SOURCE_DIR) + "/problems/no_such_problem.yaml";
  const Result r = runTie({"reach", path});
  expectUsageError(r);
  EXPECT_EQ(r.err, expectedError(path + ": cannot open: No such file or directory"));
}

// ---------------------------------------------------------------------------------------------
// tie sample

TEST(CliSample, SeededRunsAreIdenticalAndInsideTheSets) {
  const tie::ProblemFile file = tie::loadProblemFile(problemPath("toy2d"));
  const tie::Problem& problem = file.problem;
  const std::vector<std::string> args = {
      "sample", problemPath("toy2d"), "--cost", "10", "--count", "50", "--seed", "3"};
  const Result first = runTie(args), second = runTie(args);
  EXPECT_EQ(first.out, second.out);
  const json doc = parseStdout(first);
  EXPECT_EQ(keysOf(doc), (std::set<std::string>{"problem", "cost", "sampler", "proposal", "calls",
                                                "fallbacks", "samples"}));
  EXPECT_EQ(doc["sampler"], "paper");
  EXPECT_EQ(doc["proposal"], "member");
  EXPECT_EQ(doc["problem"], problem.name);
  EXPECT_EQ(doc["cost"].get<double>(), 10.0);
  EXPECT_EQ(doc["calls"], 50);
  ASSERT_EQ(doc["samples"].size(), 50u);

  // A different seed gives different samples.
  std::vector<std::string> other = args;
  other.back() = "4";
  EXPECT_NE(runTie(other).out, first.out);

  const json reach = parseStdout(runTie({"reach", problemPath("toy2d")}));
  const double delta = reach["delta"].get<double>();
  const int last = static_cast<int>(reach["forward"].size()) - 1;
  const auto nearest = [&](double t) {
    return std::clamp(static_cast<int>(std::lround(t / delta)), 0, last);
  };
  int fallbacks = 0, checked = 0;
  for (const json& s : doc["samples"]) {
    ASSERT_EQ(keysOf(s), (std::set<std::string>{"x", "t", "fallback"}));
    const double t = s["t"].get<double>();
    const Eigen::VectorXd x = toVector(s["x"]);
    ASSERT_EQ(x.size(), 2);
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, 10.0);
    EXPECT_TRUE(problem.state_bounds.contains(x)) << x.transpose();
    if (s["fallback"].get<bool>()) {
      ++fallbacks;
      continue;
    }
    ++checked;
    for (const json& e : reach["forward"][nearest(t)]["ellipsoids"]) {
      EXPECT_LE(normalizedDistance2(e, x), 1.0 + 1e-6) << "F(" << t << ") misses " << x.transpose();
    }
    for (const json& e : reach["backward"][nearest(10.0 - t)]["ellipsoids"]) {
      EXPECT_LE(normalizedDistance2(e, x), 1.0 + 1e-6)
          << "B(" << 10.0 - t << ") misses " << x.transpose();
    }
  }
  EXPECT_EQ(doc["fallbacks"], fallbacks);
  EXPECT_GT(checked, 25) << "too few informed samples to check anything";
}

TEST(CliSample, BadOptionsExitTwo) {
  const std::string toy = problemPath("toy2d");
  expectUsageError(runTie({"sample", toy, "--count", "5"}));  // missing --cost
  expectUsageError(runTie({"sample", toy, "--cost", "10"}));  // missing --count
  Result r = runTie({"sample", toy, "--cost", "10", "--count", "0"});
  expectUsageError(r);
  EXPECT_NE(r.err.find("--count"), std::string::npos) << r.err;
  for (const char* cost : {"0", "-1", "inf", "nan", "ten"}) {
    r = runTie({"sample", toy, "--cost", cost, "--count", "5"});
    expectUsageError(r);
    EXPECT_NE(r.err.find("--cost"), std::string::npos) << r.err;
  }
  expectUsageError(runTie({"sample", toy, "--cost", "10", "--count", "5", "--n-s", "0"}));
  expectUsageError(runTie({"sample", toy, "--cost", "10", "--count", "5", "--seed", "x"}));
}

TEST(CliSample, EverySamplerAndProposalPrintsItsReferenceSamples) {
  const tie::ProblemFile file = tie::loadProblemFile(problemPath("moonlander"));
  const tie::Problem& problem = file.problem;
  const tie::ReachLibrary lib =
      tie::ReachLibrary::build(problem, tie::ReachOptions::fromParams(file.config.tie));
  for (const char* sampler : {"paper", "uniform"}) {
    for (const char* proposal : {"member", "fused"}) {
      SCOPED_TRACE(std::string(sampler) + " " + proposal);
      const json doc =
          parseStdout(runTie({"sample", problemPath("moonlander"), "--cost", "6", "--count", "40",
                              "--seed", "9", "--sampler", sampler, "--proposal", proposal}));
      EXPECT_EQ(doc["sampler"], sampler);
      EXPECT_EQ(doc["proposal"], proposal);
      const bool uniform = std::string(sampler) == "uniform";
      EXPECT_EQ(doc.contains("candidates"), uniform);
      const auto reference = tie::makeInformedSampler(
          lib, problem.state_bounds,
          {.sampler = uniform ? tie::SamplerKind::uniform : tie::SamplerKind::paper,
           .proposal = std::string(proposal) == "fused" ? tie::ProposalKind::fused
                                                        : tie::ProposalKind::member,
           .n_s = file.config.tie.n_s});
      std::uint64_t candidates = 0;
      for (std::uint64_t i = 0; i < 40; ++i) {
        const tie::InformedSample s = reference->sample(6.0, 9, i);
        candidates += std::uint64_t(s.candidates);
        const json& got = doc["samples"][i];
        ASSERT_EQ(got["x"].size(), std::size_t(s.x.size()));
        for (Eigen::Index d = 0; d < s.x.size(); ++d) EXPECT_EQ(got["x"][d].get<double>(), s.x[d]);
        EXPECT_EQ(got["t"].get<double>(), s.t);
        EXPECT_EQ(got["fallback"].get<bool>(), s.fallback);
      }
      EXPECT_EQ(doc["fallbacks"].get<std::uint64_t>(), reference->fallbacks());
      if (uniform) {
        EXPECT_EQ(doc["candidates"].get<std::uint64_t>(), candidates);
        EXPECT_EQ(doc["fallbacks"], 0);
      }
    }
  }
  const Result bad =
      runTie({"sample", problemPath("toy2d"), "--cost", "6", "--count", "4", "--proposal", "best"});
  expectUsageError(bad);
  EXPECT_EQ(bad.err, "tie: --proposal: unknown value 'best' (expected member or fused)\n");
}

// ---------------------------------------------------------------------------------------------
// tie inside

TEST(CliInside, GoalCentreInsideFarLatePointOutside) {
  const tie::ProblemFile file = tie::loadProblemFile(problemPath("toy2d"));
  const tie::Problem& problem = file.problem;
  const std::string g0 = std::to_string(problem.goal.center[0]);
  const std::string g1 = std::to_string(problem.goal.center[1]);
  const std::string goal_row = "0," + g0 + "," + g1 + "\n";

  const std::string goal_file = writeTemp("goal.csv", "# t,x,xdot\n\n" + goal_row);
  json doc =
      parseStdout(runTie({"inside", problemPath("toy2d"), "--cost", "5", "--points", goal_file}));
  EXPECT_EQ(keysOf(doc), (std::set<std::string>{"problem", "cost", "inside"}));
  EXPECT_EQ(doc["problem"], problem.name);
  EXPECT_EQ(doc["cost"].get<double>(), 5.0);
  EXPECT_EQ(doc["inside"], json::parse("[true]"));

  const std::string far_file = writeTemp("far.csv", "5.000001,-4.5,2.5\n");
  doc = parseStdout(runTie({"inside", problemPath("toy2d"), "--cost", "5", "--points", far_file}));
  EXPECT_EQ(doc["inside"], json::parse("[false]"));

  // stdin, several rows, CRLF line ends.
  doc = parseStdout(runTie({"inside", problemPath("toy2d"), "--cost", "5", "--points", "-"},
                           goal_row + "5.000001,-4.5,2.5\r\n" + goal_row));
  EXPECT_EQ(doc["inside"], json::parse("[true, false, true]"));

  std::remove(goal_file.c_str());
  std::remove(far_file.c_str());
}

TEST(CliInside, BadRowsNameFileAndLine) {
  const std::string toy = problemPath("toy2d");
  struct Case {
    std::string row, message;
  };
  const std::vector<Case> cases = {
      {"1,2,3,4", "expected 1 + 2 = 3 comma-separated numbers (t, x1..x2), got 4"},
      {"1,2", "expected 1 + 2 = 3 comma-separated numbers (t, x1..x2), got 2"},
      {"1,abc,0", "column 2: 'abc' is not a number"},
      {"t,x,xdot", "column 1: 't' is not a number"},
      {"1,,0", "column 2: '' is not a number"},
      {"1,0,inf", "column 3: 'inf' is not a finite number"},
      {"nan,0,0", "column 1: 'nan' is not a finite number"},
      {"1,1e999,0", "column 2: '1e999' is not a finite number"},
      {"-0.5,0,0", "column 1: the cost-to-come t must be >= 0, got '-0.5'"},
  };
  for (const Case& c : cases) {
    // Line 3: a comment and a good row come first.
    const std::string path = writeTemp("bad.csv", "# t,x,xdot\n0,3,0\n" + c.row + "\n0,3,0\n");
    const Result r = runTie({"inside", toy, "--cost", "5", "--points", path});
    expectUsageError(r);
    EXPECT_EQ(r.err, expectedError(path + ":3: " + c.message)) << c.row;
    std::remove(path.c_str());
  }
  const Result r = runTie({"inside", toy, "--cost", "5", "--points", "-"}, "0,3,0\n1,2,x\n");
  expectUsageError(r);
  EXPECT_EQ(r.err, expectedError("<stdin>:2: column 3: 'x' is not a number"));
}

TEST(CliInside, MissingPointsFileAndOptions) {
  const std::string toy = problemPath("toy2d");
  const std::string path = ::testing::TempDir() + "tie_test_cli_no_such_points.csv";
  Result r = runTie({"inside", toy, "--cost", "5", "--points", path});
  expectUsageError(r);
  EXPECT_EQ(r.err, expectedError(path + ": cannot open: No such file or directory"));
  expectUsageError(runTie({"inside", toy, "--points", "-"}, "0,3,0\n"));  // missing --cost
  expectUsageError(runTie({"inside", toy, "--cost", "5"}));               // missing --points
}

// ---------------------------------------------------------------------------------------------
// tie plan

TEST(CliPlan, DocumentHasExactlyTheDocumentedKeysAndAReplayablePath) {
  const Result r = runTie({"plan", problemPath("toy2d"), "--strategy", "tie", "--iterations",
                           "30000", "--seed", "3", "--batch", "8", "--threads", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json d = parseStdout(r);
  EXPECT_EQ(keysOf(d), (std::set<std::string>{"problem", "strategy", "seed", "solved",
                                              "interrupted", "cost", "step", "controls", "states",
                                              "setup_seconds", "progress", "stats"}));
  EXPECT_EQ(d["interrupted"], false);
  EXPECT_EQ(keysOf(d["stats"]),
            (std::set<std::string>{"iterations", "vertices", "candidates", "rejected_by_inclusion",
                                   "sampler_calls", "fallbacks", "steer_attempts", "steer_found",
                                   "steer_blocked", "steer_lps", "goal_connections", "refinements",
                                   "threads", "batch"}));
  EXPECT_EQ(d["problem"], "toy2d");
  EXPECT_EQ(d["strategy"], "tie");
  EXPECT_EQ(d["seed"], 3);
  EXPECT_EQ(d["stats"]["iterations"], 30000);
  EXPECT_EQ(d["stats"]["threads"], 2);
  EXPECT_EQ(d["stats"]["batch"], 8);
  ASSERT_TRUE(d["solved"].get<bool>());
  // states = the start, then one state per step of every control.
  std::size_t steps = 0;
  double duration = 0.0;
  for (const auto& c : d["controls"]) {
    steps += c["steps"].get<std::size_t>();
    duration += c["steps"].get<double>() * d["step"].get<double>();
  }
  EXPECT_EQ(d["states"].size(), steps + 1);
  EXPECT_NEAR(d["cost"].get<double>(), duration, 1e-9);
  EXPECT_DOUBLE_EQ(d["progress"].back()[1].get<double>(), d["cost"].get<double>());
  // The same seed and budget with one thread prints the same plan.
  const Result again = runTie({"plan", problemPath("toy2d"), "--strategy", "tie", "--iterations",
                               "30000", "--seed", "3", "--batch", "8", "--threads", "1"});
  ASSERT_EQ(again.status, 0);
  json a = parseStdout(again), b = d;
  a["progress"] = b["progress"] = nullptr;  // wall-clock times differ
  a["setup_seconds"] = b["setup_seconds"] = nullptr;
  a["stats"]["threads"] = b["stats"]["threads"] = nullptr;
  EXPECT_EQ(a, b);
}

TEST(CliPlan, UnsolvedRunsExitZeroWithNullCost) {
  const Result r =
      runTie({"plan", problemPath("toy2d"), "--strategy", "uniform", "--iterations", "3"});
  ASSERT_EQ(r.status, 0) << r.err;
  const json d = parseStdout(r);
  EXPECT_FALSE(d["solved"].get<bool>());
  EXPECT_TRUE(d["cost"].is_null());
  EXPECT_TRUE(d["controls"].empty());
}

TEST(CliPlan, BadArgumentsExitTwo) {
  const std::string p = problemPath("toy2d");
  expectUsageError(runTie({"plan", p}));  // no strategy
  const Result unknown = runTie({"plan", p, "--strategy", "rrt"});
  expectUsageError(unknown);
  EXPECT_EQ(unknown.err, "tie: --strategy: unknown strategy 'rrt' (expected uniform, ip or tie)\n");
  const Result option = runTie({"plan", p, "--strategy", "uniform", "--tau-grid", "paper"});
  expectUsageError(option);
  EXPECT_EQ(
      option.err,
      expectedError("--tau-grid: strategy 'uniform' has no option tau_grid (it applies to tie)"));
  const Result value = runTie({"plan", p, "--strategy", "tie", "--tree-recheck", "maybe"});
  expectUsageError(value);
  EXPECT_EQ(value.err, "tie: --tree-recheck: unknown value 'maybe' (expected on or off)\n");
  expectUsageError(runTie({"plan", p, "--strategy", "tie", "--time", "1", "--iterations", "5"}));
  expectUsageError(runTie({"plan", p, "--strategy", "tie", "--time", "-1"}));
  expectUsageError(runTie({"plan", p, "--strategy", "tie", "--iterations", "0"}));
  expectUsageError(runTie({"plan", p, "--strategy", "tie", "--threads", "0"}));
  expectUsageError(runTie({"plan", p, "--strategy", "tie", "--batch", "0"}));
  expectUsageError(runTie({"plan", p, "--strategy", "tie", "--seed", "x"}));
  expectUsageError(runTie({"plan", p, "--strategy", "tie", "--directions", "-2"}));
  const Result missing = runTie({"plan", "no/such.yaml", "--strategy", "ip"});
  expectUsageError(missing);
  EXPECT_EQ(missing.err, expectedError("no/such.yaml: cannot open: No such file or directory"));
  const Result plot = runTie({"plan", problemPath("quadrotor"), "--strategy", "ip", "--iterations",
                              "10", "--plot", "/tmp/tie-never-written.png"});
  expectUsageError(plot);
  EXPECT_EQ(plot.err, expectedError("--plot: only 2-D problems can be drawn; quadrotor is 6-D"));
}

// ---------------------------------------------------------------------------------------------
// The top level

TEST(CliTopLevel, UnknownSubcommandAndNoSubcommand) {
  const Result unknown = runTie({"frobnicate", problemPath("toy2d")});
  expectUsageError(unknown);
  EXPECT_EQ(unknown.err,
            "tie: unknown subcommand 'frobnicate' (expected one of reach, sample, inside, "
            "tightness, plan, study, bound; see tie --help)\n");
  // No subcommand at all: what tie is and what it can do, not an error.
  const Result none = runTie({});
  EXPECT_EQ(none.status, 0);
  EXPECT_EQ(none.err, "");
  EXPECT_EQ(none.out, runTie({"--help"}).out);
}

TEST(CliTopLevel, HelpExitsZero) {
  Result r = runTie({"--help"});
  EXPECT_EQ(r.status, 0);
  for (const char* sub : {"reach", "sample", "inside"}) {
    EXPECT_NE(r.out.find(sub), std::string::npos) << r.out;
  }
  r = runTie({"reach", "--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--directions"), std::string::npos) << r.out;
}

}  // namespace
