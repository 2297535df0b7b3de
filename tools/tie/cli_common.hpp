#pragma once
// What every subcommand shares: loading a problem (bad input -> InputError -> exit 2), the JSON
// encodings (json_document.hpp), and writing the finished document to stdout in one piece
// (nothing half-written when something fails).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "json_document.hpp"
#include "tie/engine/problem.hpp"

namespace tie::cli {

// Registration hooks, one per subcommand file.
void addReachCommand(CLI::App& app);
void addSampleCommand(CLI::App& app);
void addInsideCommand(CLI::App& app);
void addTightnessCommand(CLI::App& app);
void addPlanCommand(CLI::App& app);
void addStudyCommand(CLI::App& app);
void addBoundCommand(CLI::App& app);

Problem loadProblemArgument(const std::string& path);

// Where the executable's data lives (plotting scripts, shipped problems): the environment
// variable `env` if set, else `installed` (relative to this executable, e.g.
// "../share/tie/tools", so that a moved prefix still works) if it holds `probe`, else
// `build_tree` (a build-tree binary has no installed data next to it). `installed` may be null.
// The whole file (InputError naming the path if it cannot be read).
std::string readTextFile(const std::string& path);

std::string dataDir(const char* env, const char* installed, const char* probe,
                    const char* build_tree);

// --cost: a finite number > 0 (InputError otherwise).
double parseCost(const std::string& text);

// Serialises and prints the document with a trailing newline, in one write.
void printJson(const nlohmann::ordered_json& document);

}  // namespace tie::cli
