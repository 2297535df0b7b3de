// tie.Problem and tie.load_problem. A problem given as Python values goes through the problem-file
// reader itself, so that it gets exactly its validation and messages: the keyword arguments (the
// top-level keys of a problem file, numpy arrays and plain values inside) are written as a YAML
// document (numbers in their shortest round-trip text, so nothing is rounded; strings quoted, so
// "0.5" stays a string as in a file) and parsed by tie::parseGeneratedProblem, whose messages
// name the field without a line: "problem: dynamics.B: has 3 rows, expected 2 (the state
// dimension, from dynamics.A)". Problem.to_dict() is the inverse, so
// tie.Problem(**problem.to_dict()) is the same problem.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <string>

#include "arguments.hpp"
#include "bindings.hpp"
#include "tie/engine/input_reporter.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/frontend/input_files.hpp"

namespace tie::python {
namespace {

// How messages about a problem given as values name it (validateProblem's name too).
constexpr const char* kSource = "problem";

// Writes one Python value as YAML; `path` names it in a TypeError for a value no problem file can
// hold (the reader checks everything else).
void emit(YAML::Emitter& out, py::handle value, const std::string& path) {
  PyObject* o = value.ptr();
  if (o == Py_None) {
    out << YAML::Null;
  } else if (PyBool_Check(o)) {
    out << (o == Py_True);
  } else if (PyLong_Check(o)) {
    out << std::string(py::str(value));
  } else if (PyFloat_Check(o)) {
    out << input::numberText(PyFloat_AsDouble(o));
  } else if (PyUnicode_Check(o)) {
    out << YAML::DoubleQuoted << value.cast<std::string>();
  } else if (py::isinstance<py::array>(value)) {
    emit(out, value.attr("tolist")(), path);
  } else if (py::hasattr(value, "dtype") && py::hasattr(value, "item")) {
    emit(out, value.attr("item")(), path);  // a numpy scalar
  } else if (PyDict_Check(o)) {
    out << YAML::BeginMap;
    for (const auto& [key, item] : py::reinterpret_borrow<py::dict>(value)) {
      if (!PyUnicode_Check(key.ptr())) {
        throw py::type_error(std::string(kSource) + ": " + (path.empty() ? "" : path + ": ") +
                             "keys must be strings, got " + typeName(key));
      }
      const std::string name = key.cast<std::string>();
      out << YAML::Key << name << YAML::Value;
      emit(out, item, path.empty() ? name : path + "." + name);
    }
    out << YAML::EndMap;
  } else if (PyList_Check(o) || PyTuple_Check(o)) {
    out << YAML::BeginSeq;
    Eigen::Index i = 0;
    for (const auto item : value) emit(out, item, input::elementPath(path, i++));
    out << YAML::EndSeq;
  } else {
    throw py::type_error(std::string(kSource) + ": " + path + ": a value of type '" +
                         typeName(value) +
                         "' cannot be given (expected numbers, strings, lists, dicts or numpy "
                         "arrays, as in a problem file)");
  }
}

ProblemFile problemFromKeywords(const py::args& args, const py::kwargs& fields) {
  if (!args.empty()) {
    throw py::type_error(
        "Problem() takes keyword arguments only: the keys of a problem file (name, dynamics, "
        "controls, state_bounds, start, goal, and optionally description, obstacles, planner, "
        "tie)");
  }
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  emit(out, fields, "");
  if (!out.good()) throw std::runtime_error("tie.Problem: YAML emitter: " + out.GetLastError());
  return parseGeneratedProblemFile(out.c_str(), kSource);
}

py::dict boxDict(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  py::dict d;
  d["lower"] = toArray(lower);
  d["upper"] = toArray(upper);
  return d;
}

// The problem as the keyword arguments of tie.Problem (the problem file's schema, every default
// filled in).
py::dict toDict(const ProblemFile& file) {
  const Problem& p = file.problem;
  py::dict d;
  d["name"] = p.name;
  d["description"] = p.description;
  py::dict dynamics;
  dynamics["A"] = toArray(p.system.A);
  dynamics["B"] = toArray(p.system.B);
  dynamics["c"] = toArray(p.system.c);
  d["dynamics"] = dynamics;
  const ControlSet& u = p.system.controls;
  py::dict controls;
  if (u.kind == ControlSet::Kind::box) {
    controls["box"] = boxDict(u.lower, u.upper);
  } else {
    py::dict e;
    e["center"] = toArray(u.center);
    e["shape"] = toArray(u.shape);
    controls["ellipsoid"] = e;
  }
  d["controls"] = controls;
  d["state_bounds"] = boxDict(p.state_bounds.lower, p.state_bounds.upper);
  d["start"] = toArray(p.start);
  py::dict goal;
  goal["center"] = toArray(p.goal.center);
  goal["radius"] = p.goal.radius;
  if (p.goal.partial()) goal["indices"] = py::cast(p.goal.indices);
  d["goal"] = goal;
  py::dict obstacles;
  if (!p.obstacles.state_boxes.empty()) {
    py::list boxes;
    for (const Box& b : p.obstacles.state_boxes) boxes.append(boxDict(b.lower, b.upper));
    obstacles["state_boxes"] = boxes;
  }
  if (const auto& w = p.obstacles.workspace) {
    py::dict ws;
    ws["position"] = py::make_tuple(w->x_index, w->y_index);
    if (w->heading) ws["heading"] = *w->heading;
    py::dict robot;
    robot["size"] = toArray(Eigen::VectorXd(w->robot_size));
    ws["robot"] = robot;
    py::list boxes;
    for (const WorkspaceBox& b : w->boxes) {
      py::dict box;
      box["center"] = toArray(Eigen::VectorXd(b.center));
      box["size"] = toArray(Eigen::VectorXd(b.size));
      box["angle"] = b.angle;
      boxes.append(box);
    }
    ws["boxes"] = boxes;
    obstacles["workspace"] = ws;
  }
  if (const auto& w = p.obstacles.workspace3d) {
    py::dict ws;
    ws["position"] = py::make_tuple(w->position[0], w->position[1], w->position[2]);
    py::dict orientation;
    if (w->roll) orientation["roll"] = *w->roll;
    if (w->pitch) orientation["pitch"] = *w->pitch;
    if (w->yaw) orientation["yaw"] = *w->yaw;
    if (!orientation.empty()) ws["orientation"] = orientation;
    py::dict robot;
    robot["size"] = toArray(Eigen::VectorXd(w->robot_size));
    ws["robot"] = robot;
    py::list boxes;
    for (const WorkspaceBox3d& b : w->boxes) {
      py::dict box;
      box["center"] = toArray(Eigen::VectorXd(b.center));
      box["size"] = toArray(Eigen::VectorXd(b.size));
      box["rpy"] = toArray(Eigen::VectorXd(b.rpy));
      boxes.append(box);
    }
    ws["boxes"] = boxes;
    obstacles["workspace3d"] = ws;
  }
  if (!obstacles.empty()) d["obstacles"] = obstacles;
  // The suggested configuration, section by section, with the parameter table's names.
  py::dict planner, tie;
  for (const ConfigParameter& c : configParameters()) {
    py::dict& section = c.section == "planner" ? planner : tie;
    const double v = c.get(file.config);
    section[py::str(std::string(c.name))] =
        c.integer ? py::object(py::int_(static_cast<long long>(v))) : py::object(py::float_(v));
  }
  d["planner"] = planner;
  d["tie"] = tie;
  return d;
}

// The suggested configuration by parameter name ({"step": 0.05, ..., "n_s": 10, ...}).
py::dict configDict(const ProblemFile& file) {
  py::dict d;
  for (const ConfigParameter& c : configParameters()) {
    const double v = c.get(file.config);
    d[py::str(std::string(c.name))] =
        c.integer ? py::object(py::int_(static_cast<long long>(v))) : py::object(py::float_(v));
  }
  return d;
}

// tie.load_problem: a path or the name of a shipped problem; the reader's message,
// FileNotFoundError when there is no such file.
ProblemFile loadProblemArgument(const py::object& path_like) {
  const std::string path = py::str(py::module_::import("os").attr("fspath")(path_like));
  try {
    py::gil_scoped_release released;
    return frontend::loadProblemArgument(path, "load_problem");
  } catch (const InputError& e) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
      throw py::error_already_set();
    }
    throw;
  }
}

}  // namespace

