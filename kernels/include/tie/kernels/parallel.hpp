#pragma once
// Thread-count control shared by the batched kernels. Every parallel variant runs a oneTBB
// parallel_for over blocks of kBlock items (simple_partitioner, grain = one block) inside `arena`
// when one is given (e.g. a tbb::task_arena(1) or (2) built once by a benchmark), else in the
// caller's arena. A batch of at most 2 kBlock items (a planner round) is cut into 4 blocks of a
// multiple of 8 instead, so that both cores share it; one of at most 8 items runs on the calling
// thread without the scheduler (B = 1 planning calls this every round). Each item's result is a
// pure function of its inputs (samples use their own counter-based stream), so the output is
// bit-identical for any thread count, block size and batch size.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <cstddef>

namespace tie::kernels {

inline constexpr std::size_t kBlock = 64;

// Calls body(begin, end) for every block [begin, end) of [0, count), in parallel.
template <class Body>
void forEachBlock(std::size_t count, tbb::task_arena* arena, const Body& body) {
  if (count <= 8) {
    if (count > 0) body(std::size_t{0}, count);
    return;
  }
  const std::size_t size = count > 2 * kBlock ? kBlock : ((count + 3) / 4 + 7) / 8 * 8;
  const std::size_t blocks = (count + size - 1) / size;
  auto run = [&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, blocks, 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t b = r.begin(); b != r.end(); ++b) {
            const std::size_t begin = b * size;
            const std::size_t end = begin + size < count ? begin + size : count;
            body(begin, end);
          }
        },
        tbb::simple_partitioner());
  };
  if (arena) {
    arena->execute(run);
  } else {
    run();
  }
}

}  // namespace tie::kernels
