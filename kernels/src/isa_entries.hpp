#pragma once
// This ISA's entry points (the signatures of kernel_table.hpp) and its table (isa_table.cpp),
// declared in its namespace; dispatch.cpp picks one ISA's table at start-up.
#ifndef TIE_ISA_NS
#error "isa_entries.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

namespace tie::kernels::detail::TIE_ISA_NS {

MembershipRange membershipRange;  // simd_membership.cpp
InclusionRange inclusionRange;    // simd_inclusion.cpp
SamplerRange samplerRange;        // simd_sampler.cpp
SamplerRange sequentialRange;     // simd_sampler_sequential.cpp
ApproxBoxMuller approxBoxMuller;  // simd_math.cpp
ApproxRoot approxRoot;            // simd_math.cpp

extern const KernelTable kTable;

}  // namespace tie::kernels::detail::TIE_ISA_NS
