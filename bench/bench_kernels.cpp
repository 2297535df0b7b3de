// Batched kernels against the scalar reference, per shipped problem (docs/performance.md):
//   BM_Inclusion/{scalar,batched,parallel}/<p>  vertices decided per second (Alg. 2)
//   BM_Sample/{scalar,batched,parallel}/<p>     samples returned per second (Alg. 1),
//   fallback_ratio BM_Membership/<p>                           point-ellipsoid tests per second,
//   flops BM_PeakFma                                  attainable FP64 FMA rate, flops
// scalar = the engine (VertexInclusion / TimeInformedSampler), batched = the SIMD kernel on the
// calling thread, parallel = the same kernel in a 2-thread tbb::task_arena.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <span>
#include <string>

#include "tie/bench/peak.hpp"
#include "tie/bench/workload.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/time_informed_sampler.hpp"
#include "tie/engine/vertex_inclusion.hpp"
#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/batched_sampler.hpp"
#include "tie/kernels/membership.hpp"

namespace {

// Typical best cost c_p per problem (docs/performance.md, "Workload"): toy2d from the issue's
// OMPL figure with the obstacle; the others twice the library lower bound (the start enters
// backward(k) at k delta = 2.9 s eightd, 1.8 s moonlander and quadrotor). Benchmarks use
// T = 1.2 c_p.
double typicalBestCost(const std::string& name) {
  if (name == "toy2d") return 18.0;
  if (name == "eightd") return 5.8;
  return 3.6;  // moonlander, quadrotor
}

constexpr std::size_t kVertices = 16384;
constexpr std::size_t kSamples = 4096;
constexpr std::size_t kPoints = 1024;

struct Setup {
  tie::Problem problem;
  tie::ReachLibrary library;
  std::unique_ptr<tie::kernels::PackedLibrary> packed;
  double T = 0.0;
  tie::bench::VertexWorkload vertices;
  double inside = 0.0;
  std::vector<tie::kernels::EllipsoidRef> ellipsoids;

  tie::kernels::StatesView states() const {
    return {vertices.states, library.dimension(), vertices.size()};
  }
  tie::kernels::StatesView points() const {  // the first kPoints vertices
    const int n = library.dimension();
    return {std::span(vertices.states).first(kPoints * n), n, kPoints};
  }
};

const Setup& setup(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Setup>> cache;
  auto& slot = cache[name];
  if (!slot) {
    auto s = std::make_unique<Setup>();
    s->problem = tie::loadProblem(std::string(TIE_SOURCE_DIR) + "/problems/" + name + ".yaml");
    s->library = tie::ReachLibrary::build(s->problem);
    s->packed = std::make_unique<tie::kernels::PackedLibrary>(s->library);
    s->T = 1.2 * typicalBestCost(name);
    s->vertices =
        tie::bench::makeVertexWorkload(s->library, s->problem.state_bounds, s->T, kVertices, 1);
    std::vector<std::uint8_t> keep(kVertices);
    tie::kernels::BatchedInclusion(*s->packed)
        .include(s->states(), s->vertices.cost_to_come, s->T, keep);
    for (auto k : keep) s->inside += k;
    s->inside /= double(kVertices);
    // Membership: the first kPoints vertices against every member of 32 backward sets spread
    // over the tested horizons.
    const int last =
        std::min(s->library.lastIndex(), static_cast<int>(std::ceil(s->T / s->library.delta())));
    for (int i = 0; i < 32; ++i) {
      for (int m = 0; m < s->packed->members(); ++m)
        s->ellipsoids.push_back({false, i * last / 31, m});
    }
    slot = std::move(s);
  }
  return *slot;
}

tbb::task_arena& arena2() {
  static tbb::task_arena arena(2);
  return arena;
}

void inclusionScalar(benchmark::State& state, std::string name) {
  const Setup& s = setup(name);
  const tie::VertexInclusion oracle(s.library);
  const int n = s.library.dimension();
  std::vector<Eigen::VectorXd> states(kVertices);
  for (std::size_t i = 0; i < kVertices; ++i)
    states[i] = Eigen::Map<const Eigen::VectorXd>(&s.vertices.states[i * n], n);
  for (auto _ : state) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < kVertices; ++i)
      kept += oracle.include(states[i], s.vertices.cost_to_come[i], s.T);
    benchmark::DoNotOptimize(kept);
  }
  state.SetItemsProcessed(state.iterations() * kVertices);
  state.counters["inside"] = s.inside;
  state.counters["T"] = s.T;
}

