// The unit-ball sampler is uniform: radii follow P(||z|| <= r) = r^n and directions are uniform
// on the sphere (Kolmogorov-Smirnov tests at a fixed seed), and the streams are reproducible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tie/engine/ball_sampler.hpp"

namespace tie {
namespace {

// Largest gap between the empirical CDF of `values` and `cdf`.
template <class Cdf>
double ksStatistic(std::vector<double> values, Cdf cdf) {
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  double d = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double F = cdf(values[i]);
    d = std::max({d, std::abs(F - i / n), std::abs((i + 1) / n - F)});
  }
  return d;
}

// Critical value of the one-sample KS test at alpha = 0.001.
double ksCritical(std::size_t n) {
  return 1.95 / std::sqrt(static_cast<double>(n));
}

class BallSampler : public ::testing::TestWithParam<int> {};

TEST_P(BallSampler, RadiiAndDirectionsAreUniform) {
  const int n = GetParam();
  const std::size_t N = 20000;
  RandomStream rng(2024, n);
  std::vector<double> radius_power, first_coordinate, angle;
  Eigen::VectorXd mean_direction = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd second_moment = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < N; ++i) {
    const Eigen::VectorXd z = sampleUnitBall(rng, n);
    const double r = z.norm();
    ASSERT_LE(r, 1.0);
    radius_power.push_back(std::pow(r, n));  // U(0,1) iff P(||z|| <= r) = r^n
    const Eigen::VectorXd u = z / r;
    mean_direction += u / double(N);
    second_moment += u * u.transpose() / double(N);
    first_coordinate.push_back(u[0]);
    if (n == 2) angle.push_back(std::atan2(u[1], u[0]));
  }
  EXPECT_LT(ksStatistic(radius_power, [](double v) { return v; }), ksCritical(N));
  // A uniform direction has mean 0 and covariance I/n.
  EXPECT_LT(mean_direction.norm(), 4.0 / std::sqrt(double(N)));
  EXPECT_LT((second_moment - Eigen::MatrixXd::Identity(n, n) / n).cwiseAbs().maxCoeff(),
            5.0 / std::sqrt(double(N)));
  if (n == 2) {
    EXPECT_LT(ksStatistic(angle,
                          [](double a) { return (a + std::numbers::pi) / (2 * std::numbers::pi); }),
              ksCritical(N));
  }
  if (n == 3) {
    // Archimedes: a coordinate of a uniform point on S^2 is uniform on [-1, 1].
    EXPECT_LT(ksStatistic(first_coordinate, [](double v) { return (v + 1) / 2; }), ksCritical(N));
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, BallSampler, ::testing::Values(2, 3, 6, 8));

TEST(BallSampler, EllipsoidSamplesAreInsideAndFillIt) {
  Eigen::Matrix2d Q;
  Q << 4.0, 1.0, 1.0, 1.0;
  const Ellipsoid e(Eigen::Vector2d(1.0, -2.0), Q);
  RandomStream rng(7, 0);
  int inner = 0;
  const int N = 20000;
  for (int i = 0; i < N; ++i) {
    const Eigen::VectorXd x = sampleEllipsoid(rng, e);
    const double d2 = e.normalizedDistance2(x);
    ASSERT_LE(d2, 1.0 + 1e-12);
    inner += d2 <= 0.25;  // the half-size ellipsoid holds a quarter of the area
  }
  EXPECT_NEAR(inner / double(N), 0.25, 4 * std::sqrt(0.25 * 0.75 / N));
}

TEST(RandomStream, IsAPureFunctionOfSeedStreamAndPosition) {
  RandomStream a(11, 5), b(11, 5), c(11, 6), d(12, 5);
  for (int i = 0; i < 100; ++i) {
    const auto va = a.nextU64();
    EXPECT_EQ(va, b.nextU64());
    EXPECT_NE(va, c.nextU64());
    EXPECT_NE(va, d.nextU64());
  }
  RandomStream e(1, 1);
  for (int i = 0; i < 10000; ++i) {
    const double u = e.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace tie
