// The batch-aware SST: valid re-simulated paths for every strategy on every shipped problem and
// on unseen ones, IP's propagation bound, TIE's inclusion, real pruning, and determinism across
// thread counts.
#include <gtest/gtest.h>

#include <set>

#include "planner_support.hpp"
#include "sanitizer_build.hpp"
#include "tie/engine/vertex_inclusion.hpp"
#include "tie/planners/composed_strategy.hpp"
#include "tie/planners/problem_validity_checker.hpp"
#include "tie/planners/strategy_registry.hpp"
#include "tie/planners/time_informed_sampling.hpp"

namespace tie {
namespace {

PlanResult plan(const Problem& p, const PlanConfig& config, const std::string& strategy_name,
                std::uint64_t iterations, int threads = 1, int batch = 1, std::uint64_t seed = 1) {
  const ProblemValidityChecker validity(p);
  return test::planWith(p, config, validity, strategy_name, iterations, seed, batch, threads);
}

struct Case {
  std::string problem, strategy;
  std::uint64_t iterations = tie_test::planBudget(40000, 20000);
  int batch = 16;
};

class ShippedPlans : public ::testing::TestWithParam<Case> {};

TEST_P(ShippedPlans, SolvesWithAValidResimulatedPath) {
  const ProblemFile f = test::shippedFile(GetParam().problem);
  const PlanResult r =
      plan(f.problem, f.config, GetParam().strategy, GetParam().iterations, 2, GetParam().batch);
  test::expectValidPlan(f.problem, f.config.planner, r);
}

std::vector<Case> allCases() {
  std::vector<Case> cases;
  for (const auto& p : test::kShippedProblems)
    for (const std::string& s : strategyNames()) cases.push_back({p, s});
  return cases;
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return info.param.problem + "_" + info.param.strategy;
}

INSTANTIATE_TEST_SUITE_P(All, ShippedPlans, ::testing::ValuesIn(allCases()), caseName);

// TIE on the 12-D problems: the largest chain (a state box in 12-D) and the quadrotor in a 3-D
// workspace (FCL boxes, a body turned by roll, pitch and yaw; every re-simulated state checked by
// the separating-axis oracle). The quadrotor's window is a narrow passage in 12-D: classic SST
// (batch 1) is through it after about 40 000 samples with seed 1, batches of 16 need 300 000.
INSTANTIATE_TEST_SUITE_P(
    TwelveD, ShippedPlans,
    ::testing::Values(Case{"chain12", "tie", tie_test::planBudget(40000, 20000), 16},
                      Case{test::kSpatialProblem, "tie", tie_test::planBudget(60000, 30000), 1}),
    caseName);

// A problem the project has never seen whose goal is reachable: the goal is where a random
// admissible control takes the start, and two state-space boxes block parts of the space. Planned
// with the default configuration and a library horizon of 10 s.
Problem unseenProblem(std::uint64_t seed) {
  Problem p = test::randomProblem(seed);
  RandomStream rng(seed, 77);
  const auto xs = test::simulateOnGrid(p.system, +1.0, p.start, 0.5, 6, false, rng, 0.7);
  p.goal.center = xs.back();
  p.goal.radius = 0.5 + 0.1 * (p.goal.center - p.start).norm();
  const double reach = (xs.back() - p.start).cwiseAbs().maxCoeff() + 12.0;
  p.state_bounds.lower = p.start.array().min(xs.back().array()) - reach;
  p.state_bounds.upper = p.start.array().max(xs.back().array()) + reach;
  for (int b = 0; b < 2; ++b) {
    Box box;
    box.lower = box.upper =
        p.state_bounds.lower + (p.state_bounds.upper - p.state_bounds.lower) * (0.1 + 0.3 * b);
    box.upper.array() += 0.8;
    if (!box.contains(p.start) && !box.contains(p.goal.center))
      p.obstacles.state_boxes.push_back(box);
  }
  return p;
}

PlanConfig unseenConfig() {
  PlanConfig c;
  c.tie.horizon = 10.0;
  return c;
}

TEST(BatchSST, UnseenProblemsGiveValidPathsForEveryStrategy) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Problem p = unseenProblem(seed);
    for (const std::string& s : strategyNames()) {
      SCOPED_TRACE(p.name + " " + s);
      test::expectValidPlan(p, unseenConfig().planner,
                            plan(p, unseenConfig(), s, tie_test::planBudget(30000, 12000), 2, 8));
    }
  }
}

