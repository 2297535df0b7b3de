#include "path_steering.hpp"

#include <algorithm>

namespace tie {

PathSteering::PathSteering(const Problem& problem, const PlannerParams& planner,
                           const StateValidityChecker& validity)
    : problem_(&problem),
      validity_(&validity),
      propagator_(problem.system, planner.step),
      hold_(std::max(1, planner.min_steps)),
      steering_(problem.system, planner.step, problem.state_bounds, hold_) {}

bool PathSteering::resimulate(const Eigen::VectorXd& x,
                              const std::vector<Eigen::VectorXd>& controls,
                              std::vector<Eigen::VectorXd>& states) const {
  states.assign(1, x);
  Eigen::VectorXd a = x, b(x.size());
  for (const Eigen::VectorXd& u : controls) {
    for (int s = 0; s < hold_; ++s) {
      propagator_.step(a, u, b);
      if (!validity_->isValid(b)) return false;
      std::swap(a, b);
    }
    states.push_back(a);
  }
  return true;
}

std::optional<SteeredSegment> PathSteering::validated(const Eigen::VectorXd& x,
                                                      const SteerResult& r) {
  if (!r.found || r.steps == 0) return std::nullopt;
  SteeredSegment segment;
  segment.hold = hold_;
  // The LP holds each control for hold_ steps: one control per held block.
  for (std::size_t k = 0; k < r.controls.size(); k += std::size_t(hold_))
    segment.controls.push_back(r.controls[k]);
  if (!resimulate(x, segment.controls, segment.states)) {
    ++blocked_;
    return std::nullopt;
  }
  return segment;
}

std::optional<SteeredSegment> PathSteering::toGoal(const Eigen::VectorXd& x, int max_steps) {
  if (max_steps < hold_) return std::nullopt;
  ++attempts_;
  auto segment = validated(x, steering_.steer(x, SteerTarget::goal(problem_->goal),
                                              std::min(max_steps, int(limits::kSteerSteps.max))));
  // The LP's target is the goal set; the planner's own arithmetic must end in it too.
  if (segment && !problem_->goal.contains(segment->states.back())) segment.reset();
  if (segment) ++found_;
  return segment;
}

std::optional<SteeredSegment> PathSteering::toState(const Eigen::VectorXd& x,
                                                    const Eigen::VectorXd& y, double tolerance,
                                                    int max_steps) {
  if (max_steps < hold_) return std::nullopt;
  ++attempts_;
  auto segment = validated(x, steering_.steer(x, SteerTarget::ball(y, tolerance),
                                              std::min(max_steps, int(limits::kSteerSteps.max))));
  if (segment && (segment->states.back() - y).norm() > tolerance) segment.reset();
  if (segment) ++found_;
  return segment;
}

}  // namespace tie
