# kernels: the reachability library repacked for the vector units (structure of arrays, 64-byte
# aligned, float64) and the batched Alg. 1 / Alg. 2 / membership kernels. Depends on engine, TBB.
#
# The hot loops are compiled once per vector ISA of TIE_KERNELS_ISAS into one library, and the
# kernels pick one table of entry points at run time (src/dispatch.cpp: TIE_ISA, else the best the
# CPU supports). Everything else, here and in the rest of the project, is compiled once, for the
# baseline ISA (the top-level CMakeLists.txt), so samples and plans are the same bits on every CPU.
# TIE_KERNELS_SIMD=OFF carries only the baseline kernels, as plain one-lane loops.
option(TIE_KERNELS_SIMD "Explicit SIMD (and the AVX2 / AVX-512 kernels) in the batched kernels" ON)

if(TIE_KERNELS_SIMD AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(_tie_isas avx512 avx2 baseline)
else()
  set(_tie_isas baseline)
endif()
set(TIE_KERNELS_ISAS ${_tie_isas} CACHE INTERNAL "The vector ISAs the kernels are compiled for")

# tie_isa_sources(<target> SOURCES <source>... [LINK <library>...]): compiles the sources once per
# ISA of TIE_KERNELS_ISAS (OBJECT libraries <target>_<isa>, with TIE_KERNELS_ISA set for
# src/isa_begin.hpp, the include directories of <target> and the usage requirements of the LINK
# libraries) and adds the objects to <target>, which gets TIE_KERNELS_CARRY_<ISA>=1 for each. The
# sources choose their ISA with a target pragma, not with -m flags (src/isa_begin.hpp says why).
# Also used by bench/support (the FMA peak kernel, per ISA like the kernels).
function(tie_isa_sources target)
  cmake_parse_arguments(PARSE_ARGV 1 _arg "" "" "SOURCES;LINK")
  set(_id_baseline 1)
  set(_id_avx2 2)
  set(_id_avx512 3)
  if(TIE_KERNELS_SIMD)
    set(_simd 1)
  else()
    set(_simd 0)
  endif()
  foreach(_isa IN LISTS TIE_KERNELS_ISAS)
    set(_obj ${target}_${_isa})
    add_library(${_obj} OBJECT ${_arg_SOURCES})
    target_link_libraries(${_obj} PRIVATE ${_arg_LINK})
    target_include_directories(${_obj} PRIVATE $<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>)
    target_compile_definitions(${_obj} PRIVATE TIE_KERNELS_ISA=${_id_${_isa}} TIE_KERNELS_SIMD=${_simd})
    # Each source is a translation unit of its own (a unity batch would put two ISA regions, or
    # their anonymous namespaces, into one).
    set_target_properties(${_obj} PROPERTIES UNITY_BUILD OFF)
    target_sources(${target} PRIVATE $<TARGET_OBJECTS:${_obj}>)
    string(TOUPPER ${_isa} _ISA)
    target_compile_definitions(${target} PRIVATE TIE_KERNELS_CARRY_${_ISA}=1)
  endforeach()
endfunction()

tie_add_library(kernels
  src/packed_library.cpp
  src/batch.cpp
  src/dispatch.cpp              # which compiled kernel runs: the ISA and the dimension
  src/exact_fallback.cpp
  src/exact_math.cpp
  src/membership.cpp
  src/batched_inclusion.cpp
  src/batched_sampler.cpp
  src/sampler_tables.cpp
)
target_link_libraries(tie_kernels PUBLIC tie::engine TBB::tbb)
# The hot loops, compiled once per ISA: each opens its ISA region (src/isa_begin.hpp) after
# src/isa_prelude.hpp, and every header it includes after that belongs to the region
# (tools/ci/isa_check.py checks the sources and the binaries).
tie_isa_sources(tie_kernels LINK tie::engine SOURCES
  src/isa_table.cpp             # the ISA's table of entry points
  src/simd_membership.cpp
  src/simd_inclusion.cpp
  src/simd_sampler.cpp          # Alg. 1: the entry point, group by group
  src/simd_sampler_lanes.cpp    # Alg. 1: group driver for the fixed dimensions
  src/simd_sampler_dynamic.cpp  # Alg. 1: group driver for any n <= 64
  src/simd_sampler_slot.cpp     # Alg. 1: per-sample set-up
  src/simd_sampler_sequential.cpp  # Alg. 1 with fused proposals, the uniform sampler
  src/simd_math.cpp             # the prefilter's approximations, for the accuracy test
)
# Bit-identical Alg. 1 draws need -ffp-contract=off, which tie::engine's PUBLIC options give every
# source here (exact_math.cpp reproduces the engine's rounding through Eigen itself).
message(STATUS "tie_kernels: ISAs ${TIE_KERNELS_ISAS} (SIMD=${TIE_KERNELS_SIMD})")
