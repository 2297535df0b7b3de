#pragma once
// The one map from a library's run-time dimension to the compiled sizes of the hot loops: every
// kernel's entry point calls withDimension and writes its body once, as a template of N.
#ifndef TIE_ISA_NS
#error "dimension_dispatch.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

namespace tie::kernels::detail::TIE_ISA_NS {

// body(std::integral_constant<int, N>{}) with N = lib's dimension when it is one of
// TIE_FOR_EACH_FIXED_DIMENSION (and fixed dimensions are on), else N = 0: the dynamic path, any
// n <= 64. Returns what body returns.
template <class Body>
inline decltype(auto) withDimension(const PackedLibrary& lib, const Body& body) {
  switch (dispatchedDimension(lib)) {
#define TIE_DIMENSION_CASE(N) \
  case N:                     \
    return body(std::integral_constant<int, N>{});
    TIE_FOR_EACH_FIXED_DIMENSION(TIE_DIMENSION_CASE)
#undef TIE_DIMENSION_CASE
    default:
      return body(std::integral_constant<int, 0>{});
  }
}

}  // namespace tie::kernels::detail::TIE_ISA_NS
