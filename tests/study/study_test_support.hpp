#pragma once
// What the `tie study` tests share: fresh folders, files, results.csv as rows, the records of a
// study folder, and `tie study` argument lists.
#include <gtest/gtest.h>
#include <unistd.h>
#include <algorithm>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cli_files.hpp"

namespace tie_test {

namespace fs = std::filesystem;

// A folder of this test process that does not exist yet.
inline fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::path(::testing::TempDir()) / ("tie_test_study_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

inline void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

inline std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.push_back("");
  return out;
}

struct Csv {
  std::string header;
  std::vector<std::vector<std::string>> rows;
};

inline Csv readCsv(const fs::path& p) {
  Csv csv;
  std::istringstream in(readFile(p));
  std::getline(in, csv.header);
  for (std::string line; std::getline(in, line);) csv.rows.push_back(split(line, ','));
  return csv;
}

// (problem, strategy, trial, seed, time) of every row.
using RowKey = std::tuple<std::string, std::string, std::string, std::string, std::string>;
inline std::multiset<RowKey> rowKeys(const Csv& csv) {
  std::multiset<RowKey> keys;
  for (const auto& r : csv.rows) keys.emplace(r[0], r[1], r[2], r[3], r[4]);
  return keys;
}

// Every row without its time column (a trial's CPU seconds, which no two runs share): what an
// iteration budget makes deterministic.
inline std::vector<std::vector<std::string>> rowsWithoutTime(const Csv& csv) {
  std::vector<std::vector<std::string>> rows = csv.rows;
  for (auto& r : rows) r.erase(r.begin() + 4);
  return rows;
}
// The same, sorted: results.csv holds its rows in the order the trials finished (appended as
// each one does) and --collect sorts them, so two folders agree on the rows, not their order.
inline std::vector<std::vector<std::string>> sortedRowsWithoutTime(const Csv& csv) {
  std::vector<std::vector<std::string>> rows = rowsWithoutTime(csv);
  std::sort(rows.begin(), rows.end());
  return rows;
}

// The expected refusal of a run whose folder holds records that do not belong.
inline std::string refusal(const fs::path& out, const std::vector<std::string>& defects) {
  std::string s = "tie: error: " + out.string() +
                  " holds records that are not finished trials of this study (use --rebuild to "
                  "move them aside and rerun their trials, or another --out):";
  for (const std::string& d : defects) s += "\n  " + d;
  return s + "\n";
}
// The expected refusal of `tie study --verify` on a folder with those defects.
inline std::string verifyRefusal(const fs::path& out, const std::vector<std::string>& defects) {
  std::string s = "tie: error: " + out.string() + " is not a consistent study:";
  for (const std::string& d : defects) s += "\n  " + d;
  return s + "\n";
}

// The record files under DIR/trials, by path relative to DIR.
inline std::map<std::string, nlohmann::json> records(const fs::path& dir) {
  std::map<std::string, nlohmann::json> out;
  if (!fs::exists(dir / "trials")) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir / "trials"))
    if (e.is_regular_file() && e.path().extension() == ".json")
      out[e.path().lexically_relative(dir).string()] = nlohmann::json::parse(readFile(e.path()));
  return out;
}

// `tie study` of uniform (and more) on toy2d for a small, exact iteration budget.
inline std::vector<std::string> iterationStudy(const fs::path& out, int trials,
                                               const std::string& planners = "uniform",
                                               int iterations = 500) {
  return {"study",
          "--problems",
          "toy2d",
          "--strategies",
          planners,
          "--trials",
          std::to_string(trials),
          "--iterations",
          std::to_string(iterations),
          "--out",
          out.string()};
}

}  // namespace tie_test
