// The structure and value readers of yaml_reader.hpp; documents are read in yaml_document.cpp.
#include "tie/engine/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>
#include <utility>

#include "yaml_node.hpp"

namespace tie::input {
namespace {

bool isQuotedOrString(const YAML::Node& node) {
  const std::string& tag = node.Tag();
  return tag == "!" || tag == "tag:yaml.org,2002:str";
}

[[noreturn]] void failType(const Reporter& r, const Field& f, const std::string& expected) {
  r.failAt(f.line(), f.path(), "expected " + expected + ", got " + f.describe());
}

// A plain scalar's text, or throws: `expected` names the wanted type in the message.
const std::string& plainScalar(const Reporter& r, const Field& f, const std::string& expected) {
  const YAML::Node& node = f.node().value;
  if (!node.IsScalar() || isQuotedOrString(node)) failType(r, f, expected);
  return node.Scalar();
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
  const std::string low = asciiLower(text);
  const std::string unsigned_low =
      (!low.empty() && (low[0] == '+' || low[0] == '-')) ? low.substr(1) : low;
  if (unsigned_low == ".inf" || unsigned_low == ".nan" || unsigned_low == "inf" ||
      unsigned_low == "nan" || unsigned_low == "infinity") {
    r.failAt(f.line(), f.path(), "must be a finite number, got " + printable(text));
  }
  const char* first = text.data();
  const char* last = first + text.size();
  if (!skipPlus(first, last)) return std::nullopt;
  double v = 0.0;
  const auto res = std::from_chars(first, last, v);
  if (res.ptr != last) return std::nullopt;
  if (res.ec == std::errc::result_out_of_range) {
    r.failAt(f.line(), f.path(), "is out of the range of a double, got " + printable(text));
  }
  if (res.ec != std::errc()) return std::nullopt;
  if (!std::isfinite(v)) {
    r.failAt(f.line(), f.path(), "must be a finite number, got " + printable(text));
  }
  return v;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Fields

Field::Field(std::shared_ptr<const Node> node, std::string path, int line)
    : node_(std::move(node)), path_(std::move(path)), line_(line) {}

std::string Field::describe() const {
  const YAML::Node& node = node_->value;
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
  if (isQuotedOrString(node)) return "the string \"" + printable(node.Scalar()) + "\"";
  return "'" + printable(node.Scalar()) + "'";
}

int lineOfNode(const YAML::Node& node, int fallback) {
  if (node.IsNull()) return fallback;  // yaml-cpp marks an empty value at the next token
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : fallback;
}

void reportYamlErrors(const Reporter& r, const std::function<void()>& read) {
  try {
    read();
  } catch (const YAML::Exception& e) {  // never let one escape as another type
    r.failAt(e.mark.line >= 0 ? e.mark.line + 1 : 0, "", std::string("YAML error: ") + e.msg);
  }
}

// ---------------------------------------------------------------------------------------------
// Structure

MapView::MapView(Reporter& r, const Field& f, std::vector<std::string> known)
    : r_(r), f_(f), known_(std::move(known)) {
  const YAML::Node& map = f.node().value;
  if (!map.IsMap()) {
    if (f.path().empty()) {
      r.failAt(f.line(), "", "expected a mapping at the top level, got " + f.describe());
    }
    failType(r, f, "a mapping");
  }
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;  // copies: `it->` yields a temporary pair
    const int key_line = lineOfNode(key, f.line());
    if (!key.IsScalar()) {
      r.failAt(key_line, f.path(),
               "keys must be plain names, got " + makeField(key, "", key_line).describe());
    }
    const std::string& name = key.Scalar();
    if (std::find(known_.begin(), known_.end(), name) == known_.end()) {
      r.failAt(key_line, f.path(), unknownName("key", name, known_));
    }
    const std::string path = f.path().empty() ? name : f.path() + "." + name;
    const auto [pos, inserted] =
        children_.emplace(name, makeField(YAML::Node(it->second), path, key_line));
    if (!inserted) {
      r.failAt(key_line, f.path(),
               "duplicate key '" + name + "' (first given at line " +
                   std::to_string(pos->second.line()) + ")");
    }
    r_.note(pos->second.path(), key_line);
  }
}

std::optional<Field> MapView::get(const std::string& key) const {
  const auto it = children_.find(key);
  if (it == children_.end()) return std::nullopt;
  return it->second;
}

Field MapView::require(const std::string& key) const {
  const auto it = children_.find(key);
  if (it == children_.end()) {
    r_.failAt(f_.line(), f_.path(), "missing required key '" + key + "'");
  }
  return it->second;
}

std::vector<Field> elements(Reporter& r, const Field& f, const std::string& expected) {
  const YAML::Node& list = f.node().value;
  if (!list.IsSequence()) failType(r, f, expected);
  std::vector<Field> out;
  out.reserve(list.size());
  Eigen::Index i = 0;
  for (auto it = list.begin(); it != list.end(); ++it, ++i) {
    const YAML::Node node = *it;
    Field e = makeField(node, elementPath(f.path(), i), lineOfNode(node, f.line()));
    r.note(e.path(), e.line());
    out.push_back(std::move(e));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Typed values

double readNumber(const Reporter& r, const Field& f) {
  const std::string& text = plainScalar(r, f, "a number");
  const auto v = toDouble(r, f, text);
  if (!v) failType(r, f, "a number");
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
      r.failAt(f.line(), f.path(), "is out of range for an integer, got " + printable(text));
    }
    return static_cast<int>(v);
  }
  if (sign_ok && res.ec == std::errc::result_out_of_range && res.ptr == last) {
    r.failAt(f.line(), f.path(), "is out of range for an integer, got " + printable(text));
  }
  if (toDouble(r, f, text)) {
    r.failAt(f.line(), f.path(), "must be an integer, got " + printable(text));
  }
  failType(r, f, "an integer");
}

bool readBool(const Reporter& r, const Field& f) {
  const std::string& text = plainScalar(r, f, "true or false");
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  failType(r, f, "true or false");
}

std::string readString(const Reporter& r, const Field& f) {
  if (!f.node().value.IsScalar()) failType(r, f, "a string");
  return f.node().value.Scalar();
}

std::string readChoice(const Reporter& r, const Field& f, const std::vector<std::string>& choices) {
  std::string value = readString(r, f);
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    r.failAt(f.line(), f.path(), unknownName("value", value, choices));
  }
  return value;
}

Eigen::VectorXd readVector(Reporter& r, const Field& f) {
  const auto items = elements(r, f, "a list of numbers");
  Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    v[static_cast<Eigen::Index>(i)] = readNumber(r, items[i]);
  }
  return v;
}

