// Problem files (docs/problem-files.md). Reading happens in three stages, each of which reports
// the first thing wrong as one line "<file>:<line>: <field.path>: <what is wrong>":
//   1. the bytes: readable, a text file (no NUL, valid UTF-8, no control characters), YAML;
//   2. the structure: every mapping has only known keys (typos get a suggestion), no duplicates,
//      every required key, and every value has the right type (numbers finite, integers
//      integral, matrices rectangular);
//   3. the meaning: dimensions agree, bounds are ordered, the start is admissible, parameters are
//      in range. Stage 3 is validateProblem's check, shared with problems built in code; during
//      parsing it finds the line of each field in a table filled by stage 2.
#include "tie/engine/problem_file.hpp"
#include "tie/engine/text_file.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace tie {
namespace {

constexpr std::size_t kMaxFileBytes = 16u << 20;  // 16 MiB: far above any sensible problem

// ---------------------------------------------------------------------------------------------
// Formatting

// Shortest text that reads back as the same double ("0.1", "-9.81", "1e+300", "nan").
std::string fmt(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string count(Eigen::Index k, const char* one, const char* many) {
  return std::to_string(k) + " " + (k == 1 ? one : many);
}

// Makes user text safe to quote in a one-line message: control characters are escaped, very
// long text is cut.
std::string sanitize(const std::string& s) {
  constexpr std::size_t kMax = 40;
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (out.size() >= kMax) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string index(const std::string& path, Eigen::Index i) {
  return path + "[" + std::to_string(i) + "]";
}
std::string index(const std::string& path, Eigen::Index i, Eigen::Index j) {
  return index(index(path, i), j);
}

// ---------------------------------------------------------------------------------------------
// Reporting

class Reporter {
 public:
  explicit Reporter(std::string source) : source_(std::move(source)) {}

  // Remembers where a field was given (1-based line; ignored if unknown). First one wins.
  void note(const std::string& path, int line) {
    if (line > 0) lines_.emplace(path, line);
  }

  // The line of `path`, or of the nearest enclosing field that has one; 0 if none.
  int lineOf(std::string path) const {
    while (!path.empty()) {
      const auto it = lines_.find(path);
      if (it != lines_.end()) return it->second;
      const auto cut = path.find_last_of(".[");
      if (cut == std::string::npos) break;
      path.erase(cut);
    }
    return 0;
  }

  [[noreturn]] void failAt(int line, const std::string& path, const std::string& what) const {
    std::string msg = source_;
    if (line > 0) msg += ":" + std::to_string(line);
    msg += ": ";
    if (!path.empty()) msg += path + ": ";
    msg += what;
    throw InputError(msg);
  }

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    failAt(lineOf(path), path, what);
  }

 private:
  std::string source_;
  std::map<std::string, int> lines_;
};

// ---------------------------------------------------------------------------------------------
// Stage 3: meaning. Paths are the schema's, so a problem built in code gets the same messages.

const char* const kStateDim = "the state dimension, from dynamics.A";
const char* const kControlDim = "the control dimension, from dynamics.B";

void checkLength(const Reporter& r, const Eigen::VectorXd& v, const std::string& path,
                 Eigen::Index expected, const char* why) {
  if (v.size() != expected) {
    r.fail(path, "has " + count(v.size(), "entry", "entries") + ", expected " +
                     std::to_string(expected) + " (" + why + ")");
  }
}

void checkFinite(const Reporter& r, const Eigen::VectorXd& v, const std::string& path) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) r.fail(index(path, i), "must be a finite number, got " + fmt(v[i]));
  }
}

void checkFinite(const Reporter& r, const Eigen::MatrixXd& m, const std::string& path) {
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (!std::isfinite(m(i, j))) {
        r.fail(index(path, i, j), "must be a finite number, got " + fmt(m(i, j)));
      }
    }
  }
}

void checkFinite(const Reporter& r, double v, const std::string& path) {
  if (!std::isfinite(v)) r.fail(path, "must be a finite number, got " + fmt(v));
}

