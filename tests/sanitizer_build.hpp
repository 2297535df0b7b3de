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

namespace tie_test {
#if defined(TIE_TEST_ASAN)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
}  // namespace tie_test