Eigen::VectorXd readVector(Reporter& r, const Field& f, Eigen::Index length, const char* why) {
  Eigen::VectorXd v = readVector(r, f);
  if (v.size() != length) {
    r.failAt(f.line(), f.path(),
             "has " + countOf(v.size(), "entry", "entries") + ", expected " +
                 std::to_string(length) + " (" + why + ")");
  }
  return v;
}

Eigen::MatrixXd readMatrix(Reporter& r, const Field& f) {
  const auto rows = elements(r, f, "a list of rows (a matrix)");
  std::vector<Eigen::VectorXd> values;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].node().value.IsSequence())
      failType(r, rows[i], "a list of numbers (a matrix row)");
    values.push_back(readVector(r, rows[i]));
    if (values[i].size() != values[0].size()) {
      r.failAt(rows[i].line(), rows[i].path(),
               "has " + countOf(values[i].size(), "entry", "entries") + ", expected " +
                   std::to_string(values[0].size()) + " (the length of " +
                   elementPath(f.path(), 0) + ")");
    }
  }
  const Eigen::Index cols = values.empty() ? 0 : values[0].size();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(values.size()), cols);
  // Rows of no entries ("[[], []]", refused by the caller) have nothing to copy, and a row view
  // of a matrix without storage would offset its null data pointer (UBSan: pointer-overflow).
  if (cols == 0) return m;
  for (std::size_t i = 0; i < values.size(); ++i) {
    m.row(static_cast<Eigen::Index>(i)) = values[i].transpose();
  }
  return m;
}

}  // namespace tie::input