void checkPositive(const Reporter& r, double v, const std::string& path) {
  checkFinite(r, v, path);
  if (!(v > 0.0)) r.fail(path, "must be positive, got " + fmt(v));
}

// lower and upper of a box named `path` (fields path.lower, path.upper), both of length n.
void checkBox(const Reporter& r, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
              const std::string& path, Eigen::Index n, const char* why) {
  checkLength(r, lower, path + ".lower", n, why);
  checkLength(r, upper, path + ".upper", n, why);
  checkFinite(r, lower, path + ".lower");
  checkFinite(r, upper, path + ".upper");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(lower[i] < upper[i])) {
      r.fail(index(path + ".lower", i), "must be less than " + index(path + ".upper", i) + " = " +
                                            fmt(upper[i]) + ", got " + fmt(lower[i]));
    }
  }
}

void checkStateIndex(const Reporter& r, int idx, const std::string& path, int n) {
  if (idx < 0 || idx >= n) {
    r.fail(path, "state index " + std::to_string(idx) +
                     " is out of range (the state dimension is " + std::to_string(n) +
                     ", so indices are 0 to " + std::to_string(n - 1) + ")");
  }
}

void checkText(const Reporter& r, const std::string& text, const std::string& path,
               bool allow_newlines) {
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\t' || (allow_newlines && c == '\n')) continue;
    if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "0x%02x", c);
      r.fail(path, std::string("contains the control character ") + buf);
    }
  }
}

