// Fused proposals (pair_proposals.hpp, ellipsoid_fusion.hpp): every fused region (ellipsoid or
// box) contains its pair's intersection (Monte Carlo on every shipped problem and on problems never
// seen), is never larger than the paper's member proposal, and a pair certified empty has no point;
// the grid pairs of S(T) are exactly the pairs Alg. 1 can draw.
#include <gtest/gtest.h>

#include "test_support.hpp"
#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/ellipsoid_fusion.hpp"
#include "tie/engine/pair_proposals.hpp"
#include "tie/engine/time_informed_sampler.hpp"

namespace tie {
namespace {

// The least cost for which the library keeps the start (Alg. 2's lower bound), in grid steps.
int lowerBoundSteps(const ReachLibrary& lib, const Eigen::VectorXd& start) {
  for (int k = 0; k <= lib.lastIndex(); ++k)
    if (lib.backward(k).contains(start)) return k;
  return -1;
}

struct Checked {
  int pairs = 0, empty = 0, points = 0;
};

// For the grid pairs of cost T: draws from the member proposal, keeps those in F ∩ B ∩ bounds,
// and checks that each lies in the fused proposal; an empty pair must keep none.
Checked checkContainment(const ReachLibrary& lib, const Box& bounds, double T, int draws,
                         std::uint64_t seed) {
  const ProposalCache member(lib, bounds, ProposalKind::member);
  const ProposalCache fused(lib, bounds, ProposalKind::fused);
  Checked c;
  RandomStream rng(seed, 1);
  for (const GridPair& g : gridPairs(lib, T)) {
    const Proposal m = member.get(g.i, g.j), f = fused.get(g.i, g.j);
    ++c.pairs;
    if (f.empty()) {
      ++c.empty;
    } else {
      // Up to the membership slack the fusion keeps (its first member is scaled by 1 + slack).
      EXPECT_LE(f.log_volume, m.log_volume + 4e-9 * lib.dimension())
          << "pair (" << g.i << ", " << g.j << "): the fused proposal is larger";
    }
    for (int d = 0; d < draws; ++d) {
      const Eigen::VectorXd x = sampleEllipsoid(rng, *m.ellipsoid);
      if (!member.accepts(g.i, g.j, m, x)) continue;
      ++c.points;
      EXPECT_FALSE(f.empty()) << "pair (" << g.i << ", " << g.j << ") certified empty, but holds "
                              << x.transpose();
      if (f.empty()) continue;
      EXPECT_TRUE(f.contains(x)) << "pair (" << g.i << ", " << g.j << "): " << x.transpose()
                                 << " outside the fusion";
    }
  }
  return c;
}

TEST(FusedProposal, ContainsEveryPairIntersectionOfTheShippedProblems) {
  for (const std::string& name : test::kShippedProblems) {
    SCOPED_TRACE(name);
    const Problem p = test::shippedProblem(name);
    const PlanConfig config = test::shippedConfig(name);
    const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
    const int k = lowerBoundSteps(lib, p.start);
    ASSERT_GT(k, 0);
    for (const double factor : {1.05, 1.5}) {
      const double T = factor * k * lib.delta();
      const Checked c = checkContainment(lib, p.state_bounds, T, 400, 7);
      EXPECT_GT(c.points, 100) << "too few points reached the intersections to test anything";
      EXPECT_LT(c.empty, c.pairs);
    }
  }
}

TEST(FusedProposal, ContainsEveryPairIntersectionOfUnseenProblems) {
  int tested = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Problem p = test::randomProblem(seed);
    SCOPED_TRACE(p.name);
    const ReachLibrary lib = ReachLibrary::build(p, test::randomReachOptions());
    const int k = lowerBoundSteps(lib, p.start);
    if (k <= 0) continue;  // the goal is out of the horizon's reach
    const Checked c = checkContainment(lib, p.state_bounds, 1.3 * k * lib.delta(), 300, seed);
    tested += c.points;
  }
  EXPECT_GT(tested, 1000);
}

TEST(FusedProposal, TwoBallsFuseToTheirLens) {
  // Two unit balls at distance 1.6 in the plane: the lens x in [-0.2, 0.2] (width 0.4), height
  // 2 * 0.6; the fusion contains it and is much smaller than a ball.
  const Ellipsoid a = Ellipsoid::ball(Eigen::Vector2d(-0.8, 0.0), 1.0);
  const Ellipsoid b = Ellipsoid::ball(Eigen::Vector2d(0.8, 0.0), 1.0);
  const std::vector<const Ellipsoid*> members{&a, &b};
  const auto f = fuseIntersection(members, nullptr);
  ASSERT_TRUE(f);
  EXPECT_LT(f->logDet(), a.logDet() - 1.0);
  for (const Eigen::Vector2d& x : {Eigen::Vector2d(0.2, 0.0), Eigen::Vector2d(-0.2, 0.0),
                                   Eigen::Vector2d(0.0, 0.6), Eigen::Vector2d(0.0, -0.6)})
    EXPECT_LE(f->normalizedDistance2(x), 1.0 + 1e-6) << x.transpose();
  // Apart by more than their radii: certified empty.
  const Ellipsoid c = Ellipsoid::ball(Eigen::Vector2d(2.5, 0.0), 1.0);
  const std::vector<const Ellipsoid*> apart{&a, &c};
  EXPECT_FALSE(fuseIntersection(apart, nullptr));
}

TEST(GridPairs, AreThePairsAlgorithmOneDraws) {
  const Problem p = test::shippedProblem("moonlander");
  const PlanConfig config = test::shippedConfig("moonlander");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  for (const double T : {0.37, 5.0, 6.05, 2.0 * lib.horizon()}) {
    const std::vector<GridPair> pairs = gridPairs(lib, T);
    ASSERT_FALSE(pairs.empty());
    EXPECT_EQ(pairs.front().t_begin, 0.0);
    EXPECT_EQ(pairs.back().t_end, T);
    for (std::size_t q = 1; q < pairs.size(); ++q) {
      EXPECT_EQ(pairs[q].t_begin, pairs[q - 1].t_end);
      EXPECT_TRUE(pairs[q].i != pairs[q - 1].i || pairs[q].j != pairs[q - 1].j);
    }
    RandomStream rng(3, 4);
    for (int s = 0; s < 2000; ++s) {
      const double t = rng.uniform(0.0, T);
      const auto it =
          std::find_if(pairs.begin(), pairs.end(), [&](const GridPair& g) { return t < g.t_end; });
      ASSERT_NE(it, pairs.end());
      EXPECT_EQ(it->i, lib.nearestIndex(t)) << "t = " << t;
      EXPECT_EQ(it->j, lib.nearestIndex(T - t)) << "t = " << t;
    }
  }
}

}  // namespace
}  // namespace tie