// Wraps a strategy and checks what the planner does with its answers.
class Recorder : public ExplorationStrategy {
 public:
  Recorder(std::unique_ptr<ExplorationStrategy> inner, const ReachLibrary* lib)
      : inner_(std::move(inner)), lib_(lib) {}
  void sampleBatch(double T, std::uint64_t seed, std::uint64_t first, StateBatch samples) override {
    inner_->sampleBatch(T, seed, first, samples);
  }
  double propagationLimit(double t, double T) const override {
    return inner_->propagationLimit(t, T);
  }
  bool recheckTreeOnImprovement() const override { return inner_->recheckTreeOnImprovement(); }
  void includeBatch(double T, ConstStateBatch states, std::span<const double> costs,
                    std::span<std::uint8_t> keep) override {
    inner_->includeBatch(T, states, costs, keep);
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (T == kNoSolution) continue;
      // IP and TIE: no candidate is propagated beyond the best cost.
      max_excess = std::max(max_excess, costs[i] - T);
      if (lib_) {
        const bool expected =
            VertexInclusion(*lib_).include(states.col(Eigen::Index(i)), costs[i], T);
        mismatches += expected != bool(keep[i]);
        if (!keep[i])
          rejected.insert(std::vector<double>(states.col(Eigen::Index(i)).data(),
                                              states.col(Eigen::Index(i)).data() + states.rows()));
      }
    }
  }
  std::unique_ptr<ExplorationStrategy> inner_;
  const ReachLibrary* lib_;
  double max_excess = -1e300;
  int mismatches = 0;
  std::set<std::vector<double>> rejected;
};

TEST(BatchSST, InformedPropagationNeverExpandsBeyondTheBestCost) {
  const auto [p, config] = test::shippedFile("toy2d");
  Recorder rec(test::makeStrategy("ip", p, config, nullptr), nullptr);
  const ProblemValidityChecker validity(p);
  SstSettings s;
  s.planner = config.planner;
  s.iterations = 60000;
  BatchSST sst(p, validity, rec, s);
  const PlanResult r = sst.solve();
  ASSERT_TRUE(r.solved);
  EXPECT_LE(rec.max_excess, 1e-9) << "a candidate's cost-to-come exceeded the best cost";
}

// A run with a Recorder (batch 8): the planner stays alive so that its tree can be inspected.
struct RecordedRun {
  explicit RecordedRun(const Problem& p) : validity(p) {}
  ProblemValidityChecker validity;
  std::unique_ptr<BatchSST> sst;
  PlanResult result;
};
std::unique_ptr<RecordedRun> planRecorded(const Problem& p, const PlanConfig& config, Recorder& rec,
                                          std::uint64_t iterations) {
  auto run = std::make_unique<RecordedRun>(p);
  SstSettings s;
  s.planner = config.planner;
  s.iterations = iterations;
  s.batch = 8;
  run->sst = std::make_unique<BatchSST>(p, run->validity, rec, s);
  run->result = run->sst->solve();
  return run;
}

TEST(BatchSST, TimeInformedExplorationNeverAddsAVertexAlgorithm2Rejects) {
  const auto [p, config] = test::shippedFile("quadrotor");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  // Candidates only (the paper's TIE): every state Alg. 2 ever rejected stays out of the tree.
  Recorder rec(test::makeStrategy("tie", p, config, &lib, {{"tree_recheck", "off"}}), &lib);
  const auto run = planRecorded(p, config, rec, 30000);
  ASSERT_TRUE(run->result.solved);
  EXPECT_EQ(rec.mismatches, 0);
  EXPECT_GT(rec.rejected.size(), 0u) << "TIE should reject some candidates";
  const SearchTree& tree = run->sst->tree();
  for (VertexId v = 0; v < tree.capacity(); ++v) {
    if (!tree.alive(v)) continue;
    std::vector<double> x(tree.state(v).data(), tree.state(v).data() + tree.stateDimension());
    EXPECT_EQ(rec.rejected.count(x), 0u) << "vertex " << v << " was rejected by Alg. 2";
  }
}

