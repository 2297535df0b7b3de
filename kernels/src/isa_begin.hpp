#pragma once
// Opens the vector-ISA region of a kernel source that is compiled once per ISA (tie_isa_sources in
// kernels/CMakeLists.txt defines TIE_KERNELS_ISA: 1 baseline, 2 avx2, 3 avx512). Everything
// declared between this header and isa_end.hpp is compiled for that ISA, by a target pragma rather
// than command-line flags, and lives in the namespace named after it, TIE_ISA_NS
// (tie::kernels::detail::avx2, ...).
//
// Why this makes one binary safe on every CPU: the linker keeps one copy of every inline function
// and template instantiation, chosen from any translation unit that emitted one. Everything this
// region defines has a name of its own per ISA, so no baseline caller can be handed its AVX copy.
// Everything it uses from elsewhere (the standard library, our public headers: isa_prelude.hpp,
// included before the region opens) was declared without the target, and GCC and Clang compile a
// function, or a template's instantiation, for the target of its declaration, not of its caller:
// those copies are baseline code even when this region instantiates them (inlined into the
// region, they take its ISA there, which is private to the region's function). Compiling the
// same sources with -mavx2 instead would give the standard library's instantiations AVX code too,
// under names every other translation unit shares. tools/ci/isa_check.py checks the result: no
// function outside an avx2 / avx512 namespace holds a VEX or EVEX instruction.
#ifndef TIE_KERNELS_ISA
#error "isa_begin.hpp: build this source through tie_isa_sources (kernels/CMakeLists.txt)"
#endif
#ifdef TIE_ISA_NS
#error "isa_begin.hpp: the ISA region is open already"
#endif

// TIE_HAVE_*: the instructions the region may use (our macros, not __AVX2__ & co.: Clang does not
// define those for a target pragma).
#if TIE_KERNELS_ISA == 3
#define TIE_ISA_NS avx512
#define TIE_ISA_NAME "avx512"
#define TIE_HAVE_AVX512 1
#define TIE_HAVE_AVX2 1
#define TIE_HAVE_FMA 1
#if defined(__clang__)
#pragma clang attribute push(                                                          \
    __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl,avx2,fma,bmi,popcnt"))), \
    apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512bw,avx512vl,avx2,fma,bmi,popcnt")
#endif
#elif TIE_KERNELS_ISA == 2
#define TIE_ISA_NS avx2
#define TIE_ISA_NAME "avx2"
#define TIE_HAVE_AVX2 1
#define TIE_HAVE_FMA 1
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma,bmi,popcnt"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,fma,bmi,popcnt")
#endif
#elif TIE_KERNELS_ISA == 1
#define TIE_ISA_NS baseline
#define TIE_ISA_NAME "baseline"
#else
#error "isa_begin.hpp: TIE_KERNELS_ISA must be 1 (baseline), 2 (avx2) or 3 (avx512)"
#endif
// SSE2 is part of x86-64 itself; TIE_KERNELS_SIMD=0 asks for plain one-lane loops.
#if TIE_KERNELS_SIMD && defined(__x86_64__)
#define TIE_HAVE_SSE2 1
#endif
