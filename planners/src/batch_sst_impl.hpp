#pragma once
// BatchSST's state and the steps of a round (batch_sst.hpp; docs/architecture.md, "One planner
// round"). The round's parallel part (extend) is in batch_sst.cpp with the rest of the round;
// goal connection and path refinement by exact steering, which run in the round's serial part,
// are in sst_steering.cpp.
#include <tbb/enumerable_thread_specific.h>

#include <functional>
#include <optional>
#include <vector>

#include "path_steering.hpp"
#include "point_index.hpp"
#include "round_witnesses.hpp"
#include "tie/planners/batch_sst.hpp"

namespace tie {

// Types of BatchSST::Impl's members: named, not in an anonymous namespace, because Impl has
// external linkage (GCC's -Wsubobject-linkage, which a unity build turns on).
namespace batch_sst_detail {

enum class SlotStatus : std::uint8_t { skipped, invalid, candidate };

// The points the two neighbour indexes search: tree vertices, witnesses.
struct VertexPoints {
  const SearchTree* tree;
  int dimension() const { return tree->stateDimension(); }
  const double* point(VertexId v) const { return tree->state(v).data(); }
};
struct WitnessPoints {
  const std::vector<double>* states;
  int n;
  int dimension() const { return n; }
  const double* point(VertexId w) const { return states->data() + std::size_t(w) * n; }
};

// The best path as the tree knows it: its states at the ends of its controls (states[0] the
// start) and, for each, the tree vertex at that state (kNoVertex where none is: a dominated end).
struct BestPath {
  std::vector<PlanControl> controls;
  std::vector<Eigen::VectorXd> states;
  std::vector<VertexId> vertices;
  std::vector<double> costs;  // cost-to-come at each state
};

}  // namespace batch_sst_detail

struct BatchSST::Impl {
  using SlotStatus = batch_sst_detail::SlotStatus;
  using VertexPoints = batch_sst_detail::VertexPoints;
  using WitnessPoints = batch_sst_detail::WitnessPoints;
  using BestPath = batch_sst_detail::BestPath;

  const Problem& problem;
  const StateValidityChecker& validity;
  ExplorationStrategy& strategy;
  SstSettings settings;
  PlannerFeatures features;
  LinearPropagator propagator;
  int n, m, B;
  std::uint64_t sample_seed, extend_seed;
  std::size_t vertex_cap;

  SearchTree tree;
  std::vector<double> witness_states;
  // Exact neighbour indexes over the tree's and the witnesses' flat arrays; their queries write
  // nothing, so the round's extensions query them in parallel (point_index.hpp).
  VertexPoints vertex_points{&tree};
  WitnessPoints witness_points{&witness_states, n};
  PointIndex<VertexPoints> active_nn{vertex_points};
  PointIndex<WitnessPoints> witness_nn{witness_points};
  std::vector<VertexId> witness_rep;     // witness -> the vertex representing it, or kNoVertex
  std::vector<VertexId> vertex_witness;  // vertex -> the witness it represents, or kNoVertex

  // Per-round buffers, allocated once.
  Eigen::MatrixXd samples, ends, candidate_states, controls;
  std::vector<VertexId> parents;
  std::vector<int> steps;
  std::vector<double> costs, candidate_costs;
  std::vector<SlotStatus> status;
  std::vector<VertexId> pre_witness;  // nearest witness before the round's commits
  std::vector<double> pre_witness_distance;
  std::vector<std::uint8_t> keep;
  // Buffers of recheckTree(), grown to the active set.
  std::vector<VertexId> recheck_ids;
  Eigen::MatrixXd recheck_states;
  std::vector<double> recheck_costs;
  std::vector<std::uint8_t> recheck_keep;
  RoundWitnesses<WitnessPoints> round_witnesses{witness_points};
  // Nearest-neighbour updates of the round, applied after the commits (the structures are only
  // read by the next round's selection): the two structures are updated concurrently.
  std::vector<VertexId> nn_add, nn_remove;
  std::size_t stale_in_nn = 0;  // deactivated vertices still in active_nn

  // Per-thread work buffers of extend(), kept across rounds (no allocation per iteration).
  struct Scratch {
    Eigen::VectorXd a, b, best, u;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;

