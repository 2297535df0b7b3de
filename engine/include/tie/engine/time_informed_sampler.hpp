#pragma once
// Algorithm 1 of the paper, the scalar reference: t ~ U[0, T]; n_s attempts to draw a point of
// F(t) ∩ B(T - t) by sampling the member ellipsoid of least volume among both sets and testing
// all the others and the state bounds; then a uniform fallback over the state bounds.
// F(t) and B(T - t) are the library sets at the grid points nearest to t and T - t.
#include <Eigen/Dense>
#include <cstdint>

#include "tie/engine/problem.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/reach_library.hpp"

namespace tie {

struct InformedSample {
  Eigen::VectorXd x;
  double t = 0.0;         // the sampled time
  bool fallback = false;  // true: uniform over the state bounds after n_s failed attempts
  int attempts = 0;
};

// Lines 3-13 of Alg. 1 for two fixed sets: up to `attempts` draws from the least-volume member
// of F and B, each tested against every other member and the state bounds. Returns the number of
// the successful attempt (x is set) or 0 when all failed.
int sampleIntersection(const ReachSet& F, const ReachSet& B, const Box& bounds, int attempts,
                       RandomStream& rng, Eigen::VectorXd& x);

class TimeInformedSampler {
 public:
  TimeInformedSampler(const ReachLibrary& library, Box state_bounds, int n_s);

  // One Alg. 1 sample for current best cost T, drawn from `rng`.
  InformedSample sample(double T, RandomStream& rng);
  // Sample number `index` of a seeded run: uses stream (seed, index), so that any batched
  // implementation can reproduce it sample by sample.
  InformedSample sample(double T, std::uint64_t seed, std::uint64_t index);

  std::uint64_t calls() const { return calls_; }
  std::uint64_t fallbacks() const { return fallbacks_; }
  double fallbackRatio() const { return calls_ ? double(fallbacks_) / double(calls_) : 0.0; }
  int attemptsPerSample() const { return n_s_; }

 private:
  const ReachLibrary* library_;
  Box bounds_;
  int n_s_;
  std::uint64_t calls_ = 0, fallbacks_ = 0;
};

}  // namespace tie
