// Stage 3 of reading a problem, one function per section of the schema. Paths are the schema's,
// so a problem built in code gets the same messages as a file.
#include "problem_checks.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>

#include "problem_workspace3d.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/reach_limits.hpp"
#include "tie/engine/zero_order_hold.hpp"

namespace tie {
namespace {

using input::checkFinite;
using input::checkLength;
using input::checkPositive;
using input::countOf;
using input::elementPath;
using input::numberText;
using input::Reporter;

const char* const kStateDim = "the state dimension, from dynamics.A";
const char* const kControlDim = "the control dimension, from dynamics.B";

// lower and upper of a box named `path` (fields path.lower, path.upper), both of length n.
void checkBox(const Reporter& r, const Box& box, const std::string& path, Eigen::Index n,
              const char* why) {
  checkLength(r, box.lower, path + ".lower", n, why);
  checkLength(r, box.upper, path + ".upper", n, why);
  checkFinite(r, box.lower, path + ".lower");
  checkFinite(r, box.upper, path + ".upper");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(box.lower[i] < box.upper[i])) {
      r.fail(elementPath(path + ".lower", i),
             "must be less than " + elementPath(path + ".upper", i) + " = " +
                 numberText(box.upper[i]) + ", got " + numberText(box.lower[i]));
    }
  }
}

void checkNameAndDescription(const Problem& p, const Reporter& r) {
  if (p.name.empty()) r.fail("name", "must not be empty");
  input::checkNoControlCharacters(r, p.name, "name", false);
  input::checkNoControlCharacters(r, p.description, "description", true);
}

void checkDynamics(const LinearSystem& sys, const Reporter& r) {
  if (sys.A.size() == 0 && sys.A.rows() == sys.A.cols()) {
    r.fail("dynamics.A", "is empty; the state dimension must be at least 1");
  }
  if (sys.A.rows() != sys.A.cols()) {
    r.fail("dynamics.A", "is " + std::to_string(sys.A.rows()) + " x " +
                             std::to_string(sys.A.cols()) + "; it must be square (n x n)");
  }
  const Eigen::Index n = sys.A.rows();
  if (n > kMaxDimension) {
    r.fail("dynamics.A", "state dimension " + std::to_string(n) + " is above the maximum of " +
                             std::to_string(kMaxDimension));
  }
  checkFinite(r, sys.A, "dynamics.A");
  if (sys.B.rows() != n) {
    r.fail("dynamics.B", "has " + countOf(sys.B.rows(), "row", "rows") + ", expected " +
                             std::to_string(n) + " (" + kStateDim + ")");
  }
  const Eigen::Index m = sys.B.cols();
  if (m == 0) r.fail("dynamics.B", "has no columns; at least one control input is needed");
  if (m > kMaxDimension) {
    r.fail("dynamics.B", "control dimension " + std::to_string(m) + " is above the maximum of " +
                             std::to_string(kMaxDimension));
  }
  checkFinite(r, sys.B, "dynamics.B");
  checkLength(r, sys.c, "dynamics.c", n, kStateDim);
  checkFinite(r, sys.c, "dynamics.c");
}

void checkEllipsoidControls(const ControlSet& u, Eigen::Index m, const Reporter& r) {
  const std::string path = "controls.ellipsoid";
  checkLength(r, u.center, path + ".center", m, kControlDim);
  checkFinite(r, u.center, path + ".center");
  if (u.shape.rows() != m || u.shape.cols() != m) {
    r.fail(path + ".shape", "is " + std::to_string(u.shape.rows()) + " x " +
                                std::to_string(u.shape.cols()) + ", expected " + std::to_string(m) +
                                " x " + std::to_string(m) + " (" + kControlDim + ")");
  }
  checkFinite(r, u.shape, path + ".shape");
  const double scale = std::max(1.0, u.shape.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = i + 1; j < m; ++j) {
      if (std::abs(u.shape(i, j) - u.shape(j, i)) > 1e-12 * scale) {
        r.fail(path + ".shape", "is not symmetric: shape" + elementPath("", i, j) + " = " +
                                    numberText(u.shape(i, j)) + " but shape" +
                                    elementPath("", j, i) + " = " + numberText(u.shape(j, i)));
      }
    }
  }
  if (Eigen::LLT<Eigen::MatrixXd>(u.shape).info() != Eigen::Success) {
    r.fail(path + ".shape", "is not positive definite (its Cholesky factorisation fails)");
  }
}

void checkControls(const ControlSet& u, Eigen::Index m, const Reporter& r) {
  if (u.kind == ControlSet::Kind::box) {
    checkBox(r, Box{u.lower, u.upper}, "controls.box", m, kControlDim);
  } else {
    checkEllipsoidControls(u, m, r);
  }
}