void checkMeaning(const Problem& p, const Reporter& r) {
  if (p.name.empty()) r.fail("name", "must not be empty");
  checkText(r, p.name, "name", false);
  checkText(r, p.description, "description", true);

  // dynamics
  const LinearSystem& sys = p.system;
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
    r.fail("dynamics.B", "has " + count(sys.B.rows(), "row", "rows") + ", expected " +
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

  // controls
  const ControlSet& u = sys.controls;
  if (u.kind == ControlSet::Kind::box) {
    checkBox(r, u.lower, u.upper, "controls.box", m, kControlDim);
  } else {
    const std::string path = "controls.ellipsoid";
    checkLength(r, u.center, path + ".center", m, kControlDim);
    checkFinite(r, u.center, path + ".center");
    if (u.shape.rows() != m || u.shape.cols() != m) {
      r.fail(path + ".shape", "is " + std::to_string(u.shape.rows()) + " x " +
                                  std::to_string(u.shape.cols()) + ", expected " +
                                  std::to_string(m) + " x " + std::to_string(m) + " (" +
                                  kControlDim + ")");
    }
    checkFinite(r, u.shape, path + ".shape");
    const double scale = std::max(1.0, u.shape.cwiseAbs().maxCoeff());
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = i + 1; j < m; ++j) {
        if (std::abs(u.shape(i, j) - u.shape(j, i)) > 1e-12 * scale) {
          r.fail(path + ".shape", "is not symmetric: shape" + index("", i, j) + " = " +
                                      fmt(u.shape(i, j)) + " but shape" + index("", j, i) + " = " +
                                      fmt(u.shape(j, i)));
        }
      }
    }
    if (Eigen::LLT<Eigen::MatrixXd>(u.shape).info() != Eigen::Success) {
      r.fail(path + ".shape", "is not positive definite (its Cholesky factorisation fails)");
    }
  }

  // state bounds, start, goal
  checkBox(r, p.state_bounds.lower, p.state_bounds.upper, "state_bounds", n, kStateDim);
  checkLength(r, p.start, "start", n, kStateDim);
  checkFinite(r, p.start, "start");
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = p.state_bounds.lower[i], hi = p.state_bounds.upper[i];
    if (p.start[i] < lo || p.start[i] > hi) {
      r.fail(index("start", i),
             fmt(p.start[i]) + " is outside the state bounds [" + fmt(lo) + ", " + fmt(hi) + "]");
    }
  }
  checkLength(r, p.goal.center, "goal.center", n, kStateDim);
  checkFinite(r, p.goal.center, "goal.center");
  checkPositive(r, p.goal.radius, "goal.radius");
  const Eigen::VectorXd nearest =
      p.goal.center.cwiseMax(p.state_bounds.lower).cwiseMin(p.state_bounds.upper);
  if ((nearest - p.goal.center).norm() > p.goal.radius) {
    r.fail("goal", "the goal ball (radius " + fmt(p.goal.radius) +
                       ") lies entirely outside the state bounds");
  }

  // obstacles
  const auto& boxes = p.obstacles.state_boxes;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    checkBox(r, boxes[k].lower, boxes[k].upper,
             index("obstacles.state_boxes", static_cast<Eigen::Index>(k)), n, kStateDim);
  }
  if (p.obstacles.workspace) {
    const Workspace& w = *p.obstacles.workspace;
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
    for (int i = 0; i < 2; ++i) checkPositive(r, w.robot_size[i], index(path + ".robot.size", i));
    for (std::size_t k = 0; k < w.boxes.size(); ++k) {
      const std::string bp = index(path + ".boxes", static_cast<Eigen::Index>(k));
      checkFinite(r, Eigen::VectorXd(w.boxes[k].center), bp + ".center");
      for (int i = 0; i < 2; ++i) checkPositive(r, w.boxes[k].size[i], index(bp + ".size", i));
      checkFinite(r, w.boxes[k].angle, bp + ".angle");
    }
  }
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    if (boxes[k].contains(p.start)) {
      r.fail("start", "lies inside the state-space obstacle " +
                          index("obstacles.state_boxes", static_cast<Eigen::Index>(k)));
    }
  }

  // planner
  const PlannerParams& pl = p.planner;
  checkPositive(r, pl.step, "planner.step");
  if (pl.min_steps < 1) {
    r.fail("planner.min_steps", "must be at least 1, got " + std::to_string(pl.min_steps));
  }
  if (pl.max_steps < pl.min_steps) {
    r.fail("planner.max_steps",
           "must be at least planner.min_steps = " + std::to_string(pl.min_steps) + ", got " +
               std::to_string(pl.max_steps));
  }
  checkPositive(r, pl.selection_radius, "planner.selection_radius");
  checkPositive(r, pl.pruning_radius, "planner.pruning_radius");
  checkFinite(r, pl.goal_bias, "planner.goal_bias");
  if (pl.goal_bias < 0.0 || pl.goal_bias > 1.0) {
    r.fail("planner.goal_bias", "must be in [0, 1], got " + fmt(pl.goal_bias));
  }

  // tie
  const TieParams& t = p.tie;
  checkPositive(r, t.delta, "tie.delta");
  checkFinite(r, t.horizon, "tie.horizon");
  if (!(t.horizon > t.delta)) {
    r.fail("tie.horizon",
           "must be greater than tie.delta = " + fmt(t.delta) + ", got " + fmt(t.horizon));
  }
  if (t.n_s < 1) r.fail("tie.n_s", "must be at least 1, got " + std::to_string(t.n_s));
  if (t.directions < 0) {
    r.fail("tie.directions", "must be at least 0, got " + std::to_string(t.directions));
  }
}

// ---------------------------------------------------------------------------------------------
// Stage 1: the bytes.

