#pragma once
// What `tie plan` writes besides its document on stdout: the plan with its tree (--save-tree,
// the plot document of scripts/plot_plan.py) and the figure drawn from it (--plot). Both paths
// are checked before anything is planned, so that a long run never ends in a refusal of its
// output; a failure after planning is one line on stderr, and the plan is printed all the same.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tie/engine/problem.hpp"
#include "tie/planners/batch_sst.hpp"

namespace tie::cli {

// InputError naming `flag` unless a file can be written at `path`: its folder exists and may be
// written, and the path is not a folder or something other than a regular file.
void checkOutputFile(const std::string& flag, const std::string& path);
// checkOutputFile for --plot, and an image type the plotting script can write, and the script
// and the Python that runs it are there.
void checkPlotFile(const std::string& path);

// The plan document with the tree (every live vertex's edge as a re-simulated polyline) and the
// problem's geometry, for scripts/plot_plan.py.
nlohmann::ordered_json plotDocument(const Problem& problem, double step,
                                    const nlohmann::ordered_json& plan, const BatchSST& sst);

// Writes the plot document to `path` (atomically); the one-line reason if it could not.
std::optional<std::string> saveTree(const std::string& path, const nlohmann::ordered_json& doc);
// Draws the plot document into `path` with scripts/plot_plan.py; the one-line reason if it
// could not (the script's traceback is reduced to its last line).
std::optional<std::string> drawPlot(const std::string& path, const nlohmann::ordered_json& doc);

}  // namespace tie::cli