// The start and goal on their own (the model's part of a problem).
void checkStartGoal(const Eigen::VectorXd& start, const GoalRegion& goal, Eigen::Index n,
                    const Reporter& r) {
  checkLength(r, start, "start", n, kStateDim);
  checkFinite(r, start, "start");
  const int nn = static_cast<int>(n);
  for (std::size_t i = 0; i < goal.indices.size(); ++i) {
    const std::string path = elementPath("goal.indices", Eigen::Index(i));
    checkStateIndex(r, goal.indices[i], path, nn);
    if (i > 0 && goal.indices[i] <= goal.indices[i - 1]) {
      r.fail(path, std::to_string(goal.indices[i]) + " does not follow " +
                       std::to_string(goal.indices[i - 1]) +
                       " (list the goal's coordinates once each, in increasing order)");
    }
  }
  if (goal.partial()) {
    const auto k = static_cast<Eigen::Index>(goal.indices.size());
    if (goal.center.size() != k) {
      r.fail("goal.center", "has " + input::countOf(goal.center.size(), "entry", "entries") +
                                ", expected " + std::to_string(k) +
                                " (one per coordinate of goal.indices)");
    }
  } else {
    checkLength(r, goal.center, "goal.center", n, kStateDim);
  }
  checkFinite(r, goal.center, "goal.center");
  checkPositive(r, goal.radius, "goal.radius");
}

// The start and goal against the state bounds.
void checkBoundsStartGoal(const Problem& p, Eigen::Index n, const Reporter& r) {
  checkBox(r, p.state_bounds, "state_bounds", n, kStateDim);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = p.state_bounds.lower[i], hi = p.state_bounds.upper[i];
    if (p.start[i] < lo || p.start[i] > hi) {
      r.fail(elementPath("start", i), numberText(p.start[i]) + " is outside the state bounds [" +
                                          numberText(lo) + ", " + numberText(hi) + "]");
    }
  }
  // The state bounds' point nearest the goal's centre (in the goal's coordinates; the others
  // are free, any value in the bounds will do).
  const Eigen::VectorXd nearest = p.goal.embed(p.state_bounds.lower)
                                      .cwiseMax(p.state_bounds.lower)
                                      .cwiseMin(p.state_bounds.upper);
  if (!p.goal.contains(nearest)) {
    r.fail("goal", "the goal ball (radius " + numberText(p.goal.radius) +
                       ") lies entirely outside the state bounds");
  }
}

void checkWorkspace(const Workspace& w, Eigen::Index n, const Reporter& r) {
  const std::string path = "obstacles.workspace";
  const int nn = static_cast<int>(n);
  checkStateIndex(r, w.x_index, path + ".position[0]", nn);
  checkStateIndex(r, w.y_index, path + ".position[1]", nn);
  if (w.x_index == w.y_index) {
    r.fail(path + ".position",
           "the two state indices must differ, got " + std::to_string(w.x_index) + " twice");
  }
  if (w.heading) {
    checkStateIndex(r, *w.heading, path + ".heading", nn);
    if (*w.heading == w.x_index || *w.heading == w.y_index) {
      r.fail(path + ".heading", "state index " + std::to_string(*w.heading) +
                                    " is already a position index (" + path + ".position)");
    }
  }
  for (int i = 0; i < 2; ++i) {
    checkPositive(r, w.robot_size[i], elementPath(path + ".robot.size", i));
  }
  for (std::size_t k = 0; k < w.boxes.size(); ++k) {
    const std::string bp = elementPath(path + ".boxes", static_cast<Eigen::Index>(k));
    checkFinite(r, Eigen::VectorXd(w.boxes[k].center), bp + ".center");
    for (int i = 0; i < 2; ++i) checkPositive(r, w.boxes[k].size[i], elementPath(bp + ".size", i));
    checkFinite(r, w.boxes[k].angle, bp + ".angle");
  }
}

// The obstacles' own fields first, then the start against the state boxes.
void checkObstacles(const Problem& p, Eigen::Index n, const Reporter& r) {
  const auto& boxes = p.obstacles.state_boxes;
  const auto boxPath = [](std::size_t k) {
    return elementPath("obstacles.state_boxes", static_cast<Eigen::Index>(k));
  };
  for (std::size_t k = 0; k < boxes.size(); ++k) checkBox(r, boxes[k], boxPath(k), n, kStateDim);
  if (p.obstacles.workspace && p.obstacles.workspace3d) {
    r.fail("obstacles", "give at most one of 'workspace' (planar) or 'workspace3d' (spatial)");
  }
  if (p.obstacles.workspace) checkWorkspace(*p.obstacles.workspace, n, r);
  if (p.obstacles.workspace3d) checkWorkspace3d(*p.obstacles.workspace3d, n, r);
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    if (boxes[k].contains(p.start)) {
      r.fail("start", "lies inside the state-space obstacle " + boxPath(k));
    }
  }
}

Eigen::MatrixXd asMatrix(const Eigen::VectorXd& v) {
  return Eigen::MatrixXd(v);
}

