#pragma once
// What every subcommand shares: the registration hooks, the front-end library (tie::frontend:
// problem loading with bad input -> InputError -> exit 2, the JSON encodings, strict option
// values), and stdout: every byte goes through writeStdout, which checks that it was written.
#include <CLI/CLI.hpp>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "tie/engine/problem.hpp"
#include "tie/frontend/input_files.hpp"
#include "tie/frontend/json_document.hpp"
#include "tie/frontend/option_values.hpp"

namespace tie::cli {

// The CLI is the front-end library's first client: its names are the CLI's own.
using namespace tie::frontend;

// Exit statuses besides 0 (docs/cli.md, "General").
inline constexpr int kExitInternal = 1;    // a failure of the engine on valid input
inline constexpr int kExitInput = 2;       // bad input or usage; stdout could not be written
inline constexpr int kExitSideOutput = 3;  // the result is on stdout, --plot / --save-tree failed

// Thrown by a subcommand that has printed everything it had to (result and messages) and only
// needs the process to end with `status`.
struct ExitWith : std::exception {
  explicit ExitWith(int s) : status(s) {}
  const char* what() const noexcept override { return "exit"; }
  int status;
};

// Registration hooks, one per subcommand file.
void addReachCommand(CLI::App& app);
void addSampleCommand(CLI::App& app);
void addInsideCommand(CLI::App& app);
void addTightnessCommand(CLI::App& app);
void addPlanCommand(CLI::App& app);
void addStudyCommand(CLI::App& app);
void addBoundCommand(CLI::App& app);

// The PROBLEM argument of a subcommand: a problem file or the name of a shipped problem (read
// with loadProblemArgument), required.
CLI::Option* addProblemArgument(CLI::App& cmd, std::string& problem);

// The value names `--help` shows (SECONDS, N, PATH, ...) for every option of every subcommand,
// from one table keyed by the option's name; run once all subcommands are registered.
void nameOptionValues(CLI::App& app);

// --cost: a finite number > 0 (InputError otherwise).
double parseCost(const std::string& text);

// Writes all of `text` to stdout (file descriptor 1, unbuffered: callers pass whole documents or
// large chunks). A failed write (a full disk, /dev/full, a closed terminal) is an InputError
// "stdout: cannot write (<reason>)", exit 2: a cut document must never end in exit 0.
void writeStdout(std::string_view text);
// Closes stdout at the end of a run, with the same InputError if the system reports a write it
// could not complete only now.
void closeStdout();
// Serialises and prints the document with a trailing newline, in one write.
void printJson(const nlohmann::ordered_json& document);

}  // namespace tie::cli
