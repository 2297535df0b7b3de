// Problem files (docs/problem-files.md). Reading happens in three stages, each of which reports
// the first thing wrong as one line "<file>:<line>: <field.path>: <what is wrong>":
//   1. the bytes: readable, a text file (no NUL, valid UTF-8, no control characters), one YAML
//      document (the generic reading layer, yaml_reader.hpp);
//   2. the structure: every mapping has only known keys (typos get a suggestion), no duplicates,
//      every required key, and every value has the right type (numbers finite, integers
//      integral, matrices rectangular): the readers below, one per section of the schema;
//   3. the meaning: dimensions agree, bounds are ordered, the start is admissible, parameters are
//      in range (problem_checks.cpp). It is validateProblem's check, shared with problems built
//      in code; during parsing it finds the line of each field in the reporter, noted by stage 2.
#include "tie/engine/problem_file.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

#include "problem_checks.hpp"
#include "problem_workspace3d.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/yaml_reader.hpp"

namespace tie {
namespace {

using input::elements;
using input::Field;
using input::MapView;
using input::readInt;
using input::readMatrix;
using input::readNumber;
using input::readString;
using input::readVector;
using input::Reporter;

const char* const kTopLevelKeys = "name, dynamics, controls, state_bounds, start and goal";

Eigen::Vector2d readPair(Reporter& r, const Field& f, const char* what) {
  return readVector(r, f, 2, what);
}

Box readBox(Reporter& r, const Field& f) {
  const MapView map(r, f, {"lower", "upper"});
  return Box{readVector(r, map.require("lower")), readVector(r, map.require("upper"))};
}

void readDynamics(Reporter& r, const Field& f, LinearSystem& sys) {
  const MapView dyn(r, f, {"A", "B", "c"});
  sys.A = readMatrix(r, dyn.require("A"));
  sys.B = readMatrix(r, dyn.require("B"));
  if (const auto c = dyn.get("c")) {
    sys.c = readVector(r, *c);
  } else {
    sys.c = Eigen::VectorXd::Zero(sys.A.rows());
  }
}

ControlSet readControls(Reporter& r, const Field& f) {
  const MapView controls(r, f, {"box", "ellipsoid"});
  if (controls.has("box") == controls.has("ellipsoid")) {
    r.failAt(f.line(), f.path(),
             controls.has("box") ? "give exactly one of 'box' or 'ellipsoid', not both"
                                 : "missing 'box' or 'ellipsoid' (give exactly one)");
  }
  ControlSet u;
  if (const auto box = controls.get("box")) {
    const Box b = readBox(r, *box);
    u.kind = ControlSet::Kind::box;
    u.lower = b.lower;
    u.upper = b.upper;
  } else {
    const MapView e(r, *controls.get("ellipsoid"), {"center", "shape"});
    u.kind = ControlSet::Kind::ellipsoid;
    u.center = readVector(r, e.require("center"));
    u.shape = readMatrix(r, e.require("shape"));
  }
  return u;
}

GoalRegion readGoal(Reporter& r, const Field& f) {
  const MapView goal(r, f, {"center", "radius", "indices"});
  GoalRegion g;
  g.center = readVector(r, goal.require("center"));
  g.radius = readNumber(r, goal.require("radius"));
  if (const auto indices = goal.get("indices")) {
    const auto entries = elements(r, *indices, "a list of state indices");
    if (entries.empty()) {
      r.failAt(indices->line(), indices->path(),
               "is empty (list the goal's coordinates, or leave indices out for all of them)");
    }
    for (const Field& i : entries) g.indices.push_back(readInt(r, i));
  }
  return g;
}

WorkspaceBox readWorkspaceBox(Reporter& r, const Field& f) {
  const MapView map(r, f, {"center", "size", "angle"});
  WorkspaceBox box;
  box.center = readPair(r, map.require("center"), "x and y");
  box.size = readPair(r, map.require("size"), "width and height");
  if (const auto a = map.get("angle")) box.angle = readNumber(r, *a);
  return box;
}

Workspace readWorkspace(Reporter& r, const Field& f) {
  const MapView map(r, f, {"position", "heading", "robot", "boxes"});
  Workspace w;
  const std::vector<int> pos =
      readStateIndices(r, map.require("position"), 2, "the planar x and y");
  w.x_index = pos[0];
  w.y_index = pos[1];
  if (const auto h = map.get("heading")) w.heading = readInt(r, *h);
  const MapView robot(r, map.require("robot"), {"size"});
  w.robot_size = readPair(r, robot.require("size"), "width and height");
  if (const auto boxes = map.get("boxes")) {
    for (const Field& b : elements(r, *boxes, "a list of boxes")) {
      w.boxes.push_back(readWorkspaceBox(r, b));
    }
  }
  return w;
}

Obstacles readObstacles(Reporter& r, const Field& f) {
  const MapView map(r, f, {"state_boxes", "workspace", "workspace3d"});
  Obstacles o;
  if (const auto sb = map.get("state_boxes")) {
    for (const Field& b : elements(r, *sb, "a list of boxes"))
      o.state_boxes.push_back(readBox(r, b));
  }
  if (const auto w = map.get("workspace")) o.workspace = readWorkspace(r, *w);
  if (const auto w = map.get("workspace3d")) o.workspace3d = readWorkspace3d(r, *w);
  return o;
}

// Only the keys given replace the defaults in `pl`.
void readPlanner(Reporter& r, const Field& f, PlannerParams& pl) {
  const MapView map(
      r, f, {"step", "min_steps", "max_steps", "selection_radius", "pruning_radius", "goal_bias"});
  if (const auto v = map.get("step")) pl.step = readNumber(r, *v);
  if (const auto v = map.get("min_steps")) pl.min_steps = readInt(r, *v);
  if (const auto v = map.get("max_steps")) pl.max_steps = readInt(r, *v);
  if (const auto v = map.get("selection_radius")) pl.selection_radius = readNumber(r, *v);
  if (const auto v = map.get("pruning_radius")) pl.pruning_radius = readNumber(r, *v);
  if (const auto v = map.get("goal_bias")) pl.goal_bias = readNumber(r, *v);
}

// Only the keys given replace the defaults in `t`.
void readTie(Reporter& r, const Field& f, TieParams& t) {
  const MapView map(r, f, {"delta", "n_s", "horizon", "directions"});
  if (const auto v = map.get("delta")) t.delta = readNumber(r, *v);
  if (const auto v = map.get("n_s")) t.n_s = readInt(r, *v);
  if (const auto v = map.get("horizon")) t.horizon = readNumber(r, *v);
  if (const auto v = map.get("directions")) t.directions = readInt(r, *v);
}

// Stage 2, in schema order.
ProblemFile readProblemFile(Reporter& r, const Field& root) {
  ProblemFile file;
  Problem& p = file.problem;
  const MapView top(r, root,
                    {"name", "description", "dynamics", "controls", "state_bounds", "start", "goal",
                     "obstacles", "planner", "tie"});
  p.name = readString(r, top.require("name"));
  if (const auto d = top.get("description")) p.description = readString(r, *d);
  readDynamics(r, top.require("dynamics"), p.system);
  p.system.controls = readControls(r, top.require("controls"));
  p.state_bounds = readBox(r, top.require("state_bounds"));
  p.start = readVector(r, top.require("start"));
  p.goal = readGoal(r, top.require("goal"));
  if (const auto obs = top.get("obstacles")) p.obstacles = readObstacles(r, *obs);
  if (const auto planner = top.get("planner")) readPlanner(r, *planner, file.config.planner);
  if (const auto tie = top.get("tie")) readTie(r, *tie, file.config.tie);
  return file;
}

// Stages 1 to 3 with the reporter `r`: the problem, then the configuration it suggests.
ProblemFile parseWith(Reporter& r, const std::string& yaml_text) {
  const Field root = input::parseYamlDocument(
      yaml_text, r, std::string("a mapping with the keys ") + kTopLevelKeys);
  ProblemFile file;
  input::reportYamlErrors(r, [&] { file = readProblemFile(r, root); });
  checkProblem(file.problem, r);
  file.config.validate(file.problem, r);
  return file;
}

}  // namespace

ProblemFile loadProblemFile(const std::string& path) {
  return parseProblemFile(
      input::readInputFile(path, std::size_t(limits::kProblemFileBytes), "a problem file"), path);
}

Problem loadProblem(const std::string& path) {
  return loadProblemFile(path).problem;
}

ProblemFile parseProblemFile(const std::string& yaml_text, const std::string& source) {
  Reporter r(source);
  ProblemFile file = parseWith(r, yaml_text);
  file.problem.source = source;
  return file;
}

ProblemFile parseGeneratedProblemFile(const std::string& yaml_text, const std::string& source) {
  Reporter r(source, false);
  return parseWith(r, yaml_text);
}

void validateModel(const LinearSystem& system, const Eigen::VectorXd& start, const GoalRegion& goal,
                   const std::string& source) {
  checkModel(system, start, goal, Reporter(source));
}

void validateDynamics(const LinearSystem& system, const std::string& source) {
  checkSystemDynamics(system, Reporter(source));
}

void validateProblem(const Problem& problem) {
  checkProblem(problem, Reporter(problem.source.empty() ? "problem" : problem.source));
}

}  // namespace tie
