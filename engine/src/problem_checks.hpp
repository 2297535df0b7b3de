#pragma once
// The meaning of a problem (docs/problem-files.md, stage 3 of problem_file.cpp): dimensions agree,
// bounds are ordered, the start is admissible, parameters are in range. Shared by parseProblem
// (which has noted the line of every field with the reporter) and validateProblem (no lines).
#include <string>

#include "tie/engine/input_reporter.hpp"
#include "tie/engine/problem.hpp"

namespace tie {

// Throws InputError through `r` for the first thing wrong, in schema order.
void checkProblem(const Problem& p, const input::Reporter& r);

// "<path>: state index <idx> is out of range (the state dimension is <n>, so indices are 0 to
// <n - 1>)" unless 0 <= idx < n.
void checkStateIndex(const input::Reporter& r, int idx, const std::string& path, int n);

}  // namespace tie