void addProblem(py::module_& m) {
  py::class_<ProblemFile, std::shared_ptr<ProblemFile>>(m, "Problem", R"doc(
A planning problem: the linear model x' = A x + B u + c with its control set, state bounds,
start, goal ball and obstacles (docs/problem-files.md), with the planner / TIE parameters its file
suggests (`config`; tie.plan and ReachLibrary.build take any of them as keywords).

Problem(**fields) takes the keys of a problem file as keyword arguments, with numpy arrays (or
lists) for vectors and matrices and dicts for the mappings, and checks them exactly like the
problem-file reader, with its messages (ValueError):

    tie.Problem(name="di", dynamics={"A": A, "B": B},
                controls={"box": {"lower": [-1], "upper": [1]}},
                state_bounds={"lower": lo, "upper": hi}, start=x0,
                goal={"center": xg, "radius": 0.5}, tie={"horizon": 10})

A key left out takes its default; None is an empty value, an error as in a file. to_dict() gives
the fields back, every default filled in, so tie.Problem(**p.to_dict()) is the same problem.
)doc")
      .def(py::init(&problemFromKeywords))
      .def_property_readonly(
          "name", [](const ProblemFile& f) { return f.problem.name; }, "The problem's name.")
      .def_property_readonly(
          "description", [](const ProblemFile& f) { return f.problem.description; },
          "Its description.")
      .def_property_readonly(
          "source", [](const ProblemFile& f) { return f.problem.source; },
          "The file it was read from ('' for a problem given as values).")
      .def_property_readonly(
          "dimension", [](const ProblemFile& f) { return f.problem.dimension(); },
          "The state dimension n.")
      .def_property_readonly(
          "control_dimension",
          [](const ProblemFile& f) { return f.problem.system.controlDimension(); },
          "The control dimension m.")
      .def_property_readonly(
          "start",
          [](const ProblemFile& f) {
            // Read-only: a write would change a copy, not the problem (a Problem is a value;
            // tie.Problem(**p.to_dict()) with another start makes another one).
            py::array_t<double> start = toArray(f.problem.start);
            start.attr("setflags")(py::arg("write") = false);
            return start;
          },
          "The start state, (n,), read-only.")
      .def_property_readonly("config", &configDict,
                             "The planner and TIE parameters the problem suggests, by name.")
      .def("to_dict", &toDict,
           "The problem as the keyword arguments of Problem(...): the problem file's schema, "
           "every default filled in, vectors and matrices as float64 numpy arrays.")
      .def("__repr__", [](const ProblemFile& f) {
        const Problem& p = f.problem;
        return "<tie.Problem '" + p.name + "': n=" + std::to_string(p.dimension()) +
               ", m=" + std::to_string(p.system.controlDimension()) + ">";
      });

  m.def("load_problem", &loadProblemArgument, py::arg("path"), R"doc(
Reads and checks a problem file (YAML, docs/problem-files.md), like every tie subcommand: a path,
or the name of a shipped problem ("toy2d").

Raises FileNotFoundError if there is no such file and ValueError for a bad file, with the
reader's one-line message "<file>:<line>: <field.path>: <what is wrong>".
)doc");
}

}  // namespace tie::python
