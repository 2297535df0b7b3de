#pragma once
// Files a front end reads on a user's behalf: whole text files (problem files, study records) and
// the folders of the data that ships with tie (plotting scripts, problems).
#include <string>

#include "tie/engine/problem.hpp"

namespace tie::frontend {

// The whole file (InputError naming the path if it cannot be read).
std::string readTextFile(const std::string& path);

// Where the executable's data lives (plotting scripts, shipped problems): the environment
// variable `env` if set, else `installed` (relative to this executable, e.g.
// "../share/tie/scripts", so that a moved prefix still works) if it holds `probe`, else
// `build_tree` (a build-tree binary has no installed data next to it). `installed` may be null.
std::string dataDir(const char* env, const char* installed, const char* probe,
                    const char* build_tree);

// A problem named on a command line or in a call: a path to a problem file.
Problem loadProblemArgument(const std::string& path);

}  // namespace tie::frontend
