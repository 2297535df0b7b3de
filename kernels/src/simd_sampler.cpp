// Batched Alg. 1, the entry point of the hot loop: the sampler's constants from the packed
// library, then the samples group by group, each group through the driver for its dimension
// (sampler_groups.hpp). Stream layout: philox_streams.hpp; per-sample set-up: sampler_slot.hpp;
// draws: sampler_draws.hpp; one attempt: sampler_attempt.hpp. Compiled once per vector ISA
// (isa_begin.hpp).
#include "isa_prelude.hpp"

#include "isa_begin.hpp"

#include "dimension_dispatch.hpp"
#include "isa_entries.hpp"
#include "sampler_groups.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

std::size_t samplerRange(const SamplerParams& p, double T, std::uint64_t seed, std::uint64_t first,
                         std::size_t begin, std::size_t end, const SampleOutputView& out) {
  const PackedLibrary& lib = *p.lib;
  const double thr = lib.threshold(), win = lib.exactWindow();
  const Sampler s{lib,
                  p.lower,
                  p.upper,
                  p.n_s,
                  lib.dimension(),
                  lib.paddedDimension(),
                  1.0 / static_cast<double>(lib.dimension()),
                  thr,
                  win,
                  std::sqrt(thr + win),
                  std::sqrt(thr - win),
                  p};
  return withDimension(lib, [&](auto dim) {
    constexpr int N = dim.value;
    std::size_t fallbacks = 0;
    for (std::size_t b = begin; b < end; b += kGroup) {
      const std::size_t e = std::min(end, b + kGroup);
      if constexpr (N > 0) {
        fallbacks += groupRunLanes<N>(s, T, seed, first, b, e, out);
      } else {
        fallbacks += groupRunDynamic(s, T, seed, first, b, e, out);
      }
    }
    return fallbacks;
  });
}

}  // namespace tie::kernels::detail::TIE_ISA_NS

#include "isa_end.hpp"
