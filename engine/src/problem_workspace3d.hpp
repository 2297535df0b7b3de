#pragma once
// The `obstacles.workspace3d` section of a problem file (docs/problem-files.md): its reader (stage
// 2 of problem_file.cpp) and its meaning (stage 3, problem_checks.cpp), kept apart from the planar
// workspace so that the spatial schema is read and checked in one place.
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "tie/engine/input_reporter.hpp"
#include "tie/engine/workspace3d.hpp"
#include "tie/engine/yaml_reader.hpp"

namespace tie {

// A list of exactly `count` integers at `f` (state indices, not yet range-checked): "expected a
// list of <count> state indices, got ..." or "has <k> entries, expected <count> (the state
// indices of <what>)". Also the planar workspace's `position`.
std::vector<int> readStateIndices(input::Reporter& r, const input::Field& f, std::size_t count,
                                  const std::string& what);

// The keys, types and list lengths of obstacles.workspace3d at `f`.
Workspace3d readWorkspace3d(input::Reporter& r, const input::Field& f);

// State indices in [0, n) and distinct, sizes positive, numbers finite; the first thing wrong
// throws InputError through `r` under the paths obstacles.workspace3d.*.
void checkWorkspace3d(const Workspace3d& w, Eigen::Index n, const input::Reporter& r);

}  // namespace tie
