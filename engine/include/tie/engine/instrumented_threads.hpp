#pragma once
// Parallel regions that ThreadSanitizer can see.
//
// Debian's oneTBB is not instrumented: TSan sees its worker threads (pthread_create is
// intercepted) but not the synchronisation inside its scheduler, so the hand-off of a task to a
// thread that steals it, and every write our tasks make before the join, look like races. In a
// build compiled with -fsanitize=thread (GCC defines __SANITIZE_THREAD__, clang has
// __has_feature(thread_sanitizer)) the project's parallel regions therefore run on this pool of
// std::threads instead, synchronised by a mutex and condition variables that TSan understands
// completely; oneTBB then only bounds the thread count (task_arena). This happens in any TSan
// build of the project, not only CI's, and a normal build never uses the pool.
//
// The pool's threads persist (so thread-local data, e.g. oneTBB's enumerable_thread_specific,
// sees a fixed set of threads) and each region's jobs are handed out in order by one counter:
// results that are pure per job do not depend on which thread ran which job.
#include <cstddef>

#if defined(__SANITIZE_THREAD__)
#define TIE_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TIE_THREAD_SANITIZER 1
#endif
#endif

namespace tie {

#if defined(TIE_THREAD_SANITIZER)
inline constexpr bool kInstrumentedThreads = true;
#else
inline constexpr bool kInstrumentedThreads = false;
#endif

// Calls job(i) for every i in [0, jobs) on at most `threads` threads (the caller's included) and
// returns when all are done; the first exception a job throws is rethrown here. Regions nest: a
// job that starts a region runs that region's jobs on the calling thread.
void runOnInstrumentedThreads(std::size_t jobs, int threads, void (*job)(void*, std::size_t),
                              void* context);

template <class Job>
void runOnInstrumentedThreads(std::size_t jobs, int threads, const Job& job) {
  runOnInstrumentedThreads(
      jobs, threads, [](void* context, std::size_t i) { (*static_cast<const Job*>(context))(i); },
      const_cast<void*>(static_cast<const void*>(&job)));
}

}  // namespace tie
