// The table of this ISA's entry points (kernel_table.hpp), compiled once per ISA like the kernels.
#include "isa_prelude.hpp"
// The ISA region.
#include "isa_begin.hpp"
#include "isa_entries.hpp"
#include "simd.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

const KernelTable kTable{TIE_ISA_NAME,  simd::W,          &membershipRange, &inclusionRange,
                         &samplerRange, &sequentialRange, &approxBoxMuller, &approxRoot};

}  // namespace tie::kernels::detail::TIE_ISA_NS

#include "isa_end.hpp"
