// Batched kernels against the scalar reference, per shipped problem (docs/performance.md):
//   BM_Inclusion/{scalar,batched,parallel}/<p>  vertices decided per second (Alg. 2)
//   BM_Sample/{scalar,batched,parallel}/<p>     samples returned per second (Alg. 1, the paper's
//                                               member proposal), fallback_ratio, acceptance
//   BM_Sample/{paper-member,paper-fused,uniform}[/scalar|/parallel]/<p>   the same per sampler
//   (quadrotor-T6: quadrotor at T = 6, eightd-T12: eightd at T = 12);
//   BM_SampleTable/<variant>/<p>: a new T's table
//   BM_SampleDim/<variant>/{fixed,dynamic}/<p>  the kernel with the compile-time dimension, and
//   with the dynamic-dimension path (eightd-T12; chain8/10/12: double integrators of n = 8, 10, 12)
//   BM_Membership/<p>                           point-ellipsoid tests per second, flops
//   BM_PeakFma                                  attainable FP64 FMA rate, flops
// scalar = the engine (VertexInclusion / TimeInformedSampler), batched = the SIMD kernel on the
// calling thread, parallel = the same kernel in a 2-thread tbb::task_arena.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <span>
#include <string>

#include "../kernels/src/fixed_dimensions.hpp"  // detail::useFixedDimensions, for BM_SampleDim
#include "tie/bench/chain_problem.hpp"
#include "tie/bench/peak.hpp"
#include "tie/bench/workload.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/sampler_options.hpp"
#include "tie/engine/time_informed_sampler.hpp"
#include "tie/engine/uniform_time_informed_sampler.hpp"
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
  int n_s = tie::TieParams{}.n_s;  // Alg. 1 attempts: the problem file's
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
    // chainN: N / 2 double integrators built in code, typical cost twice the lower bound.
    const bool chain = name.starts_with("chain");
    if (chain) {
      s->problem = tie::bench::chainOfIntegrators(std::stoi(name.substr(5)));
      s->library = tie::ReachLibrary::build(s->problem, tie::bench::chainReachOptions());
    } else {
      const tie::ProblemFile f =
          tie::loadProblemFile(std::string(TIE_SOURCE_DIR) + "/problems/" + name + ".yaml");
      s->problem = f.problem;
      s->n_s = f.config.tie.n_s;
      s->library =
          tie::ReachLibrary::build(s->problem, tie::ReachOptions::fromParams(f.config.tie));
    }
    s->packed = std::make_unique<tie::kernels::PackedLibrary>(s->library);
    s->T = 1.2 * (chain ? 2.0 * s->library.lowerBound(s->problem.start) : typicalBestCost(name));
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

// The sampler of a BM_Sample/<variant>/... name: paper-member (the problem's n_s), paper-fused
// (the same n_s), uniform (fused proposals, the default guard).
tie::SamplerOptions samplerOptions(const std::string& variant, const Setup& s) {
  tie::SamplerOptions o;
  o.n_s = s.n_s;
  o.sampler = variant == "uniform" ? tie::SamplerKind::uniform : tie::SamplerKind::paper;
  o.proposal = variant == "paper-member" ? tie::ProposalKind::member : tie::ProposalKind::fused;
  return o;
}

// Counters of a sampler benchmark: the fallback ratio, and the acceptance (samples that are not
// fallbacks per candidate drawn from a proposal).
void sampleCounters(benchmark::State& state, std::uint64_t samples, std::uint64_t fallbacks,
                    std::uint64_t candidates, double T) {
  state.SetItemsProcessed(state.iterations() * kSamples);
  state.counters["fallback_ratio"] = samples ? double(fallbacks) / double(samples) : 0.0;
  state.counters["acceptance"] =
      candidates ? double(samples - fallbacks) / double(candidates) : 0.0;
  state.counters["T"] = T;
}

void sampleScalar(benchmark::State& state, std::string name, std::string variant, double T) {
  const Setup& s = setup(name);
  if (T == 0.0) T = s.T;
  const tie::SamplerOptions o = samplerOptions(variant, s);
  tie::TimeInformedSampler paper(s.library, s.problem.state_bounds, o.n_s, o.proposal);
  tie::UniformTimeInformedSampler uniform(s.library, s.problem.state_bounds, o.proposal,
                                          o.max_candidates);
  std::uint64_t index = 0, fallbacks = 0, candidates = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      const tie::InformedSample sample = o.sampler == tie::SamplerKind::uniform
                                             ? uniform.sample(T, 42, index++)
                                             : paper.sample(T, 42, index++);
      fallbacks += sample.fallback;
      candidates += std::uint64_t(sample.candidates);
      benchmark::DoNotOptimize(sample.x.data());
    }
  }
  sampleCounters(state, index, fallbacks, candidates, T);
  if (o.sampler == tie::SamplerKind::uniform && candidates > 0) {
    // Where the candidates go: in_pair = share inside their pair's F ∩ B ∩ bounds (1 - in_pair
    // is the proposals' looseness), first = share of those kept (the rest lie in an earlier
    // pair's intersection too: the pairs' overlap).
    const double in_pair = double(index - fallbacks + uniform.covered());
    state.counters["in_pair"] = in_pair / double(candidates);
    state.counters["first"] = in_pair > 0 ? double(index - fallbacks) / in_pair : 0.0;
  }
}

