#pragma once
// The JSON the CLI prints that other front ends share (the Python module's tie.plan returns the
// plan document, with numpy arrays for the path): encodings of vectors, matrices and ellipsoids,
// and the document of `tie plan`. One definition, so that the CLI
// and the module cannot drift apart (library target tie_frontend).
#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "tie/engine/ellipsoid.hpp"
#include "tie/engine/problem.hpp"
#include "tie/frontend/plan_request.hpp"
#include "tie/planners/batch_sst.hpp"

namespace tie::frontend {

nlohmann::ordered_json toJson(const Eigen::VectorXd& v);
nlohmann::ordered_json toJson(const Eigen::MatrixXd& m);  // row-major list of rows
nlohmann::ordered_json toJson(const Ellipsoid& e);        // {"center": [...], "shape": [[...]]}

// A plan's cost as the planner knows it: a whole number of steps times the step, so it is given
// with the step's decimals (8.55 for 171 steps of 0.05 s, whose sum in floating point is
// 8.549999999999999). A cost that is no whole number of steps, or a step with more than 15
// decimals, is returned as it is.
double planCost(double cost, double step);
// planCost as text with exactly the step's decimals ("8.55", "9.00"; "none" for no solution):
// the progress line's.
std::string costText(double cost, double step);

// `tie plan`'s document for a run of `strategy` with `seed` on `problem`:
//   {"problem", "strategy", "seed", "solved", "interrupted", "cost" (null if unsolved), "step",
//    "controls": [{"u": [...], "steps": k}, ...], "states": [[...], ...],
//    "setup_seconds", "progress": [[seconds, best_cost], ...],
//    "stats": {"iterations", "vertices", "candidates", "rejected_by_inclusion", then the
//              strategy's own counters (tie: "sampler_calls", "fallbacks"; with steering
//              "steer_attempts", "steer_found", "steer_blocked", "steer_lps",
//              "goal_connections", "refinements"), "threads", "batch"},
//    "stopped": why the planner ended the run before its budget (only when it did: the vertex
//    cap)}
// Costs (also in "progress") are planCost's.
nlohmann::ordered_json planDocument(const Problem& problem, std::string_view strategy,
                                    std::uint64_t seed, const PlanRun& run);

}  // namespace tie::frontend
