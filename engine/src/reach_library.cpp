#include "tie/engine/reach_library.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ellipsoid_recursion.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/parallel_jobs.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/reach_limits.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace tie {

std::string toString(ReachMethod method) {
  return method == ReachMethod::ellipsoid ? "ellipsoid" : "sphere";
}

ReachMethod parseReachMethod(const std::string& text, const std::string& name) {
  if (text == "ellipsoid") return ReachMethod::ellipsoid;
  if (text == "sphere") return ReachMethod::sphere;
  throw InputError(name + ": unknown method '" + text + "' (expected ellipsoid or sphere)");
}

void ReachOptions::validate(int n, const input::Reporter& r) const {
  input::checkPositive(r, delta, "delta");
  input::checkFinite(r, horizon, "horizon");
  if (!(horizon > delta))
    r.fail("horizon", "must be greater than delta = " + input::numberText(delta) + ", got " +
                          input::numberText(horizon));
  input::checkAtLeast(r, directions, int(limits::kDirections.min), "directions");
  input::checkAtLeast(r, substeps, int(limits::kSubsteps.min), "substeps");
  input::checkPositive(r, start_radius, "start_radius");
  input::checkInRange(r, weight_floor, 0.0, 1.0, "weight_floor");
  if (!(weight_floor > 0.0)) r.fail("weight_floor", "must be positive, got 0");
  if (const std::string why = reachOptionsViolation(*this, n); !why.empty()) r.fail("", why);
}

ReachOptions ReachOptions::fromParams(const TieParams& params) {
  ReachOptions options;
  options.delta = params.delta;
  options.horizon = params.horizon;
  options.directions = params.directions;
  return options;
}

namespace {

// (e^{a t} - 1) / a, and t when a = 0: the Gronwall growth factor.
double growth(double a, double t) {
  return a > 0.0 ? std::expm1(a * t) / a : t;
}

// (e^{a t} - 1) / a - t, computed without cancellation for small a t.
double growthMinusLinear(double a, double t) {
  const double x = a * t;
  if (x == 0.0) return 0.0;
  if (x < 1e-3) {
    // x^2/2 + x^3/6 + x^4/24 + x^5/120, truncation error < x^6/700 (relative ~1e-19).
    return t * (x / 2.0 + x * x / 6.0 + x * x * x / 24.0 + x * x * x * x / 120.0) * (1.0 + 1e-12);
  }
  return (std::expm1(x) - x) / a;
}

// The system as seen by one recursion: forward (sign = +1) or time-reversed (sign = -1).
struct SignedSystem {
  Eigen::MatrixXd A, B;
  Eigen::VectorXd drift;  // B p + c, with signs
};

SignedSystem signedSystem(const LinearSystem& sys, double sign) {
  const Eigen::VectorXd p = sys.controls.middle();
  return {sign * sys.A, sign * sys.B, sign * (sys.B * p + sys.c)};
}

// Exact centres q(t_k), k = 0 .. last, from the augmented exponential over one grid step.
std::vector<Eigen::VectorXd> exactCenters(const SignedSystem& s, const Eigen::VectorXd& x0,
                                          double delta, int last) {
  const Eigen::Index n = s.A.rows();
  const ZeroOrderHold zoh(s.A, Eigen::MatrixXd::Zero(n, 0), s.drift, delta);
  std::vector<Eigen::VectorXd> centers{x0};
  centers.reserve(last + 1);
  for (int k = 1; k <= last; ++k) centers.push_back(zoh.Phi * centers.back() + zoh.g);
  return centers;
}

detail::RecursionSystem recursionSystem(const LinearSystem& sys, const SignedSystem& s,
                                        const Eigen::MatrixXd& Q0, const ReachOptions& opt,
                                        int last) {
  const double dt = opt.delta / opt.substeps;
  const double normA = spectralNorm(sys.A);
  const double bracket = growthMinusLinear(normA, dt);
  detail::RecursionSystem r;
  r.Phi = matrixExponential(s.A * dt);
  r.Q0 = Q0;
  r.substeps = opt.substeps;
  r.last_index = last;
  if (sys.controls.kind == ControlSet::Kind::box) {
    // One segment per input: {b_i v : |v| <= dt a_i} = E(0, (dt a_i)^2 b_i b_i^T).
    const Eigen::VectorXd a = sys.controls.halfWidths();
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      const Eigen::VectorXd w = dt * a[i] * s.B.col(i);
      if (w.squaredNorm() > 0.0) r.pieces.push_back(w * w.transpose());
      r.rho += a[i] * s.B.col(i).norm() * bracket;
    }
  } else {
    const Eigen::MatrixXd G = dt * dt * s.B * sys.controls.shape * s.B.transpose();
    if (G.trace() > 0.0) r.pieces.push_back(0.5 * (G + G.transpose()));
    r.rho = spectralNorm(s.B) * sys.controls.radius() * bracket;
  }
  return r;
}

