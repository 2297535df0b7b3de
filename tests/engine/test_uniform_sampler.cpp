// The exactly uniform sampler over S(T) (uniform_time_informed_sampler.hpp): every sample lies in
// S(T), none falls back, and a chi-square test against rejection sampling of the state bounds
// does not reject uniformity, on toy2d and on another 2-D problem; the same test rejects the
// paper's Alg. 1, whose samples crowd the small intersections near the start and the goal.
#include <gtest/gtest.h>

#include <boost/math/distributions/chi_squared.hpp>

#include "test_support.hpp"
#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/uniform_time_informed_sampler.hpp"

namespace tie {
namespace {

// Counts of 2-D points on a bins x bins grid over the box.
std::vector<double> histogram(const std::vector<Eigen::VectorXd>& points, const Box& box,
                              int bins) {
  std::vector<double> h(std::size_t(bins * bins), 0.0);
  for (const Eigen::VectorXd& x : points) {
    int cell[2];
    for (int d = 0; d < 2; ++d) {
      const double u = (x[d] - box.lower[d]) / (box.upper[d] - box.lower[d]);
      cell[d] = std::clamp(int(u * bins), 0, bins - 1);
    }
    h[std::size_t(cell[0] * bins + cell[1])] += 1.0;
  }
  return h;
}

// p-value of the two-sample chi-square test that a and b come from the same distribution.
double chiSquareP(const std::vector<double>& a, const std::vector<double>& b) {
  double A = 0.0, B = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) A += a[k], B += b[k];
  double chi2 = 0.0;
  int bins = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k] + b[k] == 0.0) continue;
    const double d = std::sqrt(B / A) * a[k] - std::sqrt(A / B) * b[k];
    chi2 += d * d / (a[k] + b[k]);
    ++bins;
  }
  return boost::math::cdf(boost::math::complement(boost::math::chi_squared(bins - 1), chi2));
}

// Points uniform over S(T): uniform over the bounds, kept iff some grid pair contains them.
std::vector<Eigen::VectorXd> rejectionReference(const UniformPairTable& table, const Box& bounds,
                                                std::size_t count) {
  std::vector<Eigen::VectorXd> out;
  RandomStream rng(77, 0);
  const int pairs = int(table.pairs().size());
  while (out.size() < count) {
    Eigen::VectorXd x = sampleBox(rng, bounds.lower, bounds.upper);
    if (table.coveredBefore(x, pairs)) out.push_back(std::move(x));
  }
  return out;
}

// A 2-D problem unlike toy2d: a lightly damped oscillator with an offset, steered across.
Problem oscillator() {
  Problem p;
  p.name = "oscillator";
  p.system.A = (Eigen::MatrixXd(2, 2) << 0.0, 1.0, -0.5, -0.1).finished();
  p.system.B = (Eigen::MatrixXd(2, 1) << 0.0, 1.0).finished();
  p.system.c = Eigen::Vector2d(0.0, 0.2);
  p.system.controls =
      ControlSet::makeBox(Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0));
  p.state_bounds.lower = Eigen::Vector2d(-4.0, -3.0);
  p.state_bounds.upper = Eigen::Vector2d(4.0, 3.0);
  p.start = Eigen::Vector2d(-2.0, 0.0);
  p.goal.center = Eigen::Vector2d(2.0, 0.0);
  p.goal.radius = 0.3;
  return p;
}

// The oscillator's library: a 12 s horizon.
ReachOptions oscillatorOptions() {
  ReachOptions o;
  o.horizon = 12.0;
  return o;
}

void expectUniformOverSupport(const Problem& p, const ReachOptions& options, double T) {
  const ReachLibrary lib = ReachLibrary::build(p, options);
  UniformTimeInformedSampler uniform(lib, p.state_bounds, ProposalKind::fused);
  TimeInformedSampler paper(lib, p.state_bounds, TieParams{}.n_s);
  const UniformPairTable& table = uniform.table(T);
  const int pairs = int(table.pairs().size());
  constexpr std::size_t kCount = 3000;
  std::vector<Eigen::VectorXd> drawn, alg1;
  for (std::uint64_t i = 0; i < kCount; ++i) {
    const InformedSample s = uniform.sample(T, 5, i);
    ASSERT_FALSE(s.fallback) << "sample " << i;
    ASSERT_TRUE(table.coveredBefore(s.x, pairs)) << "sample " << i << " outside S(T)";
    drawn.push_back(s.x);
  }
  for (std::uint64_t i = 0; alg1.size() < kCount; ++i) {
    const InformedSample s = paper.sample(T, 5, i);
    if (!s.fallback) alg1.push_back(s.x);
  }
  EXPECT_EQ(uniform.fallbacks(), 0u);
  const std::vector<Eigen::VectorXd> reference = rejectionReference(table, p.state_bounds, kCount);
  const auto ref = histogram(reference, p.state_bounds, 12);
  const double p_uniform = chiSquareP(histogram(drawn, p.state_bounds, 12), ref);
  const double p_paper = chiSquareP(histogram(alg1, p.state_bounds, 12), ref);
  EXPECT_GT(p_uniform, 1e-3) << p.name << ": uniformity rejected";
  EXPECT_LT(p_paper, 1e-3) << p.name << ": the test cannot tell Alg. 1 from uniform";
  ::testing::Test::RecordProperty(p.name + "_p_uniform", std::to_string(p_uniform));
  ::testing::Test::RecordProperty(p.name + "_p_paper", std::to_string(p_paper));
}

TEST(UniformSampler, IsUniformOverTheSupportOfAlgorithmOneOnToy2d) {
  expectUniformOverSupport(test::shippedProblem("toy2d"), test::shippedReachOptions("toy2d"), 20.0);
}

TEST(UniformSampler, IsUniformOverTheSupportOfAlgorithmOneOnAnOscillator) {
  const Problem p = oscillator();
  const ReachLibrary lib = ReachLibrary::build(p, oscillatorOptions());
  const double T = 1.4 * lib.lowerBound(p.start);
  ASSERT_GT(T, 0.0);
  expectUniformOverSupport(p, oscillatorOptions(), T);
}

TEST(UniformSampler, SampleIDependsOnlyOnTheCostTheSeedAndI) {
  const Problem p = test::shippedProblem("moonlander");
  const PlanConfig config = test::shippedConfig("moonlander");
  const ReachLibrary lib = ReachLibrary::build(p, ReachOptions::fromParams(config.tie));
  UniformTimeInformedSampler a(lib, p.state_bounds, ProposalKind::fused);
  UniformTimeInformedSampler b(lib, p.state_bounds, ProposalKind::fused);
  for (std::uint64_t i = 0; i < 50; ++i) a.sample(7.0, 3, i);  // a different history
  for (std::uint64_t i = 60; i > 50; --i) {
    const InformedSample x = a.sample(6.0, 3, i), y = b.sample(6.0, 3, i);
    EXPECT_EQ(x.x, y.x);
    EXPECT_EQ(x.candidates, y.candidates);
  }
}

}  // namespace
}  // namespace tie
