# kernels: the reachability library repacked for the vector units (structure of arrays, 64-byte
# aligned, float64) and the batched Alg. 1 / Alg. 2 / membership kernels. Depends on engine, TBB.
#
# TIE_KERNELS_SIMD=OFF builds the same kernels as plain scalar structure-of-arrays loops (one lane).
# TIE_KERNELS_AVX512 (default: on when the compiler and the host support it) builds the Eigen-free
# hot-loop sources for AVX-512; everything that includes Eigen keeps the project's flags.
option(TIE_KERNELS_SIMD "Explicit SIMD path in the batched kernels" ON)

include(CheckCXXSourceRuns)
set(_tie_avx512_flags -mavx512f -mavx512dq -mavx512vl -mavx512bw)
if(NOT DEFINED TIE_KERNELS_AVX512)
  set(CMAKE_REQUIRED_FLAGS "-mavx512f -mavx512dq -mavx512vl -mavx512bw")
  check_cxx_source_runs([=[
    #include <immintrin.h>
    int main() {
      if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512dq")) return 1;
      __m512d a = _mm512_set1_pd(1.0);
      a = _mm512_fmadd_pd(a, a, a);
      return _mm512_reduce_add_pd(a) == 16.0 ? 0 : 1;
    }]=] TIE_HOST_HAS_AVX512)
  unset(CMAKE_REQUIRED_FLAGS)
  set(_tie_avx512_default OFF)
  if(TIE_HOST_HAS_AVX512 AND TIE_NATIVE)
    set(_tie_avx512_default ON)
  endif()
  option(TIE_KERNELS_AVX512 "Build the Eigen-free kernel sources for AVX-512" ${_tie_avx512_default})
endif()

tie_add_library(kernels
  src/packed_library.cpp
  src/exact_fallback.cpp
  src/exact_math.cpp
  src/membership.cpp
  src/batched_inclusion.cpp
  src/batched_sampler.cpp
  src/simd_membership.cpp
  src/simd_inclusion.cpp
  src/simd_sampler.cpp
  src/simd_peak.cpp
  src/workload.cpp
)
target_link_libraries(tie_kernels PUBLIC tie::engine TBB::tbb)
if(TIE_KERNELS_SIMD)
  target_compile_definitions(tie_kernels PRIVATE TIE_KERNELS_SIMD=1)
else()
  target_compile_definitions(tie_kernels PRIVATE TIE_KERNELS_SIMD=0)
endif()

# The hot loops live in Eigen-free translation units, so they may use AVX-512 even though GCC 12
# + Eigen forces the rest of the project to AVX2 + FMA (see the top-level CMakeLists.txt).
set(_tie_simd_sources src/simd_membership.cpp src/simd_inclusion.cpp src/simd_sampler.cpp
    src/simd_peak.cpp)
if(TIE_KERNELS_SIMD AND TIE_KERNELS_AVX512)
  set_source_files_properties(${_tie_simd_sources} PROPERTIES COMPILE_OPTIONS "${_tie_avx512_flags}")
endif()
# Bit-identical Alg. 1 draws: no FMA contraction in the exact arithmetic (see exact_math.cpp).
set_source_files_properties(src/exact_math.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
message(STATUS "tie_kernels: SIMD=${TIE_KERNELS_SIMD} AVX512=${TIE_KERNELS_AVX512}")
