#pragma once
// Alg. 1 as a sampling part: once a solution of cost T exists, samples of the time-informed set
// from the batched kernels (the paper's sampler or the exactly uniform one, with member or fused
// proposals: sampler_options.hpp), which give exactly the engine's scalar TimeInformedSampler /
// UniformTimeInformedSampler samples, in parallel over the batch in the caller's oneTBB arena.
// Before the first solution: UniformSampling's samples. Counters: "sampler_calls" (samples
// drawn from Alg. 1) and "fallbacks" (of those, uniform samples of the bounds after n_s failed
// attempts).
#include <memory>

#include "tie/engine/sampler_options.hpp"
#include "tie/planners/kernel_library.hpp"
#include "tie/planners/sampling.hpp"

namespace tie {

class TimeInformedSampling final : public Sampling {
 public:
  TimeInformedSampling(const Problem& problem, std::shared_ptr<const KernelLibrary> library,
                       const SamplerOptions& options);
  ~TimeInformedSampling() override;

  void sampleBatch(double best_cost, std::uint64_t seed, std::uint64_t first_index,
                   StateBatch samples) override;
  void addCounters(StrategyCounters& counters) const override;
  std::uint64_t calls() const { return calls_; }
  std::uint64_t fallbacks() const { return fallbacks_; }

 private:
  struct Kernels;  // the batched sampler and its draw-ahead cache
  UniformSampling uniform_;
  std::shared_ptr<const KernelLibrary> library_;
  std::unique_ptr<Kernels> kernels_;
  std::uint64_t calls_ = 0, fallbacks_ = 0;
};

}  // namespace tie
