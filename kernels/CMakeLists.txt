# kernels: the reachability library repacked for the vector units (structure of arrays, 64-byte
# aligned, float64) and the batched Alg. 1 / Alg. 2 / membership kernels. Depends on engine, TBB.
#
# TIE_KERNELS_SIMD=OFF builds the same kernels as plain scalar structure-of-arrays loops (one lane).
# TIE_KERNELS_AVX512 (default: on when the compiler and the host support it) builds the Eigen-free
# hot-loop sources for AVX-512; everything that includes Eigen keeps the project's flags.
option(TIE_KERNELS_SIMD "Explicit SIMD path in the batched kernels" ON)

include(CheckCXXSourceRuns)
set(TIE_KERNELS_AVX512_FLAGS -mavx512f -mavx512dq -mavx512vl -mavx512bw
    CACHE INTERNAL "Compile options of the kernels' hot-loop sources with TIE_KERNELS_AVX512")
if(NOT DEFINED TIE_KERNELS_AVX512)
  list(JOIN TIE_KERNELS_AVX512_FLAGS " " CMAKE_REQUIRED_FLAGS)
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

# tie_simd_sources(<target> <source>...): builds <target> for the kernels' SIMD path
# (TIE_KERNELS_SIMD=0/1) and the given Eigen-free sources with TIE_KERNELS_AVX512_FLAGS when
# TIE_KERNELS_AVX512 is on. Also used by bench/support (the FMA peak kernel), whose width must be
# the kernels' width.
function(tie_simd_sources target)
  if(TIE_KERNELS_SIMD)
    target_compile_definitions(${target} PRIVATE TIE_KERNELS_SIMD=1)
  else()
    target_compile_definitions(${target} PRIVATE TIE_KERNELS_SIMD=0)
  endif()
  if(TIE_KERNELS_SIMD AND TIE_KERNELS_AVX512)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "${TIE_KERNELS_AVX512_FLAGS}")
  endif()
  # Never merged into a unity build's batches (-DCMAKE_UNITY_BUILD=ON, as CI builds): these
  # sources may carry AVX-512 flags of their own, and their code must not share a translation
  # unit (and its inline functions) with the baseline sources.
  set_source_files_properties(${ARGN} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endfunction()

# The hot loops live in Eigen-free translation units, so they may use AVX-512 even though GCC 12
# + Eigen forces the rest of the project to AVX2 + FMA (see the top-level CMakeLists.txt). Every
# source that includes simd.hpp (directly or through the private sampler_*.hpp, simd_math.hpp,
# philox_streams.hpp, sample_stream.hpp, sampler_coverage.hpp and simd_ellipsoid.hpp headers) must be in this list.
set(_tie_simd_sources
  src/simd_membership.cpp
  src/simd_inclusion.cpp
  src/simd_sampler.cpp          # Alg. 1: dispatch by dimension
  src/simd_sampler_lanes.cpp    # Alg. 1: group driver for n = 2, 4, ..., 12
  src/simd_sampler_dynamic.cpp  # Alg. 1: group driver for any n <= 64
  src/simd_sampler_slot.cpp     # Alg. 1: per-sample set-up
  src/simd_sampler_sequential.cpp  # Alg. 1 with fused proposals, the uniform sampler
  src/simd_math.cpp             # the prefilter's approximations, for the accuracy test
)
tie_add_library(kernels
  src/packed_library.cpp
  src/batch.cpp
  src/exact_fallback.cpp
  src/exact_math.cpp
  src/membership.cpp
  src/batched_inclusion.cpp
  src/batched_sampler.cpp
  src/sampler_tables.cpp
  ${_tie_simd_sources}
)
target_link_libraries(tie_kernels PUBLIC tie::engine TBB::tbb)
tie_simd_sources(tie_kernels ${_tie_simd_sources})
# Bit-identical Alg. 1 draws need -ffp-contract=off, which tie::engine's PUBLIC options give every
# source here (exact_math.cpp reproduces the engine's rounding through Eigen itself).
message(STATUS "tie_kernels: SIMD=${TIE_KERNELS_SIMD} AVX512=${TIE_KERNELS_AVX512}")
