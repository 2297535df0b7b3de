#pragma once
// The JSON the CLI prints that other front ends share (the Python module's tie.plan returns the
// plan document, with numpy arrays for the path): encodings of vectors, matrices and ellipsoids,
// and the document of `tie plan`. One definition, so that the CLI
// and the module cannot drift apart (library target tie_frontend).
#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

#include "tie/engine/ellipsoid.hpp"
#include "tie/engine/problem.hpp"
#include "tie/planners/batch_sst.hpp"

namespace tie::frontend {

nlohmann::ordered_json toJson(const Eigen::VectorXd& v);
nlohmann::ordered_json toJson(const Eigen::MatrixXd& m);  // row-major list of rows
nlohmann::ordered_json toJson(const Ellipsoid& e);        // {"center": [...], "shape": [[...]]}

// `tie plan`'s document for a run of `strategy` with `seed` on `problem`:
//   {"problem", "strategy", "seed", "solved", "cost" (null if unsolved), "step",
//    "controls": [{"u": [...], "steps": k}, ...], "states": [[...], ...],
//    "progress": [[seconds, best_cost], ...],
//    "stats": {"iterations", "vertices", "candidates", "rejected_by_inclusion", then the
//              strategy's own counters (tie: "sampler_calls", "fallbacks"), "threads", "batch"}}
nlohmann::ordered_json planDocument(const Problem& problem, std::string_view strategy,
                                    std::uint64_t seed, const PlanResult& result);

}  // namespace tie::frontend
