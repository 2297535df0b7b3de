#include "tie/kernels/batched_sampler.hpp"

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string>

#include "batch_checks.hpp"
#include "kernel_table.hpp"
#include "sampler_tables.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/sampler_options.hpp"

namespace tie::kernels {

namespace {
// Entries of the paper sampler's doomed-pair cache (detail::DoomedCache): 8 bytes each, 128 KiB,
// whatever the library's size; a T meets about 2 T / delta pairs.
constexpr std::size_t kDoomedEntries = std::size_t(1) << 14;
}  // namespace

struct BatchedSampler::Impl {
  SamplerOptions options;
  AlignedVector<double> lower, upper;
  std::unique_ptr<std::atomic<std::uint64_t>[]> doomed;
  // paper + fused and uniform: the engine's proposals and the table of the last T asked for.
  std::unique_ptr<ProposalCache> cache;
  detail::ProposalSource source{};
  mutable std::mutex mutex;
  mutable std::shared_ptr<const detail::ProposalTable> table;

  detail::SamplerMode mode() const {
    if (options.sampler == SamplerKind::uniform) return detail::SamplerMode::uniform;
    return options.proposal == ProposalKind::fused ? detail::SamplerMode::paper_fused
                                                   : detail::SamplerMode::paper_member;
  }  // (options.proposal is resolved: never ProposalKind::automatic)

  // Samples [0, out.count()) on the calling thread or in parallel over blocks.
  std::size_t run(const PackedLibrary& lib, double T, std::uint64_t seed, std::uint64_t first,
                  const SampleOutputView& out, tbb::task_arena* arena, bool parallel) const {
    detail::checkDimension("BatchedSampler", out.x(), lib);
    detail::SamplerParams p{&lib, lower.data(), upper.data(), options.n_s, {}};
    p.mode = mode();
    p.max_candidates = options.max_candidates;
    std::shared_ptr<const detail::ProposalTable> tab;
    if (p.mode == detail::SamplerMode::paper_member) {
      p.doomed = {doomed.get(), kDoomedEntries - 1};
    } else {
      tab = tableOf(T, parallel ? arena : nullptr, parallel);
      p.table = tab.get();
      p.source = &source;
    }
    // Alg. 1 (either proposal) through the group drivers, the uniform sampler sample by sample.
    const detail::KernelTable& kernels = detail::activeKernels();
    detail::SamplerRange* const kernel =
        p.mode == detail::SamplerMode::uniform ? kernels.sequential : kernels.sampler;
    const auto range = [&](std::size_t begin, std::size_t end) {
      return kernel(p, T, seed, first, begin, end, out);
    };
    if (!parallel) return range(0, out.count());
    std::atomic<std::size_t> fallbacks{0};
    forEachBlock(out.count(), arena, [&](std::size_t begin, std::size_t end) {
      fallbacks.fetch_add(range(begin, end), std::memory_order_relaxed);
    });
    return fallbacks.load();
  }

  // The table of cost T, built if T is not the last one's (its fused proposals in `arena` for a
  // parallel call). One lock per call, none per sample: the sampling phase reads the table it is
  // given.
  std::shared_ptr<const detail::ProposalTable> tableOf(double T, tbb::task_arena* arena,
                                                       bool parallel) const {
    const std::lock_guard lock(mutex);
    if (!table || table->T != T) {
      if (mode() == detail::SamplerMode::uniform) {
        table = detail::buildUniformTable(source, T);
      } else {
        inArena(arena, [&] { table = detail::buildPaperTable(source, T, parallel); });
      }
    }
    return table;
  }
};

BatchedSampler::BatchedSampler(const PackedLibrary& library, const Box& state_bounds, int n_s)
    : BatchedSampler(library, state_bounds,
                     SamplerOptions{SamplerKind::paper, ProposalKind::member, n_s,
                                    SamplerOptions{}.max_candidates}) {}

BatchedSampler::BatchedSampler(const PackedLibrary& library, const Box& state_bounds,
                               const SamplerOptions& options)
    : lib_(&library), impl_(std::make_unique<Impl>()) {
  const int n = library.dimension();
  if (state_bounds.lower.size() != n || state_bounds.upper.size() != n) {
    throw std::invalid_argument("BatchedSampler: state bounds of dimension " +
                                std::to_string(state_bounds.lower.size()) + " for a library of " +
                                "dimension " + std::to_string(n));
  }
  if (options.n_s < 0) {
    throw std::invalid_argument("BatchedSampler: n_s " + std::to_string(options.n_s) +
                                " (expected >= 0)");
  }
  if (options.max_candidates < 0) {
    throw std::invalid_argument("BatchedSampler: max_candidates " +
                                std::to_string(options.max_candidates) + " (expected >= 0)");
  }
  Impl& m = *impl_;
  m.options = options;
  m.options.proposal = options.resolvedProposal();
  // Padded to the kernels' row count; padding lanes never fail a bounds test.
  m.lower.assign(library.paddedDimension(), -1e300);
  m.upper.assign(library.paddedDimension(), 1e300);
  for (int i = 0; i < n; ++i)
    m.lower[i] = state_bounds.lower[i], m.upper[i] = state_bounds.upper[i];
  if (m.mode() == detail::SamplerMode::paper_member) {
    m.doomed = std::make_unique<std::atomic<std::uint64_t>[]>(kDoomedEntries);
    for (std::size_t i = 0; i < kDoomedEntries; ++i)
      m.doomed[i].store(0, std::memory_order_relaxed);
  } else {
    m.cache = std::make_unique<ProposalCache>(library.library(), state_bounds, m.options.proposal);
    m.source = {m.cache.get(), lib_};
  }
}

BatchedSampler::~BatchedSampler() = default;
BatchedSampler::BatchedSampler(BatchedSampler&&) noexcept = default;
BatchedSampler& BatchedSampler::operator=(BatchedSampler&&) noexcept = default;

const SamplerOptions& BatchedSampler::options() const {
  return impl_->options;
}

int BatchedSampler::attemptsPerSample() const {
  return impl_->options.n_s;
}

std::size_t BatchedSampler::sample(double T, std::uint64_t seed, std::uint64_t first_index,
                                   const SampleOutputView& out) const {
  return impl_->run(*lib_, T, seed, first_index, out, nullptr, false);
}

std::size_t BatchedSampler::sampleParallel(double T, std::uint64_t seed, std::uint64_t first_index,
                                           const SampleOutputView& out,
                                           tbb::task_arena* arena) const {
  return impl_->run(*lib_, T, seed, first_index, out, arena, true);
}

}  // namespace tie::kernels