// Throws unless the text is UTF-8 without NUL bytes or control characters other than tab,
// line feed and carriage return.
void checkBytes(const std::string& text, const Reporter& r) {
  int line = 1;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t size = text.size();
  for (std::size_t i = 0; i < size;) {
    const unsigned char c = s[i];
    if (c == '\n') ++line;
    if (c == 0) r.failAt(line, "", "not a text file (it contains a NUL byte)");
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "0x%02x", c);
        r.failAt(line, "",
                 std::string("not a text file (it contains the control character ") + buf + ")");
      }
      ++i;
      continue;
    }
    // Multi-byte sequence: length, minimum code point (no overlong forms), no surrogates.
    std::size_t len = 0;
    char32_t cp = 0, min = 0;
    if ((c & 0xe0) == 0xc0) {
      len = 2, cp = c & 0x1f, min = 0x80;
    } else if ((c & 0xf0) == 0xe0) {
      len = 3, cp = c & 0x0f, min = 0x800;
    } else if ((c & 0xf8) == 0xf0) {
      len = 4, cp = c & 0x07, min = 0x10000;
    }
    bool ok = len != 0 && i + len <= size;
    for (std::size_t k = 1; ok && k < len; ++k) {
      ok = (s[i + k] & 0xc0) == 0x80;
      cp = (cp << 6) | (s[i + k] & 0x3f);
    }
    ok = ok && cp >= min && cp <= 0x10ffff && !(cp >= 0xd800 && cp <= 0xdfff);
    if (!ok) r.failAt(line, "", "not a text file (it is not valid UTF-8)");
    i += len;
  }
}

// ---------------------------------------------------------------------------------------------
// Stage 2: the structure.

struct Field {
  YAML::Node node;
  std::string path;
  int line = 0;  // 1-based; 0 if unknown
};

int lineOfNode(const YAML::Node& node, int fallback) {
  if (node.IsNull()) return fallback;  // yaml-cpp marks an empty value at the next token
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : fallback;
}

bool isQuotedOrString(const YAML::Node& node) {
  const std::string& tag = node.Tag();
  return tag == "!" || tag == "tag:yaml.org,2002:str";
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "an empty value";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      break;
  }
  if (isQuotedOrString(node)) return "the string \"" + sanitize(node.Scalar()) + "\"";
  return "'" + sanitize(node.Scalar()) + "'";
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The known key closest to `key`: a case-insensitive match, else the first at edit distance at
// most 2 (and shorter than the key itself, so that one-letter keys get no random suggestion).
std::optional<std::string> suggestion(const std::string& key,
                                      const std::vector<std::string>& known) {
  for (const auto& k : known) {
    if (lower(k) == lower(key)) return k;
  }
  std::optional<std::string> best;
  std::size_t best_d = 3;
  for (const auto& k : known) {
    const std::size_t d = editDistance(key, k);
    if (d < best_d && d < key.size()) best = k, best_d = d;
  }
  return best;
}

// A mapping with a fixed set of keys. Checks the keys on construction.
class MapView {
 public:
  MapView(Reporter& r, const Field& f, std::vector<std::string> known)
      : r_(r), f_(f), known_(std::move(known)) {
    if (!f.node.IsMap()) {
      if (f.path.empty()) {
        r.failAt(f.line, "", "expected a mapping at the top level, got " + describe(f.node));
      }
      r.failAt(f.line, f.path, "expected a mapping, got " + describe(f.node));
    }
    for (auto it = f.node.begin(); it != f.node.end(); ++it) {
      const YAML::Node key = it->first;  // copies: `it->` yields a temporary pair
      const int key_line = lineOfNode(key, f.line);
      if (!key.IsScalar()) {
        r.failAt(key_line, f.path, "keys must be plain names, got " + describe(key));
      }
      const std::string& name = key.Scalar();
      if (std::find(known_.begin(), known_.end(), name) == known_.end()) {
        std::string what = "unknown key '" + sanitize(name) + "'";
        if (const auto s = suggestion(name, known_)) {
          what += " (did you mean '" + *s + "'?)";
        } else {
          what += " (expected one of: " + join(known_) + ")";
        }
        r.failAt(key_line, f.path, what);
      }
      const auto [pos, inserted] =
          children_.emplace(name, Field{YAML::Node(it->second), child(name), key_line});
      if (!inserted) {
        r.failAt(key_line, f.path,
                 "duplicate key '" + name + "' (first given at line " +
                     std::to_string(pos->second.line) + ")");
      }
      r_.note(pos->second.path, key_line);
    }
  }

  std::optional<Field> get(const std::string& key) const {
    const auto it = children_.find(key);
    if (it == children_.end()) return std::nullopt;
    return it->second;
  }

