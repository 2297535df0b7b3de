#pragma once
// Batched Alg. 1, the two group drivers that the dispatch (simd_sampler.cpp) picks between by
// dimension. Each evaluates samples [begin, end) of the batch (at most kGroup; global stream index
// first + j) and returns the number of fallbacks among them.
#ifndef TIE_ISA_NS
#error "sampler_groups.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

#include "sampler_slot.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

// n = N in {2, 4, 6, 8, 10, 12}: one lane per sample for the whole group (simd_sampler_lanes.cpp).
template <int N>
std::size_t groupRunLanes(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first,
                          std::size_t begin, std::size_t end, const SampleOutputView& out);

// Any n <= 64 whose rows are padded to a multiple of 8, i.e. all but 2 and 4
// (simd_sampler_dynamic.cpp).
std::size_t groupRunDynamic(const Sampler& s, double T, std::uint64_t seed, std::uint64_t first,
                            std::size_t begin, std::size_t end, const SampleOutputView& out);

}  // namespace tie::kernels::detail::TIE_ISA_NS
