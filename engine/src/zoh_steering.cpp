#include "tie/engine/zoh_steering.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "reach_screen.hpp"
#include "steering_lp.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"
#include "tie/engine/limits.hpp"

namespace tie {

using input::numberText;
using steering::LpOutcome;
using steering::LpSets;

namespace {

// The outer polytopes are widened by this (relative) against round-off, so that an LP verdict
// "infeasible" stays a proof for the exact sets.
constexpr double kOuterMargin = 1e-7;
// The inner polytopes are shrunk by these in turn while a re-simulated candidate lands a hair
// outside the exact sets (docs/steering.md, "Margins").
constexpr double kInnerMargins[] = {1e-7, 1e-6, 1e-5};

std::string entryCount(Eigen::Index k) {
  return std::to_string(k) + (k == 1 ? " entry" : " entries");
}

void checkFiniteEntries(const Eigen::VectorXd& v, const std::string& field) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw InputError(field + ": entry " + std::to_string(i) + " is " + numberText(v[i]) +
                       " (expected a finite number)");
  }
}

void checkSteeringControls(const ControlSet& u, Eigen::Index m) {
  if (u.kind == ControlSet::Kind::box) {
    if (u.lower.size() != m || u.upper.size() != m)
      throw InputError("controls: the box has " + entryCount(u.lower.size()) + " and " +
                       entryCount(u.upper.size()) + ", the system " + std::to_string(m) +
                       " inputs");
    checkFiniteEntries(u.lower, "controls.lower");
    checkFiniteEntries(u.upper, "controls.upper");
    if ((u.lower.array() > u.upper.array()).any())
      throw InputError("controls: lower > upper in some coordinate");
    return;
  }
  if (u.center.size() != m || u.shape.rows() != m || u.shape.cols() != m)
    throw InputError("controls: the ellipsoid is not of dimension " + std::to_string(m) +
                     " (the system's inputs)");
  checkFiniteEntries(u.center, "controls.center");
  if (!u.shape.allFinite() || Eigen::LLT<Eigen::MatrixXd>(u.shape).info() != Eigen::Success)
    throw InputError("controls.shape: not a finite positive definite matrix");
}

}  // namespace

bool SteerTarget::contains(const Eigen::VectorXd& x) const {
  double sum = 0.0;
  if (indices.empty()) {
    sum = (x - center).squaredNorm();
  } else {
    for (std::size_t j = 0; j < indices.size(); ++j) {
      const double d = x[indices[j]] - center[static_cast<Eigen::Index>(j)];
      sum += d * d;
    }
  }
  return sum <= radius * radius;
}

struct ZohSteering::Impl {
  // Checked before every N of a search: when it holds, the search ends, nothing found.
  std::function<bool()> interrupt;
  LinearSystem system;
  ZeroOrderHold zoh;
  Box bounds;
  int hold = 1;
  steering::SteeringLp lp;
  steering::ReachScreen screen;

  Impl(const LinearSystem& s, double dt, const Box& b, int h)
      : system(s),
        zoh(s, dt),
        bounds(b),
        hold(h),
        lp(zoh, s.controls, b, h),
        screen(zoh, s.controls, h) {}

  int n() const { return system.stateDimension(); }

  // The target in the LP's terms: the centre over all n coordinates and which are constrained.
  struct Resolved {
    Eigen::VectorXd center;
    std::vector<int> indices;
    std::vector<bool> active;
    double radius = 0.0;
  };

  Resolved check(const Eigen::VectorXd& x0, const SteerTarget& t, int max_steps) const;
  struct Search {
    int lower = -1;
    bool exact = false;
    SteerResult result;
  };
  Search search(const Eigen::VectorXd& x0, const SteerTarget& target, int max_steps);
  bool verify(const Eigen::VectorXd& x0, const SteerTarget& target, int steps,
              SteerResult& out) const;
  Eigen::VectorXd intoU(Eigen::VectorXd u) const;
};

