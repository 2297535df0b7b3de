// No edit of a valid problem file makes the reader fail in any other way than with InputError,
// and the edits that must break the file do.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "problem_file_cases.hpp"
#include "problem_file_support.hpp"
#include "problem_file_workspace3d_cases.hpp"
#include "test_support.hpp"
#include "tie/engine/input_error.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/problem_file.hpp"

using problem_file_cases::appended;
using problem_file_cases::edit;
using problem_file_cases::integrator;
using problem_file_cases::kBase;
using problem_file_cases::whole;
using tie::InputError;
using tie::Problem;
using tie::test::kShippedProblems;
using tie::test::loadError;
using tie::test::problemPath;
using tie::test::readText;
using tie::test::TempDir;

// ---------------------------------------------------------------------------------------------
// Mutations of toy2d.yaml: every single edit either loads or throws InputError; the edits that
// must break the file do throw it.

namespace {

enum class Outcome { ok, input_error, other };

void PrintTo(Outcome o, std::ostream* os) {
  *os << (o == Outcome::ok ? "ok" : o == Outcome::input_error ? "input_error" : "other");
}

Outcome tryParse(const std::string& text, std::string* message = nullptr) {
  try {
    tie::parseProblemFile(text, "mutant.yaml");
    return Outcome::ok;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (message) *message = msg;
    // One line, naming the source.
    if (msg.find('\n') != std::string::npos || msg.rfind("mutant.yaml", 0) != 0) {
      if (message) *message = "badly formed message: " + msg;
      return Outcome::other;
    }
    return Outcome::input_error;
  } catch (const std::exception& e) {
    if (message) *message = std::string("other exception: ") + e.what();
    return Outcome::other;
  } catch (...) {
    if (message) *message = "unknown exception";
    return Outcome::other;
  }
}

// toy2d.yaml without its comments (so that edits hit only YAML).
std::string toy2dText() {
  std::string out;
  std::istringstream in(readText(problemPath("toy2d")));
  for (std::string line; std::getline(in, line);) {
    const auto hash = line.find(" #");
    if (!line.empty() && line[0] == '#') continue;
    if (hash != std::string::npos) line.erase(hash);
    out += line + "\n";
  }
  return out;
}

struct Match {
  std::size_t pos, len;
  std::string text;
};

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isKeyChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

// Names directly followed by ':'.
std::vector<Match> findKeys(const std::string& text) {
  std::vector<Match> out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!isKeyChar(text[i]) || (i > 0 && isKeyChar(text[i - 1]))) continue;
    std::size_t end = i;
    while (end < text.size() && isKeyChar(text[end])) ++end;
    if (end < text.size() && text[end] == ':') out.push_back({i, end - i, text.substr(i, end - i)});
  }
  return out;
}

// Numbers ("-0.5", "20") after '[', ' ' or ','.
std::vector<Match> findNumbers(const std::string& text) {
  std::vector<Match> out;
  for (std::size_t i = 1; i < text.size(); ++i) {
    const char before = text[i - 1];
    if (before != '[' && before != ' ' && before != ',') continue;
    std::size_t end = i;
    if (end < text.size() && text[end] == '-') ++end;
    const std::size_t digits = end;
    while (end < text.size() && isDigit(text[end])) ++end;
    if (end == digits) continue;
    if (end + 1 < text.size() && text[end] == '.' && isDigit(text[end + 1])) {
      ++end;
      while (end < text.size() && isDigit(text[end])) ++end;
    }
    out.push_back({i, end - i, text.substr(i, end - i)});
    i = end;
  }
  return out;
}

// Innermost open ... close groups, e.g. "[-3, 0]" or "{center: [3, 0], radius: 0.5}".
std::vector<Match> findInnermost(const std::string& text, char open, char close) {
  std::vector<Match> out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != open) continue;
    const std::size_t end = text.find_first_of(std::string{open, close}, i + 1);
    if (end != std::string::npos && text[end] == close) {
      out.push_back({i, end + 1 - i, text.substr(i, end + 1 - i)});
    }
  }
  return out;
}