  Field require(const std::string& key) const {
    const auto it = children_.find(key);
    if (it == children_.end()) r_.failAt(f_.line, f_.path, "missing required key '" + key + "'");
    return it->second;
  }

  bool has(const std::string& key) const { return children_.count(key) != 0; }
  const Field& field() const { return f_; }

 private:
  std::string child(const std::string& key) const {
    return f_.path.empty() ? key : f_.path + "." + key;
  }

  Reporter& r_;
  Field f_;
  std::vector<std::string> known_;
  std::map<std::string, Field> children_;
};

// The elements of a list, each with its path and line.
std::vector<Field> elements(Reporter& r, const Field& f, const std::string& expected) {
  if (!f.node.IsSequence())
    r.failAt(f.line, f.path, "expected " + expected + ", got " + describe(f.node));
  std::vector<Field> out;
  out.reserve(f.node.size());
  Eigen::Index i = 0;
  for (auto it = f.node.begin(); it != f.node.end(); ++it, ++i) {
    const YAML::Node node = *it;
    Field e{node, index(f.path, i), lineOfNode(node, f.line)};
    r.note(e.path, e.line);
    out.push_back(std::move(e));
  }
  return out;
}

// A plain scalar's text, or throws: `expected` names the wanted type in the message.
const std::string& plainScalar(const Reporter& r, const Field& f, const std::string& expected) {
  if (!f.node.IsScalar() || isQuotedOrString(f.node)) {
    r.failAt(f.line, f.path, "expected " + expected + ", got " + describe(f.node));
  }
  return f.node.Scalar();
}

// Skips one leading '+' (std::from_chars takes only '-'); false if no digits can follow.
bool skipPlus(const char*& first, const char* last) {
  if (first != last && *first == '+') {
    ++first;
    if (first != last && (*first == '+' || *first == '-')) return false;
  }
  return first != last;
}

// Parses YAML number syntax (decimal, exponent, .inf, .nan); nullopt if it is not a number.
// Out-of-range values and non-finite numbers are reported here.
std::optional<double> toDouble(const Reporter& r, const Field& f, const std::string& text) {
  const std::string low = lower(text);
  const std::string unsigned_low =
      (!low.empty() && (low[0] == '+' || low[0] == '-')) ? low.substr(1) : low;
  if (unsigned_low == ".inf" || unsigned_low == ".nan" || unsigned_low == "inf" ||
      unsigned_low == "nan" || unsigned_low == "infinity") {
    r.failAt(f.line, f.path, "must be a finite number, got " + sanitize(text));
  }
  const char* first = text.data();
  const char* last = first + text.size();
  if (!skipPlus(first, last)) return std::nullopt;
  double v = 0.0;
  const auto res = std::from_chars(first, last, v);
  if (res.ptr != last) return std::nullopt;
  if (res.ec == std::errc::result_out_of_range) {
    r.failAt(f.line, f.path, "is out of the range of a double, got " + sanitize(text));
  }
  if (res.ec != std::errc()) return std::nullopt;
  if (!std::isfinite(v)) r.failAt(f.line, f.path, "must be a finite number, got " + sanitize(text));
  return v;
}

double readNumber(const Reporter& r, const Field& f) {
  const std::string& text = plainScalar(r, f, "a number");
  const auto v = toDouble(r, f, text);
  if (!v) r.failAt(f.line, f.path, "expected a number, got " + describe(f.node));
  return *v;
}

int readInt(const Reporter& r, const Field& f) {
  const std::string& text = plainScalar(r, f, "an integer");
  const char* first = text.data();
  const char* last = first + text.size();
  const bool sign_ok = skipPlus(first, last);
  long long v = 0;
  const auto res = std::from_chars(first, last, v);
  if (sign_ok && res.ptr == last && res.ec == std::errc()) {
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      r.failAt(f.line, f.path, "is out of range for an integer, got " + sanitize(text));
    }
    return static_cast<int>(v);
  }
  if (sign_ok && res.ec == std::errc::result_out_of_range && res.ptr == last) {
    r.failAt(f.line, f.path, "is out of range for an integer, got " + sanitize(text));
  }
  if (toDouble(r, f, text)) r.failAt(f.line, f.path, "must be an integer, got " + sanitize(text));
  r.failAt(f.line, f.path, "expected an integer, got " + describe(f.node));
}