  // Steering (sst_steering.cpp): made when the strategy asks for goal connection or refinement.
  std::optional<PathSteering> steering;
  BestPath best_path;
  std::uint64_t connections = 0, refinements = 0;
  // Goal connection's backoff (connectToGoal): failed attempts in a row, and the iteration
  // before which it does not try again.
  int connect_failures = 0;
  std::uint64_t connect_after = 0;

  double best = kNoSolution;
  PlanResult result;
  std::uint64_t iteration = 0;
  double elapsed_before = 0.0;
  std::function<void(const PlanResult&)> on_improvement;
  std::function<void(std::uint64_t, double, double)> on_round;
  // During run(): whether the time budget is spent or the caller's stop predicate holds.
  std::function<bool()> halted;

  Impl(const Problem& p, const StateValidityChecker& v, ExplorationStrategy& s, SstSettings st);

  // ---- batch_sst.cpp: SST ----
  Eigen::Map<const Eigen::VectorXd> witnessPoint(VertexId id) const {
    return Eigen::Map<const Eigen::VectorXd>(witness_points.point(id), n);
  }
  VertexId addWitness(const Eigen::Ref<const Eigen::VectorXd>& x, VertexId rep, bool index);
  void represent(VertexId v, VertexId w);
  void pruneUpwards(VertexId u);
  void applyNearestNeighbourUpdates();
  bool selectable(VertexId v) const { return tree.alive(v) && tree.active(v); }
  VertexId select(int i) const;
  void extend(int i, std::uint64_t index, Scratch& s);
  int extendRound(int planned);
  // The nearest witness of the previous rounds within the pruning radius of x and its distance,
  // or (kNoVertex, kNoSolution).
  void preWitness(const Eigen::Ref<const Eigen::VectorXd>& x, VertexId& w, double& d) const;
  // SST's witness logic for a candidate whose nearest witness of the previous rounds is
  // (pre_w, pre_d) (preWitness): the new vertex, or kNoVertex when an existing representative
  // dominates it.
  VertexId insert(VertexId parent, const Eigen::Ref<const Eigen::VectorXd>& x,
                  const Eigen::Ref<const Eigen::VectorXd>& u, int steps, double cost,
                  VertexId pre_w, double pre_d);
  // The same, with the previous rounds' nearest witness looked up here (the serial part).
  VertexId insert(VertexId parent, const Eigen::Ref<const Eigen::VectorXd>& x,
                  const Eigen::Ref<const Eigen::VectorXd>& u, int steps, double cost);
  void commit(int i, double seconds);
  void recheckTree();
  // A new best path: the tree path to `last` (kNoVertex-free), then `tail` from its state.
  void recordPath(VertexId last, const std::vector<PlanControl>& tail, double cost, double seconds);
  PlanResult solve();
  void run();
  PlanStats stats() const;

  // ---- sst_steering.cpp: exact steering ----
  // Goal connection for the vertices added this round (nn_add); true if it improved the best.
  bool connectToGoal(double seconds);
  // Shortcuts of the best path, up to a few passes; true if it improved the best.
  bool refineBest(double seconds);
  // One shortcut (a tail into the goal, else an inner one); true if it improved the best.
  bool shortcutOnce(double seconds);
  // Whether the steering may spend another LP: a budget that grows with the iterations, in LP
  // solves (a deterministic unit).
  bool steeringBudgetLeft() const;
  // The states at the ends of `tail`'s controls as tree vertices from `from`, whose cost is
  // `cost` (SST's witness logic; stops at the first dominated one): the vertex ids, kNoVertex
  // from the first dominated one on.
  std::vector<VertexId> insertChain(VertexId from, const std::vector<PlanControl>& tail,
                                    const std::vector<Eigen::VectorXd>& states, double cost);
  // `tail` from tree vertex `attach` (cost-to-come t0) as the new best path, its states into the
  // tree (best_path.vertices names those that joined it).
  void adoptTail(VertexId attach, double t0, const std::vector<PlanControl>& tail,
                 const std::vector<Eigen::VectorXd>& states, double seconds);
  // The same from best_path state `from`.
  void takePath(std::size_t from, const std::vector<PlanControl>& tail,
                const std::vector<Eigen::VectorXd>& states, double seconds);
};

}  // namespace tie
