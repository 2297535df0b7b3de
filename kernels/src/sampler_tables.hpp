#pragma once
// Building the batched samplers' per-T tables (sampler_proposals.hpp) from the engine's
// ProposalCache and UniformPairTable (sampler_tables.cpp). Baseline only (Eigen).
#include <memory>

#include "sampler_params.hpp"
#include "sampler_proposals.hpp"
#include "tie/engine/pair_proposals.hpp"
#include "tie/kernels/parallel.hpp"

namespace tie::kernels::detail {

struct ProposalSource {
  const ProposalCache* cache;
  const PackedLibrary* lib;
};

// Alg. 1 with the cache's proposals: every pair (near(t), near(T - t)), t in [0, T], by kf.
// The fused proposals are computed in parallel within the current arena when `parallel` (the
// table is the same either way: sampler_tables.cpp, proposalsOf).
std::shared_ptr<const ProposalTable> buildPaperTable(const ProposalSource& source, double T,
                                                     bool parallel);
// The uniform sampler: UniformPairTable(cache, T) with the coverage arrays.
std::shared_ptr<const ProposalTable> buildUniformTable(const ProposalSource& source, double T);

}  // namespace tie::kernels::detail