void checkModelMagnitudes(const LinearSystem& sys, const Eigen::VectorXd& start,
                          const GoalRegion& goal, const Reporter& r) {
  checkMagnitude(r, sys.A, "dynamics.A");
  checkMagnitude(r, sys.B, "dynamics.B");
  checkMagnitude(r, asMatrix(sys.c), "dynamics.c");
  const ControlSet& u = sys.controls;
  if (u.kind == ControlSet::Kind::box) {
    checkMagnitude(r, asMatrix(u.lower), "controls.box.lower");
    checkMagnitude(r, asMatrix(u.upper), "controls.box.upper");
  } else {
    checkMagnitude(r, asMatrix(u.center), "controls.ellipsoid.center");
    checkMagnitude(r, u.shape, "controls.ellipsoid.shape");
  }
  checkMagnitude(r, asMatrix(start), "start");
  checkMagnitude(r, asMatrix(goal.center), "goal.center");
  checkMagnitude(r, goal.radius, "goal.radius");
}

// The magnitudes of what is not the model: bounds and obstacles.
void checkMagnitudes(const Problem& p, const Reporter& r) {
  const auto vector = asMatrix;
  checkMagnitude(r, vector(p.state_bounds.lower), "state_bounds.lower");
  checkMagnitude(r, vector(p.state_bounds.upper), "state_bounds.upper");
  for (std::size_t k = 0; k < p.obstacles.state_boxes.size(); ++k) {
    const std::string bp = elementPath("obstacles.state_boxes", static_cast<Eigen::Index>(k));
    checkMagnitude(r, vector(p.obstacles.state_boxes[k].lower), bp + ".lower");
    checkMagnitude(r, vector(p.obstacles.state_boxes[k].upper), bp + ".upper");
  }
  if (const auto& w = p.obstacles.workspace) {
    const std::string path = "obstacles.workspace";
    checkMagnitude(r, vector(w->robot_size), path + ".robot.size");
    for (std::size_t k = 0; k < w->boxes.size(); ++k) {
      const std::string bp = elementPath(path + ".boxes", static_cast<Eigen::Index>(k));
      checkMagnitude(r, vector(w->boxes[k].center), bp + ".center");
      checkMagnitude(r, vector(w->boxes[k].size), bp + ".size");
      checkMagnitude(r, w->boxes[k].angle, bp + ".angle");
    }
  }
  if (const auto& w = p.obstacles.workspace3d) {
    const std::string path = "obstacles.workspace3d";
    checkMagnitude(r, Eigen::MatrixXd(w->robot_size), path + ".robot.size");
    for (std::size_t k = 0; k < w->boxes.size(); ++k) {
      const std::string bp = elementPath(path + ".boxes", static_cast<Eigen::Index>(k));
      checkMagnitude(r, Eigen::MatrixXd(w->boxes[k].center), bp + ".center");
      checkMagnitude(r, Eigen::MatrixXd(w->boxes[k].size), bp + ".size");
      checkMagnitude(r, Eigen::MatrixXd(w->boxes[k].rpy), bp + ".rpy");
    }
  }
}

}  // namespace

void checkMagnitude(const Reporter& r, const Eigen::MatrixXd& m, const std::string& path) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (std::abs(m(i, j)) <= kMaxMagnitude) continue;
      const std::string at = m.cols() > 1   ? elementPath(path, i, j)
                             : m.rows() > 1 ? elementPath(path, i)
                                            : path;
      r.fail(at, numberText(m(i, j)) + " is above the maximum magnitude of " +
                     numberText(kMaxMagnitude));
    }
}

void checkMagnitude(const Reporter& r, double v, const std::string& path) {
  checkMagnitude(r, Eigen::MatrixXd::Constant(1, 1, v), path);
}

void checkStateIndex(const Reporter& r, int idx, const std::string& path, int n) {
  if (idx < 0 || idx >= n) {
    r.fail(path, "state index " + std::to_string(idx) +
                     " is out of range (the state dimension is " + std::to_string(n) +
                     ", so indices are 0 to " + std::to_string(n - 1) + ")");
  }
}

void checkSystemDynamics(const LinearSystem& sys, const Reporter& r) {
  checkDynamics(sys, r);
  checkMagnitude(r, sys.A, "dynamics.A");
  checkMagnitude(r, sys.B, "dynamics.B");
  checkMagnitude(r, asMatrix(sys.c), "dynamics.c");
}

void checkModel(const LinearSystem& sys, const Eigen::VectorXd& start, const GoalRegion& goal,
                const Reporter& r) {
  checkSystemDynamics(sys, r);
  checkControls(sys.controls, sys.B.cols(), r);
  checkStartGoal(start, goal, sys.A.rows(), r);
  checkModelMagnitudes(sys, start, goal, r);
}

void checkProblem(const Problem& p, const Reporter& r) {
  checkNameAndDescription(p, r);
  checkModel(p.system, p.start, p.goal, r);
  const Eigen::Index n = p.system.A.rows();
  checkBoundsStartGoal(p, n, r);
  checkObstacles(p, n, r);
  checkMagnitudes(p, r);
}

}  // namespace tie
