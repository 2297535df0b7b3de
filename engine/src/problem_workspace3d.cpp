#include "problem_workspace3d.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "problem_checks.hpp"

namespace tie {
namespace {

using input::elementPath;
using input::elements;
using input::Field;
using input::MapView;
using input::readInt;
using input::readVector;
using input::Reporter;

const char* const kPath = "obstacles.workspace3d";
const char* const kAngleNames[3] = {"roll", "pitch", "yaw"};

Eigen::Vector3d readTriple(Reporter& r, const Field& f, const char* what) {
  return readVector(r, f, 3, what);
}

WorkspaceBox3d readBox3d(Reporter& r, const Field& f) {
  const MapView map(r, f, {"center", "size", "rpy"});
  WorkspaceBox3d box;
  box.center = readTriple(r, map.require("center"), "x, y and z");
  box.size = readTriple(r, map.require("size"), "length, width and height");
  if (const auto a = map.get("rpy")) box.rpy = readTriple(r, *a, "roll, pitch and yaw");
  return box;
}

// The angle members of `w` in the order of kAngleNames.
std::array<std::optional<int>*, 3> angles(Workspace3d& w) {
  return {&w.roll, &w.pitch, &w.yaw};
}
std::array<const std::optional<int>*, 3> angles(const Workspace3d& w) {
  return {&w.roll, &w.pitch, &w.yaw};
}

}  // namespace

std::vector<int> readStateIndices(Reporter& r, const Field& f, std::size_t count,
                                  const std::string& what) {
  const auto idx = elements(r, f, "a list of " + std::to_string(count) + " state indices");
  if (idx.size() != count) {
    r.failAt(f.line(), f.path(),
             "has " + input::countOf(static_cast<Eigen::Index>(idx.size()), "entry", "entries") +
                 ", expected " + std::to_string(count) + " (the state indices of " + what + ")");
  }
  std::vector<int> out;
  for (const Field& i : idx) out.push_back(readInt(r, i));
  return out;
}

Workspace3d readWorkspace3d(Reporter& r, const Field& f) {
  const MapView map(r, f, {"position", "orientation", "robot", "boxes"});
  Workspace3d w;
  const std::vector<int> pos = readStateIndices(r, map.require("position"), 3, "x, y and z");
  std::copy(pos.begin(), pos.end(), w.position.begin());
  if (const auto o = map.get("orientation")) {
    const MapView orientation(r, *o, {kAngleNames[0], kAngleNames[1], kAngleNames[2]});
    for (std::size_t a = 0; a < 3; ++a) {
      if (const auto v = orientation.get(kAngleNames[a])) *angles(w)[a] = readInt(r, *v);
    }
  }
  const MapView robot(r, map.require("robot"), {"size"});
  w.robot_size = readTriple(r, robot.require("size"), "length, width and height");
  if (const auto boxes = map.get("boxes")) {
    for (const Field& b : elements(r, *boxes, "a list of boxes"))
      w.boxes.push_back(readBox3d(r, b));
  }
  return w;
}

void checkWorkspace3d(const Workspace3d& w, Eigen::Index n, const Reporter& r) {
  const std::string path = kPath;
  const int nn = static_cast<int>(n);
  for (Eigen::Index i = 0; i < 3; ++i) {
    checkStateIndex(r, w.position[std::size_t(i)], elementPath(path + ".position", i), nn);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      if (w.position[i] == w.position[j]) {
        r.fail(path + ".position", "the three state indices must differ, got " +
                                       std::to_string(w.position[i]) + " twice");
      }
    }
  }
  // Every orientation index is its own state: neither a position nor another angle.
  std::vector<std::pair<int, std::string>> taken;
  for (std::size_t a = 0; a < 3; ++a) {
    const std::optional<int>& index = *angles(w)[a];
    if (!index) continue;
    const std::string ap = path + ".orientation." + kAngleNames[a];
    checkStateIndex(r, *index, ap, nn);
    for (const int p : w.position) {
      if (*index == p) {
        r.fail(ap, "state index " + std::to_string(*index) + " is already a position index (" +
                       path + ".position)");
      }
    }
    for (const auto& [other, other_path] : taken) {
      if (*index == other) {
        r.fail(ap,
               "state index " + std::to_string(*index) + " is already the index of " + other_path);
      }
    }
    taken.emplace_back(*index, ap);
  }
  for (Eigen::Index i = 0; i < 3; ++i) {
    input::checkPositive(r, w.robot_size[i], elementPath(path + ".robot.size", i));
  }
  for (std::size_t k = 0; k < w.boxes.size(); ++k) {
    const std::string bp = elementPath(path + ".boxes", static_cast<Eigen::Index>(k));
    const WorkspaceBox3d& b = w.boxes[k];
    input::checkFinite(r, Eigen::VectorXd(b.center), bp + ".center");
    for (Eigen::Index i = 0; i < 3; ++i) {
      input::checkPositive(r, b.size[i], elementPath(bp + ".size", i));
    }
    input::checkFinite(r, Eigen::VectorXd(b.rpy), bp + ".rpy");
  }
}

}  // namespace tie
