// The witnesses a planner round creates (planners/src/round_witnesses.hpp), used as the planner's
// insert uses them: every commit asks for the round's witnesses within the pruning radius of its
// state and adds a witness when none is near. Checked: every witness within the radius is offered
// (against brute force, across the switch from a scan to the index), and the work of a round is
// linear in its size up to a log factor — counted as point reads and offers, not timed, so it
// cannot pass by luck on a fast machine. A scan of every earlier witness (what a round did before)
// reads B^2 / 2 points for B commits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <set>
#include <vector>

#include "round_witnesses.hpp"

namespace tie {
namespace {

// The planner's witness array, counting how often a point is read (the index reads one
// coordinate per call: n calls are one distance).
struct CountingPoints {
  std::vector<double> values;
  int n = 0;
  mutable std::size_t reads = 0;
  int dimension() const { return n; }
  const double* point(std::int32_t id) const {
    ++reads;
    return values.data() + std::size_t(id) * std::size_t(n);
  }
  double distance(std::int32_t id, const double* q) const {
    double s = 0.0;
    const double* p = values.data() + std::size_t(id) * std::size_t(n);
    for (int d = 0; d < n; ++d) s += (p[d] - q[d]) * (p[d] - q[d]);
    return std::sqrt(s);
  }
};

struct RoundWork {
  std::size_t reads = 0, offers = 0, witnesses = 0;
};

// One round of `commits` states uniform in [-1, 1]^n; the witnesses of earlier rounds are not
// involved (the planner's witness index answers for them). With `check`, every query's offers
// are compared with the brute-force set of witnesses within the radius.
RoundWork runRound(int n, std::size_t commits, double radius, std::uint64_t seed, bool check) {
  CountingPoints points{{}, n};
  points.values.reserve(commits * std::size_t(n));
  RoundWitnesses<CountingPoints> round(points);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RoundWork work;
  std::vector<double> q(static_cast<std::size_t>(n));
  for (std::size_t c = 0; c < commits; ++c) {
    for (double& x : q) x = u(rng);
    std::set<VertexId> offered;
    bool near = false;
    round.within(q.data(), radius, [&](VertexId w) {
      ++work.offers;
      if (check) offered.insert(w);
      near = near || points.distance(w, q.data()) <= radius;
    });
    if (check) {
      for (const VertexId w : round.ids()) {
        if (points.distance(w, q.data()) <= radius) {
          EXPECT_EQ(offered.count(w), 1u) << "witness " << w << " within the radius not offered";
        }
      }
    }
    if (!near) {
      const auto w = static_cast<VertexId>(points.values.size() / std::size_t(n));
      points.values.insert(points.values.end(), q.begin(), q.end());
      round.add(w);
    }
  }
  work.reads = points.reads;
  work.witnesses = round.ids().size();
  return work;
}

TEST(RoundWitnesses, EveryWitnessWithinTheRadiusIsOffered) {
  for (const int n : {2, 6, 12})
    for (const double radius : {0.05, 0.3, 1.0}) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", radius " + std::to_string(radius));
      // 40 commits stay below the scan threshold, 3000 go well past it.
      for (const std::size_t commits : {40u, 3000u}) runRound(n, commits, radius, 7, true);
    }
}

TEST(RoundWitnesses, ARoundsWorkIsLinearInItsSize) {
  // The chain's 12 dimensions and a quadrotor's 6, with a radius that leaves most commits a
  // witness of their own (the costly case: the set of witnesses grows with the round).
  for (const int n : {6, 12}) {
    SCOPED_TRACE("n = " + std::to_string(n));
    double per_commit_small = 0.0;
    for (const std::size_t commits : {std::size_t(1) << 10, std::size_t(1) << 16}) {
      const RoundWork w = runRound(n, commits, 0.2, 3, false);
      const double distances = double(w.reads) / double(n) + double(w.offers);
      const double per_commit = distances / double(commits);
      ASSERT_GT(w.witnesses, commits / 2) << "most commits add a witness";
      std::cout << "n = " << n << ", B = " << commits << ": " << per_commit
                << " distances per commit, " << w.witnesses << " witnesses\n";
      if (commits == (std::size_t(1) << 10)) {
        per_commit_small = per_commit;
      } else {
        // 64 times the commits: a scan would do 64 times the work per commit; the index may
        // grow like log B (and its forest of 2^i trees like log^2 B).
        EXPECT_LT(per_commit, 6.0 * per_commit_small);
        EXPECT_LT(distances, 0.05 * double(commits) * double(commits) / 2.0)
            << "a scan computes B^2 / 2 distances";
      }
    }
  }
}

}  // namespace
}  // namespace tie
