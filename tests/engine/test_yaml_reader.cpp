// The YAML reading layer on its own (tie/engine/yaml_reader.hpp, input_reporter.hpp), on small
// documents of a made-up schema: every refusal is the exact one-line message with the line (and,
// for syntax errors, the column) where it is, suggestions name the closest known key, the typed
// readers refuse what is not exactly their type or out of its range, and a document is one UTF-8
// YAML document.
#include <gtest/gtest.h>
#include <yaml-cpp/exceptions.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tie/engine/input_error.hpp"
#include "tie/engine/input_reporter.hpp"
#include "tie/engine/yaml_reader.hpp"

namespace fs = std::filesystem;
namespace input = tie::input;

namespace {

// The message of the InputError that `f` throws ("" and a failure if none).
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const tie::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error";
  return "";
}

// A document of "cfg.yaml" with its reporter, read one field at a time by the tests.
struct Doc {
  input::Reporter r{"cfg.yaml"};
  input::Field root;
  explicit Doc(const std::string& text) : root(input::parseYamlDocument(text, r, "a job")) {}

  // The value of top-level key `key` (the top level may hold any key).
  input::Field at(const std::string& key) {
    const input::MapView map(r, root, {key});
    return map.require(key);
  }
};

// The message of parsing `text` as a document.
std::string documentError(const std::string& text) {
  return errorOf([&] { const Doc doc(text); });
}

// The message of reading the value of "v: <value>" with `read`.
std::string valueError(const std::string& value,
                       const std::function<void(input::Reporter&, const input::Field&)>& read) {
  Doc doc("v: " + value + "\n");
  const input::Field f = doc.at("v");
  return errorOf([&] { read(doc.r, f); });
}

double number(const std::string& value) {
  Doc doc("v: " + value + "\n");
  return input::readNumber(doc.r, doc.at("v"));
}

int integer(const std::string& value) {
  Doc doc("v: " + value + "\n");
  return input::readInt(doc.r, doc.at("v"));
}

