// BatchSST (batch_sst.hpp): SST's rounds. Steering (goal connection, refinement) is in
// sst_steering.cpp.
#include "tie/planners/batch_sst.hpp"

#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "batch_sst_impl.hpp"
#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/parallel_jobs.hpp"
#include "tie/engine/problem_file.hpp"

namespace tie {
namespace {

// Random-stream domains: slot i of a run draws its sample from (seed_samples, i) and its goal
// bias, control and duration from (seed_extend, i).
std::uint64_t domainSeed(std::uint64_t seed, std::uint64_t domain) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (domain + 1);  // splitmix64 finaliser
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

std::size_t BatchSST::vertexBytes(int n, int m) {
  // state, control, cost, parent, steps, children, flags; a witness's state and two links; the
  // two indexes' slots (about 32 bytes each).
  return std::size_t(8 * (2 * n + m) + 8 + 4 + 4 + 4 + 2 + 8 + 64);
}

BatchSST::Impl::Impl(const Problem& p, const StateValidityChecker& v, ExplorationStrategy& s,
                     SstSettings st)
    : problem(p),
      validity(v),
      strategy(s),
      settings(st),
      features(s.plannerFeatures()),
      propagator(p.system, st.planner.step),
      n(p.dimension()),
      m(p.system.controlDimension()),
      B(std::max(1, st.batch)),
      sample_seed(domainSeed(st.seed, 0)),
      extend_seed(domainSeed(st.seed, 1)),
      vertex_cap(
          std::min(st.max_vertices.value_or(std::numeric_limits<std::size_t>::max()),
                   std::size_t(std::min<std::int64_t>(
                       limits::kVertices,
                       limits::kTreeBytes / std::int64_t(BatchSST::vertexBytes(
                                                p.dimension(), p.system.controlDimension())))))),
      tree(n, m),
      scratch([dim = p.dimension(), mm = p.system.controlDimension()] {
        return Scratch{Eigen::VectorXd(dim), Eigen::VectorXd(dim), Eigen::VectorXd(dim),
                       Eigen::VectorXd(mm)};
      }) {
  samples.resize(n, B);
  ends.resize(n, B);
  candidate_states.resize(n, B);
  controls.resize(m, B);
  parents.resize(B);
  steps.resize(B);
  costs.resize(B);
  candidate_costs.resize(B);
  status.resize(B);
  pre_witness.resize(B);
  pre_witness_distance.resize(B);
  keep.resize(B);
  const VertexId root = tree.add(kNoVertex, p.start, Eigen::VectorXd::Zero(m), 0, 0.0);
  active_nn.add(root);
  addWitness(p.start, root, true);
  result.step = st.planner.step;
  if (features.goal_connection || features.refinement)
    steering.emplace(problem, settings.planner, validity);
  // A start inside the goal is a solution of cost 0, which nothing improves.
  if (problem.goal.contains(p.start)) recordPath(root, {}, 0.0, 0.0);
}

VertexId BatchSST::Impl::addWitness(const Eigen::Ref<const Eigen::VectorXd>& x, VertexId rep,
                                    bool index) {
  const auto id = static_cast<VertexId>(witness_rep.size());
  witness_states.insert(witness_states.end(), x.data(), x.data() + n);
  witness_rep.push_back(rep);
  if (rep != kNoVertex) represent(rep, id);
  if (index) witness_nn.add(id);
  return id;
}

void BatchSST::Impl::represent(VertexId v, VertexId w) {
  if (vertex_witness.size() <= std::size_t(v)) vertex_witness.resize(std::size_t(v) + 1, kNoVertex);
  vertex_witness[v] = w;
  witness_rep[w] = v;
}

// Removes u and then its ancestors while they are inactive and childless (never the root). A
// removed vertex that still represented a witness (one deactivated by recheckTree) frees it.
void BatchSST::Impl::pruneUpwards(VertexId u) {
  while (u != kNoVertex && u != 0 && !tree.active(u) && tree.children(u) == 0) {
    if (const VertexId w = vertex_witness[u]; w != kNoVertex) {
      witness_rep[w] = kNoVertex;
      vertex_witness[u] = kNoVertex;
    }
    u = tree.remove(u);
  }
}

// Applies the round's updates: new witnesses to witness_nn; new vertices to active_nn, and the
// deactivated ones out of it (lazily: their slots stay, skipped by every query, until a rebuild
// once they reach a quarter of the active ones). Only then are pruned ids recycled, so an id in
// a slot always names the vertex it was added as. The two indexes are updated at once.
void BatchSST::Impl::applyNearestNeighbourUpdates() {
  auto witnesses = [&] { witness_nn.add(round_witnesses.ids()); };
  auto vertices = [&] {
    stale_in_nn += nn_remove.size();
    if (stale_in_nn > std::max<std::size_t>(256, tree.activeCount() / 4)) {
      std::vector<VertexId> live;
      live.reserve(tree.activeCount());
      for (VertexId v = 0; v < tree.capacity(); ++v)
        if (selectable(v)) live.push_back(v);
      active_nn.rebuild(live);
      stale_in_nn = 0;
      tree.recycle();  // ids pruned before the rebuild are no longer in any structure
    } else {
      for (VertexId v : nn_remove) active_nn.remove(v);
      std::erase_if(nn_add, [&](VertexId v) { return !selectable(v); });
      active_nn.add(nn_add);
    }
  };
  if (!round_witnesses.empty()) {
    parallelInvoke(witnesses, vertices);
  } else {
    witnesses();
    vertices();
  }
  nn_add.clear();
  nn_remove.clear();
}

// BestNear: the cheapest active vertex within the selection radius of sample i, else the
// nearest active vertex. Ties in cost (and in distance) go to the lower id, so the choice does
// not depend on the order the index visits its points. Vertices deactivated during this round
// leave active_nn only with the round's updates; they are skipped here, as OMPL's SST skips
// inactive motions.
VertexId BatchSST::Impl::select(int i) const {
  const double* query = samples.col(i).data();
  VertexId best_v = kNoVertex;
  // Within the radius, else the nearest selectable vertex (there is one: the root never leaves),
  // in one traversal of the index.
  const VertexId nearest = active_nn.withinElseNearest(
      query, settings.planner.selection_radius,
      [&](VertexId v, double) {
        if (best_v == kNoVertex || tree.cost(v) < tree.cost(best_v) ||
            (tree.cost(v) == tree.cost(best_v) && v < best_v))
          best_v = v;
      },
      [&](VertexId u) { return selectable(u); });
  if (best_v != kNoVertex) return best_v;
  return nearest == kNoVertex ? 0 : nearest;
}

// Selection, controls, durations, propagation and validity for slot i (runs in parallel). With
// directed controls, features.directed_controls controls and durations are drawn from the slot's
// stream one after another and the valid end nearest the sample is kept (ties: the first drawn);
// one is SST's single random control, with the same draws.
void BatchSST::Impl::extend(int i, std::uint64_t index, Scratch& sc) {
  RandomStream rng(extend_seed, index);
  const auto& pp = settings.planner;
  if (rng.uniform() < pp.goal_bias) {
    // A point of the goal ball; for a goal on some coordinates the sample keeps the others.
    const GoalRegion& goal = problem.goal;
    const Eigen::VectorXd in_ball =
        goal.center + goal.radius * sampleUnitBall(rng, int(goal.center.size()));
    samples.col(i) = goal.embed(samples.col(i), in_ball);
  }
  const VertexId parent = select(i);
  parents[i] = parent;
  const double t = tree.cost(parent);
  const double limit = strategy.propagationLimit(t, best);
  int max_steps = pp.max_steps;
  if (std::isfinite(limit)) {
    max_steps =
        limit <= 0.0
            ? 0
            : static_cast<int>(std::min<double>(pp.max_steps, std::floor(limit / pp.step + 1e-9)));
  }
  if (max_steps < pp.min_steps) {
    status[i] = SlotStatus::skipped;
    return;
  }
  status[i] = SlotStatus::invalid;
  double nearest = kNoSolution;
  for (int draw = 0; draw < features.directed_controls; ++draw) {
    const int k = pp.min_steps +
                  static_cast<int>(rng.nextU64() % std::uint64_t(max_steps - pp.min_steps + 1));
    propagator.sampleControl(rng, sc.u);
    sc.a = tree.state(parent);
    bool valid = true;
    for (int s = 0; s < k && valid; ++s) {
      propagator.step(sc.a, sc.u, sc.b);
      valid = validity.isValid(sc.b);
      std::swap(sc.a, sc.b);
    }
    if (!valid) continue;
    const double d = features.directed_controls == 1 ? 0.0 : (sc.a - samples.col(i)).norm();
    if (status[i] == SlotStatus::candidate && !(d < nearest)) continue;
    nearest = d;
    status[i] = SlotStatus::candidate;
    steps[i] = k;
    controls.col(i) = sc.u;
    ends.col(i) = sc.a;
  }
  if (status[i] != SlotStatus::candidate) return;
  costs[i] = t + steps[i] * pp.step;
  // The witness query against the set as it was before this round (read-only here); commit
  // adds the witnesses created earlier in the same round.
  preWitness(ends.col(i), pre_witness[i], pre_witness_distance[i]);
}

void BatchSST::Impl::recordPath(VertexId last, const std::vector<PlanControl>& tail, double cost,
                                double seconds) {
  std::vector<VertexId> chain;
  for (VertexId v = last; v != kNoVertex; v = tree.parent(v)) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());  // the root first
  best_path = {};
  result.controls.clear();
  for (std::size_t k = 1; k < chain.size(); ++k)
    result.controls.push_back({tree.control(chain[k]), tree.steps(chain[k])});
  result.controls.insert(result.controls.end(), tail.begin(), tail.end());
  // Re-simulate from the start with the same arithmetic as the tree.
  result.states.assign(1, problem.start);
  best_path.states.assign(1, problem.start);
  best_path.costs.assign(1, 0.0);
  best_path.vertices = chain;
  best_path.vertices.resize(chain.size() + tail.size(), kNoVertex);
  Eigen::VectorXd a = problem.start, b(n);
  double t = 0.0;
  for (const auto& c : result.controls) {
    for (int s = 0; s < c.steps; ++s) {
      propagator.step(a, c.u, b);
      std::swap(a, b);
      result.states.push_back(a);
    }
    t += c.steps * settings.planner.step;
    best_path.states.push_back(a);
    best_path.costs.push_back(t);
  }
  best_path.controls = result.controls;
  best = cost;
  result.solved = true;
  result.cost = best;
  result.progress.emplace_back(seconds, best);
  if (on_improvement) on_improvement(result);
}

// The nearest witness of x among those indexed (before this round), if it lies within the
// pruning radius: no other can represent x (insert makes a new witness when none is that close),
// so the query need not look farther. In 12-D, where most new states have no witness that near,
// the unbounded query was a quarter of a long quadrotor plan.
void BatchSST::Impl::preWitness(const Eigen::Ref<const Eigen::VectorXd>& x, VertexId& w,
                                double& d) const {
  w = kNoVertex;
  d = kNoSolution;
  if (witness_nn.size() == 0) return;
  w = witness_nn.nearestWithin(x.data(), settings.planner.pruning_radius,
                               [](VertexId) { return true; });
  if (w != kNoVertex) d = (witnessPoint(w) - x).norm();
}

VertexId BatchSST::Impl::insert(VertexId parent, const Eigen::Ref<const Eigen::VectorXd>& x,
                                const Eigen::Ref<const Eigen::VectorXd>& u, int k, double cost,
                                VertexId pre_w, double pre_d) {
  // The nearest witness: the previous rounds' answer or one created earlier in this round.
  VertexId w = pre_w;
  double d = w == kNoVertex ? kNoSolution : pre_d;
  const double radius = settings.planner.pruning_radius;
  round_witnesses.within(x.data(), radius, [&](VertexId rw) {
    const double dr = (witnessPoint(rw) - x).norm();
    if (dr < d || (dr == d && rw < w)) {
      d = dr;
      w = rw;
    }
  });
  if (w == kNoVertex || d > radius) {
    w = addWitness(x, kNoVertex, false);
    round_witnesses.add(w);
  }
  const VertexId old = witness_rep[w];
  if (old != kNoVertex && tree.cost(old) <= cost) return kNoVertex;  // dominated: not added
  const VertexId v = tree.add(parent, x, u, k, cost);
  nn_add.push_back(v);
  represent(v, w);
  if (old == kNoVertex) return v;
  // The old representative is dominated: deactivate it, then remove childless inactive
  // vertices up the tree.
  vertex_witness[old] = kNoVertex;
  if (tree.active(old)) {
    tree.markInactive(old);
    nn_remove.push_back(old);
  }
  pruneUpwards(old);
  return v;
}

VertexId BatchSST::Impl::insert(VertexId parent, const Eigen::Ref<const Eigen::VectorXd>& x,
                                const Eigen::Ref<const Eigen::VectorXd>& u, int k, double cost) {
  VertexId pre_w = kNoVertex;
  double pre_d = kNoSolution;
  preWitness(x, pre_w, pre_d);
  return insert(parent, x, u, k, cost, pre_w, pre_d);
}

void BatchSST::Impl::commit(int i, double seconds) {
  const VertexId parent = parents[i];
  if (!tree.alive(parent)) return;  // pruned by an earlier commit of this round
  const auto x = ends.col(i);
  const bool solution = problem.goal.contains(x) && costs[i] < best;
  if (solution) recordPath(parent, {{controls.col(i), steps[i]}}, costs[i], seconds);
  const VertexId v = insert(parent, x, controls.col(i), steps[i], costs[i], pre_witness[i],
                            pre_witness_distance[i]);
  if (solution) best_path.vertices.back() = v;
}

// After an improvement: the strategy re-decides every active vertex for the new best cost; those
// it refuses become inactive and, once childless, leave the tree (freeing their witness). The
// root stays.
void BatchSST::Impl::recheckTree() {
  recheck_ids.clear();
  for (VertexId v = 1; v < tree.capacity(); ++v)
    if (selectable(v)) recheck_ids.push_back(v);
  const auto count = static_cast<Eigen::Index>(recheck_ids.size());
  if (count == 0) return;
  if (recheck_states.cols() < count) recheck_states.resize(n, count + count / 2);
  recheck_costs.resize(recheck_ids.size());
  recheck_keep.resize(recheck_ids.size());
  for (Eigen::Index i = 0; i < count; ++i) {
    recheck_states.col(i) = tree.state(recheck_ids[i]);
    recheck_costs[i] = tree.cost(recheck_ids[i]);
  }
  strategy.includeBatch(best, ConstStateBatch(recheck_states.data(), n, count), recheck_costs,
                        recheck_keep);
  for (std::size_t i = 0; i < recheck_ids.size(); ++i) {
    if (recheck_keep[i]) continue;
    tree.markInactive(recheck_ids[i]);
    nn_remove.push_back(recheck_ids[i]);
    ++result.stats.deactivated_by_inclusion;
    pruneUpwards(recheck_ids[i]);
  }
}

// The whole run happens inside an arena of settings.threads threads, so that every parallel
// region of a round (the extensions, the strategy's batched kernels, the index updates) uses
// exactly that many, and a run with one thread is serial.
PlanResult BatchSST::Impl::solve() {
  tbb::task_arena arena(std::max(1, settings.threads));
  arena.execute([&] { run(); });
  result.stats = stats();
  return result;
}

// Extends slots 0 .. planned - 1 in chunks, checking the time budget and the caller's stop
// between them: the slots extended, `planned` unless the run was halted inside the round. A round
// can be costly (65536 slots on chain12 once its tree holds 50000 vertices: 30 s, the
// nearest-vertex queries of uniform samples in 12-D visiting most of the k-d tree), and without
// the cut `--time` and Ctrl-C would wait for all of it. The rest of the round (inclusion, commits)
// then works on the extended prefix, and the next round starts at its first unextended slot (the
// samples and controls are keyed by the slot's iteration). Only a time limit or a stop cuts a
// round, so a run with a fixed iteration budget is the same for any thread count and chunking.
int BatchSST::Impl::extendRound(int planned) {
  constexpr int kChunk = 1024;
  for (int first = 0; first < planned; first += kChunk) {
    if (first > 0 && halted()) return first;
    const int chunk = std::min(kChunk, planned - first);
    parallelJobs(std::size_t(chunk), 4, [&](std::size_t j) {
      const int i = first + int(j);
      extend(i, iteration + std::uint64_t(i), scratch.local());
    });
  }
  return planned;
}

void BatchSST::Impl::run() {
  PlanClock clock(settings.clock);
  auto seconds = [&] { return elapsed_before + clock.seconds(); };
  const std::uint64_t budget_end =
      settings.iterations ? iteration + *settings.iterations : ~std::uint64_t{0};
  // The time budget or the caller's stop, checked before every round and between the steering's
  // calls (steeringBudgetLeft), so a round with many steers does not overrun either.
  halted = [&] {
    return (settings.time_limit && seconds() >= *settings.time_limit) ||
           (settings.stop && settings.stop());
  };
  if (steering) steering->setInterrupt([this] { return halted(); });
  // A path of cost 0 (the start in the goal) cannot be improved: nothing to plan.
  while (iteration < budget_end && best > 0.0) {
    if (halted()) break;
    const int planned = static_cast<int>(std::min<std::uint64_t>(B, budget_end - iteration));
    // Every slot may add a vertex, steering two chains more: stop before the cap is passed.
    const std::size_t steered = steering ? 2 * std::size_t(limits::kSteerSteps.max) : 0;
    if (std::size_t(tree.capacity()) + std::size_t(planned) + steered > vertex_cap) {
      result.stopped = "the tree reached its cap of " + std::to_string(vertex_cap) +
                       " vertices (about " + std::to_string(BatchSST::vertexBytes(n, m)) +
                       " bytes each)";
      break;
    }
    const StateBatch batch(samples.data(), n, planned);
    strategy.sampleBatch(best, sample_seed, iteration, batch);
    const int count = extendRound(planned);
    // Inclusion for the valid candidates, in one batch.
    int c = 0;
    for (int i = 0; i < count; ++i) {
      if (status[i] != SlotStatus::candidate) continue;
      candidate_states.col(c) = ends.col(i);
      candidate_costs[c] = costs[i];
      ++c;
    }
    result.stats.candidates += std::uint64_t(c);
    strategy.includeBatch(best, ConstStateBatch(candidate_states.data(), n, c),
                          std::span<const double>(candidate_costs.data(), std::size_t(c)),
                          std::span<std::uint8_t>(keep.data(), std::size_t(c)));
    const double now = seconds();
    const double best_before = best;
    round_witnesses.clear();
    c = 0;
    for (int i = 0; i < count; ++i) {
      if (status[i] != SlotStatus::candidate) continue;
      if (keep[c++]) {
        commit(i, now);
      } else {
        ++result.stats.rejected_by_inclusion;
      }
    }
    if (features.goal_connection) connectToGoal(now);
    if (best < best_before && features.refinement) refineBest(now);
    if (best < best_before && strategy.recheckTreeOnImprovement()) recheckTree();
    // Pruned ids are recycled only at a rebuild of active_nn (which may still hold them).
    applyNearestNeighbourUpdates();
    iteration += std::uint64_t(count);
    if (on_round) on_round(iteration, seconds(), best);
  }
  if (steering) steering->setInterrupt(nullptr);
  halted = nullptr;  // it refers to this call's clock
  elapsed_before = seconds();
}

PlanStats BatchSST::Impl::stats() const {
  PlanStats s = result.stats;
  s.iterations = iteration;
  s.vertices = tree.size();
  s.active_vertices = tree.activeCount();
  s.witnesses = witness_rep.size();
  s.counters = strategy.counters();
  s.goal_connections = connections;
  s.refinements = refinements;
  if (steering) {
    s.steer_attempts = steering->attempts();
    s.steer_found = steering->found();
    s.steer_blocked = steering->blocked();
    s.steer_lps = steering->lpSolves();
    // Also by name, with the strategy's counters: what every front end reports (plan documents,
    // studies, OMPL's properties) without a field of its own; absent when the steering is off.
    for (const auto& [name, value] : {std::pair{"steer_attempts", s.steer_attempts},
                                      {"steer_found", s.steer_found},
                                      {"steer_blocked", s.steer_blocked},
                                      {"steer_lps", s.steer_lps},
                                      {"goal_connections", s.goal_connections},
                                      {"refinements", s.refinements}})
      s.counters.emplace_back(name, value);
  }
  s.threads = std::max(1, settings.threads);
  s.batch = B;
  return s;
}

void BatchSST::checkInputs(const Problem& problem, const SstSettings& settings) {
  if (!settings.iterations && !settings.time_limit && !settings.stop)
    throw InputError("planner: give an iteration budget, a time limit or a stop predicate");
  limits::kBatch.check(settings.batch, "batch");
  limits::kThreads.check(settings.threads, "threads");
  if (settings.iterations)
    limits::kIterations.check(
        std::int64_t(std::min<std::uint64_t>(*settings.iterations,
                                             std::uint64_t(limits::kIterations.max) + 1)),
        "iterations");
  if (settings.time_limit) limits::kSeconds.check(*settings.time_limit, "time limit");
  validateProblem(problem);
  settings.planner.validate(input::Reporter("config"));
}

BatchSST::BatchSST(const Problem& problem, const StateValidityChecker& validity,
                   ExplorationStrategy& strategy, SstSettings settings) {
  checkInputs(problem, settings);
  if (!validity.isValid(problem.start)) throw InputError("planner: the start state is invalid");
  impl_ = std::make_unique<Impl>(problem, validity, strategy, settings);
}

BatchSST::~BatchSST() = default;
PlanResult BatchSST::solve() {
  return impl_->solve();
}
void BatchSST::onImprovement(std::function<void(const PlanResult&)> callback) {
  impl_->on_improvement = std::move(callback);
}
void BatchSST::onRound(std::function<void(std::uint64_t, double, double)> callback) {
  impl_->on_round = std::move(callback);
}
const SearchTree& BatchSST::tree() const {
  return impl_->tree;
}
double BatchSST::bestCost() const {
  return impl_->best;
}
PlanStats BatchSST::stats() const {
  return impl_->stats();
}

}  // namespace tie
