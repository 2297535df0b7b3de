#pragma once
// What `tie --version` reports: the project's version and the vector ISA the batched kernels run
// with (chosen at run time: tie::kernels::activeIsa, which this layer leaves to the front ends).
#include <string>
#include <string_view>

namespace tie::frontend {

// The project's version ("0.1.0", CMake's PROJECT_VERSION).
std::string version();
// "tie 0.1.0; SIMD: <isa>", where `isa` is tie::kernels::isaDescription() (e.g. "avx2 (carries
// avx512, avx2, baseline)"): the line a front end prints for its version.
std::string versionLine(std::string_view isa);

}  // namespace tie::frontend
