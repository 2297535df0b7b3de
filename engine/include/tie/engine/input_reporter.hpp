#pragma once
// Reporting bad input as one line "<source>:<line>: <field.path>: <what is wrong>", the text
// helpers such messages are made of, and the value checks shared by input readers and by objects
// built in code. A reader (yaml_reader.hpp) notes the line of every field it reads, so that a check
// run after reading, by field path, still names the line; for objects built in code no line is
// known and the message reads "<source>: <field.path>: <what is wrong>".
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tie::input {

class Reporter {
 public:
  // show_lines = false: messages never name a line ("<source>: <field.path>: ..."), for input
  // whose lines are not the user's (YAML text generated from values given in code).
  explicit Reporter(std::string source, bool show_lines = true)
      : source_(std::move(source)), show_lines_(show_lines) {}

  const std::string& source() const { return source_; }

  // Remembers where a field was given (1-based line; ignored if unknown). First one wins.
  void note(const std::string& path, int line);

  // The line of `path`, or of the nearest enclosing field that has one; 0 if none.
  int lineOf(std::string path) const;

  // Throws InputError "<source>[:<line>]: [<path>: ]<what>" (no line if 0, no path if empty).
  [[noreturn]] void failAt(int line, const std::string& path, const std::string& what) const;
  // The same at the line of `path` (lineOf).
  [[noreturn]] void fail(const std::string& path, const std::string& what) const;

 private:
  std::string source_;
  bool show_lines_ = true;
  std::map<std::string, int> lines_;
};

// ---------------------------------------------------------------------------------------------
// Message text

// Shortest text that reads back as the same double ("0.1", "-9.81", "1e+300", "nan").
std::string numberText(double v);
// "1 entry", "3 entries".
std::string countOf(Eigen::Index k, const char* one, const char* many);
// User text made safe to quote in a one-line message: control characters are escaped, text
// longer than 40 characters is cut ("...").
std::string printable(const std::string& s);
// "a", "a or b", "a, b or c".
std::string orList(const std::vector<std::string>& names);
// "a, b, c".
std::string joinNames(const std::vector<std::string>& names);
// `s` with A-Z as a-z.
std::string asciiLower(std::string s);
// The known name closest to `name`, for a "did you mean" suggestion: the same name in another
// case, else the nearest by edit distance if at most 2 and less than the name's length.
std::optional<std::string> suggestion(const std::string& name,
                                      const std::vector<std::string>& known);
// "unknown <what> '<name>'" with the suggestion, or the list of known names:
// "unknown key 'horizn' (did you mean 'horizon'?)".
std::string unknownName(const char* what, const std::string& name,
                        const std::vector<std::string>& known);
// "path[i]", "path[i][j]".
std::string elementPath(const std::string& path, Eigen::Index i);
std::string elementPath(const std::string& path, Eigen::Index i, Eigen::Index j);

// ---------------------------------------------------------------------------------------------
// Value checks: each throws through r.fail(path, ...) with the message quoted.

// "has <k> entries, expected <expected> (<why>)"
void checkLength(const Reporter& r, const Eigen::VectorXd& v, const std::string& path,
                 Eigen::Index expected, const char* why);
// "must be a finite number, got <v>", at path, path[i] or path[i][j].
void checkFinite(const Reporter& r, double v, const std::string& path);
void checkFinite(const Reporter& r, const Eigen::VectorXd& v, const std::string& path);
void checkFinite(const Reporter& r, const Eigen::MatrixXd& m, const std::string& path);
// Finite, then "must be positive, got <v>".
void checkPositive(const Reporter& r, double v, const std::string& path);
// Finite, then "must be in [<lo>, <hi>], got <v>".
void checkInRange(const Reporter& r, double v, double lo, double hi, const std::string& path);
// "must be at least <min>, got <v>".
void checkAtLeast(const Reporter& r, int v, int min, const std::string& path);
// "contains the control character 0x<hh>"; tabs are allowed, line feeds if `allow_newlines`.
void checkNoControlCharacters(const Reporter& r, const std::string& text, const std::string& path,
                              bool allow_newlines);

}  // namespace tie::input
