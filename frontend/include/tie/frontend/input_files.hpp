#pragma once
// Files a front end reads on a user's behalf: problems named by a path or by a shipped name,
// whole text files (study records), and the folders of the data that ships with tie (plotting
// scripts, problems).
#include <string>
#include <vector>

#include "tie/engine/problem_file.hpp"

namespace tie::frontend {

// The whole file (InputError naming the path if it cannot be read).
std::string readTextFile(const std::string& path);

// Where the executable's data lives (plotting scripts, shipped problems): the environment
// variable `env` if set, else `installed` (relative to this executable, e.g.
// "../share/tie/scripts", so that a moved prefix still works) if it holds `probe`, else
// `build_tree` (a build-tree binary has no installed data next to it). `installed` may be null.
std::string dataDir(const char* env, const char* installed, const char* probe,
                    const char* build_tree);
// The shipped problems: $TIE_PROBLEMS_DIR, the installed share/tie/problems, or the source tree.
std::string shippedProblemsDir();
// The plotting and report scripts: $TIE_SCRIPTS_DIR, the installed share/tie/scripts, or the
// source tree.
std::string scriptsDir();
// The names of the shipped problems, sorted ("chain10", ..., "toy2d").
std::vector<std::string> shippedProblemNames();

// The file a problem argument names: a path to a problem file, or the name of a shipped problem
// ("toy2d"). A bare name that is neither: InputError "<what>: 'x' is neither a problem file nor a
// shipped problem (chain10, ..., toy2d)"; a path that cannot be read is left to the reader, whose
// message names it.
std::string resolveProblem(const std::string& arg, const std::string& what);
// The problem file of resolveProblem(arg, what), read and checked.
ProblemFile loadProblemArgument(const std::string& arg, const std::string& what = "problem");

}  // namespace tie::frontend
