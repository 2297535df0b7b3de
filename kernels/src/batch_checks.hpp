#pragma once
// A kernel's checks of the views it is given (batch.cpp; std::invalid_argument with a message
// that names the kernel and the view).
#include <cstddef>

#include "tie/kernels/batch.hpp"
#include "tie/kernels/packed_library.hpp"

namespace tie::kernels::detail {

// The states have the library's dimension.
void checkDimension(const char* kernel, const StatesView& states, const PackedLibrary& lib);
// A span has `expected` entries (`per`: what one entry stands for, for the message).
void checkEntries(const char* kernel, const char* name, std::size_t size, std::size_t expected,
                  const char* per);

}  // namespace tie::kernels::detail
