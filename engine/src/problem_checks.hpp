#pragma once
// The meaning of a problem (docs/problem-files.md, stage 3 of problem_file.cpp): dimensions agree,
// bounds are ordered, the start is admissible, parameters are in range. Shared by parseProblem
// (which has noted the line of every field with the reporter) and validateProblem (no lines).
#include <Eigen/Core>
#include <string>

#include "tie/engine/input_reporter.hpp"
#include "tie/engine/problem.hpp"

namespace tie {

// Throws InputError through `r` for the first thing wrong, in schema order.
void checkProblem(const Problem& p, const input::Reporter& r);
// Its dynamics alone: A, B, c sizes, finiteness and magnitudes.
void checkSystemDynamics(const LinearSystem& sys, const input::Reporter& r);
// The model's part of it: dynamics, controls, start and goal (lengths, finiteness, magnitudes),
// with the problem's field paths.
void checkModel(const LinearSystem& sys, const Eigen::VectorXd& start, const GoalRegion& goal,
                const input::Reporter& r);

// "<path>: <v> is above the maximum magnitude of 1e+15" (limits.hpp) for an entry of m (path,
// path[i] or path[i][j]) or for v.
void checkMagnitude(const input::Reporter& r, const Eigen::MatrixXd& m, const std::string& path);
void checkMagnitude(const input::Reporter& r, double v, const std::string& path);

// "<path>: state index <idx> is out of range (the state dimension is <n>, so indices are 0 to
// <n - 1>)" unless 0 <= idx < n.
void checkStateIndex(const input::Reporter& r, int idx, const std::string& path, int n);

}  // namespace tie
