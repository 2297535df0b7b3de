// BatchSST's exact steering (docs/planner.md, "Steering"): goal connection and path refinement,
// run in the round's serial part after the commits, in a fixed order, on one PathSteering, so
// that the plan does not depend on the thread count. The LP work is bounded by a budget in LP
// solves that grows with the iterations (steeringBudgetLeft), a deterministic unit: a run with a
// fixed seed and iteration budget plans the same on any machine.
#include <algorithm>
#include <cmath>

#include "batch_sst_impl.hpp"

namespace tie {
namespace {

// The steering may solve kBaseLps LPs plus one per PlannerFeatures::iterations_per_lp
// iterations.
constexpr std::uint64_t kBaseLps = 64;
// Refinement: passes per improvement, and the tail connections tried per pass.
constexpr int kRefinePasses = 4;
constexpr std::size_t kTailTries = 8;
// Goal connection backs off while obstacles block it: after f attempts in a row whose steer
// crossed an invalid state it skips min(2^f, 2^kMaxConnectWaitLog2) iterations. Among many
// obstacles most steers into the goal cross a wall (Kino-PAX house: 10 of 977 in 10 s,
// docs/results.md (h'')), and each costs LPs that path refinement then lacks. A success resets it;
// an attempt the dynamics alone refuse says nothing about the obstacles and leaves it. Counted
// in iterations, so the plan stays the same for any thread count.
constexpr int kMaxConnectWaitLog2 = 12;

std::vector<PlanControl> held(const SteeredSegment& segment) {
  std::vector<PlanControl> out;
  for (const Eigen::VectorXd& u : segment.controls) out.push_back({u, segment.hold});
  return out;
}

}  // namespace

bool BatchSST::Impl::steeringBudgetLeft() const {
  // The LP budget, then the run's own end (time or stop: these end the run, so they cost no
  // determinism; with an iteration budget alone they never hold).
  const auto per_lp = std::uint64_t(std::max(1, features.iterations_per_lp));
  return steering && steering->lpSolves() < kBaseLps + iteration / per_lp && !(halted && halted());
}

std::vector<VertexId> BatchSST::Impl::insertChain(VertexId from,
                                                  const std::vector<PlanControl>& tail,
                                                  const std::vector<Eigen::VectorXd>& states,
                                                  double cost) {
  std::vector<VertexId> ids(tail.size(), kNoVertex);
  VertexId parent = from;
  for (std::size_t k = 0; k < tail.size(); ++k) {
    cost += tail[k].steps * settings.planner.step;  // as an extension adds it
    const VertexId v = insert(parent, states[k], tail[k].u, tail[k].steps, cost);
    if (v == kNoVertex) break;  // dominated: the rest has no parent in the tree
    ids[k] = v;
    parent = v;
  }
  return ids;
}

void BatchSST::Impl::adoptTail(VertexId attach, double t0, const std::vector<PlanControl>& tail,
                               const std::vector<Eigen::VectorXd>& states, double seconds) {
  double cost = t0;
  for (const PlanControl& c : tail) cost += c.steps * settings.planner.step;
  recordPath(attach, tail, cost, seconds);
  const std::vector<VertexId> ids = insertChain(attach, tail, states, t0);
  std::copy(ids.begin(), ids.end(), best_path.vertices.end() - std::ptrdiff_t(ids.size()));
}

void BatchSST::Impl::takePath(std::size_t from, const std::vector<PlanControl>& tail,
                              const std::vector<Eigen::VectorXd>& states, double seconds) {
  adoptTail(best_path.vertices[from], best_path.costs[from], tail, states, seconds);
}

bool BatchSST::Impl::connectToGoal(double seconds) {
  if (!steering || nn_add.empty()) return false;
  const double step = settings.planner.step;
  const double held_step = steering->hold() * step;
  // The round's most promising new vertex: the least cost-to-come plus time-to-goal bound, if
  // that can still beat the best cost (ties: the lower id).
  VertexId pick = kNoVertex;
  double pick_score = kNoSolution, pick_bound = 0.0;
  for (const VertexId v : nn_add) {
    if (!selectable(v)) continue;
    const double bound = std::max(strategy.timeToGoalBound(tree.state(v)), held_step);
    const double score = tree.cost(v) + bound;
    if (!(score < best) || !std::isfinite(score)) continue;
    if (score < pick_score || (score == pick_score && v < pick)) {
      pick = v;
      pick_score = score;
      pick_bound = bound;
    }
  }
  if (pick == kNoVertex || !steeringBudgetLeft()) return false;
  if (iteration < connect_after) return false;
  const std::uint64_t blocked_before = steering->blocked();
  const double t = tree.cost(pick);
  // Steps that still improve the best cost, or, before the first solution, the bound's steps
  // and as many again.
  const double room = std::isfinite(best) ? (best - t) / step : 2.0 * pick_bound / step + 20.0;
  const int max_steps =
      static_cast<int>(std::min<double>(limits::kSteerSteps.max, std::ceil(room - 1e-9) - 1.0));
  const auto segment = steering->toGoal(Eigen::VectorXd(tree.state(pick)), max_steps);
  if (!segment) {
    if (steering->blocked() > blocked_before) {  // an obstacle, not the dynamics: back off
      connect_failures = std::min(connect_failures + 1, kMaxConnectWaitLog2);
      connect_after = iteration + (std::uint64_t(1) << connect_failures);
    }
    return false;
  }
  const std::vector<PlanControl> tail = held(*segment);
  double cost = t;
  for (const PlanControl& c : tail) cost += c.steps * step;
  if (!(cost < best)) return false;
  ++connections;
  connect_failures = 0;
  adoptTail(pick, t, tail, {segment->states.begin() + 1, segment->states.end()}, seconds);
  return true;
}

bool BatchSST::Impl::shortcutOnce(double seconds) {
  const BestPath& path = best_path;
  const std::size_t M = path.controls.size();
  const double step = settings.planner.step;
  const auto stepsBetween = [&](std::size_t a, std::size_t b) {
    int k = 0;
    for (std::size_t j = a; j < b; ++j) k += path.controls[j].steps;
    return k;
  };
  const auto attachable = [&](std::size_t a) {
    return path.vertices[a] != kNoVertex && tree.alive(path.vertices[a]);
  };
  // 1. The tail: from the earliest state a steer into the goal beats the rest of the path from.
  const std::size_t stride = std::max<std::size_t>(1, M / kTailTries);
  for (std::size_t a = 0; a < M && steeringBudgetLeft(); a += stride) {
    if (!attachable(a)) continue;
    const auto segment = steering->toGoal(path.states[a], stepsBetween(a, M) - 1);
    if (!segment) continue;
    takePath(a, held(*segment), {segment->states.begin() + 1, segment->states.end()}, seconds);
    return true;
  }
  // 2. Inner shortcuts a -> b over windows of halving width, the rest of the path re-simulated
  // from where the shortcut ends and checked again (it ends within a tolerance of path state b).
  for (std::size_t w = M / 2; w >= 2; w /= 2) {
    for (std::size_t a = 0; a + w <= M && steeringBudgetLeft();
         a += std::max<std::size_t>(1, w / 2)) {
      const std::size_t b = a + w;
      if (!attachable(a)) continue;
      const Eigen::VectorXd& y = path.states[b];
      const auto segment = steering->toState(path.states[a], y, 1e-6 * (1.0 + y.norm()),
                                             stepsBetween(a, b) - steering->hold());
      if (!segment) continue;
      std::vector<PlanControl> tail = held(*segment);
      std::vector<Eigen::VectorXd> states(segment->states.begin() + 1, segment->states.end());
      Eigen::VectorXd x = segment->states.back(), next(n);
      bool valid = true;
      for (std::size_t j = b; j < M && valid; ++j) {
        for (int s = 0; s < path.controls[j].steps && valid; ++s) {
          propagator.step(x, path.controls[j].u, next);
          valid = validity.isValid(next);
          std::swap(x, next);
        }
        tail.push_back(path.controls[j]);
        states.push_back(x);
      }
      if (!valid || !problem.goal.contains(x)) continue;
      double cost = path.costs[a];
      for (const PlanControl& c : tail) cost += c.steps * step;
      if (!(cost < best)) continue;
      takePath(a, tail, states, seconds);
      return true;
    }
  }
  return false;
}

bool BatchSST::Impl::refineBest(double seconds) {
  if (!steering || !result.solved) return false;
  bool improved = false;
  for (int pass = 0; pass < kRefinePasses && steeringBudgetLeft(); ++pass) {
    if (!shortcutOnce(seconds)) break;
    improved = true;
    ++refinements;
  }
  return improved;
}

}  // namespace tie
