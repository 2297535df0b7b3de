#include "steering_lp.hpp"

// COIN-OR CLP rather than GLPK: CLP is EPL (GLPK's GPL would make every binary that links the
// engine GPL), its dual simplex re-solves from the previous basis after bound changes and
// appended rows, which is what the step-by-step search does hundreds of times per second, and
// its model can be grown and cut in place.
#include <ClpSimplex.hpp>
#include <CoinFinite.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

namespace tie::steering {
namespace {

const double kInf = COIN_DBL_MAX;
// Feasibility tolerance of the simplex: far below the margins of docs/steering.md (1e-9 relative
// and up), so that a solution CLP calls feasible re-simulates inside sets shrunk by them.
constexpr double kPrimalTolerance = 1e-9;
// Levels of the norm cones: the target's ball within a factor 1 + 1.9e-5 per tree level, each
// control piece's within 1 + 3e-4 (docs/steering.md, "The ball as a polytope").
constexpr int kTargetLevels = 8;
constexpr int kControlLevels = 6;
// startFinishOptions of ClpSimplex::dual: keep the work areas and the factorisation (1), reuse
// the factorisation (2) and skip the set-up (4) when only bounds changed since the last solve.
constexpr int kKeepWork = 1;
constexpr int kWarm = 1 | 2 | 4;

double finiteOr(double v, double inf) {
  return std::isfinite(v) ? v : inf;
}

}  // namespace

SteeringLp::SteeringLp(const ZeroOrderHold& zoh, const ControlSet& controls, const Box& bounds,
                       int hold)
    : n_(static_cast<int>(zoh.Phi.rows())),
      hold_(hold),
      ellipsoid_(controls.kind == ControlSet::Kind::ellipsoid),
      Phi_(zoh.Phi),
      bounds_(bounds),
      model_(std::make_unique<ClpSimplex>()) {
  u_middle_ = controls.middle();
  if (ellipsoid_) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(controls.shape);
    T_ = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
    G_ = zoh.Gu * T_;
    g_ = zoh.g + zoh.Gu * u_middle_;
    m_ = static_cast<int>(T_.cols());
  } else {
    G_ = zoh.Gu;
    g_ = zoh.g;
    m_ = static_cast<int>(zoh.Gu.cols());
    control_lower_ = controls.lower;
    control_upper_ = controls.upper;
  }
  lower_scale_ = bounds.lower.cwiseAbs().cwiseMax(1.0);
  upper_scale_ = bounds.upper.cwiseAbs().cwiseMax(1.0);
  x0_ = Eigen::VectorXd::Zero(n_);
  active_.assign(n_, false);

  ClpSimplex& lp = *model_;
  lp.setLogLevel(0);
  lp.setPrimalTolerance(kPrimalTolerance);
  lp.scaling(0);  // the rows are O(1) already; no rescaling work per solve
  lp.setOptimizationDirection(1.0);
  lp.createStatus();
  // d = y_0 - c, y_0, and the norm tree over d.
  LpBlock block(lp);
  std::vector<int> d(n_);
  for (int i = 0; i < n_; ++i) d[i] = block.addColumn(0.0, 0.0);
  y_col_ = {block.firstColumn() + n_};
  for (int i = 0; i < n_; ++i) block.addColumn(-kInf, kInf);
  for (int i = 0; i < n_; ++i) block.addRow(-kInf, kInf, {{d[i], 1.0}, {y_col_[0] + i, -1.0}});
  target_tree_ = addNormTree(block, d, kTargetLevels);
  block.appendTo(lp);
  lp.setObjectiveCoefficient(target_tree_.root, 1.0);
  step_row_ = {lp.getNumRows()};
  step_col_ = {lp.getNumCols()};
  if (ellipsoid_) {
    // The factor of a piece's tree, from a throwaway block (the trees are all alike).
    ClpSimplex scratch;
    LpBlock probe(scratch);
    std::vector<int> z(m_);
    for (int j = 0; j < m_; ++j) z[j] = probe.addColumn(-1.0, 1.0);
    control_factor_ = addNormTree(probe, z, kControlLevels).factor;
  }
  applyStateBounds();
}

SteeringLp::~SteeringLp() = default;
SteeringLp::SteeringLp(SteeringLp&&) noexcept = default;
SteeringLp& SteeringLp::operator=(SteeringLp&&) noexcept = default;

void SteeringLp::setStart(const Eigen::VectorXd& x0) {
  x0_ = x0;
  const int y = y_col_[steps_];
  for (int r = 0; r < n_; ++r) model_->setColumnBounds(y + r, x0_[r], x0_[r]);
}

