#pragma once
// Thread-count control shared by the batched kernels and the planner. Every parallel variant runs
// a oneTBB parallel_for over blocks of kBlock items (simple_partitioner, grain = one block) inside
// `arena` when one is given (e.g. a tbb::task_arena(1) or (2) built once by a benchmark), else in
// the caller's arena; an arena of one thread runs the blocks on the calling thread without the
// scheduler. A batch of at most 2 kBlock items (a planner round) is cut into 4 blocks of a
// multiple of 8 instead, so that both cores share it; one of at most 8 items runs on the calling
// thread without the scheduler (B = 1 planning calls this every round). Each item's result is a
// pure function of its inputs (samples use their own counter-based stream), so the output is
// bit-identical for any thread count, block size and batch size.
//
// In a ThreadSanitizer build the regions run on tie's instrumented std::thread pool instead of
// oneTBB's scheduler (tie/engine/parallel_jobs.hpp), with the arena's thread count.
#include <tbb/task_arena.h>

#include <cstddef>

#include "tie/engine/parallel_jobs.hpp"

namespace tie::kernels {

inline constexpr std::size_t kBlock = 64;

// Runs `region` in `arena` (null: the caller's arena).
template <class Region>
void inArena(tbb::task_arena* arena, const Region& region) {
  if (arena) {
    arena->execute(region);
  } else {
    region();
  }
}

// The engine's parallelJobs and parallelInvoke (tie/engine/parallel_jobs.hpp): one implementation
// for the library build, the kernels and the planner.
using tie::parallelInvoke;
using tie::parallelJobs;

// Calls body(begin, end) for every block [begin, end) of [0, count), in parallel.
template <class Body>
void forEachBlock(std::size_t count, tbb::task_arena* arena, const Body& body) {
  if (count <= 8) {
    if (count > 0) body(std::size_t{0}, count);
    return;
  }
  const std::size_t size = count > 2 * kBlock ? kBlock : ((count + 3) / 4 + 7) / 8 * 8;
  const std::size_t blocks = (count + size - 1) / size;
  inArena(arena, [&] {
    parallelJobs(blocks, 1, [&](std::size_t b) {
      const std::size_t begin = b * size;
      const std::size_t end = begin + size < count ? begin + size : count;
      body(begin, end);
    });
  });
}

}  // namespace tie::kernels
