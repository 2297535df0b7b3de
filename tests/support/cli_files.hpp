#pragma once
// Files and texts around a `tie` child process in the CLI and study tests: shipped problem paths
// (test_support.hpp's), a fresh folder per test file, whole-file reads, and stderr without the
// progress lines.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_support.hpp"

namespace tie_test {

using tie::test::problemPath;

// A fresh, empty folder in the test's temporary directory, unique per process, test file
// (`owner`) and name.
inline std::filesystem::path freshFolder(const std::string& owner, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) /
      ("tie_test_" + owner + "_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// stderr without `tie plan`'s and `tie study`'s progress lines.
inline std::string withoutProgress(const std::string& err) {
  std::istringstream lines(err);
  std::string kept;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("plan: ", 0) != 0 && line.rfind("study: ", 0) != 0) kept += line + "\n";
  return kept;
}

}  // namespace tie_test
