#pragma once
// Which time-informed sampler draws the samples, and with which proposal:
//   paper   + member: Alg. 1 exactly as the paper (t ~ U[0, T], n_s draws from the least-volume
//                     member ellipsoid of F(t) and B(T - t), then a uniform fallback);
//   paper   + fused:  Alg. 1 drawing from the pair's fused proposal (pair_proposals.hpp): the
//                     same distribution of accepted samples, fewer fallbacks;
//   uniform + either: exactly uniform over S(T), the support of Alg. 1
//                     (uniform_time_informed_sampler.hpp).
// The scalar references are TimeInformedSampler and UniformTimeInformedSampler; the batched
// kernels reproduce them bit for bit.
#include <string>

#include "tie/engine/pair_proposals.hpp"

namespace tie {

enum class SamplerKind { paper, uniform };
std::string toString(SamplerKind kind);

// The proposal `sampler` draws from when asked for `proposal`: the one place that decides what
// ProposalKind::automatic (front ends: "auto", their default) means. The paper's sampler keeps the
// paper's member proposal; the exactly uniform sampler draws from fused proposals, because from
// member proposals it keeps about one candidate in 20 000 (quadrotor, T = 6) and so reaches its
// guard.
constexpr ProposalKind resolveProposal(SamplerKind sampler, ProposalKind proposal) {
  if (proposal != ProposalKind::automatic) return proposal;
  return sampler == SamplerKind::uniform ? ProposalKind::fused : ProposalKind::member;
}

struct SamplerOptions {
  SamplerKind sampler = SamplerKind::paper;
  ProposalKind proposal = ProposalKind::automatic;
  int n_s = 10;  // paper: draws per sample before the fallback
  // uniform: the guard, candidates per sample; reaching it while S(T) is not empty is an error
  // (EngineError), never a silent fallback (uniform_time_informed_sampler.hpp).
  int max_candidates = 100000;

  ProposalKind resolvedProposal() const { return resolveProposal(sampler, proposal); }
};

}  // namespace tie
