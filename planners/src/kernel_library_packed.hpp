#pragma once
// KernelLibrary's packed form (private to planners/src: the kernels' headers stay out of the
// planners' public headers).
#include "tie/kernels/packed_library.hpp"
#include "tie/planners/kernel_library.hpp"

namespace tie {

struct KernelLibrary::Packed {
  kernels::PackedLibrary library;
};

}  // namespace tie
