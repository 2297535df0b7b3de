#pragma once
// The reachability library packed for the batched kernels (kernels::PackedLibrary), once per
// strategy and shared by the parts that use it (TimeInformedSampling, TimeInformedInclusion). The
// packed form lives behind a pointer, so that this header (and everything that includes it)
// needs neither the kernels' nor oneTBB's headers.
#include <memory>

#include "tie/engine/reach_library.hpp"

namespace tie {

class KernelLibrary {
 public:
  // `library` must outlive this object.
  explicit KernelLibrary(const ReachLibrary& library);
  ~KernelLibrary();
  KernelLibrary(const KernelLibrary&) = delete;
  KernelLibrary& operator=(const KernelLibrary&) = delete;

  const ReachLibrary& library() const { return *library_; }
  struct Packed;  // planners/src/kernel_library.hpp
  const Packed& packed() const { return *packed_; }

 private:
  const ReachLibrary* library_;
  std::unique_ptr<const Packed> packed_;
};

}  // namespace tie