void sampleBatched(benchmark::State& state, std::string name, std::string variant, double T,
                   bool parallel, bool fixed_dimensions) {
  const Setup& s = setup(name);
  tie::kernels::detail::useFixedDimensions(fixed_dimensions);
  if (T == 0.0) T = s.T;
  const tie::kernels::BatchedSampler sampler(*s.packed, s.problem.state_bounds,
                                             samplerOptions(variant, s));
  const int n = s.library.dimension();
  std::vector<double> x(kSamples * n), t(kSamples);
  std::vector<std::uint8_t> fb(kSamples);
  std::vector<std::int32_t> att(kSamples), cand(kSamples);
  const tie::kernels::SampleOutputView view(x, n, t, fb, att, cand);
  // The per-T table (paper-fused, uniform) is built by the first call for a T: not timed here
  // (BM_SampleTable/<variant>/<p> times it).
  sampler.sample(T, 41, 0, view);
  std::uint64_t index = 0, fallbacks = 0, candidates = 0;
  for (auto _ : state) {
    fallbacks += parallel ? sampler.sampleParallel(T, 42, index, view, &arena2())
                          : sampler.sample(T, 42, index, view);
    index += kSamples;
    for (const std::int32_t c : cand) candidates += std::uint64_t(c);
    benchmark::DoNotOptimize(x.data());
  }
  sampleCounters(state, index, fallbacks, candidates, T);
  tie::kernels::detail::useFixedDimensions(true);
}

// What a new T costs the table-based samplers: a fresh sampler (its ProposalCache empty) draws
// one sample, i.e. fuses every pair of T (in parallel on 2 threads) and packs the table.
void sampleTable(benchmark::State& state, std::string name, std::string variant, double T) {
  const Setup& s = setup(name);
  if (T == 0.0) T = s.T;
  const int n = s.library.dimension();
  std::vector<double> x(n), t(1);
  std::vector<std::uint8_t> fb(1);
  std::vector<std::int32_t> att(1);
  const tie::kernels::SampleOutputView view(x, n, t, fb, att);
  for (auto _ : state) {
    const tie::kernels::BatchedSampler sampler(*s.packed, s.problem.state_bounds,
                                               samplerOptions(variant, s));
    sampler.sampleParallel(T, 42, 0, view, &arena2());
    benchmark::DoNotOptimize(x.data());
  }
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

const bool kernel_benchmarks_registered = [] {
  for (const std::string p : {"toy2d", "eightd", "moonlander", "quadrotor"}) {
    benchmark::RegisterBenchmark(("BM_Inclusion/scalar/" + p).c_str(), inclusionScalar, p)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Inclusion/batched/" + p).c_str(), inclusionBatched, p, false)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Inclusion/parallel/" + p).c_str(), inclusionBatched, p, true)
        ->UseRealTime();
    // Alg. 1 as the paper: the engine, the kernel, the kernel on 2 threads.
    benchmark::RegisterBenchmark(("BM_Sample/scalar/" + p).c_str(), sampleScalar, p, "paper-member",
                                 0.0)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Sample/batched/" + p).c_str(), sampleBatched, p,
                                 "paper-member", 0.0, false, true)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Sample/parallel/" + p).c_str(), sampleBatched, p,
                                 "paper-member", 0.0, true, true)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_Membership/" + p).c_str(), membership, p)->UseRealTime();
  }
  // Every sampler: BM_Sample/<variant>/<p> is the kernel on the calling thread,
  // .../scalar/<p> the engine's reference, .../parallel/<p> the kernel on 2 threads; <p> at the
  // problems' typical T, quadrotor-T6 at T = 6 and eightd-T12 at T = 12.
  const std::map<std::string, std::pair<std::string, double>> at_T = {
      {"quadrotor-T6", {"quadrotor", 6.0}}, {"eightd-T12", {"eightd", 12.0}}};
  const auto problemAndT = [&](const std::string& p) {
    const auto it = at_T.find(p);
    return it == at_T.end() ? std::pair{p, 0.0} : it->second;
  };
  for (const std::string v : {"paper-member", "paper-fused", "uniform"}) {
    for (const std::string p :
         {"toy2d", "eightd", "moonlander", "quadrotor", "quadrotor-T6", "eightd-T12"}) {
      const auto [problem, T] = problemAndT(p);
      const std::string base = "BM_Sample/" + v + "/";
      benchmark::RegisterBenchmark((base + p).c_str(), sampleBatched, problem, v, T, false, true)
          ->UseRealTime();
      // paper-member at the typical T: BM_Sample/{scalar,parallel}/<p> above.
      if (v == "paper-member" && T == 0.0) continue;
      if (v != "paper-member") {
        benchmark::RegisterBenchmark(("BM_SampleTable/" + v + "/" + p).c_str(), sampleTable,
                                     problem, v, T)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      }
      benchmark::RegisterBenchmark((base + "scalar/" + p).c_str(), sampleScalar, problem, v, T)
          ->UseRealTime();
      benchmark::RegisterBenchmark((base + "parallel/" + p).c_str(), sampleBatched, problem, v, T,
                                   true, true)
          ->UseRealTime();
    }
  }
  // What the compile-time dimensions buy over the dynamic path (calling thread).
  for (const std::string v : {"paper-member", "paper-fused"}) {
    for (const std::string p : {"eightd-T12", "chain8", "chain10", "chain12"}) {
      const auto [problem, T] = problemAndT(p);
      for (const bool fixed : {true, false}) {
        const std::string name = "BM_SampleDim/" + v + "/" + (fixed ? "fixed/" : "dynamic/") + p;
        benchmark::RegisterBenchmark(name.c_str(), sampleBatched, problem, v, T, false, fixed)
            ->UseRealTime();
      }
    }
  }
  benchmark::RegisterBenchmark("BM_PeakFma", peakFma)->UseRealTime();
  return true;
}();

}  // namespace