std::string readString(const Reporter& r, const Field& f) {
  if (!f.node.IsScalar()) r.failAt(f.line, f.path, "expected a string, got " + describe(f.node));
  return f.node.Scalar();
}

Eigen::VectorXd readVector(Reporter& r, const Field& f) {
  const auto items = elements(r, f, "a list of numbers");
  Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    v[static_cast<Eigen::Index>(i)] = readNumber(r, items[i]);
  }
  return v;
}

Eigen::Vector2d readPair(Reporter& r, const Field& f, const char* what) {
  const Eigen::VectorXd v = readVector(r, f);
  if (v.size() != 2) {
    r.failAt(f.line, f.path,
             "has " + count(v.size(), "entry", "entries") + ", expected 2 (" + what + ")");
  }
  return v;
}

// A list of rows, all of the same length: rows x cols (0 x 0 for an empty list).
Eigen::MatrixXd readMatrix(Reporter& r, const Field& f) {
  const auto rows = elements(r, f, "a list of rows (a matrix)");
  std::vector<Eigen::VectorXd> values;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].node.IsSequence()) {
      r.failAt(rows[i].line, rows[i].path,
               "expected a list of numbers (a matrix row), got " + describe(rows[i].node));
    }
    values.push_back(readVector(r, rows[i]));
    if (values[i].size() != values[0].size()) {
      r.failAt(rows[i].line, rows[i].path,
               "has " + count(values[i].size(), "entry", "entries") + ", expected " +
                   std::to_string(values[0].size()) + " (the length of " + index(f.path, 0) + ")");
    }
  }
  const Eigen::Index cols = values.empty() ? 0 : values[0].size();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(values.size()), cols);
  for (std::size_t i = 0; i < values.size(); ++i) {
    m.row(static_cast<Eigen::Index>(i)) = values[i].transpose();
  }
  return m;
}

Box readBox(Reporter& r, const Field& f) {
  const MapView map(r, f, {"lower", "upper"});
  return Box{readVector(r, map.require("lower")), readVector(r, map.require("upper"))};
}

Workspace readWorkspace(Reporter& r, const Field& f) {
  const MapView map(r, f, {"position", "heading", "robot", "boxes"});
  Workspace w;
  const Field pos = map.require("position");
  const auto idx = elements(r, pos, "a list of 2 state indices");
  if (idx.size() != 2) {
    r.failAt(pos.line, pos.path,
             "has " + count(static_cast<Eigen::Index>(idx.size()), "entry", "entries") +
                 ", expected 2 (the state indices of the planar x and y)");
  }
  w.x_index = readInt(r, idx[0]);
  w.y_index = readInt(r, idx[1]);
  if (const auto h = map.get("heading")) w.heading = readInt(r, *h);
  const MapView robot(r, map.require("robot"), {"size"});
  w.robot_size = readPair(r, robot.require("size"), "width and height");
  if (const auto boxes = map.get("boxes")) {
    for (const Field& b : elements(r, *boxes, "a list of boxes")) {
      const MapView bm(r, b, {"center", "size", "angle"});
      WorkspaceBox box;
      box.center = readPair(r, bm.require("center"), "x and y");
      box.size = readPair(r, bm.require("size"), "width and height");
      if (const auto a = bm.get("angle")) box.angle = readNumber(r, *a);
      w.boxes.push_back(box);
    }
  }
  return w;
}

