#include "tie/planners/problem_preflight.hpp"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <mutex>
#include <numbers>
#include <set>

#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"
#include "tie/planners/workspace_collision.hpp"

namespace tie {
namespace {

using input::elementPath;
using input::numberText;

std::string vectorText(const Eigen::VectorXd& x) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < x.size(); ++i) s += (i ? ", " : "") + numberText(x[i]);
  return s + "]";
}

// The fixed sequence of the goal's spread points: SplitMix64, so that the points do not depend on
// the standard library's distributions.
class FixedSequence {
 public:
  double uniform() {  // in (0, 1)
    state_ += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return (double(z >> 11) + 0.5) / 9007199254740992.0;
  }
  double normal() {  // Box-Muller
    return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * std::numbers::pi * uniform());
  }

 private:
  std::uint64_t state_ = 0;
};

template <class WorkspaceT>
std::string workspaceBoxAt(const WorkspaceT& w, const std::string& path, const Eigen::VectorXd& x) {
  if (!WorkspaceCollision(w).collides(x)) return "";
  // Which box: each on its own (only on the way to a refusal, so the cost does not matter).
  for (std::size_t k = 0; k < w.boxes.size(); ++k) {
    WorkspaceT one = w;
    one.boxes = {w.boxes[k]};
    if (WorkspaceCollision(one).collides(x)) return elementPath(path, Eigen::Index(k));
  }
  return path;
}

// "lies in obstacles.state_boxes[0]", or how the checker refuses it otherwise.
std::string refusalOf(const Problem& p, const Eigen::VectorXd& x) {
  const std::string at = obstacleAt(p, x);
  if (at.empty()) return "is refused by the validity checker";
  return at.starts_with("outside") ? "lies " + at : "lies in " + at;
}

void checkStart(const Problem& p, const StateValidityChecker& validity) {
  if (validity.isValid(p.start)) return;
  throw InputError(p.name + ": start " + vectorText(p.start) + " " + refusalOf(p, p.start));
}

void checkGoal(const Problem& p, const StateValidityChecker& validity) {
  const std::vector<Eigen::VectorXd> points = goalTestPoints(p.goal, p.state_bounds);
  for (const Eigen::VectorXd& x : points)
    if (validity.isValid(x)) return;
  throw InputError(p.name + ": goal ball (centre " + vectorText(p.goal.center) + ", radius " +
                   numberText(p.goal.radius) + ") lies in obstacles: its centre " +
                   refusalOf(p, points.front()) + ", and none of the " +
                   std::to_string(points.size()) +
                   " points of the ball tested (its centre, points on its axes, " +
                   std::to_string(kGoalSamplePoints) +
                   " points spread over it) is valid, so no plan can reach it");
}

std::optional<std::string> inflationWarning(const Problem& p, const ReachOptions& o) {
  if (!o.inflate_goal) return std::nullopt;
  if (p.goal.partial()) return std::nullopt;  // its free coordinates already span the bounds
  const double inflation =
      goalInflation(p.system, outerGoalEllipsoid(p.goal, p.state_bounds), o.delta);
  const double radius = p.goal.radius + inflation;
  // The point of the bounds farthest from the goal's centre is one of their corners.
  const Eigen::VectorXd far = (p.state_bounds.lower - p.goal.center)
                                  .cwiseAbs()
                                  .cwiseMax((p.state_bounds.upper - p.goal.center).cwiseAbs());
  if (!(far.norm() <= radius)) return std::nullopt;
  return p.name + ": the goal inflation of one library step (delta " + numberText(o.delta) +
         ") is " + numberText(inflation) + ", so the inflated goal ball (radius " +
         numberText(radius) +
         ") contains the state bounds: the time-informed set covers them and prunes nothing (a "
         "smaller tie.delta inflates less)";
}

}  // namespace

std::vector<Eigen::VectorXd> goalTestPoints(const GoalRegion& goal, const Box& state_bounds) {
  const Eigen::Index k = goal.center.size();
  const Eigen::VectorXd middle =
      goal.partial() ? Eigen::VectorXd(0.5 * (state_bounds.lower + state_bounds.upper))
                     : goal.center;
  std::vector<Eigen::VectorXd> points{goal.embed(middle)};
  // On the axes at half and nearly full radius (the boundary itself is a rounding away from
  // outside the ball).
  for (const double f : {0.5, 1.0 - 1e-9})
    for (Eigen::Index i = 0; i < k; ++i)
      for (const double sign : {-1.0, 1.0}) {
        Eigen::VectorXd x = goal.center;
        x[i] += sign * f * goal.radius;
        points.push_back(goal.embed(middle, x));
      }
  // Spread uniformly over the ball: a normal direction, radius r u^(1/k); free coordinates
  // uniform in the bounds.
  FixedSequence seq;
  for (int j = 0; j < kGoalSamplePoints; ++j) {
    Eigen::VectorXd d(k);
    for (Eigen::Index i = 0; i < k; ++i) d[i] = seq.normal();
    const double norm = d.norm();
    if (!(norm > 0.0)) continue;
    const double r = goal.radius * std::pow(seq.uniform(), 1.0 / double(k));
    Eigen::VectorXd rest = middle;
    if (goal.partial()) {
      for (Eigen::Index i = 0; i < rest.size(); ++i)
        rest[i] =
            state_bounds.lower[i] + seq.uniform() * (state_bounds.upper[i] - state_bounds.lower[i]);
    }
    points.push_back(goal.embed(rest, goal.center + d * (r / norm)));
  }
  return points;
}

std::string obstacleAt(const Problem& p, const Eigen::VectorXd& x) {
  const Box& b = p.state_bounds;
  if (b.lower.size() == x.size() &&
      ((x.array() < b.lower.array()).any() || (x.array() > b.upper.array()).any()))
    return "outside state_bounds";
  for (std::size_t k = 0; k < p.obstacles.state_boxes.size(); ++k)
    if (p.obstacles.state_boxes[k].contains(x))
      return elementPath("obstacles.state_boxes", Eigen::Index(k));
  if (p.obstacles.workspace)
    return workspaceBoxAt(*p.obstacles.workspace, "obstacles.workspace.boxes", x);
  if (p.obstacles.workspace3d)
    return workspaceBoxAt(*p.obstacles.workspace3d, "obstacles.workspace3d.boxes", x);
  return "";
}

PreflightReport preflightProblem(const Problem& problem, const StateValidityChecker& validity,
                                 const std::optional<ReachOptions>& library) {
  checkStart(problem, validity);
  checkGoal(problem, validity);
  PreflightReport report;
  if (library)
    if (auto w = inflationWarning(problem, *library)) report.warnings.push_back(std::move(*w));
  return report;
}

void checkProblemUpFront(const Problem& problem, const StateValidityChecker& validity,
                         const std::optional<ReachOptions>& library) {
  static std::mutex mutex;
  static std::set<std::string> said;
  for (const std::string& w : preflightProblem(problem, validity, library).warnings) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (said.insert(w).second) std::cerr << "tie: warning: " << w << std::endl;
  }
}

}  // namespace tie