void inclusionBatched(benchmark::State& state, std::string name, bool parallel) {
  const Setup& s = setup(name);
  const tie::kernels::BatchedInclusion kernel(*s.packed);
  const tie::kernels::StatesView states = s.states();
  std::vector<std::uint8_t> keep(kVertices);
  for (auto _ : state) {
    if (parallel) {
      kernel.includeParallel(states, s.vertices.cost_to_come, s.T, keep, &arena2());
    } else {
      kernel.include(states, s.vertices.cost_to_come, s.T, keep);
    }
    benchmark::DoNotOptimize(keep.data());
  }
  state.SetItemsProcessed(state.iterations() * kVertices);
  state.counters["inside"] = s.inside;
  state.counters["T"] = s.T;
}

void sampleScalar(benchmark::State& state, std::string name) {
  const Setup& s = setup(name);
  tie::TimeInformedSampler sampler(s.library, s.problem.state_bounds, s.problem.tie.n_s);
  std::uint64_t index = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      auto sample = sampler.sample(s.T, 42, index++);
      benchmark::DoNotOptimize(sample.x.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * kSamples);
  state.counters["fallback_ratio"] = sampler.fallbackRatio();
}

void sampleBatched(benchmark::State& state, std::string name, bool parallel) {
  const Setup& s = setup(name);
  const tie::kernels::BatchedSampler sampler(*s.packed, s.problem.state_bounds, s.problem.tie.n_s);
  const int n = s.library.dimension();
  std::vector<double> x(kSamples * n), t(kSamples);
  std::vector<std::uint8_t> fb(kSamples);
  std::vector<std::int32_t> att(kSamples);
  const tie::kernels::SampleOutputView view(x, n, t, fb, att);
  std::uint64_t index = 0, fallbacks = 0;
  for (auto _ : state) {
    fallbacks += parallel ? sampler.sampleParallel(s.T, 42, index, view, &arena2())
                          : sampler.sample(s.T, 42, index, view);
    index += kSamples;
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * kSamples);
  state.counters["fallback_ratio"] = index ? double(fallbacks) / double(index) : 0.0;
}

void membership(benchmark::State& state, std::string name) {
  const Setup& s = setup(name);
  const tie::kernels::MembershipKernel kernel(*s.packed);
  const tie::kernels::StatesView points = s.points();
  std::vector<std::uint8_t> out(s.ellipsoids.size() * kPoints);
  for (auto _ : state) {
    kernel.contains(points, s.ellipsoids, out);
    benchmark::DoNotOptimize(out.data());
  }
  const double tests = double(state.iterations()) * kPoints * double(s.ellipsoids.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(tests));
  state.counters["flops"] = benchmark::Counter(
      tests * tie::kernels::MembershipKernel::flopsPerTest(s.library.dimension()),
      benchmark::Counter::kIsRate);
}

void peakFma(benchmark::State& state) {
  double sink = 0.0, flops = 0.0;
  for (auto _ : state) {
    flops += tie::bench::peakFma(1 << 20, &sink);
    benchmark::DoNotOptimize(sink);
  }
  state.counters["flops"] = benchmark::Counter(flops, benchmark::Counter::kIsRate);
  state.counters["simd_width"] = tie::bench::simdWidth();
}

const bool registered = [] {
  for (const std::string p : {"toy2d", "eightd", "moonlander", "quadrotor"}) {
    benchmark::RegisterBenchmark(("BM_Inclusion/scalar/" + p).c_str(), inclusionScalar, p)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Inclusion/batched/" + p).c_str(), inclusionBatched, p, false)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Inclusion/parallel/" + p).c_str(), inclusionBatched, p, true)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Sample/scalar/" + p).c_str(), sampleScalar, p)->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Sample/batched/" + p).c_str(), sampleBatched, p, false)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Sample/parallel/" + p).c_str(), sampleBatched, p, true)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Membership/" + p).c_str(), membership, p)->UseRealTime();
  }
  benchmark::RegisterBenchmark("BM_PeakFma", peakFma)->UseRealTime();
  return true;
}();

}  // namespace
