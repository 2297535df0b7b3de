// The checks of a plan configuration: each parameter's own range is a row of the parameter table
// (kParameters below), which a problem file, a configuration built in code and every front end
// that sets one parameter by name (the OMPL planner's setters, the Python keywords) all use, with
// the problem-file field paths; then the relations between parameters and with the problem.
#include "tie/engine/plan_config.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "problem_checks.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/reach_limits.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace tie {

using input::numberText;
using input::Reporter;

namespace {

// ---- the ranges, in the messages of a problem file ----

void positive(const Reporter& r, double v, const std::string& path) {
  input::checkPositive(r, v, path);
  checkMagnitude(r, v, path);
}

void finite(const Reporter& r, double v, const std::string& path) {
  input::checkFinite(r, v, path);
  checkMagnitude(r, v, path);
}

void probability(const Reporter& r, double v, const std::string& path) {
  input::checkInRange(r, v, 0.0, 1.0, path);
}

// An integer as its digits (numberText would write 1e+06), anything else as numberText does.
std::string integerText(double v) {
  return std::trunc(v) == v && std::abs(v) < 1e18 ? std::to_string(static_cast<long long>(v))
                                                  : numberText(v);
}

// An integer limit: "must be at least <min>, got <v>", "<v> is above the maximum of <max>".
template <const IntegerLimit& limit>
void within(const Reporter& r, double v, const std::string& path) {
  if (v < double(limit.min))
    r.fail(path, "must be at least " + std::to_string(limit.min) + ", got " + integerText(v));
  if (v > double(limit.max))
    r.fail(path, integerText(v) + " is above the maximum of " + std::to_string(limit.max));
}

// The row of field `member` of part `part` ("planner" or "tie") of a PlanConfig.
template <auto PlanConfig::*part, auto member>
constexpr ConfigParameter parameter(std::string_view section, std::string_view name,
                                    std::string_view description,
                                    void (*check)(const Reporter&, double, const std::string&)) {
  using T = std::remove_cvref_t<decltype(PlanConfig{}.*part.*member)>;
  return {name,
          section,
          description,
          std::is_same_v<T, int>,
          [](const PlanConfig& c) { return double(c.*part.*member); },
          [](PlanConfig& c, double v) { c.*part.*member = static_cast<T>(v); },
          check};
}

template <auto PlannerParams::*member>
constexpr ConfigParameter plannerParameter(std::string_view name, std::string_view description,
                                           void (*check)(const Reporter&, double,
                                                         const std::string&)) {
  return parameter<&PlanConfig::planner, member>("planner", name, description, check);
}

template <auto TieParams::*member>
constexpr ConfigParameter tieParameter(std::string_view name, std::string_view description,
                                       void (*check)(const Reporter&, double, const std::string&)) {
  return parameter<&PlanConfig::tie, member>("tie", name, description, check);
}

const ConfigParameter kParameters[] = {
    plannerParameter<&PlannerParams::step>("step", "propagation step [s]", positive),
    plannerParameter<&PlannerParams::min_steps>("min_steps", "fewest steps per control",
                                                within<limits::kStepsPerControl>),
    plannerParameter<&PlannerParams::max_steps>("max_steps", "most steps per control",
                                                within<limits::kStepsPerControl>),
    plannerParameter<&PlannerParams::selection_radius>("selection_radius",
                                                       "SST's BestNear selection radius", positive),
    plannerParameter<&PlannerParams::pruning_radius>("pruning_radius", "SST's witness radius",
                                                     positive),
    plannerParameter<&PlannerParams::goal_bias>("goal_bias", "probability of a goal sample",
                                                probability),
    tieParameter<&TieParams::delta>("delta", "the reachability library's grid step [s]", positive),
    tieParameter<&TieParams::n_s>("n_s", "Alg. 1's attempts per sample", within<limits::kAttempts>),
    tieParameter<&TieParams::horizon>("horizon", "the reachability library's horizon [s]", finite),
    tieParameter<&TieParams::directions>("directions", "direction-tight ellipsoids per grid point",
                                         within<limits::kDirections>),
};

// Every row of `section` on the values of `config`.
void checkSection(const Reporter& r, const PlanConfig& config, std::string_view section) {
  for (const ConfigParameter& p : kParameters)
    if (p.section == section) p.checkValue(r, p.get(config));
}

}  // namespace

void ConfigParameter::checkValue(const Reporter& r, double value) const {
  if (integer && !(std::isfinite(value) && std::trunc(value) == value))
    r.fail(path(), "must be an integer, got " + numberText(value));
  check(r, value, path());
}

void PlannerParams::validate(const Reporter& r) const {
  checkSection(r, PlanConfig{*this, {}}, "planner");
  if (max_steps < min_steps) {
    r.fail("planner.max_steps",
           "must be at least planner.min_steps = " + std::to_string(min_steps) + ", got " +
               std::to_string(max_steps));
  }
}

void TieParams::validate(const Reporter& r) const {
  checkSection(r, PlanConfig{{}, *this}, "tie");
  if (!(horizon > delta)) {
    r.fail("tie.horizon", "must be greater than tie.delta = " + numberText(delta) + ", got " +
                              numberText(horizon));
  }
  if (gridPoints(delta, horizon) > kMaxGridPoints)
    r.fail("tie.horizon", numberText(horizon) + " / tie.delta = " + numberText(delta) +
                              " makes more than " + std::to_string(kMaxGridPoints) +
                              " grid points (the maximum)");
}

void PlanConfig::validate(const Problem& p, const Reporter& r) const {
  planner.validate(r);
  tie.validate(r);
  if (const std::string why = reachOptionsViolation(ReachOptions::fromParams(tie), p.dimension());
      !why.empty())
    r.fail("tie", "the reachability library is too large: " + why);
  const double radius =
      reachRadiusBound(p.system, p.start, outerGoalEllipsoid(p.goal, p.state_bounds), tie.horizon);
  if (!(radius <= kMaxReachRadius))
    r.fail("tie.horizon",
           "the reachable sets over " + numberText(tie.horizon) + " s may reach a radius of " +
               numberText(radius) +
               " (Gronwall bound, ||dynamics.A||_2 = " + numberText(spectralNorm(p.system.A)) +
               "), above the maximum of " + numberText(kMaxReachRadius) + "; shorten the horizon");
}

void PlanConfig::validate(const Problem& problem) const {
  validate(problem, Reporter("config"));
}

std::span<const ConfigParameter> configParameters() {
  return kParameters;
}

const ConfigParameter& findConfigParameter(std::string_view name) {
  std::vector<std::string> names;
  for (const ConfigParameter& p : kParameters) {
    if (p.name == name) return p;
    names.emplace_back(p.name);
  }
  throw InputError(input::unknownName("parameter", std::string(name), names));
}

}  // namespace tie
