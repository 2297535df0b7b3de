#pragma once
// Reading and validating problem files (YAML). Every field is checked; a bad file throws
// InputError with one line: "<file>:<line>: <field.path>: <what is wrong>" (the line where
// yaml-cpp knows it; "<file>: <field>: ..." otherwise).
#include <string>

#include "tie/engine/input_error.hpp"
#include "tie/engine/problem.hpp"

namespace tie {

Problem loadProblem(const std::string& path);
// The same checks on YAML text already in memory; `source` names it in messages.
Problem parseProblem(const std::string& yaml_text, const std::string& source);
// The same checks on YAML text generated from values given in code (the Python module's
// tie.Problem(...) writes its keyword arguments as such a document): its lines are not the
// user's, so messages name none ("<source>: <field.path>: <what is wrong>", as validateProblem's).
// The problem's `source` is left empty.
Problem parseGeneratedProblem(const std::string& yaml_text, const std::string& source);
// Validates a problem built in code (dimensions, bounds, start, goal, parameters); throws
// InputError naming the field.
void validateProblem(const Problem& problem);

}  // namespace tie