// The entries of flow mappings whose keys are in `keys`, with the ", " that separates them from
// their neighbour, so that deleting one leaves valid YAML: "lower: [-0.5], " or ", radius: 0.5".
std::vector<Match> findFlowEntries(const std::string& text, const std::vector<std::string>& keys) {
  std::vector<Match> out;
  for (const std::string& key : keys) {
    for (std::size_t i = text.find(key + ": "); i != std::string::npos;
         i = text.find(key + ": ", i + 1)) {
      if (i == 0 || (text[i - 1] != '{' && text[i - 1] != ' ')) continue;
      std::size_t end = i + key.size() + 2;
      end = text[end] == '[' ? text.find(']', end) + 1 : text.find_first_of(",}", end);
      if (text[i - 1] == '{' && text.compare(end, 2, ", ") == 0) {
        out.push_back({i, end + 2 - i, text.substr(i, end + 2 - i)});
      } else if (text[i - 1] == ' ' && i >= 2 && text[i - 2] == ',') {
        out.push_back({i - 2, end - (i - 2), text.substr(i - 2, end - (i - 2))});
      }
    }
  }
  return out;
}

std::string replaceAt(const std::string& text, const Match& m, const std::string& with) {
  return text.substr(0, m.pos) + with + text.substr(m.pos + m.len);
}

}  // namespace

TEST(Mutations, Toy2dItselfLoads) {
  std::string msg;
  EXPECT_EQ(tryParse(toy2dText(), &msg), Outcome::ok) << msg;
}

TEST(Mutations, RenamedKeys) {
  const std::string text = toy2dText();
  const auto keys = findKeys(text);
  ASSERT_GE(keys.size(), 25u);
  for (const Match& key : keys) {
    for (const std::string& renamed : {key.text + "x", key.text + "_", "x" + key.text}) {
      std::string msg;
      EXPECT_EQ(tryParse(replaceAt(text, key, renamed), &msg), Outcome::input_error)
          << key.text << " -> " << renamed << ": " << msg;
      EXPECT_NE(msg.find("unknown key '" + renamed + "'"), std::string::npos) << msg;
    }
  }
}

TEST(Mutations, DeletedKeys) {
  // Deleting a line (and the lines indented below it) must break the file exactly when the line
  // holds a required key; optional keys fall back to their defaults.
  const std::string text = toy2dText();
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const auto indent = [](const std::string& s) { return s.find_first_not_of(' '); };
  const std::vector<std::string> optional = {
      "description",      "obstacles",      "planner",   "step", "min_steps", "max_steps",
      "selection_radius", "pruning_radius", "goal_bias", "tie",  "delta",     "n_s",
      "horizon"};
  int broke = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(' ') == std::string::npos) continue;
    std::size_t end = i + 1;
    while (end < lines.size() && indent(lines[end]) > indent(lines[i])) ++end;
    std::string mutant;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      if (k < i || k >= end) mutant += lines[k] + "\n";
    }
    const std::string key =
        lines[i].substr(indent(lines[i]), lines[i].find(':') - indent(lines[i]));
    const bool is_optional = std::find(optional.begin(), optional.end(), key) != optional.end();
    std::string msg;
    const Outcome got = tryParse(mutant, &msg);
    EXPECT_NE(got, Outcome::other) << "deleting line " << i + 1 << ": " << msg;
    if (!is_optional) {
      EXPECT_EQ(got, Outcome::input_error) << "deleting line " << i + 1 << " (" << key << ")";
      ++broke;
    } else {
      EXPECT_EQ(got, Outcome::ok) << "deleting line " << i + 1 << " (" << key << "): " << msg;
    }
  }
  EXPECT_GE(broke, 10);
  // Deleting single entries of flow mappings: all of them are required.
  const auto entries = findFlowEntries(text, {"lower", "upper", "center", "radius"});
  ASSERT_GE(entries.size(), 8u);
  for (const Match& e : entries) {
    std::string msg;
    EXPECT_EQ(tryParse(replaceAt(text, e, ""), &msg), Outcome::input_error) << e.text;
    EXPECT_NE(msg.find("missing required key"), std::string::npos) << e.text << ": " << msg;
  }
}