// The initial directions l0 of the direction-tight families: evenly spread half-circle angles in
// 2-D; a fixed pseudo-random set of unit vectors in higher dimensions.
std::vector<Eigen::VectorXd> initialDirections(int n, int count) {
  std::vector<Eigen::VectorXd> dirs;
  if (n == 2) {
    for (int i = 0; i < count; ++i) {
      const double angle = std::numbers::pi * i / count;
      Eigen::VectorXd l(2);
      l << std::cos(angle), std::sin(angle);
      dirs.push_back(std::move(l));
    }
    return dirs;
  }
  RandomStream rng(0x71e5eedULL, static_cast<std::uint64_t>(n));
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd l(n);
    do {
      for (int j = 0; j < n; ++j) l[j] = rng.normal();
    } while (l.norm() < 1e-3);
    dirs.push_back(l.normalized());
  }
  return dirs;
}

std::string timeLabel(double t) {
  std::ostringstream out;
  out << t;
  return out.str();
}

// The inputs of a library, refused with InputError before any work (limits.hpp): the model with
// the problem checks' own messages, then the options.
void checkLibraryInputs(const LinearSystem& sys, const Eigen::VectorXd& start,
                        const GoalRegion& goal, const AxisEllipsoid& goal_set,
                        const ReachOptions& opt) {
  validateModel(sys, start, goal, "reach");
  opt.validate(int(sys.A.rows()), input::Reporter("reach"));
  const double radius = reachRadiusBound(sys, start, goal_set, opt.horizon);
  if (!(radius <= kMaxReachRadius))
    throw InputError("reach: horizon: the reachable sets over " + timeLabel(opt.horizon) +
                     " s may reach a radius of " + timeLabel(radius) +
                     " (Gronwall bound, ||A|| = " + timeLabel(spectralNorm(sys.A)) +
                     "), above the maximum of " + timeLabel(kMaxReachRadius));
}

}  // namespace

double goalInflation(const LinearSystem& sys, const AxisEllipsoid& goal, double delta) {
  const double normA = spectralNorm(sys.A);
  const Eigen::VectorXd p = sys.controls.middle();
  const double beta = (sys.A * goal.center + sys.B * p + sys.c).norm() +
                      normA * goal.axes.maxCoeff() + sys.maxInputSpeed();
  return beta * growth(normA, delta);
}

int ReachLibrary::nearestIndex(double t) const {
  // Clamped as a double: an index beyond int range must not wrap.
  return static_cast<int>(std::round(std::clamp(t / options_.delta, 0.0, double(lastIndex()))));
}

double ReachLibrary::lowerBound(const Eigen::Ref<const Eigen::VectorXd>& start) const {
  if (start.size() != dimension_) {
    throw std::invalid_argument("ReachLibrary::lowerBound: the start has " +
                                std::to_string(start.size()) + " coordinates, the library " +
                                std::to_string(dimension_));
  }
  const Eigen::VectorXd x = start;
  for (int k = 0; k <= lastIndex(); ++k) {
    if (backward(k).contains(x)) return k * delta();
  }
  return -1.0;
}

ReachLibrary ReachLibrary::build(const Problem& problem, const ReachOptions& options) {
  validateModel(problem.system, problem.start, problem.goal, "reach");
  const Box& bounds = problem.state_bounds;
  if (problem.goal.partial() &&
      (bounds.lower.size() != problem.start.size() || bounds.upper.size() != problem.start.size() ||
       !(bounds.lower.array() <= bounds.upper.array()).all())) {
    throw InputError(
        "reach: state_bounds: not a box of the state's dimension, which a goal on "
        "some coordinates needs (its free coordinates range over it)");
  }
  return build(problem.system, problem.start, problem.goal,
               outerGoalEllipsoid(problem.goal, problem.state_bounds), options);
}

ReachLibrary ReachLibrary::build(const LinearSystem& sys, const Eigen::VectorXd& start,
                                 const GoalRegion& goal, const ReachOptions& options) {
  if (goal.partial()) {
    throw InputError(
        "reach: goal.indices: a goal on some coordinates needs the state bounds (its free "
        "coordinates range over them): build the library from the Problem");
  }
  return build(sys, start, goal, outerGoalEllipsoid(goal, Box{}), options);
}