ZohSteering::Impl::Resolved ZohSteering::Impl::check(const Eigen::VectorXd& x0,
                                                     const SteerTarget& t, int max_steps) const {
  if (x0.size() != n())
    throw InputError("x0: " + entryCount(x0.size()) + ", expected " + std::to_string(n()) +
                     " (the state dimension)");
  checkFiniteEntries(x0, "x0");
  Resolved r;
  r.active.assign(n(), false);
  if (t.indices.empty()) {
    for (int i = 0; i < n(); ++i) r.indices.push_back(i);
  } else {
    for (std::size_t j = 0; j < t.indices.size(); ++j) {
      const int i = t.indices[j];
      if (i < 0 || i >= n())
        throw InputError("target.indices: " + std::to_string(i) +
                         " is not a state coordinate (expected 0 to " + std::to_string(n() - 1) +
                         ")");
      if (j > 0 && i <= t.indices[j - 1])
        throw InputError("target.indices: not strictly increasing (" + std::to_string(i) +
                         " after " + std::to_string(t.indices[j - 1]) + ")");
      r.indices.push_back(i);
    }
  }
  const auto k = static_cast<Eigen::Index>(r.indices.size());
  if (t.center.size() != k)
    throw InputError("target.center: " + entryCount(t.center.size()) + ", expected " +
                     std::to_string(k) + " (one per target coordinate)");
  checkFiniteEntries(t.center, "target.center");
  if (!(t.radius >= 0.0) || !std::isfinite(t.radius))
    throw InputError("target.radius: " + numberText(t.radius) + " is not a finite number >= 0");
  if (max_steps < 0 || max_steps > kMaxSteerSteps)
    throw InputError("max_steps: " + std::to_string(max_steps) + " is outside 0 .. " +
                     std::to_string(kMaxSteerSteps) + " (kMaxSteerSteps)");
  const std::int64_t m = system.controlDimension();
  const std::int64_t entries = std::int64_t(max_steps) * n() * (n() + 2 * m + 1);
  if (entries > kMaxSteerEntries)
    throw InputError("max_steps: " + std::to_string(max_steps) + " steps x " + std::to_string(n()) +
                     " x (" + std::to_string(n()) + " + 2 x " + std::to_string(m) +
                     " + 1) = " + std::to_string(entries) + " LP entries is above the maximum of " +
                     std::to_string(kMaxSteerEntries) + " (kMaxSteerEntries)");
  r.center = Eigen::VectorXd::Zero(n());
  for (Eigen::Index j = 0; j < k; ++j) {
    r.center[r.indices[j]] = t.center[j];
    r.active[r.indices[j]] = true;
  }
  r.radius = t.radius;
  return r;
}

Eigen::VectorXd ZohSteering::Impl::intoU(Eigen::VectorXd u) const {
  const ControlSet& U = system.controls;
  if (U.kind == ControlSet::Kind::box) return u.cwiseMax(U.lower).cwiseMin(U.upper);
  // The LP's point is inside U up to round-off: pull it towards the centre until the exact test
  // passes (a relative step of a few ulps per round).
  for (double shrink = 1.0 - 1e-15; !U.contains(u, 0.0); shrink *= 1.0 - 1e-12) {
    const Eigen::VectorXd d = u - U.center;
    const double q = std::sqrt(d.dot(U.shape.ldlt().solve(d)));
    u = U.center + d * (shrink / std::max(q, 1.0));
  }
  return u;
}

bool ZohSteering::Impl::verify(const Eigen::VectorXd& x0, const SteerTarget& target, int steps,
                               SteerResult& out) const {
  const std::vector<Eigen::VectorXd> pieces = lp.pieceControls();
  out.controls.clear();
  out.states.assign(1, x0);
  for (const Eigen::VectorXd& raw : pieces) {
    const Eigen::VectorXd u = intoU(raw);
    for (int j = 0; j < hold; ++j) {
      out.controls.push_back(u);
      out.states.push_back(zoh.apply(out.states.back(), u));
      if (!bounds.contains(out.states.back())) return false;
    }
  }
  if (!target.contains(out.states.back())) return false;
  out.found = true;
  out.steps = steps;
  return true;
}

