#pragma once
// Which compiled dimension a kernel runs (dispatch.cpp). The hot loops are compiled for the
// dimensions of TIE_FOR_EACH_FIXED_DIMENSION and for any n <= 64 (N = 0, the dynamic path: rows
// padded to a multiple of 8); dimension_dispatch.hpp maps a library to one of them.
#include "tie/kernels/packed_library.hpp"

// X(N) for every compile-time dimension N (explicit instantiations and the dispatch's cases).
#define TIE_FOR_EACH_FIXED_DIMENSION(X) X(2) X(4) X(6) X(8) X(10) X(12)

namespace tie::kernels::detail {

// useFixedDimensions(false) sends every n whose rows are padded to a multiple of 8 (n >= 5) to
// the dynamic path: for tests of that path and for tie_bench to measure what the fixed sizes buy.
// Default true. Applies to kernel calls that start afterwards.
void useFixedDimensions(bool on);
// lib.dimension() if a compile-time size serves it, else 0 (the dynamic path).
int dispatchedDimension(const PackedLibrary& lib);

}  // namespace tie::kernels::detail
