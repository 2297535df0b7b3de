#pragma once
// Which sanitizer this test binary is built with (CI's jobs, tools/ci/sanitizers.sh). GCC defines
// __SANITIZE_ADDRESS__ / __SANITIZE_THREAD__; clang answers __has_feature. In such a build the
// allocator belongs to the sanitizer's runtime: tests that replace malloc or measure the heap
// account for it.
#if defined(__SANITIZE_ADDRESS__)
#define TIE_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TIE_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_THREAD__)
#define TIE_TEST_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TIE_TEST_TSAN 1
#endif
#endif
#if defined(TIE_TEST_ASAN) || defined(TIE_TEST_TSAN)
#define TIE_SANITIZED_ALLOCATOR 1
#endif

namespace tie_test {
#if defined(TIE_TEST_ASAN)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
}  // namespace tie_test
