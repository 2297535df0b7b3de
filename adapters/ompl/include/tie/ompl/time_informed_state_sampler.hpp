#pragma once
// Time-informed sampling as an OMPL state sampler, so that OMPL's own planners (control::SST
// above all) explore only the time-informed set:
//
//   space->setStateSamplerAllocator(tie::ompl_adapter::timeInformedSamplerAllocator(
//       library, bounds, n_s, [&] { return best_cost; }, seed));
//
// Before a solution (the cost getter returns +infinity) samples are uniform over the state
// bounds; afterwards every sample is drawn for the current best cost T by the sampler that a
// tie::SamplerOptions names (sampler_options.hpp; an int n_s means the paper's Alg. 1 with the
// member proposal): Alg. 1 draws a time t ~ U[0, T] and a point of F(t) ∩ B(T - t), or, after n_s
// failed attempts, a uniform fallback; the uniform sampler a point uniform over the support of
// Alg. 1.
// The first n coordinates of an OMPL state are the model's; further coordinates (for instance the
// time coordinate of tie::ompl_adapter::makeSimpleSetup's space) are set to 0.
// Sample number i of a sampler comes from the counter-based stream (seed, i) (the engine's
// TimeInformedSampler / UniformTimeInformedSampler), so a run is reproducible for a fixed seed.
#include <ompl/base/StateSampler.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/sampler_options.hpp"
#include "tie/engine/time_informed_sampler.hpp"

namespace tie::ompl_adapter {

// Totals over every sampler an allocator made (OMPL planners allocate their own samplers).
struct SamplerCounters {
  std::atomic<std::uint64_t> calls{0};      // informed samples (after the first solution)
  std::atomic<std::uint64_t> fallbacks{0};  // of which uniform fallbacks
  std::atomic<std::uint64_t> uniform{0};    // uniform samples before the first solution
  double fallbackRatio() const {
    const auto c = calls.load();
    return c ? double(fallbacks.load()) / double(c) : 0.0;
  }
};

class TimeInformedStateSampler : public ompl::base::StateSampler {
 public:
  using CostGetter = std::function<double()>;  // current best cost; +infinity before a solution

  TimeInformedStateSampler(const ompl::base::StateSpace* space,
                           std::shared_ptr<const ReachLibrary> library, Box state_bounds,
                           const SamplerOptions& options, CostGetter best_cost, std::uint64_t seed,
                           std::shared_ptr<SamplerCounters> counters = nullptr);
  TimeInformedStateSampler(const ompl::base::StateSpace* space,
                           std::shared_ptr<const ReachLibrary> library, Box state_bounds, int n_s,
                           CostGetter best_cost, std::uint64_t seed,
                           std::shared_ptr<SamplerCounters> counters = nullptr);

  void sampleUniform(ompl::base::State* state) override;
  // Near / Gaussian samples are a local refinement around `near`; they are not informed.
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                         double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean,
                      double stdDev) override;

  std::uint64_t calls() const { return sampler_->calls(); }
  std::uint64_t fallbacks() const { return sampler_->fallbacks(); }

 private:
  void write(const Eigen::VectorXd& x, ompl::base::State* state) const;

  std::shared_ptr<const ReachLibrary> library_;
  Box bounds_;
  std::unique_ptr<InformedSampler> sampler_;
  CostGetter best_cost_;
  std::uint64_t seed_, index_ = 0;
  std::shared_ptr<SamplerCounters> counters_;
  ompl::base::StateSamplerPtr fallback_;  // the space's default sampler, for near / Gaussian
};

// An allocator for StateSpace::setStateSamplerAllocator. The k-th sampler it makes uses seed
// seed + k, so that several samplers of one planner draw different streams.
ompl::base::StateSamplerAllocator timeInformedSamplerAllocator(
    std::shared_ptr<const ReachLibrary> library, Box state_bounds, const SamplerOptions& options,
    TimeInformedStateSampler::CostGetter best_cost, std::uint64_t seed,
    std::shared_ptr<SamplerCounters> counters = nullptr);
ompl::base::StateSamplerAllocator timeInformedSamplerAllocator(
    std::shared_ptr<const ReachLibrary> library, Box state_bounds, int n_s,
    TimeInformedStateSampler::CostGetter best_cost, std::uint64_t seed,
    std::shared_ptr<SamplerCounters> counters = nullptr);

}  // namespace tie::ompl_adapter
