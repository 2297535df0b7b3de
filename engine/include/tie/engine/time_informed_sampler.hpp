#pragma once
// Algorithm 1 of the paper, the scalar reference: t ~ U[0, T]; n_s attempts to draw a point of
// F(t) ∩ B(T - t) ∩ state bounds from the pair's proposal (pair_proposals.hpp: the member
// ellipsoid of least volume among both sets, as the paper, or the fused one), each tested against
// what the proposal leaves to test; then a uniform fallback over the state bounds.
// F(t) and B(T - t) are the library sets at the grid points nearest to t and T - t.
//
// Random stream of a sample: t, then per attempt n normals (Box-Muller, pairs) and one uniform
// for the radius, then the n uniforms of the fallback box. A pair whose fused proposal certifies
// an empty intersection makes no attempt: the fallback box follows t.
#include <Eigen/Dense>
#include <cstdint>

#include "tie/engine/pair_proposals.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/reach_library.hpp"

namespace tie {

struct InformedSample {
  Eigen::VectorXd x;
  // The sampled time (uniform sampler: the middle of its pair's interval, T / 2 for a fallback).
  double t = 0.0;
  bool fallback = false;  // true: uniform over the state bounds after the attempts failed
  int attempts = 0;       // the successful attempt (1-based); n_s (paper) for a fallback
  int candidates = 0;     // points drawn from proposals (paper: attempts made)
};

// Lines 3-13 of Alg. 1 for two fixed sets: up to `attempts` draws from the least-volume member
// of F and B, each tested against every other member and the state bounds. Returns the number of
// the successful attempt (x is set) or 0 when all failed.
int sampleIntersection(const ReachSet& F, const ReachSet& B, const Box& bounds, int attempts,
                       RandomStream& rng, Eigen::VectorXd& x);

// What every time-informed sampler of the engine answers: sample `index` of a seeded run for best
// cost T is a function of (T, seed, index) only.
class InformedSampler {
 public:
  virtual ~InformedSampler() = default;
  virtual InformedSample sample(double T, std::uint64_t seed, std::uint64_t index) = 0;
  virtual std::uint64_t calls() const = 0;
  virtual std::uint64_t fallbacks() const = 0;
  double fallbackRatio() const { return calls() ? double(fallbacks()) / double(calls()) : 0.0; }
};

class TimeInformedSampler : public InformedSampler {
 public:
  // The paper's sampler with the member proposal.
  TimeInformedSampler(const ReachLibrary& library, Box state_bounds, int n_s);
  TimeInformedSampler(const ReachLibrary& library, Box state_bounds, int n_s,
                      ProposalKind proposal);

  // One Alg. 1 sample for current best cost T, drawn from `rng`.
  InformedSample sample(double T, RandomStream& rng);
  // Sample number `index` of a seeded run: uses stream (seed, index), so that any batched
  // implementation can reproduce it sample by sample.
  InformedSample sample(double T, std::uint64_t seed, std::uint64_t index) override;

  std::uint64_t calls() const override { return calls_; }
  std::uint64_t fallbacks() const override { return fallbacks_; }
  int attemptsPerSample() const { return n_s_; }
  ProposalKind proposal() const { return proposals_.kind(); }
  const ProposalCache& proposals() const { return proposals_; }

 private:
  const ReachLibrary* library_;
  int n_s_;
  ProposalCache proposals_;
  std::uint64_t calls_ = 0, fallbacks_ = 0;
};

}  // namespace tie
