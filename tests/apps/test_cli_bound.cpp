// `tie bound` end to end: the document's fields and values on the shipped quadrotor_free (its
// known optimum 2.75 s) and the Kino-PAX fixture, and its options (the refusals of bad values
// are in test_cli_limits.cpp with the other subcommands').
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace {

using nlohmann::json;
using tie_test::Result;
using tie_test::runTie;

using tie::test::problemPath;

TEST(CliBound, QuadrotorFreeDocument) {
  const Result r = runTie({"bound", problemPath("quadrotor_free")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const json doc = json::parse(r.out);
  for (const char* key : {"problem", "from", "step", "max_steps", "lower", "upper", "steps",
                          "steps_upper", "exact", "library_lower"}) {
    EXPECT_TRUE(doc.contains(key)) << key;
  }
  EXPECT_EQ(doc["problem"], "quadrotor_free");
  EXPECT_EQ(doc["step"], 0.05);
  EXPECT_EQ(doc["from"], json::array({-2.5, 0, 0, 0, 0, 0}));
  EXPECT_NEAR(doc["lower"].get<double>(), 2.75, 0.05 + 1e-9);
  EXPECT_NEAR(doc["upper"].get<double>(), 2.75, 0.05 + 1e-9);
  EXPECT_LE(doc["lower"].get<double>(), doc["upper"].get<double>());
  EXPECT_NEAR(doc["lower"].get<double>(), doc["steps"].get<int>() * 0.05, 1e-12);
  EXPECT_NEAR(doc["upper"].get<double>(), doc["steps_upper"].get<int>() * 0.05, 1e-12);
  EXPECT_LE(doc["library_lower"].get<double>(), doc["lower"].get<double>() + 0.1);
}

// Kino-PAX's own goal (the position within 0.05, any velocity: goal.indices): 3.6 s against
// 4.2 s arriving at rest; the times with the step's decimals, as the text says them.
TEST(CliBound, APositionGoalAndTimesWithTheStepsDecimals) {
  const Result r = runTie({"bound", problemPath("benchmarks/kinopax_empty")});
  ASSERT_EQ(r.status, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc["lower"], 3.6);
  EXPECT_EQ(doc["upper"], 3.6);
  EXPECT_NE(r.out.find("\"lower\":3.6,"), std::string::npos) << r.out;
  const Result toy =
      runTie({"bound", std::string(TIE_SOURCE_DIR) +
                           "/fuzz/corpus/problem_file_fuzzer/toy2d_partial_goal.yaml"});
  ASSERT_EQ(toy.status, 0) << toy.err;
  EXPECT_NE(toy.out.find("\"lower\":5.3,"), std::string::npos) << toy.out;  // 106 steps of 0.05
}

TEST(CliBound, KinoPaxFixtureAndOptions) {
  const std::string fixture =
      std::string(TIE_SOURCE_DIR) + "/tests/data/steering/kinopax_double_integrator.yaml";
  Result r = runTie({"bound", fixture});
  ASSERT_EQ(r.status, 0) << r.err;
  json doc = json::parse(r.out);
  EXPECT_NEAR(doc["lower"].get<double>(), 4.2, 0.1 + 1e-9);
  EXPECT_NEAR(doc["upper"].get<double>(), 4.2, 0.1 + 1e-9);
  // From the goal's centre: zero; with too few steps: no upper bound, lower past the search.
  r = runTie({"bound", fixture, "--from", "0.8,0.95,0.9,0,0,0"});
  ASSERT_EQ(r.status, 0) << r.err;
  doc = json::parse(r.out);
  EXPECT_EQ(doc["lower"], 0.0);
  EXPECT_EQ(doc["upper"], 0.0);
  EXPECT_EQ(doc["exact"], true);
  r = runTie({"bound", fixture, "--max-steps", "10", "--step", "0.2"});
  ASSERT_EQ(r.status, 0) << r.err;
  doc = json::parse(r.out);
  EXPECT_EQ(doc["step"], 0.2);
  EXPECT_TRUE(doc["upper"].is_null());
  EXPECT_TRUE(doc["steps"].is_null());
  EXPECT_NEAR(doc["lower"].get<double>(), 11 * 0.2, 1e-12);
}

}  // namespace
