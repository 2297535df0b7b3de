#pragma once
// Everything a kernel source compiled once per vector ISA uses from outside its ISA region: the
// standard library, the intrinsics, our public headers and the baseline side's declarations. A
// source includes this first and then opens the region (isa_begin.hpp); headers of the region
// include nothing else (tools/ci/isa_check.py checks it). Included before the region opens, all of
// it keeps the baseline ISA: the inline functions and templates here are shared with the other
// translation units, so their one linked copy must run on every CPU.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <span>
#include <type_traits>
#include <vector>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "engine_arithmetic.hpp"
#include "fixed_dimensions.hpp"
#include "kernel_table.hpp"
#include "sampler_params.hpp"
#include "sampler_proposals.hpp"
#include "tie/kernels/aligned.hpp"
#include "tie/kernels/batch.hpp"
#include "tie/kernels/ellipsoid_ref.hpp"
#include "tie/kernels/packed_library.hpp"