void SteeringLp::setTarget(const Eigen::VectorXd& center, const std::vector<bool>& active) {
  active_ = active;
  // Rows and columns 0 .. n-1 are d's: d_i = y_0,i - c_i, or nothing outside the target.
  for (int i = 0; i < n_; ++i) {
    if (active_[i]) {
      model_->setRowBounds(i, -center[i], -center[i]);
      setColumn(i, -kInf, kInf);
    } else {
      model_->setRowBounds(i, -kInf, kInf);
      setColumn(i, 0.0, 0.0);
    }
  }
}

// State bounds (widened or shrunk) for y_0 .. y_{N-1}, x0 for y_N, free past the start. A
// nonbasic column keeps a status that its new bounds allow; when the start moves, the old
// start (nonbasic, fixed) and the new one (basic, a state until now) swap their statuses, so the
// basis stays one of the same motion instead of a state jumping to a bound.
void SteeringLp::setColumn(int c, double lo, double up, std::vector<int>* unfixed,
                           std::vector<int>* fixed) {
  ClpSimplex& lp = *model_;
  // Unchanged bounds are left alone: every change costs CLP work at the next solve.
  if (lp.getColLower()[c] == lo && lp.getColUpper()[c] == up) return;
  lp.setColumnBounds(c, lo, up);
  const ClpSimplex::Status st = lp.getColumnStatus(c);
  if (st == ClpSimplex::basic) {
    if (lo == up && fixed != nullptr) fixed->push_back(c);
    return;
  }
  const bool has_lower = lo > -kInf, has_upper = up < kInf;
  if (lo == up) {
    lp.setColumnStatus(c, ClpSimplex::isFixed);
    return;
  }
  if (st == ClpSimplex::isFixed && unfixed != nullptr) unfixed->push_back(c);
  // A nonbasic status its bounds allow: at a finite bound (the one it was at if it still
  // exists), else free.
  if (st == ClpSimplex::atUpperBound && has_upper) return;
  if (st == ClpSimplex::atLowerBound && has_lower) return;
  lp.setColumnStatus(c, has_lower   ? ClpSimplex::atLowerBound
                        : has_upper ? ClpSimplex::atUpperBound
                                    : ClpSimplex::isFree);
}

void SteeringLp::applyStateBounds() {
  ClpSimplex& lp = *model_;
  std::vector<int> unfixed, fixed;  // nonbasic fixed columns now free to move; basic ones now fixed
  const auto set = [&](int c, double lo, double up) { setColumn(c, lo, up, &unfixed, &fixed); };
  for (int i = 0; i <= capacity_; ++i) {
    const int y = y_col_[i];
    for (int r = 0; r < n_; ++r) {
      if (i < steps_) {
        set(y + r, finiteOr(bounds_.lower[r] - sets_.state_widen * lower_scale_[r], -kInf),
            finiteOr(bounds_.upper[r] + sets_.state_widen * upper_scale_[r], kInf));
      } else if (i == steps_) {
        set(y + r, x0_[r], x0_[r]);
      } else {
        set(y + r, -kInf, kInf);
      }
    }
  }
  for (std::size_t k = 0; k < std::min(unfixed.size(), fixed.size()); ++k) {
    lp.setColumnStatus(unfixed[k], ClpSimplex::basic);
    lp.setColumnStatus(fixed[k], ClpSimplex::isFixed);
  }
}

void SteeringLp::setSets(const LpSets& sets) {
  sets_ = sets;
  setColumn(target_tree_.root, 0.0, std::max(0.0, sets_.target));
  for (const int root : piece_root_) setColumn(root, 0.0, std::max(0.0, sets_.control));
  applyStateBounds();
}

void SteeringLp::setSteps(int steps) {
  // Room for a few more steps at once: a search usually goes on upwards, and every growth costs a
  // fresh factorisation.
  if (steps > capacity_) appendSteps(steps + hold_ * std::max(2, steps / (4 * hold_)));
  steps_ = steps;
  applyStateBounds();
}

void SteeringLp::trim(int steps) {
  if (capacity_ <= 2 * steps + 32) return;
  dropWork();
  ClpSimplex& lp = *model_;
  std::vector<int> which;
  for (int r = step_row_[steps]; r < lp.getNumRows(); ++r) which.push_back(r);
  lp.deleteRows(static_cast<int>(which.size()), which.data());
  which.clear();
  for (int c = step_col_[steps]; c < lp.getNumCols(); ++c) which.push_back(c);
  lp.deleteColumns(static_cast<int>(which.size()), which.data());
  const int pieces = (steps + hold_ - 1) / hold_;
  piece_col_.resize(pieces);
  if (ellipsoid_) piece_root_.resize(pieces);
  step_row_.resize(steps + 1);
  step_col_.resize(steps + 1);
  y_col_.resize(steps + 1);
  capacity_ = steps;
  steps_ = std::min(steps_, steps);
  rebuilt_ = true;
  applyStateBounds();
}