Problem readProblem(Reporter& r, const YAML::Node& root) {
  Problem p;
  const MapView top(r, Field{root, "", lineOfNode(root, 1)},
                    {"name", "description", "dynamics", "controls", "state_bounds", "start", "goal",
                     "obstacles", "planner", "tie"});
  p.name = readString(r, top.require("name"));
  if (const auto d = top.get("description")) p.description = readString(r, *d);

  const MapView dyn(r, top.require("dynamics"), {"A", "B", "c"});
  p.system.A = readMatrix(r, dyn.require("A"));
  p.system.B = readMatrix(r, dyn.require("B"));
  if (const auto c = dyn.get("c")) {
    p.system.c = readVector(r, *c);
  } else {
    p.system.c = Eigen::VectorXd::Zero(p.system.A.rows());
  }

  const MapView controls(r, top.require("controls"), {"box", "ellipsoid"});
  if (controls.has("box") == controls.has("ellipsoid")) {
    const Field& cf = controls.field();
    r.failAt(cf.line, cf.path,
             controls.has("box") ? "give exactly one of 'box' or 'ellipsoid', not both"
                                 : "missing 'box' or 'ellipsoid' (give exactly one)");
  }
  ControlSet& u = p.system.controls;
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

  p.state_bounds = readBox(r, top.require("state_bounds"));
  p.start = readVector(r, top.require("start"));
  const MapView goal(r, top.require("goal"), {"center", "radius"});
  p.goal.center = readVector(r, goal.require("center"));
  p.goal.radius = readNumber(r, goal.require("radius"));

  if (const auto obs = top.get("obstacles")) {
    const MapView om(r, *obs, {"state_boxes", "workspace"});
    if (const auto sb = om.get("state_boxes")) {
      for (const Field& b : elements(r, *sb, "a list of boxes")) {
        p.obstacles.state_boxes.push_back(readBox(r, b));
      }
    }
    if (const auto w = om.get("workspace")) p.obstacles.workspace = readWorkspace(r, *w);
  }

  if (const auto planner = top.get("planner")) {
    const MapView pm(
        r, *planner,
        {"step", "min_steps", "max_steps", "selection_radius", "pruning_radius", "goal_bias"});
    if (const auto v = pm.get("step")) p.planner.step = readNumber(r, *v);
    if (const auto v = pm.get("min_steps")) p.planner.min_steps = readInt(r, *v);
    if (const auto v = pm.get("max_steps")) p.planner.max_steps = readInt(r, *v);
    if (const auto v = pm.get("selection_radius")) p.planner.selection_radius = readNumber(r, *v);
    if (const auto v = pm.get("pruning_radius")) p.planner.pruning_radius = readNumber(r, *v);
    if (const auto v = pm.get("goal_bias")) p.planner.goal_bias = readNumber(r, *v);
  }
  if (const auto tie = top.get("tie")) {
    const MapView tm(r, *tie, {"delta", "n_s", "horizon", "directions"});
    if (const auto v = tm.get("delta")) p.tie.delta = readNumber(r, *v);
    if (const auto v = tm.get("n_s")) p.tie.n_s = readInt(r, *v);
    if (const auto v = tm.get("horizon")) p.tie.horizon = readNumber(r, *v);
    if (const auto v = tm.get("directions")) p.tie.directions = readInt(r, *v);
  }
  return p;
}

// True if some line starts a YAML document ("---").
bool hasDocumentMarker(const std::string& text) {
  for (std::size_t pos = 0; pos < text.size();) {
    if (text.compare(pos, 3, "---") == 0) return true;
    pos = text.find('\n', pos);
    if (pos == std::string::npos) break;
    ++pos;
  }
  return false;
}

[[noreturn]] void failYaml(const Reporter& r, const YAML::Exception& e) {
  const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
  std::string what = "not valid YAML: " + e.msg;
  if (e.mark.column >= 0) what += " (column " + std::to_string(e.mark.column + 1) + ")";
  r.failAt(line, "", what);
}

// The documents of a YAML stream, seen as parser events (no nodes are built).
class DocumentScan : public YAML::EventHandler {
 public:
  struct Document {
    YAML::Mark mark;
    bool empty = true;  // its root is an empty (null) node
  };
  std::vector<Document> documents;

