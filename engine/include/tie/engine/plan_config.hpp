#pragma once
// How a problem is planned, apart from the problem itself (problem.hpp): the planner's parameters
// (a problem file's `planner:` section) and the time-informed parameters (its `tie:` section: the
// reachability library's grid and Alg. 1's attempts). A problem file suggests one
// (ProblemFile::config, problem_file.hpp); tie::PlanSetup owns the one its runs use, and a caller
// changes any of it by name (configParameters(): the names the OMPL planner declares as
// parameters and the Python module takes as keywords) or as a struct.
#include <span>
#include <string>
#include <string_view>

#include "tie/engine/input_reporter.hpp"
#include "tie/engine/problem.hpp"

namespace tie {

// Extra direction-tight ellipsoids per grid point by default; chosen from the tightness/speed
// measurements in docs/reachability.md.
inline constexpr int kDefaultDirections = 8;

struct PlannerParams {
  double step = 0.05;  // propagation step [s]: every cost is a whole number of steps
  int min_steps = 1;   // steps per control
  int max_steps = 20;
  double selection_radius = 0.2;  // SST's BestNear radius
  double pruning_radius = 0.1;    // SST's witness radius
  double goal_bias = 0.05;        // probability of a goal sample

  // Throws InputError through `r` for the first value out of range ("planner.step: must be
  // positive, got 0"; a problem file's reporter adds its line).
  void validate(const input::Reporter& r) const;
};

struct TieParams {
  double delta = 0.1;     // the library's grid step [s]
  int n_s = 10;           // Alg. 1's attempts per sample
  double horizon = 30.0;  // the library's last grid time [s]
  int directions = kDefaultDirections;

  void validate(const input::Reporter& r) const;
};

struct PlanConfig {
  PlannerParams planner;
  TieParams tie;

  // Both parts, then what depends on the problem too: magnitudes, the library's size for the
  // problem's dimension and the Gronwall radius of its sets over the horizon (limits.hpp).
  void validate(const Problem& problem, const input::Reporter& r) const;
  // The same for a configuration built in code: messages "config: planner.step: ...".
  void validate(const Problem& problem) const;
};

// One parameter of a PlanConfig by name: the same names in a problem file's sections, the OMPL
// planner's declared parameters and the Python module's keywords.
struct ConfigParameter {
  std::string_view name;     // "step", "n_s", ...: unique over both sections
  std::string_view section;  // "planner" or "tie"
  std::string_view description;
  bool integer = false;
  double (*get)(const PlanConfig& config);
  void (*set)(PlanConfig& config, double value);
  // The parameter's own range (its relations to others are PlanConfig::validate's): InputError
  // through `r` naming `path`, with the messages of a problem file ("must be positive, got 0").
  void (*check)(const input::Reporter& r, double value, const std::string& path);

  std::string path() const { return std::string(section) + "." + std::string(name); }
  // check() with the parameter's path, and that an integer parameter's value is an integer.
  void checkValue(const input::Reporter& r, double value) const;
};

// Every parameter, planner's first, in the order of the problem-file schema.
std::span<const ConfigParameter> configParameters();
// The row of `name`; InputError "unknown parameter 'x' (did you mean 'step'?)" otherwise.
const ConfigParameter& findConfigParameter(std::string_view name);

}  // namespace tie
