// The batch views (tie/kernels/batch.hpp): state j of a view is the column j of an n x count
// Eigen matrix, a view of the wrong size is refused when it is built, and every kernel refuses
// views that do not fit its library or each other, with a message that describes the values.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/kernels/batch.hpp"
#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/batched_sampler.hpp"
#include "tie/kernels/membership.hpp"

namespace tie {
namespace {

// The message of the std::invalid_argument that f throws ("" if it throws none).
std::string invalidArgument(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(StatesView, StateJIsColumnJOfTheMatrix) {
  Eigen::MatrixXd m(3, 5);
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) m(i, j) = 10.0 * double(j) + double(i);
  const kernels::MutableStatesView view{std::span(m.data(), std::size_t(m.size())), 3, 5};
  EXPECT_EQ(view.dimension(), 3);
  EXPECT_EQ(view.count(), 5u);
  for (std::size_t j = 0; j < view.count(); ++j) {
    EXPECT_EQ(view.state(j), &m(0, Eigen::Index(j)));
    EXPECT_EQ(Eigen::Map<const Eigen::Vector3d>(view.state(j)), m.col(Eigen::Index(j)));
  }
  const kernels::StatesView read_only = view;  // a mutable view is also a read-only one
  EXPECT_EQ(read_only.state(4), view.state(4));
  EXPECT_EQ(read_only.count(), 5u);
}

TEST(StatesView, RefusesAWrongSize) {
  std::vector<double> data(11);
  EXPECT_EQ(invalidArgument([&] { kernels::StatesView(data, 4, 3); }),
            "states view: 11 values for 3 states of dimension 4 (expected 12 values)");
  EXPECT_EQ(invalidArgument([&] { kernels::StatesView(data, 0, 0); }),
            "states view: dimension 0 (expected >= 1)");
  EXPECT_EQ(invalidArgument([&] { kernels::StatesView(std::span(data).first(8), 4, 2); }), "");
}

TEST(SampleOutputView, RefusesMismatchedSpans) {
  std::vector<double> x(8), t(4);
  std::vector<std::uint8_t> fallback(4), short_fallback(3);
  std::vector<std::int32_t> attempts(4), long_attempts(5);
  EXPECT_EQ(invalidArgument([&] { kernels::SampleOutputView(x, 2, t, fallback, attempts); }), "");
  EXPECT_EQ(invalidArgument([&] { kernels::SampleOutputView(x, 3, t, fallback, attempts); }),
            "states view: 8 values for 4 states of dimension 3 (expected 12 values)");
  EXPECT_EQ(invalidArgument([&] { kernels::SampleOutputView(x, 2, t, short_fallback, attempts); }),
            "sample output view: fallback has 3 entries (expected 4, one per entry of t)");
  EXPECT_EQ(invalidArgument([&] { kernels::SampleOutputView(x, 2, t, fallback, long_attempts); }),
            "sample output view: attempts has 5 entries (expected 4, one per entry of t)");
}

TEST(BatchViews, KernelsRefuseViewsThatDoNotFit) {
  const Problem p = test::shippedProblem("toy2d");
  const PlanConfig config = test::shippedConfig("toy2d");  // n = 2
  ReachOptions options = ReachOptions::fromParams(config.tie);
  options.horizon = 1.0;
  const ReachLibrary lib = ReachLibrary::build(p, options);
  const kernels::PackedLibrary packed(lib);
  std::vector<double> x(12), t(4), costs(4), short_costs(3);
  std::vector<std::uint8_t> fallback(4), keep(4), long_keep(6), out(8);
  std::vector<std::int32_t> attempts(4);

  const kernels::BatchedSampler sampler(packed, p.state_bounds, 3);
  const kernels::SampleOutputView three_d(x, 3, t, fallback, attempts);
  EXPECT_EQ(invalidArgument([&] { sampler.sample(1.0, 1, 0, three_d); }),
            "BatchedSampler: the states have dimension 3, the library 2");
  EXPECT_EQ(invalidArgument([&] { sampler.sampleParallel(1.0, 1, 0, three_d); }),
            "BatchedSampler: the states have dimension 3, the library 2");

  const kernels::BatchedInclusion inclusion(packed);
  const kernels::StatesView states{std::span(x).first(8), 2, 4};
  EXPECT_EQ(invalidArgument([&] { inclusion.include(states, costs, 1.0, keep); }), "");
  EXPECT_EQ(invalidArgument([&] {
              inclusion.include({x, 3, 4}, costs, 1.0, keep);
            }),
            "BatchedInclusion: the states have dimension 3, the library 2");
  EXPECT_EQ(invalidArgument([&] { inclusion.include(states, short_costs, 1.0, keep); }),
            "BatchedInclusion: cost_to_come has 3 entries (expected 4, one per state)");
  EXPECT_EQ(invalidArgument([&] { inclusion.includeParallel(states, costs, 1.0, long_keep); }),
            "BatchedInclusion: keep has 6 entries (expected 4, one per state)");

  const kernels::MembershipKernel membership(packed);
  const std::vector<kernels::EllipsoidRef> ids = {{true, 0, 0}, {false, 1, 0}};
  EXPECT_EQ(invalidArgument([&] { membership.contains(states, ids, out); }), "");
  EXPECT_EQ(invalidArgument([&] {
              membership.contains({x, 3, 4}, ids, out);
            }),
            "MembershipKernel: the states have dimension 3, the library 2");
  EXPECT_EQ(
      invalidArgument([&] { membership.containsParallel(states, ids, std::span(out).first(7)); }),
      "MembershipKernel: out has 7 entries (expected 8, one per ellipsoid and point)");
}

}  // namespace
}  // namespace tie
