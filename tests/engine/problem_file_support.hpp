#pragma once
// What the problem-file tests share: reading a file, a fresh directory per test, and the message
// of a file that fails to load.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "tie/engine/input_error.hpp"
#include "tie/engine/problem_file.hpp"

namespace tie::test {

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "tie_problem_file_" + std::string(info->test_suite_name()) + "_" +
                       info->name() + "_" + std::to_string(std::random_device{}());
    std::replace(name.begin(), name.end(), '/', '_');  // parameterised tests: "Keys/Suite"
    path_ = std::filesystem::path(testing::TempDir()) / name;
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::ofstream out(p, std::ios::binary);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    return p;
  }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

// The message of the InputError that loading `text` from a file "bad.yaml" throws, with the
// temporary directory cut off the front: "bad.yaml:4: dynamics.B: ...".
inline std::string loadError(const std::string& text) {
  TempDir dir;
  const std::string path = dir.write("bad.yaml", text);
  try {
    tie::loadProblem(path);
  } catch (const tie::InputError& e) {
    const std::string msg = e.what();
    const std::string prefix = dir.path() + "/";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg.substr(prefix.size());
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

}  // namespace tie::test
