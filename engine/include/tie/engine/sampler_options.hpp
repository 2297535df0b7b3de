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

struct SamplerOptions {
  SamplerKind sampler = SamplerKind::paper;
  ProposalKind proposal = ProposalKind::member;
  int n_s = 10;                 // paper: draws per sample before the fallback
  int max_candidates = 100000;  // uniform: the guard (draws per sample before a fallback)
};

}  // namespace tie
