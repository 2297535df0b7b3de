#pragma once
// What BatchedSampler hands the batched Alg. 1 hot loops (batched_sampler.cpp builds it once per
// call): the sampler's kind, its budgets, the state bounds and, per kind, the doomed-pair cache
// or the table of proposals of this T. Eigen-free, so that the vector sources can read it.
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "tie/kernels/packed_library.hpp"

namespace tie::kernels::detail {

// The paper sampler's (kf, kb) pairs whose attempts provably all fail: a direct-mapped cache of
// `mask + 1` entries (a power of two), each (key << 2) | state with key = kf (K + 1) + kb + 1 and
// state 1 = doomed (the sampled member is provably disjoint from a member of the other set or
// from the state bounds: every attempt fails, the sample is a fallback), 2 = not provably. A pure
// function of the pair, filled lazily; racing threads write the same value, and a collision only
// evicts (recomputed when met again). Bounded, unlike a (K + 1)^2 table.
struct DoomedCache {
  std::atomic<std::uint64_t>* entries;
  std::size_t mask;
};

struct ProposalTable;
struct PackedProposal;
struct ProposalSource;  // sampler_tables.cpp: the engine's ProposalCache and the packed library

enum class SamplerMode { paper_member, paper_fused, uniform };

struct SamplerParams {
  const PackedLibrary* lib;
  const double* lower;  // the state bounds, padded to the library's row count
  const double* upper;
  int n_s;
  DoomedCache doomed;  // paper_member
  SamplerMode mode = SamplerMode::paper_member;
  const ProposalTable* table = nullptr;    // paper_fused, uniform: the table of this T
  const ProposalSource* source = nullptr;  // paper_fused: pairs the table lacks
  int max_candidates = 0;                  // uniform
};

// The proposal of pair (kf, kb) for a pair the table of T does not hold (rounding at the edge of
// a grid cell): computed through the engine's cache, packed into storage of the calling thread,
// valid until its next call on that thread (sampler_tables.cpp).
const PackedProposal& proposalOutsideTable(const ProposalSource& source, int kf, int kb);
// The uniform sampler's guard reached while S(T) is not empty: throws the engine's EngineError
// (tie::uniformGuardReached; sampler_tables.cpp).
[[noreturn]] void uniformGuardReached(const SamplerParams& p, double T);

}  // namespace tie::kernels::detail
