#pragma once
// The vector ISA the batched kernels run with. One binary carries the hot loops compiled for
// several ISAs ("avx512": AVX-512 F/DQ/BW/VL, "avx2": AVX2 + FMA, "baseline": x86-64's SSE2; only
// "baseline" elsewhere) and picks one at the first kernel call: the one the environment variable
// TIE_ISA names if set, else the best this CPU supports. Every ISA computes the same bits (the
// kernels reproduce the engine, which is compiled once, for the baseline), so the choice changes
// speed only.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tie::kernels {

// The ISA in use: "avx512", "avx2" or "baseline". Throws tie::InputError when TIE_ISA names an ISA
// that is unknown, not carried by this binary or not supported by this CPU (the message says
// which, and what this CPU supports).
std::string_view activeIsa();
// The ISAs this binary carries, best first.
std::span<const std::string_view> compiledIsas();
// Those of them this CPU runs, best first.
std::vector<std::string_view> supportedIsas();
// Makes `isa` the one in use for the kernel calls that start afterwards (tests and benchmarks);
// throws tie::InputError as activeIsa does for TIE_ISA.
void forceIsa(std::string_view isa);
// One line for version texts and run headers: "avx512 (carries avx512, avx2, baseline)".
std::string isaDescription();

}  // namespace tie::kernels
