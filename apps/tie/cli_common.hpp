#pragma once
// What every subcommand shares: the registration hooks, the front-end library (tie::frontend:
// problem loading with bad input -> InputError -> exit 2, the JSON encodings, strict option
// values), and writing the finished document to stdout in one piece (nothing half-written when
// something fails).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "tie/engine/problem.hpp"
#include "tie/frontend/input_files.hpp"
#include "tie/frontend/json_document.hpp"
#include "tie/frontend/option_values.hpp"

namespace tie::cli {

// The CLI is the front-end library's first client: its names are the CLI's own.
using namespace tie::frontend;

// Registration hooks, one per subcommand file.
void addReachCommand(CLI::App& app);
void addSampleCommand(CLI::App& app);
void addInsideCommand(CLI::App& app);
void addTightnessCommand(CLI::App& app);
void addPlanCommand(CLI::App& app);
void addStudyCommand(CLI::App& app);
void addBoundCommand(CLI::App& app);

// --cost: a finite number > 0 (InputError otherwise).
double parseCost(const std::string& text);

// Serialises and prints the document with a trailing newline, in one write.
void printJson(const nlohmann::ordered_json& document);

}  // namespace tie::cli
