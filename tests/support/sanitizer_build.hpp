#pragma once
// Which sanitizer this test binary is built with (CI's jobs, tools/ci/sanitizers.sh). GCC defines
// __SANITIZE_ADDRESS__; clang answers __has_feature. ThreadSanitizer is detected where the
// engine needs it (TIE_THREAD_SANITIZER, instrumented_threads.hpp). In such a build the allocator
// belongs to the sanitizer's runtime: tests that replace malloc or measure the heap account for
// it.
#include "tie/engine/instrumented_threads.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TIE_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TIE_TEST_ASAN 1
#endif
#endif
#if defined(TIE_TEST_ASAN) || defined(TIE_THREAD_SANITIZER)
#define TIE_SANITIZED_ALLOCATOR 1
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace tie_test {
#if defined(TIE_TEST_ASAN)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#if defined(TIE_SANITIZED_ALLOCATOR)  // ASan or TSan: any sanitizer build
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

// The sample or vertex count of a long oracle loop (kernels against the scalar reference): the
// full count in a plain build, a quarter of it under a sanitizer. An instrumented build is there
// to check every memory access, every operation's definedness and every shared write of the
// code that runs, and every path of these loops (each lane count, fallback, tail) runs within
// the first few hundred samples; the full counts give the comparisons their reach into rare
// cases (a tight T's fallbacks), which needs the speed of the Release job, where they run.
// (At ASan's -O1 these loops are 20x slower than in Release: CI's time budget.)
inline std::size_t oracleCount(std::size_t full) {
  return kSanitized ? std::max<std::size_t>(full / 4, 1) : full;
}

// A planner test's iteration budget: `full` in a plain build, `sanitized` (each chosen where the
// test's plans still solve, seen in a Release build with this constant forced) under a
// sanitizer. What an instrumented build checks, every access and every shared write, is done by
// the first rounds of each kind (goal connection, refinement, pruning, both thread counts); the
// longer budgets reach deeper trees and rarer improvements, which is the Release job's part.
inline std::uint64_t planBudget(std::uint64_t full, std::uint64_t sanitized) {
  return kSanitized ? sanitized : full;
}
}  // namespace tie_test
