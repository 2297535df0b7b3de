#pragma once
// A strict reader for YAML input files, for any schema (problem files, study or job
// configurations). It refuses what YAML would otherwise accept silently: text that is not UTF-8,
// several documents, keys the schema does not know (with a "did you mean" suggestion), duplicate
// keys, quoted numbers, non-finite numbers, integers with a fraction, ragged matrices, empty values
// where a value is due. Every refusal is one line "<source>:<line>: <field.path>: <what is wrong>"
// through an input::Reporter, which also notes the line of every field read, so that later checks
// by path (input_reporter.hpp) name it too.
//
// yaml-cpp is a private dependency of tie_engine: a Field is an opaque handle to a node of the
// parsed document (defined in engine/src/yaml_node.hpp), so this header needs no yaml-cpp.
#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tie/engine/input_reporter.hpp"

namespace tie::input {

// One value of a document: its node, its path from the root ("dynamics.A[1][0]"; "" for the root)
// and the line it was given on (1-based; 0 if unknown).
class Field {
 public:
  struct Node;  // the yaml-cpp node (engine/src/yaml_node.hpp)

  Field(std::shared_ptr<const Node> node, std::string path, int line);

  const Node& node() const { return *node_; }
  const std::string& path() const { return path_; }
  int line() const { return line_; }
  // How the value reads in a message: "an empty value", "a list", "a mapping", "'3'" (a plain
  // scalar), "the string \"3\"" (a quoted or !!str one).
  std::string describe() const;

 private:
  std::shared_ptr<const Node> node_;
  std::string path_;
  int line_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Documents

// Reads the file at `path` (at most max_bytes, a whole number of MiB); throws InputError
// "<path>: cannot open: <reason>", "<path>: cannot read: <reason>" or "<path>: is larger than
// <N> MiB; not <kind>" (kind: "a problem file").
std::string readInputFile(const std::string& path, std::size_t max_bytes, const std::string& kind);

// The root of the one YAML document in `text` (path "", a null node for "~" or "---"). Refuses
// text with a NUL byte, invalid UTF-8 or control characters other than tab, CR and LF; text that
// is not valid YAML; more than one document (empty documents after the first, as from a trailing
// "---", are ignored); and no document at all: "empty file (expected <expected>)".
Field parseYamlDocument(const std::string& text, const Reporter& r, const std::string& expected);

// Runs `read`, turning a yaml-cpp exception that escapes it (not expected from the readers below)
// into InputError "<source>[:<line>]: YAML error: <message>".
void reportYamlErrors(const Reporter& r, const std::function<void()>& read);

// ---------------------------------------------------------------------------------------------
// Structure

// A mapping with a fixed set of keys, checked on construction: "unknown key 'k' (did you mean
// 'key'?)" (the same name in another case, or edit distance at most 2 and less than the key's
// length) or "(expected one of: ...)", "duplicate key 'k' (first given at line L)", "keys must be
// plain names, got ...". Notes the line of every child with `r`.
class MapView {
 public:
  MapView(Reporter& r, const Field& f, std::vector<std::string> known);

  std::optional<Field> get(const std::string& key) const;
  // The child, or "<f.path>: missing required key '<key>'" at the mapping's line.
  Field require(const std::string& key) const;
  bool has(const std::string& key) const { return children_.count(key) != 0; }
  const Field& field() const { return f_; }

 private:
  Reporter& r_;
  Field f_;
  std::vector<std::string> known_;
  std::map<std::string, Field> children_;
};

// The elements of a list, each with its path ("path[i]") and line, noted with `r`; "expected
// <expected>, got ..." unless `f` is a list.
std::vector<Field> elements(Reporter& r, const Field& f, const std::string& expected);

// ---------------------------------------------------------------------------------------------
// Typed values. Each throws "<f.path>: expected <type>, got <f.describe()>" for a value of
// another type, at f.line().

// A plain YAML number (decimal, exponent; "+1" and ".5" too): finite ("must be a finite number,
// got .nan") and within the range of a double ("is out of the range of a double, got 1e999").
double readNumber(const Reporter& r, const Field& f);
// A plain integer without fraction or exponent ("must be an integer, got 1.5") that fits an int
// ("is out of range for an integer, got 99999999999").
int readInt(const Reporter& r, const Field& f);
// A plain `true` or `false` (also True, TRUE, False, FALSE).
bool readBool(const Reporter& r, const Field& f);
// Any scalar, quoted or not ("name: 2d" is the string "2d").
std::string readString(const Reporter& r, const Field& f);
// A string that is one of `choices`: "unknown value 'v' (did you mean 'w'?)" or "unknown value 'v'
// (expected one of: ...)".
std::string readChoice(const Reporter& r, const Field& f, const std::vector<std::string>& choices);
// A list of numbers.
Eigen::VectorXd readVector(Reporter& r, const Field& f);
// A list of exactly `length` numbers: "has <k> entries, expected <length> (<why>)".
Eigen::VectorXd readVector(Reporter& r, const Field& f, Eigen::Index length, const char* why);
// A list of rows, each a list of numbers, all of the length of the first: rows x cols (0 x 0 for
// an empty list).
Eigen::MatrixXd readMatrix(Reporter& r, const Field& f);

}  // namespace tie::input