ReachLibrary ReachLibrary::build(const LinearSystem& sys, const Eigen::VectorXd& start,
                                 const GoalRegion& goal, const AxisEllipsoid& goal_set,
                                 const ReachOptions& opt) {
  checkLibraryInputs(sys, start, goal, goal_set, opt);

  ReachLibrary lib;
  const int n = sys.stateDimension();
  lib.dimension_ = n;
  lib.options_ = opt;
  const int last = static_cast<int>(std::ceil(opt.horizon / opt.delta - 1e-9));
  lib.goal_inflation_ = opt.inflate_goal ? tie::goalInflation(sys, goal_set, opt.delta) : 0.0;
  lib.inflated_goal_ = {goal_set.center, goal_set.axes.array() + lib.goal_inflation_};

  const SignedSystem fwd = signedSystem(sys, +1.0), bwd = signedSystem(sys, -1.0);
  const auto fwd_centers = exactCenters(fwd, start, opt.delta, last);
  const auto bwd_centers = exactCenters(bwd, goal_set.center, opt.delta, last);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  // The sphere bound carries a ball: the inflated goal's largest axis.
  const double r0 = lib.inflated_goal_.axes.maxCoeff();
  const Eigen::MatrixXd goal_shape = lib.inflated_goal_.axes.array().square().matrix().asDiagonal();

  // Member shapes per grid point: families[f][k], forward families first.
  std::vector<std::vector<detail::FactoredShape>> fwd_shapes, bwd_shapes;
  if (opt.method == ReachMethod::sphere) {
    // Paper eq. (sphere): radius (e^{||A|| t} - 1) ||B|| u_max / ||A||, about the exact centre,
    // plus the start / goal ball carried by e^{||A|| t}.
    const double normA = spectralNorm(sys.A), normB = spectralNorm(sys.B);
    const double umax = sys.controls.radius();
    fwd_shapes.resize(1);
    bwd_shapes.resize(1);
    for (int k = 0; k <= last; ++k) {
      const double t = k * opt.delta, carry = std::exp(normA * t);
      const double input = growth(normA, t) * normB * umax;
      const double rf = input + carry * opt.start_radius, rb = input + carry * r0;
      fwd_shapes[0].push_back(detail::factorShape(rf * rf * I));
      bwd_shapes[0].push_back(detail::factorShape(rb * rb * I));
    }
  } else {
    const auto rec_f =
        recursionSystem(sys, fwd, opt.start_radius * opt.start_radius * I, opt, last);
    const auto rec_b = recursionSystem(sys, bwd, goal_shape, opt, last);
    const auto dirs = initialDirections(n, opt.directions);
    const int families = 1 + opt.directions;
    fwd_shapes.resize(families);
    bwd_shapes.resize(families);
    // Every family is an independent recursion: run them in parallel (the result does not depend
    // on the schedule).
    parallelJobs(std::size_t(2 * families), 1, [&](std::size_t index) {
      const int job = static_cast<int>(index);
      const bool forward = job < families;
      const int f = forward ? job : job - families;
      const Eigen::VectorXd* l = f == 0 ? nullptr : &dirs[f - 1];
      (forward ? fwd_shapes : bwd_shapes)[f] =
          detail::runRecursion(forward ? rec_f : rec_b, l, opt.weight_floor);
    });
  }

  lib.forward_.resize(last + 1);
  lib.backward_.resize(last + 1);
  const int families = static_cast<int>(fwd_shapes.size());
  parallelJobs(std::size_t(2 * (last + 1)), 1, [&](std::size_t index) {
    const int job = static_cast<int>(index);
    const bool forward = job <= last;
    const int k = forward ? job : job - (last + 1);
    const auto& shapes = forward ? fwd_shapes : bwd_shapes;
    const auto& center = forward ? fwd_centers[k] : bwd_centers[k];
    std::vector<Ellipsoid> members;
    members.reserve(families);
    for (int f = 0; f < families; ++f) {
      const detail::FactoredShape& shape = shapes[f][k];
      if (!shape.ok) {
        throw EngineError(std::string(forward ? "forward set at t = " : "backward set at h = ") +
                          timeLabel(k * opt.delta) + ", ellipsoid " + std::to_string(f) +
                          (f == 0 ? " (trace weights)" : " (direction " + std::to_string(f) + ")") +
                          ": shape is not positive definite or not finite (Cholesky failed)");
      }
      members.push_back(Ellipsoid::fromFactors(center, shape.chol, shape.inv_chol, shape.log_det,
                                               shape.bounding_radius));
    }
    (forward ? lib.forward_ : lib.backward_)[k] = ReachSet(std::move(members));
  });
  return lib;
}

}  // namespace tie
