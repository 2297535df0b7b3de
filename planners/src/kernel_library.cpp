#include "kernel_library_packed.hpp"

namespace tie {

KernelLibrary::KernelLibrary(const ReachLibrary& library)
    : library_(&library),
      packed_(std::make_unique<const Packed>(Packed{kernels::PackedLibrary(library)})) {}

KernelLibrary::~KernelLibrary() = default;

}  // namespace tie
