#pragma once
// Starting other programs (the plotting script; a study's sbatch, squeue, scancel) without a
// shell: posix_spawn with
// an argument vector, stdout and stderr captured, the exit status returned.
#include <optional>
#include <string>
#include <vector>

namespace tie::frontend {

struct ProgramOutput {
  int status = -1;  // exit status, or 128 + signal
  std::string out, err;
};

// The first executable `name` in the directories of $PATH; nullopt if there is none.
std::optional<std::string> findOnPath(const std::string& name);

// Runs `program` (a path) with `args` (argv[1..]) and the current environment, stdin from
// /dev/null; EngineError if it cannot be started.
ProgramOutput runProgram(const std::string& program, const std::vector<std::string>& args);

}  // namespace tie::frontend