ZohSteering::Impl::Search ZohSteering::Impl::search(const Eigen::VectorXd& x0,
                                                    const SteerTarget& target, int max_steps) {
  const Resolved t = check(x0, target, max_steps);
  const double r = t.radius;
  // The outer sets are widened relative to the radius and to the centre's magnitude, so that a
  // zero radius too leaves room for the round-off of the LP's rows.
  const double slack = kOuterMargin * std::max(1.0, t.center.cwiseAbs().maxCoeff());
  const LpSets outer{.state_widen = kOuterMargin,
                     .target = r * (1.0 + kOuterMargin) + slack,
                     .control = 1.0 + kOuterMargin};
  const auto inner = [&](double margin) {
    return LpSets{.state_widen = -margin,
                  .target = r * (1.0 - margin) / lp.targetFactor(),
                  .control = (1.0 - margin) / lp.controlFactor()};
  };

  Search s;
  lp.setStart(x0);
  lp.setTarget(t.center, t.active);
  screen.start(x0);
  // N = 0: x0 itself, against the outer set and the exact ball.
  {
    double sq = 0.0;
    for (const int i : t.indices) sq += (x0[i] - t.center[i]) * (x0[i] - t.center[i]);
    if (std::sqrt(sq) <= outer.target) s.lower = 0;
    if (target.contains(x0)) {
      s.result = {true, 0, {}, {x0}};
      s.exact = true;
      return s;
    }
  }
  for (int steps = hold; steps <= max_steps; steps += hold) {
    if (interrupt && interrupt()) break;
    screen.advance();
    if (!screen.mayReach(t.center, t.indices, r)) continue;
    lp.setSteps(steps);
    lp.setSets(outer);
    const LpOutcome outcome = lp.solve();
    if (outcome == LpOutcome::infeasible) continue;
    if (s.lower < 0) s.lower = steps;
    if (outcome != LpOutcome::feasible) continue;
    if (verify(x0, target, steps, s.result)) {
      s.exact = s.lower == steps;
      break;
    }
    // The inner LP's feasible set lies inside the outer one, so its nearest end is no nearer:
    // skip it when the outer one's is already past the inner bound.
    const double nearest = lp.objective();
    bool found = false;
    for (const double margin : kInnerMargins) {
      const LpSets sets = inner(margin);
      if (nearest > sets.target * (1.0 + 1e-9)) break;
      lp.setSets(sets);
      if (lp.solve() != LpOutcome::feasible) break;
      if ((found = verify(x0, target, steps, s.result))) break;
    }
    if (found) break;
  }
  if (!s.result.found) s.result = SteerResult{};
  lp.trim(s.result.found ? s.result.steps : hold);
  return s;
}

ZohSteering::ZohSteering(const LinearSystem& system, double dt, const Box& state_bounds, int hold) {
  const Eigen::Index n = system.A.rows();
  if (system.A.cols() != n || system.B.rows() != n || system.c.size() != n)
    throw InputError("system: A, B and c do not have the same number of rows");
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InputError("dt: " + numberText(dt) + " is not a finite number > 0");
  if (hold < 1) throw InputError("hold: " + std::to_string(hold) + " is less than 1");
  if (state_bounds.lower.size() != n || state_bounds.upper.size() != n)
    throw InputError("state_bounds: " + entryCount(state_bounds.lower.size()) + " and " +
                     entryCount(state_bounds.upper.size()) + ", expected " + std::to_string(n) +
                     " (the state dimension)");
  if ((state_bounds.lower.array() > state_bounds.upper.array()).any())
    throw InputError("state_bounds: lower > upper in some coordinate");
  checkSteeringControls(system.controls, system.B.cols());
  impl_ = std::make_unique<Impl>(system, dt, state_bounds, hold);
}

ZohSteering::~ZohSteering() = default;
ZohSteering::ZohSteering(ZohSteering&&) noexcept = default;
ZohSteering& ZohSteering::operator=(ZohSteering&&) noexcept = default;

int ZohSteering::stateDimension() const {
  return impl_->n();
}
double ZohSteering::dt() const {
  return impl_->zoh.dt;
}
int ZohSteering::hold() const {
  return impl_->hold;
}
const ZeroOrderHold& ZohSteering::zeroOrderHold() const {
  return impl_->zoh;
}
long ZohSteering::lpSolves() const {
  return impl_->lp.solves();
}

void ZohSteering::setInterrupt(std::function<bool()> interrupt) {
  impl_->interrupt = std::move(interrupt);
}

SteerResult ZohSteering::steer(const Eigen::VectorXd& x0, const SteerTarget& target,
                               int max_steps) {
  return impl_->search(x0, target, max_steps).result;
}

MinimumTime ZohSteering::minimumTime(const Eigen::VectorXd& x0, const SteerTarget& target,
                                     int max_steps) {
  const Impl::Search s = impl_->search(x0, target, max_steps);
  const double dt = impl_->zoh.dt;
  MinimumTime out;
  out.steps_lower = s.lower;
  out.lower = s.lower >= 0 ? dt * s.lower : dt * ((max_steps / impl_->hold + 1) * impl_->hold);
  out.steps_upper = s.result.found ? s.result.steps : -1;
  out.upper = s.result.found ? dt * s.result.steps : std::numeric_limits<double>::infinity();
  out.exact = s.exact;
  return out;
}

}  // namespace tie
