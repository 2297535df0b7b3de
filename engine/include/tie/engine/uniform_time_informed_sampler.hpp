#pragma once
// An exactly uniform sampler over S(T), the support of Alg. 1: the union over t in [0, T] of
// F(near(t)) ∩ B(near(T - t)) ∩ state bounds (the scalar reference; kernels/ batches it).
//
// Alg. 1 draws t uniformly, so its samples are uniform within each grid pair's intersection but
// not over their union: small intersections near the start and the goal get far more samples per
// unit volume. Here, per attempt:
//   1. a grid pair p of S(T) (gridPairs, in increasing t) is drawn with probability proportional
//      to the volume of its proposal (pair_proposals.hpp; pairs certified empty have weight 0),
//   2. x is drawn uniformly in that proposal,
//   3. x is kept iff it lies in F_p ∩ B_p ∩ bounds and p is the FIRST pair (in t order) whose
//      intersection contains x.
// The density of a kept point is proportional to sum_p [x in S_p][p = first(x)] / vol(prop_p) *
// vol(prop_p) = 1 on S(T): exactly uniform. Step 3 tests x against the intersections of every
// earlier pair: that is where a sample is tested against many reachable sets at once.
// Nothing falls back while S(T) is non-empty; `max_candidates` points per sample remain as a
// guard, which a sample must not reach: reaching it is an error (EngineError,
// uniformGuardReached), never a silent uniform sample of the bounds. With fused proposals (the
// default) a sample of the shipped problems needs 28 to 77 candidates on average at the costs
// tests/kernels/test_kernels_uniform_sampler.cpp checks (the busiest of 40 000 needed 766), so the
// guard of 100 000 is out of reach; from member proposals it is not. Only an empty S(T) (T below
// what the library can reach) falls back to a uniform sample of the bounds, counted as a fallback.
//
// Random stream of a sample: per attempt one uniform for the pair, then n normals and one uniform
// for the point in the unit ball; after the guard, the n uniforms of the fallback box.
#include <cstdint>
#include <memory>
#include <vector>

#include "tie/engine/pair_proposals.hpp"
#include "tie/engine/sampler_options.hpp"
#include "tie/engine/time_informed_sampler.hpp"

namespace tie {

// The grid pairs of S(T) with their proposals and the cumulative proposal volumes.
class UniformPairTable {
 public:
  UniformPairTable(const ProposalCache& proposals, double T);

  double cost() const { return T_; }
  const std::vector<GridPair>& pairs() const { return pairs_; }
  const Proposal& proposal(int p) const { return proposals_[std::size_t(p)]; }
  // Weights relative to the largest proposal: exp(log volume - max), 0 for an empty pair.
  const std::vector<double>& cumulative() const { return cumulative_; }
  bool empty() const { return !(total_ > 0.0); }
  // The pair of a uniform u in [0, 1): the first p with cumulative[p] > u * total.
  int draw(double u) const;
  // Whether some pair before `p` (in t order) has x in its F ∩ B (bounds not tested). The nearest
  // pairs overlap the most, so they are tested first; the answer does not depend on the order.
  bool coveredBefore(const Eigen::VectorXd& x, int p) const;

 private:
  const ProposalCache* cache_;
  double T_;
  std::vector<GridPair> pairs_;
  std::vector<Proposal> proposals_;
  std::vector<double> cumulative_;
  double total_ = 0.0;
};

class UniformTimeInformedSampler : public InformedSampler {
 public:
  // ProposalKind::automatic draws from fused proposals (resolveProposal).
  UniformTimeInformedSampler(const ReachLibrary& library, Box state_bounds, ProposalKind proposal,
                             int max_candidates = SamplerOptions{}.max_candidates);

  InformedSample sample(double T, std::uint64_t seed, std::uint64_t index) override;
  InformedSample sample(double T, RandomStream& rng);
  // The table of cost T (kept for the last T asked for).
  const UniformPairTable& table(double T);

  std::uint64_t calls() const override { return calls_; }
  std::uint64_t fallbacks() const override { return fallbacks_; }
  std::uint64_t candidates() const { return candidates_; }
  // Candidates in their own pair's F ∩ B ∩ bounds but rejected because an earlier pair's
  // intersection holds them too: what the overlap of the pairs costs (the rest of the rejected
  // candidates lie outside their pair's intersection: what the proposals' looseness costs).
  std::uint64_t covered() const { return covered_; }
  int maxCandidates() const { return max_candidates_; }
  const ProposalCache& proposals() const { return proposals_; }

 private:
  ProposalCache proposals_;
  int max_candidates_;
  std::unique_ptr<UniformPairTable> table_;
  std::uint64_t calls_ = 0, fallbacks_ = 0, candidates_ = 0, covered_ = 0;
};

// Throws the EngineError of a sample that drew max_candidates candidates while S(T) is not
// empty (shared by the kernels, so that both report it alike).
[[noreturn]] void uniformGuardReached(double T, int max_candidates, ProposalKind proposal);

// The scalar reference sampler `options` names (paper: TimeInformedSampler with options.n_s and
// options.proposal; uniform: UniformTimeInformedSampler).
std::unique_ptr<InformedSampler> makeInformedSampler(const ReachLibrary& library,
                                                     const Box& state_bounds,
                                                     const SamplerOptions& options);

}  // namespace tie
