#pragma once
// Reading and validating problem files (YAML). Every field is checked; a bad file throws
// InputError with one line: "<file>:<line>: <field.path>: <what is wrong>" (the line where
// yaml-cpp knows it; "<file>: <field>: ..." otherwise).
//
// A file holds the problem (the system and the task) and, in its `planner:` and `tie:` sections,
// the configuration it suggests for planning it (plan_config.hpp): the two come back apart.
#include <string>

#include "tie/engine/input_error.hpp"
#include "tie/engine/plan_config.hpp"
#include "tie/engine/problem.hpp"

namespace tie {

struct ProblemFile {
  Problem problem;
  PlanConfig config;  // the file's planner: and tie: sections over the defaults
};

ProblemFile loadProblemFile(const std::string& path);
// The problem of a file, without its suggested configuration.
Problem loadProblem(const std::string& path);
// The same checks on YAML text already in memory; `source` names it in messages.
ProblemFile parseProblemFile(const std::string& yaml_text, const std::string& source);
// The same checks on YAML text generated from values given in code (the Python module's
// tie.Problem(...) writes its keyword arguments as such a document): its lines are not the
// user's, so messages name none ("<source>: <field.path>: <what is wrong>", as validateProblem's).
// The problem's `source` is left empty.
ProblemFile parseGeneratedProblemFile(const std::string& yaml_text, const std::string& source);
// Validates a problem built in code (dimensions, bounds, start, goal); throws InputError naming
// the field. A configuration has its own check, PlanConfig::validate.
void validateProblem(const Problem& problem);
// The model part of those checks (dynamics, controls, start, goal) for what is built from a model
// alone (the reachability library, the steering LP): InputError "<source>: <field.path>: ...".
void validateModel(const LinearSystem& system, const Eigen::VectorXd& start, const GoalRegion& goal,
                   const std::string& source);
// The dynamics alone (A, B, c: sizes, finite, magnitudes), e.g. a model an OMPL planner is given
// before its spaces are read.
void validateDynamics(const LinearSystem& system, const std::string& source);

}  // namespace tie
