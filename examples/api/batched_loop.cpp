// docs/api.md, "Batched sampling and inclusion in your own planner loop": a toy planner that, once
// it has a solution of cost T, draws its samples with the batched Alg. 1 and decides its new
// vertices with the batched Alg. 2, a batch per round, into buffers allocated once. The checks
// after the loop confirm the text's claims: batched answers equal the scalar engine's, and the
// samples do not depend on how the run is cut into batches. Exit status 0 iff they hold.
// The regions between "doc:begin NAME" and "doc:end NAME" are quoted in docs/api.md.
#include <Eigen/Dense>
#include <cstdint>
#include <cstdio>
#include <span>
#include <vector>

#include "example_support.hpp"
#include "tie/engine/linear_system.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/time_informed_sampler.hpp"
#include "tie/engine/vertex_inclusion.hpp"
#include "tie/engine/zero_order_hold.hpp"
#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/batched_sampler.hpp"
#include "tie/kernels/packed_library.hpp"

using example::check;

namespace {

// The toy planner's tree: states (row-major) and cost-to-come, reserved once.
struct Tree {
  std::vector<double> states;
  std::vector<double> cost;
  std::size_t size() const { return cost.size(); }
};
}  // namespace

int main() {
  // The double integrator (docs/api.md's first section shows how a system is built).
  const tie::Problem problem = example::doubleIntegrator();
  const tie::LinearSystem& system = problem.system;
  const Eigen::VectorXd& start = problem.start;
  const tie::Box& bounds = problem.state_bounds;
  tie::ReachOptions options;
  options.horizon = 8.0;
  const tie::ReachLibrary library = tie::ReachLibrary::build(system, start, problem.goal, options);
  const int n_s = 10;
  const std::uint64_t seed = 42;
  const std::uint64_t rounds = 8;
  const double best_cost = 5.0;  // the planner's current solution (4 s is optimal here)

  // doc:begin setup
  // Once per library: the packed copy for the vector units (it keeps a reference to `library`,
  // which must outlive it), and the two kernels (they keep a reference to `packed`).
  const tie::kernels::PackedLibrary packed(library);
  const tie::kernels::BatchedSampler sampler(packed, bounds, n_s);
  const tie::kernels::BatchedInclusion inclusion(packed);

  // Once per run: every buffer the kernels write, sized for the largest batch.
  const std::size_t B = 256;  // samples per round
  const int n = library.dimension();
  std::vector<double> samples(B * n), sample_time(B);  // sample j at samples[j * n]
  std::vector<std::uint8_t> fallback(B);
  std::vector<std::int32_t> attempts(B);
  std::vector<double> candidates(B * n), candidate_cost(B);  // new vertices, row-major
  std::vector<std::uint8_t> keep(B);
  // doc:end setup

  // The toy planner: a tree grown from the start, one step of 0.5 s with a random control from the
  // nearest vertex towards each sample (a real planner does SST's selection and propagation here).
  Tree tree;
  tree.states.reserve((rounds * B + 1) * n);
  tree.cost.reserve(rounds * B + 1);
  tree.states.assign(start.data(), start.data() + n);
  tree.cost.push_back(0.0);
  const tie::ZeroOrderHold step(system, 0.5);
  auto extend = [&](const double* target, std::uint64_t index, double* child, double& cost) {
    std::size_t parent = 0;
    double best = 1e300;
    for (std::size_t v = 0; v < tree.size(); ++v) {
      double d2 = 0.0;
      for (int d = 0; d < n; ++d) {
        const double diff = tree.states[v * n + d] - target[d];
        d2 += diff * diff;
      }
      if (d2 < best) best = d2, parent = v;
    }
    tie::RandomStream rng(seed + 1, index);
    const Eigen::Vector<double, 1> u(rng.uniform(-1.0, 1.0));
    const Eigen::Map<const Eigen::VectorXd> x(tree.states.data() + parent * n, n);
    Eigen::Map<Eigen::VectorXd> next(child, n);
    next.noalias() = step.Phi * x;
    next += step.Gu * u + step.g;
    cost = tree.cost[parent] + step.dt;
  };

  std::size_t fallbacks = 0, proposed = 0, kept = 0;
  std::vector<double> all_samples;  // for the checks below only
  // doc:begin loop
  for (std::uint64_t round = 0; round < rounds; ++round) {
    // Alg. 1: sample j of this batch is sample number round * B + j of the seeded run, whatever
    // the batch size (sampleParallel: the same, over the caller's oneTBB arena).
    const tie::kernels::SampleOutputView out(samples, n, sample_time, fallback, attempts);
    fallbacks += sampler.sample(best_cost, seed, round * B, out);

    // Your planner: extend the tree towards the samples, c candidate vertices.
    std::size_t c = 0;
    for (std::size_t j = 0; j < B; ++j, ++c) {
      extend(&samples[j * n], round * B + j, &candidates[c * n], candidate_cost[c]);
    }

    // Alg. 2: keep[i] = 1 iff candidate i may still improve a solution of cost best_cost.
    const tie::kernels::StatesView batch{std::span(candidates).first(c * n), n, c};
    inclusion.include(batch, std::span(candidate_cost).first(c), best_cost,
                      std::span(keep).first(c));
    for (std::size_t i = 0; i < c; ++i) {
      if (!keep[i]) continue;  // cannot lie on a path shorter than best_cost: never add it
      tree.states.insert(tree.states.end(), &candidates[i * n], &candidates[(i + 1) * n]);
      tree.cost.push_back(candidate_cost[i]);
    }
    // doc:end loop
    proposed += c;
    all_samples.insert(all_samples.end(), samples.begin(), samples.end());
    // The verdicts of this round are the scalar Alg. 2's.
    const tie::VertexInclusion scalar(library);
    for (std::size_t i = 0; i < c; ++i) {
      const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(&candidates[i * n], n);
      if ((keep[i] != 0) != scalar.include(v, candidate_cost[i], best_cost)) {
        check(false, "a batched Alg. 2 verdict differs from the scalar one");
      }
      kept += keep[i];
    }
    // doc:begin loop
  }
  // doc:end loop

  std::printf(
      "%llu rounds of %zu: %zu Alg. 1 fallbacks, %zu of %zu candidate vertices kept, "
      "tree of %zu vertices\n",
      static_cast<unsigned long long>(rounds), B, fallbacks, kept, proposed, tree.size());
  check(kept > 0 && kept < proposed, "Alg. 2 keeps some candidates and rejects others");

  // One batch of rounds * B samples, in parallel, gives the same samples as the rounds above,
  // and the scalar Alg. 1 gives them too.
  const std::size_t total = rounds * B;
  std::vector<double> x(total * n), t(total);
  std::vector<std::uint8_t> fb(total);
  std::vector<std::int32_t> at(total);
  const std::size_t total_fallbacks = sampler.sampleParallel(best_cost, seed, 0, {x, n, t, fb, at});
  check(x == all_samples && total_fallbacks == fallbacks,
        "one parallel batch draws exactly the samples of the rounds");
  tie::TimeInformedSampler scalar_sampler(library, bounds, n_s);
  bool same = true;
  for (std::size_t j = 0; j < total; ++j) {
    const tie::InformedSample s = scalar_sampler.sample(best_cost, seed, j);
    same = same && s.x == Eigen::Map<const Eigen::VectorXd>(&x[j * n], n) && s.t == t[j];
  }
  check(same, "every batched sample equals the scalar Alg. 1 sample of its index");
  return example::exitStatus();
}
