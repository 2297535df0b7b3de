#pragma once
// The one way tie runs independent jobs in parallel: the library build (engine), the batched
// kernels' blocks (kernels) and a planner round's extensions (planners) all call parallelJobs, so
// that the thread count is whatever oneTBB arena the caller runs in (a tbb::task_arena of one
// thread runs everything on the calling thread, in order) and a ThreadSanitizer build sees every
// region on tie's instrumented threads (instrumented_threads.hpp). The jobs' results must not
// depend on which thread runs them, so no output depends on the thread count.
//
// The implementation is compiled once (engine/src/parallel_jobs.cpp), so this header needs no
// oneTBB: a job is passed by reference through a plain function pointer, not a std::function (no
// allocation per call).
#include <cstddef>
#include <type_traits>

namespace tie {

// A non-owning reference to a callable job(std::size_t).
class JobRef {
 public:
  template <class Job, class = std::enable_if_t<!std::is_same_v<std::decay_t<Job>, JobRef>>>
  JobRef(const Job& job)  // NOLINT(google-explicit-constructor): a reference, as in a call
      : object_(&job),
        call_([](const void* o, std::size_t i) { (*static_cast<const Job*>(o))(i); }) {}
  void operator()(std::size_t i) const { call_(object_, i); }

 private:
  const void* object_;
  void (*call_)(const void*, std::size_t);
};

// Calls job(i) for every i in [0, jobs), in parallel within the caller's arena, `grain` jobs per
// task (at least 1); serially, in order, when the arena has one thread or there is one job.
void parallelJobs(std::size_t jobs, std::size_t grain, JobRef job);

// The number of threads of the caller's arena.
int arenaThreads();

// a() and b() at once within the caller's arena (one after the other with one thread).
template <class A, class B>
void parallelInvoke(const A& a, const B& b) {
  parallelJobs(2, 1, [&](std::size_t i) { i == 0 ? a() : b(); });
}

}  // namespace tie
