#pragma once
// The hot loops' entry points, one table per vector ISA. Each ISA's sources (compiled once per ISA,
// isa_begin.hpp) define the functions below in their own namespace and fill a table with them
// (isa_table.cpp); the public classes call whichever table dispatch.cpp chose at start-up. Plain
// function types over plain arguments (references, pointers, spans, doubles), so that a call
// crosses from the baseline ISA to another without depending on how either passes vectors.
#include <cstddef>
#include <cstdint>
#include <span>

#include "sampler_params.hpp"
#include "tie/kernels/batch.hpp"
#include "tie/kernels/ellipsoid_ref.hpp"
#include "tie/kernels/packed_library.hpp"

namespace tie::kernels::detail {

// Points [begin, end) of `points` against every ellipsoid of ids: out[e * points.count() + i].
using MembershipRange = void(const PackedLibrary& lib, const StatesView& points, std::size_t begin,
                             std::size_t end, std::span<const EllipsoidRef> ids,
                             std::span<std::uint8_t> out);
// keep[i] for the vertices [begin, end) (state i of states, cost-to-come cost_to_come[i]).
using InclusionRange = void(const PackedLibrary& lib, const StatesView& states,
                            std::span<const double> cost_to_come, double T, std::size_t begin,
                            std::size_t end, std::span<std::uint8_t> keep);
// Samples [begin, end) of the batch (global stream index first + j); returns the fallback count.
// samplerRange: paper + member and paper + fused (the group drivers); sequentialRange: the
// uniform sampler, sample by sample.
using SamplerRange = std::size_t(const SamplerParams& p, double T, std::uint64_t seed,
                                 std::uint64_t first, std::size_t begin, std::size_t end,
                                 const SampleOutputView& out);
// The sampler prefilter's approximations, for the accuracy test: (rho cos, rho sin) of 2 pi u2
// with rho = sqrt(-2 log u1), and w^(1/n).
using ApproxBoxMuller = void(const double* u1, const double* u2, double* c, double* s,
                             std::size_t count);
using ApproxRoot = void(const double* w, double inv_n, double* r, std::size_t count);

struct KernelTable {
  const char* isa;  // "avx512", "avx2" or "baseline"
  int width;        // doubles per vector register in its hot loops
  MembershipRange* membership;
  InclusionRange* inclusion;
  SamplerRange* sampler;
  SamplerRange* sequential;
  ApproxBoxMuller* approx_box_muller;
  ApproxRoot* approx_root;
};

// The table of the ISA in use (dispatch.cpp): chosen at the first call, from TIE_ISA or the CPU.
// Throws tie::InputError when TIE_ISA names an ISA that is unknown, not in this binary or not
// supported by the CPU.
const KernelTable& activeKernels();

}  // namespace tie::kernels::detail
