// The prefilter's vector approximations (simd_math.hpp) as entry points for the accuracy test in
// tests/kernels/test_kernels_sampler.cpp, for any count (padded to W here). Compiled once per
// vector ISA like the sampler, so the test checks the code the sampler runs.
#include "isa_prelude.hpp"

#include "isa_begin.hpp"

#include "isa_entries.hpp"
#include "simd_math.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

using namespace simd;

void approxBoxMuller(const double* u1, const double* u2, double* c, double* s, std::size_t count) {
  for (std::size_t i = 0; i < count; i += W) {
    alignas(64) double a[W], b[W], rc[W], rs[W];
    for (int l = 0; l < W; ++l) {
      a[l] = i + l < count ? u1[i + l] : 1.0;
      b[l] = i + l < count ? u2[i + l] : 0.0;
    }
    boxMullerArrays(a, b, rc, rs, W);
    for (int l = 0; l < W && i + l < count; ++l) c[i + l] = rc[l], s[i + l] = rs[l];
  }
}

void approxRoot(const double* w, double inv_n, double* r, std::size_t count) {
  for (std::size_t i = 0; i < count; i += W) {
    alignas(64) double a[W], ra[W];
    for (int l = 0; l < W; ++l) a[l] = i + l < count ? w[i + l] : 0.5;
    rootArrays(a, inv_n, ra, W);
    for (int l = 0; l < W && i + l < count; ++l) r[i + l] = ra[l];
  }
}

}  // namespace tie::kernels::detail::TIE_ISA_NS

#include "isa_end.hpp"
