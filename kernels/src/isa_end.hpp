#pragma once
// Closes the vector-ISA region that isa_begin.hpp opened (the end of a kernel source).
#ifndef TIE_ISA_NS
#error "isa_end.hpp: no ISA region is open"
#endif
#if TIE_KERNELS_ISA >= 2
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif
