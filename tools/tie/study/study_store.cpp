#include "study_store.hpp"

#include <fstream>
#include <sstream>

#include "../atomic_file.hpp"
#include "../cli_common.hpp"
#include "study_outputs.hpp"
#include "tie/engine/input_error.hpp"

namespace tie::cli::study {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string mismatch(const fs::path& file, const char* what, const std::string& was,
                     const std::string& now) {
  return file.string() + ": " + what + ": this folder holds a study run with " + was + ", not " +
         now + " (use another --out, or the same options)";
}

std::string text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

}  // namespace

StudyStore::StudyStore(fs::path dir, const StudyHeader& header)
    : dir_(std::move(dir)), header_(header) {
  std::error_code ec;
  fs::create_directories(dir_ / "trials", ec);
  if (ec)
    throw InputError(dir_.string() + ": cannot create the study folder (" + ec.message() + ")");
  // Temporaries of a killed run are never part of the results.
  for (const auto& e : fs::recursive_directory_iterator(dir_)) {
    if (e.is_regular_file() && isAtomicTemporary(e.path())) fs::remove(e.path(), ec);
  }
  const fs::path file = dir_ / "study.json";
  if (fs::exists(file)) {
    json j;
    try {
      j = json::parse(readTextFile(file.string()));
      const double t = j.at("time_limit").get<double>();
      const std::string clock = j.at("clock").get<std::string>();
      const auto seed = j.at("seed").get<std::uint64_t>();
      if (t != header.time_limit)
        throw InputError(
            mismatch(file, "time_limit", "--time " + text(t), "--time " + text(header.time_limit)));
      if (clock != header.clock)
        throw InputError(mismatch(file, "clock", "--clock " + clock, "--clock " + header.clock));
      if (seed != header.seed)
        throw InputError(mismatch(file, "seed", "--seed " + std::to_string(seed),
                                  "--seed " + std::to_string(header.seed)));
      header_.started = j.at("started").get<std::string>();
    } catch (const json::exception& e) {
      throw InputError(file.string() + ": not a study header (" + e.what() + ")");
    }
    return;
  }
  json j = {{"time_limit", header.time_limit}, {"clock", header.clock}, {"seed", header.seed},
            {"started", header.started},       {"host", header.host},   {"cpu", header.cpu}};
  writeFileAtomically(file, j.dump(2) + "\n");
}

fs::path StudyStore::recordPath(const TrialSpec& s) const {
  return dir_ / "trials" / fileSafe(s.problem) / fileSafe(s.planner.label()) /
         ("trial-" + std::to_string(s.trial) + ".json");
}

bool StudyStore::finished(const TrialSpec& spec) const {
  return fs::exists(recordPath(spec));
}

void StudyStore::write(const TrialSpec& spec, const TrialRecord& record) const {
  const fs::path path = recordPath(spec);
  fs::create_directories(path.parent_path());
  writeFileAtomically(path, toJson(record).dump() + "\n");
}

std::vector<TrialRecord> StudyStore::loadAll() const {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "trials")) {
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<TrialRecord> out;
  for (const fs::path& f : files) {
    try {
      out.push_back(recordFromJson(json::parse(readTextFile(f.string()))));
    } catch (const std::exception& e) {
      throw InputError(f.string() + ": not a trial record (" + e.what() + ")");
    }
  }
  return out;
}

std::vector<fs::path> StudyStore::writeDerived(
    const std::map<std::string, std::string>& problem_texts) const {
  const std::vector<TrialRecord> records = loadAll();
  std::vector<const TrialRecord*> all;
  std::map<std::string, std::vector<const TrialRecord*>> by_problem;
  std::map<std::string, std::map<std::string, int>> runs;  // problem -> label -> runs
  for (const TrialRecord& r : records) {
    all.push_back(&r);
    by_problem[r.problem].push_back(&r);
    ++runs[r.problem][r.label];
  }
  std::vector<fs::path> written;
  writeFileAtomically(dir_ / "results.csv", resultsCsv(all));
  written.push_back(dir_ / "results.csv");
  for (const auto& [problem, recs] : by_problem) {
    LogContext c;
    c.host = header_.host;
    c.cpu = header_.cpu;
    c.started = header_.started;
    const auto it = problem_texts.find(problem);
    c.problem_text =
        it != problem_texts.end() ? it->second : "(problem file not given in this run)";
    c.seed = header_.seed;
    c.time_limit = header_.time_limit;
    c.clock = header_.clock;
    c.total_seconds = 0.0;
    for (const TrialRecord* r : recs) c.total_seconds += r->wall_seconds;
    for (const auto& [label, n] : runs[problem]) c.trials = std::max(c.trials, n);
    const fs::path log = dir_ / (fileSafe(problem) + ".log");
    writeFileAtomically(log, omplLog(problem, recs, c));
    written.push_back(log);
  }
  return written;
}

}  // namespace tie::cli::study