// The work areas and factorisation CLP kept for warm solves describe the old size: they go
// before rows or columns are added or deleted (kept, they made later solves wrong).
void SteeringLp::dropWork() {
  model_->setWhatsChanged(0);
  rebuilt_ = true;
}

void SteeringLp::appendSteps(int to) {
  dropWork();
  ClpSimplex& lp = *model_;
  LpBlock block(lp);
  // Step by step: the piece's controls and norm tree (rows and columns), y_{i+1}, the step's
  // rows. So the rows and columns of steps >= i are exactly those from step_row_[i] and
  // step_col_[i] on, which is what trim() cuts.
  for (int i = capacity_; i < to; ++i) {
    step_col_.resize(i + 1);
    step_row_.resize(i + 1);
    step_col_[i] = block.firstColumn() + block.columns();
    step_row_[i] = block.firstRow() + block.rows();
    if (i % hold_ == 0) {
      piece_col_.push_back(step_col_[i]);
      if (ellipsoid_) {
        std::vector<int> z(m_);
        for (int j = 0; j < m_; ++j) z[j] = block.addColumn(-1.0, 1.0);
        piece_root_.push_back(addNormTree(block, z, kControlLevels).root);
      } else {
        for (int j = 0; j < m_; ++j) block.addColumn(control_lower_[j], control_upper_[j]);
      }
    }
    const int pc = piece_col_[i / hold_];
    y_col_.push_back(block.firstColumn() + block.columns());
    for (int r = 0; r < n_; ++r) block.addColumn(-kInf, kInf);
    for (int r = 0; r < n_; ++r) {
      std::vector<LpBlock::Entry> e{{y_col_[i] + r, 1.0}};
      for (int c = 0; c < n_; ++c) {
        if (Phi_(r, c) != 0.0) e.push_back({y_col_[i + 1] + c, -Phi_(r, c)});
      }
      for (int j = 0; j < m_; ++j) {
        if (G_(r, j) != 0.0) e.push_back({pc + j, -G_(r, j)});
      }
      block.addRow(g_[r], g_[r], e);
    }
  }
  block.appendTo(lp);
  // A basis for the new block: the states basic and the step rows' slacks nonbasic (one basic
  // per row, as appendTo's slack basis had); the cone rows keep their slacks.
  for (int i = capacity_; i < to; ++i) {
    const int first_step_row = (i + 1 < to ? step_row_[i + 1] : lp.getNumRows()) - n_;
    for (int r = 0; r < n_; ++r) {
      lp.setColumnStatus(y_col_[i + 1] + r, ClpSimplex::basic);
      lp.setRowStatus(first_step_row + r, ClpSimplex::isFixed);
    }
  }
  step_row_.push_back(lp.getNumRows());
  step_col_.push_back(lp.getNumCols());
  capacity_ = to;
  rebuilt_ = true;
  for (const int root : piece_root_) setColumn(root, 0.0, std::max(0.0, sets_.control));
}

LpOutcome SteeringLp::solve() {
  ClpSimplex& lp = *model_;
  for (int attempt = 0; attempt < 2; ++attempt) {
    ++solves_;
    if (attempt == 1) {  // no verdict from the warm start: from scratch
      dropWork();
      lp.allSlackBasis(true);
    }
    lp.dual(0, rebuilt_ ? kKeepWork : kWarm);
    rebuilt_ = false;
    if (lp.status() == 0) return LpOutcome::feasible;
    if (lp.status() == 1) {
      // With an ellipsoidal U (a norm tree per piece) CLP's dual simplex was seen to end in
      // "infeasible" on feasible LPs, from warm and from fresh starts alike, where its primal
      // simplex finds the feasible point (tests/test_zoh_steering.cpp, EllipsoidSystems). The
      // lower bound rests on this verdict, so there it needs both.
      if (ellipsoid_) {
        ++solves_;
        lp.primal(0, kKeepWork);
        if (lp.status() == 0) return LpOutcome::feasible;
        if (lp.status() != 1) return LpOutcome::unknown;
      }
      return LpOutcome::infeasible;
    }
  }
  return LpOutcome::unknown;
}

double SteeringLp::objective() const {
  return model_->primalColumnSolution()[target_tree_.root];
}

std::vector<Eigen::VectorXd> SteeringLp::pieceControls() const {
  const double* x = model_->primalColumnSolution();
  const int pieces = steps_ / hold_;
  std::vector<Eigen::VectorXd> out(pieces);
  for (int p = 0; p < pieces; ++p) {
    const int c = piece_col_[p];
    if (ellipsoid_) {
      out[pieces - 1 - p] = u_middle_ + T_ * Eigen::Map<const Eigen::VectorXd>(x + c, m_);
    } else {
      out[pieces - 1 - p] = Eigen::Map<const Eigen::VectorXd>(x + c, m_);
    }
  }
  return out;  // piece p counts back from the end
}

}  // namespace tie::steering
