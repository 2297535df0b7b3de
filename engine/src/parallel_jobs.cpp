#include "tie/engine/parallel_jobs.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>

#include "tie/engine/instrumented_threads.hpp"

namespace tie {

int arenaThreads() {
  return tbb::this_task_arena::max_concurrency();
}

void parallelJobs(std::size_t jobs, std::size_t grain, JobRef job) {
  const int threads = arenaThreads();
  if (threads <= 1 || jobs <= 1) {
    for (std::size_t i = 0; i < jobs; ++i) job(i);
  } else if constexpr (kInstrumentedThreads) {
    runOnInstrumentedThreads(jobs, threads, job);
  } else {
    // One task per `grain` jobs exactly (simple_partitioner): blocks of the kernels are sized by
    // their caller for both cores, and the partitioner must not merge them.
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, jobs, std::max<std::size_t>(1, grain)),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t i = r.begin(); i != r.end(); ++i) job(i);
        },
        tbb::simple_partitioner());
  }
}

}  // namespace tie
