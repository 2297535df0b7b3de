// The planner's neighbour index (planners/src/point_index.hpp) against brute force: exact
// nearest (ties to the lower id), radius sets, the nearest within a radius and the radius set
// else the nearest, under additions, lazy removals and rebuilds, with many points at equal
// distances; and the same answers when two threads query at once.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <thread>

#include "point_index.hpp"

namespace tie {
namespace {

struct FlatPoints {
  std::vector<double> values;
  int n = 0;
  int dimension() const { return n; }
  const double* point(std::int32_t id) const { return values.data() + std::size_t(id) * n; }
  double d2(std::int32_t id, const double* q) const {
    double s = 0.0;
    for (int d = 0; d < n; ++d) s += (point(id)[d] - q[d]) * (point(id)[d] - q[d]);
    return s;
  }
};

// Points on an integer grid (many equal distances) or uniform, in dimension n.
FlatPoints makePoints(int n, int count, bool grid, std::mt19937_64& rng) {
  FlatPoints p{{}, n};
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> g(-3, 3);
  for (int i = 0; i < count * n; ++i) p.values.push_back(grid ? g(rng) : u(rng));
  return p;
}

std::int32_t bruteNearest(const FlatPoints& p, const std::set<std::int32_t>& live, const double* q,
                          const std::function<bool(std::int32_t)>& accept) {
  std::int32_t best = -1;
  double best_d2 = 0.0;
  for (const std::int32_t id : live) {  // ascending ids: the first at the best distance wins
    if (!accept(id)) continue;
    const double d2 = p.d2(id, q);
    if (best == -1 || d2 < best_d2) best = id, best_d2 = d2;
  }
  return best;
}

TEST(PointIndex, ExactNearestAndRadiusSetsUnderAdditionsRemovalsAndRebuilds) {
  std::mt19937_64 rng(5);
  for (const int n : {2, 6, 12}) {
    for (const bool grid : {true, false}) {
      SCOPED_TRACE("n = " + std::to_string(n) + (grid ? ", grid" : ", uniform"));
      const FlatPoints points = makePoints(n, 3000, grid, rng);
      PointIndex<FlatPoints> index(points);
      std::set<std::int32_t> live;
      std::int32_t next = 0;
      std::uniform_real_distribution<double> u(-1.2, 1.2);
      for (int round = 0; round < 60; ++round) {
        std::vector<std::int32_t> batch;
        for (int k = 0; k < 40 && next < 3000; ++k) batch.push_back(next++);
        index.add(batch);
        live.insert(batch.begin(), batch.end());
        for (int k = 0; k < 10 && !live.empty(); ++k) {  // remove a few
          auto it = live.begin();
          std::advance(it, std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(rng));
          index.remove(*it);
          live.erase(it);
        }
        if (round % 20 == 19) index.rebuild(std::vector<std::int32_t>(live.begin(), live.end()));
        ASSERT_EQ(index.size(), live.size());
        for (int query = 0; query < 20; ++query) {
          std::vector<double> q(static_cast<std::size_t>(n));
          for (double& x : q) x = grid ? std::round(2 * u(rng)) : u(rng);
          const auto even = [](std::int32_t id) { return id % 2 == 0; };
          ASSERT_EQ(index.nearest(q.data(), [](std::int32_t) { return true; }),
                    bruteNearest(points, live, q.data(), [](std::int32_t) { return true; }));
          ASSERT_EQ(index.nearest(q.data(), even), bruteNearest(points, live, q.data(), even));
          const double radius = grid ? 2.0 : 0.6;  // on the grid: points exactly at the radius
          std::set<std::int32_t> got, want;
          index.within(q.data(), radius, [&](std::int32_t id, double d2) {
            EXPECT_EQ(d2, points.d2(id, q.data()));
            EXPECT_TRUE(got.insert(id).second) << "reported twice: " << id;
          });
          for (const std::int32_t id : live)
            if (points.d2(id, q.data()) <= radius * radius) want.insert(id);
          ASSERT_EQ(got, want);
          // The nearest within the radius: the nearest when it is that close, else none.
          const std::int32_t nearest = bruteNearest(points, live, q.data(), even);
          const bool close = nearest >= 0 && points.d2(nearest, q.data()) <= radius * radius;
          ASSERT_EQ(index.nearestWithin(q.data(), radius, even), close ? nearest : -1);
          // Within, else the nearest: the accepted ids within the radius, or the nearest.
          std::set<std::int32_t> got_even, want_even;
          for (const std::int32_t id : want)
            if (even(id)) want_even.insert(id);
          const std::int32_t fallback = index.withinElseNearest(
              q.data(), radius,
              [&](std::int32_t id, double) { EXPECT_TRUE(got_even.insert(id).second) << id; },
              even);
          ASSERT_EQ(got_even, want_even);
          ASSERT_EQ(fallback, want_even.empty() ? nearest : -1);
        }
      }
    }
  }
}

// A radius of 0 is a query for q itself: a point there is found by both radius queries.
TEST(PointIndex, ARadiusOfZeroFindsAPointAtTheQuery) {
  const FlatPoints points{{0.0, 0.0, 1.0, 2.0, 1.0, 2.0, 3.0, 3.0}, 2};
  PointIndex<FlatPoints> index(points);
  index.add(std::vector<std::int32_t>{0, 1, 2, 3});
  const auto all = [](std::int32_t) { return true; };
  const double at[] = {1.0, 2.0}, off[] = {1.0, 2.5};
  EXPECT_EQ(index.nearestWithin(at, 0.0, all), 1);  // ids 1 and 2 coincide: the lower id
  EXPECT_EQ(index.nearestWithin(off, 0.0, all), -1);
  std::vector<std::int32_t> visited;
  EXPECT_EQ(index.withinElseNearest(
                at, 0.0, [&](std::int32_t id, double) { visited.push_back(id); }, all),
            -1);
  std::sort(visited.begin(), visited.end());
  EXPECT_EQ(visited, (std::vector<std::int32_t>{1, 2}));
  EXPECT_EQ(index.withinElseNearest(
                off, 0.0, [](std::int32_t, double) { FAIL(); }, all),
            1);
}

TEST(PointIndex, ConcurrentQueriesGiveTheSerialAnswers) {
  std::mt19937_64 rng(9);
  const FlatPoints points = makePoints(6, 20000, false, rng);
  PointIndex<FlatPoints> index(points);
  std::vector<std::int32_t> ids(20000);
  for (std::int32_t i = 0; i < 20000; ++i) ids[std::size_t(i)] = i;
  index.add(ids);
  const FlatPoints queries = makePoints(6, 4000, false, rng);
  auto answer = [&](int lo, int hi, std::vector<std::int32_t>& out) {
    for (int i = lo; i < hi; ++i)
      out[std::size_t(i)] = index.nearest(queries.point(i), [](std::int32_t) { return true; });
  };
  std::vector<std::int32_t> serial(4000), parallel(4000);
  answer(0, 4000, serial);
  std::thread other([&] { answer(0, 2000, parallel); });
  answer(2000, 4000, parallel);
  other.join();
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace tie
