#pragma once
// The meaning of a problem (docs/problem-files.md, stage 3 of problem_file.cpp): dimensions agree,
// bounds are ordered, the start is admissible, parameters are in range. Shared by parseProblem
// (which has noted the line of every field with the reporter) and validateProblem (no lines).
#include "tie/engine/input_reporter.hpp"
#include "tie/engine/problem.hpp"

namespace tie {

// Throws InputError through `r` for the first thing wrong, in schema order.
void checkProblem(const Problem& p, const input::Reporter& r);

}  // namespace tie