// With the tree recheck (the default): every includeBatch answer, for candidates and for the
// tree's vertices after an improvement, is Alg. 2's; at the end every active vertex is inside the
// time-informed set of the final best cost; deactivated vertices leave once childless.
TEST(BatchSST, TimeInformedExplorationKeepsOnlyVerticesInsideTheCurrentTis) {
  for (const std::string name : {"toy2d", "quadrotor"}) {
    SCOPED_TRACE(name);
    const ProblemFile f = test::shippedFile(name);
    const Problem& p = f.problem;
    const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(f.config.tie));
    Recorder rec(test::makeStrategy("tie", p, f.config, &lib), &lib);
    ASSERT_TRUE(rec.recheckTreeOnImprovement());
    const auto run = planRecorded(p, f.config, rec, 40000);
    const PlanResult& r = run->result;
    ASSERT_TRUE(r.solved);
    test::expectValidPlan(p, f.config.planner, r);
    EXPECT_EQ(rec.mismatches, 0);
    EXPECT_GT(r.stats.deactivated_by_inclusion, 0u) << "no vertex left the shrinking TIS";
    const SearchTree& tree = run->sst->tree();
    const VertexInclusion alg2(lib);
    std::size_t active = 0;
    for (VertexId v = 1; v < tree.capacity(); ++v) {
      if (!tree.alive(v)) continue;
      if (!tree.active(v)) {
        EXPECT_GT(tree.children(v), 0) << "childless inactive vertex " << v;
        continue;
      }
      ++active;
      EXPECT_TRUE(alg2.include(tree.state(v), tree.cost(v), r.cost))
          << "active vertex " << v << " is outside the TIS of the final best cost";
    }
    EXPECT_GT(active, 100u);
    EXPECT_LE(r.stats.active_vertices, r.stats.witnesses);
  }
}

// B = 1 rounds are served from samples drawn 64 ahead: the samples and counters equal one call
// for the whole range, also across a change of the best cost and of the seed.
TEST(BatchSST, TimeInformedSamplesDrawnAheadEqualOneBatch) {
  const auto [p, config] = test::shippedFile("quadrotor");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  const int n = p.dimension();
  const auto packed = std::make_shared<const KernelLibrary>(lib);
  const SamplerOptions options{.n_s = config.tie.n_s};
  TimeInformedSampling one(p, packed, options), whole(p, packed, options);
  const std::uint64_t seed = 9, first = 1000;
  const Eigen::Index count = 300;
  Eigen::MatrixXd reference(n, count), got(n, count);
  // T changes at sample 130, the seed at 250 (each part in one reference call).
  const auto T = [](Eigen::Index i) { return i < 130 ? 4.4 : 3.9; };
  const auto S = [&](Eigen::Index i) { return i < 250 ? seed : seed + 1; };
  for (const auto& [lo, hi] :
       {std::pair<Eigen::Index, Eigen::Index>{0, 130}, {130, 250}, {250, count}})
    whole.sampleBatch(T(lo), S(lo), first + std::uint64_t(lo),
                      StateBatch(reference.col(lo).data(), reference.rows(), hi - lo));
  for (Eigen::Index i = 0; i < count; ++i)
    one.sampleBatch(T(i), S(i), first + std::uint64_t(i),
                    StateBatch(got.col(i).data(), got.rows(), 1));
  EXPECT_EQ((got - reference).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(one.calls(), whole.calls());
  EXPECT_EQ(one.fallbacks(), whole.fallbacks());
  EXPECT_GT(one.fallbacks(), 0u);
}

TEST(BatchSST, PruningKeepsTheTreeSparse) {
  const auto [p, config] = test::shippedFile("toy2d");
  auto strategy = test::makeStrategy("uniform", p, config, nullptr);
  const ProblemValidityChecker validity(p);
  SstSettings s;
  s.planner = config.planner;
  s.iterations = 100000;
  BatchSST sst(p, validity, *strategy, s);
  const PlanResult r = sst.solve();
  const SearchTree& tree = sst.tree();
  // SST's invariants: at most one active vertex per witness, and no childless inactive vertex.
  EXPECT_LE(r.stats.active_vertices, r.stats.witnesses);
  std::size_t live = 0;
  for (VertexId v = 0; v < tree.capacity(); ++v) {
    if (!tree.alive(v)) continue;
    ++live;
    if (!tree.active(v) && v != 0) {
      EXPECT_GT(tree.children(v), 0) << "childless inactive vertex";
    }
  }
  EXPECT_EQ(live, r.stats.vertices);
  // Without pruning every candidate that beat its witness would stay; with it the tree holds a
  // small fraction of what was ever added.
  EXPECT_LT(double(r.stats.vertices), 0.1 * double(r.stats.candidates));
  RecordProperty("vertices", std::to_string(r.stats.vertices));
}

TEST(BatchSST, IdenticalPlansForOneAndTwoThreads) {
  for (const std::string name : {"toy2d", "quadrotor"}) {
    const auto [p, config] = test::shippedFile(name);
    for (const std::string& strategy : strategyNames()) {
      for (int batch : {1, 16, 64}) {
        const std::uint64_t budget = tie_test::planBudget(20000, 6000);
        const PlanResult a = plan(p, config, strategy, budget, 1, batch, 7);
        const PlanResult b = plan(p, config, strategy, budget, 2, batch, 7);
        SCOPED_TRACE(name + " " + strategy + " batch " + std::to_string(batch));
        test::expectSamePlan(a, b);
      }
    }
  }
}

}  // namespace
}  // namespace tie