  void OnDocumentStart(const YAML::Mark& mark) override { documents.push_back({mark, true}); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { content(); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {
    content();
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    content();
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    content();
  }
  void OnMapEnd() override {}

 private:
  void content() {
    if (!documents.empty()) documents.back().empty = false;
  }
};

// The one document of the text (a null node if it is "~" or "---"); throws unless the text is
// valid YAML holding exactly one document, ignoring empty documents after it.
YAML::Node loadSingleDocument(const std::string& text, const Reporter& r) {
  DocumentScan scan;
  try {
    // Not YAML::LoadAll: yaml-cpp 0.7 does not consume a ',' where the root node of a document
    // should start; it reports an empty document there again and again, and LoadAll never returns
    // (YAML::Load silently returns null). So scan a bounded number of documents and stop where
    // one starts at the same place as the one before.
    constexpr std::size_t kMaxDocuments = 64;
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (scan.documents.size() < kMaxDocuments && parser.HandleNextDocument(scan)) {
      const auto& d = scan.documents;
      if (d.size() >= 2 && d[d.size() - 1].mark.pos == d[d.size() - 2].mark.pos) {
        const YAML::Mark& m = d.back().mark;
        const std::size_t pos = static_cast<std::size_t>(std::max(m.pos, 0));
        const std::string token = pos < text.size() ? sanitize(text.substr(pos, 1)) : "end";
        r.failAt(m.line + 1, "",
                 "not valid YAML: unexpected '" + token + "' (column " +
                     std::to_string(m.column + 1) + ")");
      }
    }
  } catch (const YAML::Exception& e) {
    failYaml(r, e);
  }
  auto& docs = scan.documents;
  if (docs.empty()) {
    r.failAt(0, "",
             "empty file (expected a mapping with the keys name, dynamics, controls, "
             "state_bounds, start and goal)");
  }
  // Empty documents after the first (a trailing "---") are harmless; anything else is not.
  while (docs.size() > 1 && docs.back().empty) docs.pop_back();
  if (docs.size() > 1) {
    const int line = docs[1].mark.line + 1;
    if (hasDocumentMarker(text)) {
      r.failAt(line, "", "holds " + std::to_string(docs.size()) + " YAML documents, expected one");
    }
    // yaml-cpp starts a new document where the top-level node ends, e.g. at a key indented
    // less than the first one or a mapping key after a top-level list.
    r.failAt(line, "",
             "not valid YAML: text after the end of the top-level node (check the indentation)");
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    failYaml(r, e);
  }
}

}  // namespace

Problem loadProblem(const std::string& path) {
  const Reporter r(path);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    r.failAt(0, "", std::string("cannot open: ") + std::strerror(EISDIR));
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) r.failAt(0, "", std::string("cannot open: ") + std::strerror(errno));
  const FileText in = readAll(file, kMaxFileBytes);
  std::fclose(file);
  if (in.read_errno != 0)
    r.failAt(0, "", std::string("cannot read: ") + std::strerror(in.read_errno));
  if (in.too_large) {
    r.failAt(0, "",
             "is larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB; not a problem file");
  }
  const std::string& text = in.text;
  return parseProblem(text, path);
}

Problem parseProblem(const std::string& yaml_text, const std::string& source) {
  Reporter r(source);
  checkBytes(yaml_text, r);
  const YAML::Node root = loadSingleDocument(yaml_text, r);
  Problem p;
  try {
    p = readProblem(r, root);
  } catch (const YAML::Exception& e) {  // not expected; never let one escape as another type
    r.failAt(e.mark.line >= 0 ? e.mark.line + 1 : 0, "", std::string("YAML error: ") + e.msg);
  }
  p.source = source;
  checkMeaning(p, r);
  return p;
}

void validateProblem(const Problem& problem) {
  const Reporter r(problem.source.empty() ? "problem" : problem.source);
  checkMeaning(problem, r);
}

}  // namespace tie