void readNumber(input::Reporter& r, const input::Field& f) {
  input::readNumber(r, f);
}
void readInt(input::Reporter& r, const input::Field& f) {
  input::readInt(r, f);
}
void readBool(input::Reporter& r, const input::Field& f) {
  input::readBool(r, f);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The reporter

TEST(InputReporter, MessageFormat) {
  const input::Reporter r("cfg.yaml");
  EXPECT_EQ(errorOf([&] { r.failAt(3, "job.threads", "is bad"); }),
            "cfg.yaml:3: job.threads: is bad");
  EXPECT_EQ(errorOf([&] { r.failAt(0, "job.threads", "is bad"); }),
            "cfg.yaml: job.threads: is bad");
  EXPECT_EQ(errorOf([&] { r.failAt(3, "", "is bad"); }), "cfg.yaml:3: is bad");
  EXPECT_EQ(errorOf([&] { r.failAt(0, "", "is bad"); }), "cfg.yaml: is bad");
}

TEST(InputReporter, LineOfTheNearestNotedField) {
  input::Reporter r("cfg.yaml");
  r.note("job", 2);
  r.note("job.weights", 4);
  r.note("job.weights", 9);  // the first line noted wins
  r.note("job.name", 0);     // unknown lines are not noted
  EXPECT_EQ(r.lineOf("job.weights"), 4);
  EXPECT_EQ(r.lineOf("job.weights[1]"), 4);
  EXPECT_EQ(r.lineOf("job.name"), 2);
  EXPECT_EQ(r.lineOf("other"), 0);
  EXPECT_EQ(errorOf([&] { r.fail("job.weights[1]", "is bad"); }),
            "cfg.yaml:4: job.weights[1]: is bad");
}

TEST(InputReporter, ValueChecks) {
  input::Reporter r("cfg.yaml");
  r.note("rate", 5);
  EXPECT_NO_THROW(input::checkInRange(r, 1.0, 0.0, 1.0, "rate"));  // closed
  EXPECT_EQ(errorOf([&] { input::checkInRange(r, 1.5, 0.0, 1.0, "rate"); }),
            "cfg.yaml:5: rate: must be in [0, 1], got 1.5");
  EXPECT_EQ(errorOf([&] { input::checkInRange(r, std::nan(""), 0.0, 1.0, "rate"); }),
            "cfg.yaml:5: rate: must be a finite number, got nan");
  EXPECT_EQ(errorOf([&] { input::checkPositive(r, 0.0, "rate"); }),
            "cfg.yaml:5: rate: must be positive, got 0");
  EXPECT_EQ(errorOf([&] { input::checkAtLeast(r, 0, 1, "threads"); }),
            "cfg.yaml: threads: must be at least 1, got 0");
  EXPECT_NO_THROW(input::checkAtLeast(r, 1, 1, "threads"));
  EXPECT_EQ(errorOf([&] { input::checkLength(r, Eigen::VectorXd::Zero(3), "rate", 2, "a pair"); }),
            "cfg.yaml:5: rate: has 3 entries, expected 2 (a pair)");
  const Eigen::Vector3d v(1, std::numeric_limits<double>::infinity(), 0);
  EXPECT_EQ(errorOf([&] { input::checkFinite(r, Eigen::VectorXd(v), "rate"); }),
            "cfg.yaml:5: rate[1]: must be a finite number, got inf");
  EXPECT_EQ(errorOf([&] { input::checkNoControlCharacters(r, "a\nb", "rate", false); }),
            "cfg.yaml:5: rate: contains the control character 0x0a");
  EXPECT_NO_THROW(input::checkNoControlCharacters(r, "a\n\tb", "rate", true));
}

TEST(InputReporter, MessageText) {
  EXPECT_EQ(input::numberText(0.1), "0.1");
  EXPECT_EQ(input::numberText(-9.81), "-9.81");
  EXPECT_EQ(input::numberText(20.0), "20");
  EXPECT_EQ(input::countOf(1, "row", "rows"), "1 row");
  EXPECT_EQ(input::countOf(0, "row", "rows"), "0 rows");
  EXPECT_EQ(input::printable("a\tb\nc\x01"), "a\\tb\\nc\\x01");
  EXPECT_EQ(input::printable(std::string(50, 'x')), std::string(40, 'x') + "...");
  EXPECT_EQ(input::joinNames({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(input::elementPath("m", 1, 2), "m[1][2]");
}

// ---------------------------------------------------------------------------------------------
// Documents

TEST(YamlDocument, OneDocument) {
  // The line is where the second document starts: its "---".
  EXPECT_EQ(documentError("a: 1\n---\nb: 2\n"), "cfg.yaml:2: holds 2 YAML documents, expected one");
  EXPECT_EQ(documentError("--- 1\n--- 2\n--- 3\n"),
            "cfg.yaml:2: holds 3 YAML documents, expected one");
  EXPECT_EQ(documentError("  a: 1\nb: 2\n"),
            "cfg.yaml:2: not valid YAML: text after the end of the top-level node (check the "
            "indentation)");
  EXPECT_NO_THROW(Doc("a: 1\n---\n"));  // a trailing marker alone is harmless
  EXPECT_NO_THROW(Doc("---\na: 1\n"));
}

TEST(YamlDocument, Empty) {
  EXPECT_EQ(documentError(""), "cfg.yaml: empty file (expected a job)");
  EXPECT_EQ(documentError("# nothing\n\n"), "cfg.yaml: empty file (expected a job)");
}

TEST(YamlDocument, SyntaxErrorsHaveLineAndColumn) {
  EXPECT_EQ(documentError("a: 1\nb: [1, 2\n"),
            "cfg.yaml:3: not valid YAML: end of sequence flow not found (column 1)");
  EXPECT_EQ(documentError("a: 1\nb: {c: 1]\n"),
            "cfg.yaml:2: not valid YAML: illegal flow end (column 9)");
  EXPECT_EQ(documentError("a: 1\n--- ,\n"),
            "cfg.yaml:2: not valid YAML: unexpected ',' (column 5)");
}

TEST(YamlDocument, RefusesWhatIsNotUtf8Text) {
  EXPECT_EQ(documentError("a: 1\nb: \xff\n"),
            "cfg.yaml:2: not a text file (it is not valid UTF-8)");
  EXPECT_EQ(documentError("a: \xe2\x82\n"),  // truncated 3-byte sequence
            "cfg.yaml:1: not a text file (it is not valid UTF-8)");
  EXPECT_EQ(documentError("a: \xf4\x90\x80\x80\n"),  // above U+10FFFF
            "cfg.yaml:1: not a text file (it is not valid UTF-8)");
  EXPECT_EQ(documentError("a: \xe0\x80\xaf\n"),  // overlong
            "cfg.yaml:1: not a text file (it is not valid UTF-8)");
  EXPECT_EQ(documentError(std::string("a: 1\n\n\0", 7)),
            "cfg.yaml:3: not a text file (it contains a NUL byte)");
  EXPECT_EQ(documentError("a: \x1b[0m\n"),
            "cfg.yaml:1: not a text file (it contains the control character 0x1b)");
  // Multi-byte UTF-8, CR LF line ends and tabs in scalars are text.
  Doc doc("a: \"\xe2\x82\xac\t\xf0\x9f\x99\x82\"\r\nb: 1\r\n");
  const input::MapView map(doc.r, doc.root, {"a", "b"});
  EXPECT_EQ(input::readString(doc.r, map.require("a")), "\xe2\x82\xac\t\xf0\x9f\x99\x82");
  EXPECT_EQ(input::readInt(doc.r, map.require("b")), 1);
}

TEST(YamlDocument, RootField) {
  Doc doc("\n\n# comment\njob: {}\n");
  EXPECT_EQ(doc.root.path(), "");
  EXPECT_EQ(doc.root.line(), 4);
  EXPECT_EQ(doc.root.describe(), "a mapping");
}

TEST(YamlDocument, ReadInputFile) {
  const fs::path dir = fs::path(testing::TempDir()) /
                       ("tie_test_yaml_reader_" + std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  const std::string missing = (dir / "none.yaml").string();
  EXPECT_EQ(errorOf([&] { input::readInputFile(missing, 1u << 20, "a job file"); }),
            missing + ": cannot open: No such file or directory");
  EXPECT_EQ(errorOf([&] { input::readInputFile(dir.string(), 1u << 20, "a job file"); }),
            dir.string() + ": cannot open: Is a directory");
  const std::string big = (dir / "big.yaml").string();
  std::ofstream(big) << std::string((1u << 20) + 1, '#');
  EXPECT_EQ(errorOf([&] { input::readInputFile(big, 1u << 20, "a job file"); }),
            big + ": is larger than 1 MiB; not a job file");
  const std::string small = (dir / "small.yaml").string();
  std::ofstream(small) << "a: 1\n";
  EXPECT_EQ(input::readInputFile(small, 1u << 20, "a job file"), "a: 1\n");
  fs::remove_all(dir);
}

TEST(YamlDocument, YamlExceptionsBecomeInputErrors) {
  const input::Reporter r("cfg.yaml");
  YAML::Mark mark;
  mark.line = 2;
  mark.column = 4;
  EXPECT_EQ(errorOf([&] {
              input::reportYamlErrors(r, [&] { throw YAML::ParserException(mark, "odd node"); });
            }),
            "cfg.yaml:3: YAML error: odd node");
  // InputError passes unchanged.
  EXPECT_EQ(errorOf([&] { input::reportYamlErrors(r, [&] { r.failAt(7, "x", "is bad"); }); }),
            "cfg.yaml:7: x: is bad");
}

// ---------------------------------------------------------------------------------------------
// Mappings and lists

TEST(YamlMapView, UnknownKeySuggestions) {
  const auto error = [](const std::string& text) {
    return errorOf([&] {
      Doc doc(text);
      const input::MapView top(doc.r, doc.root, {"job"});
      const input::MapView job(doc.r, top.require("job"), {"threads", "verbose", "mode", "id"});
    });
  };
  EXPECT_EQ(error("job:\n  threads: 1\n  verbos: true\n"),
            "cfg.yaml:3: job: unknown key 'verbos' (did you mean 'verbose'?)");
  EXPECT_EQ(error("job:\n  Threads: 1\n"),
            "cfg.yaml:2: job: unknown key 'Threads' (did you mean 'threads'?)");
  EXPECT_EQ(error("job: {mdoe: fast}\n"),
            "cfg.yaml:1: job: unknown key 'mdoe' (did you mean 'mode'?)");
  // Edit distance 3 is too far; a one-letter key gets no suggestion of a two-letter one.
  EXPECT_EQ(error("job: {trds: 1}\n"),
            "cfg.yaml:1: job: unknown key 'trds' (expected one of: threads, verbose, mode, id)");
  EXPECT_EQ(error("job: {x: 1}\n"),
            "cfg.yaml:1: job: unknown key 'x' (expected one of: threads, verbose, mode, id)");
  EXPECT_EQ(error("jobs: {}\n"), "cfg.yaml:1: unknown key 'jobs' (did you mean 'job'?)");
  EXPECT_EQ(error("job: {}\njob: {}\n"), "cfg.yaml:2: duplicate key 'job' (first given at line 1)");
  EXPECT_EQ(error("job:\n  ? [1]\n  : 2\n"),
            "cfg.yaml:2: job: keys must be plain names, got a list");
  EXPECT_EQ(error("job: [1]\n"), "cfg.yaml:1: job: expected a mapping, got a list");
  EXPECT_EQ(error("- job\n"), "cfg.yaml:1: expected a mapping at the top level, got a list");
}

TEST(YamlMapView, Suggestion) {
  const std::vector<std::string> known = {"horizon", "delta", "n_s"};
  EXPECT_EQ(input::suggestion("horizn", known), "horizon");
  EXPECT_EQ(input::suggestion("HORIZON", known), "horizon");
  EXPECT_EQ(input::suggestion("dleta", known), "delta");  // a transposition is 2 edits
  EXPECT_EQ(input::suggestion("ns", known), "n_s");
  EXPECT_EQ(input::suggestion("x", known), std::nullopt);
  EXPECT_EQ(input::suggestion("length", known), std::nullopt);
}

TEST(YamlMapView, RequiredAndOptionalKeys) {
  Doc doc("name: a\njob:\n  threads: 2\n");
  const input::MapView top(doc.r, doc.root, {"name", "job", "extra"});
  EXPECT_TRUE(top.has("job"));
  EXPECT_FALSE(top.has("extra"));
  EXPECT_FALSE(top.get("extra").has_value());
  const input::Field job = top.require("job");
  EXPECT_EQ(job.path(), "job");
  EXPECT_EQ(job.line(), 2);
  const input::MapView jm(doc.r, job, {"threads", "mode"});
  EXPECT_EQ(jm.require("threads").path(), "job.threads");
  EXPECT_EQ(jm.require("threads").line(), 3);
  EXPECT_EQ(errorOf([&] { jm.require("mode"); }), "cfg.yaml:2: job: missing required key 'mode'");
  EXPECT_EQ(errorOf([&] { top.require("extra"); }), "cfg.yaml:1: missing required key 'extra'");
  // Every child's line is noted, for checks by path after reading.
  EXPECT_EQ(doc.r.lineOf("job.threads"), 3);
}

TEST(YamlMapView, ElementsHaveTheirPathsAndLines) {
  Doc doc("list:\n  - 1\n  -\n    - 2\n  - [3, 4]\n");
  const auto items = input::elements(doc.r, doc.at("list"), "a list");
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].path(), "list[0]");
  EXPECT_EQ(items[0].line(), 2);
  EXPECT_EQ(items[1].line(), 4);
  EXPECT_EQ(items[2].line(), 5);
  EXPECT_EQ(doc.r.lineOf("list[2]"), 5);
  EXPECT_EQ(valueError("3", [](auto& r, const auto& f) { input::elements(r, f, "a list of ids"); }),
            "cfg.yaml:1: v: expected a list of ids, got '3'");
}

// ---------------------------------------------------------------------------------------------
// Typed values

TEST(YamlTypedReaders, Numbers) {
  EXPECT_EQ(number("3"), 3.0);
  EXPECT_EQ(number("-0.5"), -0.5);
  EXPECT_EQ(number("+2"), 2.0);
  EXPECT_EQ(number(".5"), 0.5);
  EXPECT_EQ(number("1e-3"), 1e-3);
  EXPECT_EQ(number("4.9e-324"), 4.9e-324);  // the smallest subnormal reads exactly
  EXPECT_EQ(valueError("\"1\"", readNumber),
            "cfg.yaml:1: v: expected a number, got the string \"1\"");
  EXPECT_EQ(valueError("!!str 1", readNumber),
            "cfg.yaml:1: v: expected a number, got the string \"1\"");
  EXPECT_EQ(valueError("1_000", readNumber), "cfg.yaml:1: v: expected a number, got '1_000'");
  EXPECT_EQ(valueError("+-1", readNumber), "cfg.yaml:1: v: expected a number, got '+-1'");
  EXPECT_EQ(valueError("", readNumber), "cfg.yaml:1: v: expected a number, got an empty value");
  EXPECT_EQ(valueError("{}", readNumber), "cfg.yaml:1: v: expected a number, got a mapping");
  EXPECT_EQ(valueError("-.INF", readNumber), "cfg.yaml:1: v: must be a finite number, got -.INF");
  EXPECT_EQ(valueError("infinity", readNumber),
            "cfg.yaml:1: v: must be a finite number, got infinity");
  EXPECT_EQ(valueError("-1e400", readNumber),
            "cfg.yaml:1: v: is out of the range of a double, got -1e400");
}

TEST(YamlTypedReaders, Integers) {
  EXPECT_EQ(integer("+7"), 7);
  EXPECT_EQ(integer("-2147483648"), std::numeric_limits<int>::min());
  EXPECT_EQ(integer("2147483647"), std::numeric_limits<int>::max());
  EXPECT_EQ(valueError("2147483648", readInt),
            "cfg.yaml:1: v: is out of range for an integer, got 2147483648");
  EXPECT_EQ(valueError("-99999999999999999999", readInt),
            "cfg.yaml:1: v: is out of range for an integer, got -99999999999999999999");
  EXPECT_EQ(valueError("3.0", readInt), "cfg.yaml:1: v: must be an integer, got 3.0");
  EXPECT_EQ(valueError("1e2", readInt), "cfg.yaml:1: v: must be an integer, got 1e2");
  EXPECT_EQ(valueError("0x10", readInt), "cfg.yaml:1: v: expected an integer, got '0x10'");
  EXPECT_EQ(valueError("'3'", readInt), "cfg.yaml:1: v: expected an integer, got the string \"3\"");
  EXPECT_EQ(valueError(".nan", readInt), "cfg.yaml:1: v: must be a finite number, got .nan");
}

TEST(YamlTypedReaders, Booleans) {
  for (const char* t : {"true", "True", "TRUE"}) {
    Doc doc(std::string("v: ") + t + "\n");
    EXPECT_TRUE(input::readBool(doc.r, doc.at("v"))) << t;
  }
  for (const char* f : {"false", "False", "FALSE"}) {
    Doc doc(std::string("v: ") + f + "\n");
    EXPECT_FALSE(input::readBool(doc.r, doc.at("v"))) << f;
  }
  EXPECT_EQ(valueError("yes", readBool), "cfg.yaml:1: v: expected true or false, got 'yes'");
  EXPECT_EQ(valueError("1", readBool), "cfg.yaml:1: v: expected true or false, got '1'");
  EXPECT_EQ(valueError("\"true\"", readBool),
            "cfg.yaml:1: v: expected true or false, got the string \"true\"");
  EXPECT_EQ(valueError("[true]", readBool), "cfg.yaml:1: v: expected true or false, got a list");
}

TEST(YamlTypedReaders, StringsAndChoices) {
  const std::vector<std::string> modes = {"sound", "paper"};
  {
    Doc doc("a: 2d\nb: \"paper\"\n");
    const input::MapView map(doc.r, doc.root, {"a", "b"});
    EXPECT_EQ(input::readString(doc.r, map.require("a")), "2d");
    EXPECT_EQ(input::readChoice(doc.r, map.require("b"), modes), "paper");
  }
  const auto choice = [&](auto& r, const auto& f) { input::readChoice(r, f, modes); };
  EXPECT_EQ(valueError("sond", choice),
            "cfg.yaml:1: v: unknown value 'sond' (did you mean 'sound'?)");
  EXPECT_EQ(valueError("fast", choice),
            "cfg.yaml:1: v: unknown value 'fast' (expected one of: sound, paper)");
  EXPECT_EQ(valueError("[sound]", choice), "cfg.yaml:1: v: expected a string, got a list");
  EXPECT_EQ(valueError("", [](auto& r, const auto& f) { input::readString(r, f); }),
            "cfg.yaml:1: v: expected a string, got an empty value");
}

TEST(YamlTypedReaders, VectorsAndMatrices) {
  {
    Doc doc("v: [1, -2.5]\nm:\n  - [1, 2]\n  - [3, 4]\n");
    const input::MapView map(doc.r, doc.root, {"v", "m"});
    EXPECT_EQ(input::readVector(doc.r, map.require("v"), 2, "x and y"), Eigen::Vector2d(1, -2.5));
    Eigen::MatrixXd m(2, 2);
    m << 1, 2, 3, 4;
    EXPECT_EQ(input::readMatrix(doc.r, map.require("m")), m);
  }
  EXPECT_EQ(valueError("[1, 2, 3]",
                       [](auto& r, const auto& f) { input::readVector(r, f, 2, "x and y"); }),
            "cfg.yaml:1: v: has 3 entries, expected 2 (x and y)");
  EXPECT_EQ(valueError("[1, x]", [](auto& r, const auto& f) { input::readVector(r, f); }),
            "cfg.yaml:1: v[1]: expected a number, got 'x'");
  const auto matrix = [](auto& r, const auto& f) { input::readMatrix(r, f); };
  EXPECT_EQ(valueError("[[1, 2], [3]]", matrix),
            "cfg.yaml:1: v[1]: has 1 entry, expected 2 (the length of v[0])");
  EXPECT_EQ(valueError("[1, 2]", matrix),
            "cfg.yaml:1: v[0]: expected a list of numbers (a matrix row), got '1'");
  EXPECT_EQ(valueError("7", matrix), "cfg.yaml:1: v: expected a list of rows (a matrix), got '7'");
  Doc doc("v: []\n");
  EXPECT_EQ(input::readMatrix(doc.r, doc.at("v")).size(), 0);
}

TEST(YamlTypedReaders, LinesInBlockStyle) {
  const std::string text =
      "job:\n"           // 1
      "  weights:\n"     // 2
      "    - 1\n"        // 3
      "    - 2\n"        // 4
      "    - heavy\n"    // 5
      "  threads: 2\n";  // 6
  Doc doc(text);
  const input::MapView job(doc.r, doc.at("job"), {"weights", "threads"});
  EXPECT_EQ(errorOf([&] { input::readVector(doc.r, job.require("weights")); }),
            "cfg.yaml:5: job.weights[2]: expected a number, got 'heavy'");
  // A check after reading, by path, finds the line of the field.
  const int threads = input::readInt(doc.r, job.require("threads"));
  EXPECT_EQ(errorOf([&] { input::checkAtLeast(doc.r, threads, 4, "job.threads"); }),
            "cfg.yaml:6: job.threads: must be at least 4, got 2");
}