TEST(Mutations, ReplacedValues) {
  const std::string text = toy2dText();
  // Every number (not inside the description string).
  const std::string body = text.substr(text.find("dynamics:"));
  const std::size_t offset = text.size() - body.size();
  auto numbers = findNumbers(body);
  ASSERT_GE(numbers.size(), 25u);
  const std::vector<std::string> replacements = {
      "abc",   "\"1\"", "'1'",     "[1]",   "[]",   "{a: 1}", "{}",   ".nan",
      "-.inf", ".NaN",  "~",       "null",  "true", "1e999",  "0x1F", "1_0",
      "--1",   "+-1",   "!!str 1", "*nope", "\"\"", ": ",     ",",    "- 1"};
  int count = 0;
  for (Match m : numbers) {
    m.pos += offset;
    for (const std::string& r : replacements) {
      std::string msg;
      EXPECT_EQ(tryParse(replaceAt(text, m, r), &msg), Outcome::input_error)
          << "number " << m.text << " at " << m.pos << " -> " << r << ": " << msg;
      ++count;
    }
  }
  EXPECT_GE(count, 500);
  // Integer fields given non-integers.
  for (const char* key : {"min_steps: 1", "max_steps: 20", "n_s: 10"}) {
    for (const char* r : {"1.5", "2.0", "1e1", "inf"}) {
      const std::string k = key;
      const std::string mutant = whole(text).edit(k, k.substr(0, k.find(':') + 2) + r).text();
      EXPECT_EQ(tryParse(mutant), Outcome::input_error) << key << " -> " << r;
    }
  }
  // Every list (outside the description) replaced by a scalar, a mapping, a nested list, an
  // empty list and a string.
  std::vector<Match> lists;
  for (const Match& l : findInnermost(text, '[', ']')) {
    if (l.pos >= offset) lists.push_back(l);
  }
  ASSERT_GE(lists.size(), 8u);
  for (const Match& l : lists) {
    for (const std::string& r :
         std::vector<std::string>{"7", "{x: 1}", "[" + l.text + "]", "[]", "\"" + l.text + "\""}) {
      std::string msg;
      EXPECT_EQ(tryParse(replaceAt(text, l, r), &msg), Outcome::input_error)
          << l.text << " -> " << r << ": " << msg;
    }
  }
  // Every flow mapping replaced by a scalar or a list.
  std::vector<Match> maps;
  for (const Match& m : findInnermost(text, '{', '}')) {
    if (m.pos >= offset) maps.push_back(m);
  }
  ASSERT_GE(maps.size(), 4u);
  for (const Match& m : maps) {
    for (const std::string r : {"7", "[1, 2]", "{}"}) {
      EXPECT_EQ(tryParse(replaceAt(text, m, r)), Outcome::input_error) << m.text << " -> " << r;
    }
  }
  // The name: a list or a mapping.
  for (const std::string r : {"[toy2d]", "{a: b}", "\"\""}) {
    EXPECT_EQ(tryParse(whole(text).edit("name: toy2d", "name: " + r).text()), Outcome::input_error)
        << r;
  }
}

TEST(Mutations, EveryByte) {
  // Deleting, doubling or overwriting any one byte: no crash, nothing but InputError.
  const std::string text = toy2dText();
  const char kJunk[] = "\0:[]{}-#,'\"&*!|>\t\xff\xc3 ";
  const std::string junk(kJunk, sizeof kJunk - 1);
  int errors = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    std::vector<std::string> mutants = {text.substr(0, i) + text.substr(i + 1),
                                        text.substr(0, i + 1) + text.substr(i)};
    for (const char c : junk) mutants.push_back(text.substr(0, i) + c + text.substr(i + 1));
    for (const std::string& mutant : mutants) {
      std::string msg;
      const Outcome got = tryParse(mutant, &msg);
      ASSERT_NE(got, Outcome::other) << "at byte " << i << ": " << msg;
      errors += got == Outcome::input_error;
    }
  }
  EXPECT_GT(errors, static_cast<int>(text.size()));
  // Every prefix of the file: nothing but InputError (or success, once it is complete).
  for (std::size_t len = 0; len < text.find("obstacles:"); ++len) {
    ASSERT_NE(tryParse(text.substr(0, len)), Outcome::other) << len;
  }
}
