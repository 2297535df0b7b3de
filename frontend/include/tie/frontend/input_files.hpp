#pragma once
// Files a front end reads on a user's behalf: problems named by a path or by a shipped name,
// whole files of its own (study records), and the folders of the data that ships with tie (plotting
// scripts, problems).
#include <cstdint>
#include <string>
#include <vector>

#include "tie/engine/problem_file.hpp"

namespace tie::frontend {

// The whole of the regular file `path` if it has at most `max_bytes` bytes; otherwise InputError
// "<path>: cannot read: <why>" (a symbolic link, a FIFO, a device, a folder, larger than the
// limit, or the system's reason). The file is opened without following a link in its last
// component and without blocking, and checked (fstat) before a byte is read, so a FIFO cannot
// hang the reader nor /dev/zero fill its memory. For the files a program keeps for itself (a
// study's records, header and task list): they are never links, and never larger than it writes.
std::string readRegularFile(const std::string& path, std::int64_t max_bytes);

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
