#pragma once
// The rows of a `tie inside` points file: "t,x1,...,xn" per line, the cost-to-come t >= 0 and
// then the state, all finite numbers. Blank lines and lines starting with '#' are skipped; any
// other bad row is an InputError naming the file and line ("<name>:<line>: ...").
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "tie/engine/limits.hpp"

namespace tie::cli {

// Rows of a points file (memory: the points and the answers are held until the document is
// printed): limits::kPoints; one more is an InputError "<name>:<line>: more than 10000000
// points ...".
inline constexpr auto kMaxPoints = std::size_t(limits::kPoints.max);

struct Point {
  double t = 0.0;
  Eigen::VectorXd x;
};

// Parses the rows of a points file for an n-dimensional problem; `name` is how messages refer
// to the file.
std::vector<Point> parsePoints(const std::string& text, const std::string& name, int n);

}  // namespace tie::cli
