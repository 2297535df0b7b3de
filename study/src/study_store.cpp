#include "tie/study/study_store.hpp"

#include <algorithm>
#include <ctime>

#include "tie/engine/input_error.hpp"
#include "tie/frontend/atomic_file.hpp"
#include "tie/frontend/input_files.hpp"
#include "tie/study/json_fields.hpp"
#include "tie/study/sha256.hpp"
#include "tie/study/study_outputs.hpp"

namespace tie::study {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* kHeaderFile = "study.json";

StudyHeader readHeader(const fs::path& file) {
  try {
    return headerFromJson(parseDocument(frontend::readTextFile(file.string())));
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not a study header (" + e.what() + ")");
  }
}

// DIR/stale/<UTC time>[-n]: a fresh folder for what a rebuild moves aside.
fs::path staleFolder(const fs::path& dir) {
  const std::time_t t = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", std::gmtime(&t));
  fs::path folder = dir / "stale" / stamp;
  for (int n = 2; fs::exists(folder); ++n)
    folder = dir / "stale" / (stamp + ("-" + std::to_string(n)));
  return folder;
}

void moveAside(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  if (!ec) fs::rename(from, to, ec);
  if (ec)
    throw InputError(from.string() + ": cannot move it to " + to.string() + " (" + ec.message() +
                     ")");
}

}  // namespace

StudyStore::StudyStore(fs::path dir, StudyHeader header)
    : dir_(std::move(dir)), header_(std::move(header)) {}

StudyStore StudyStore::open(const fs::path& dir) {
  const fs::path file = dir / kHeaderFile;
  if (!fs::is_regular_file(file))
    throw InputError(file.string() + ": no study header here (is " + dir.string() +
                     " a study folder?)");
  return StudyStore(dir, readHeader(file));
}

StudyStore StudyStore::openForRun(const fs::path& dir, const StudyHeader& wanted, bool rebuild,
                                  std::vector<fs::path>& moved) {
  std::error_code ec;
  fs::create_directories(dir / "trials", ec);
  if (ec)
    throw InputError(dir.string() + ": cannot create the study folder (" + ec.message() + ")");
  const fs::path file = dir / kHeaderFile;
  StudyHeader header = wanted;
  std::vector<fs::path> stale_files;  // moved aside with a rebuild
  if (fs::exists(file)) {
    std::optional<StudyHeader> existing;
    try {
      existing = readHeader(file);
    } catch (const InputError& e) {
      if (!rebuild)
        throw InputError(std::string(e.what()) +
                         " (use --rebuild to move it and the records aside and rerun their "
                         "trials, or another --out)");
      stale_files.push_back(file);  // unreadable or of an earlier tie: replaced
    }
    if (existing) {
      if (const auto conflict = headerConflict(*existing, wanted); conflict && !rebuild)
        throw InputError(file.string() + ": " + conflict->field + ": " + conflict->text +
                         " (use another --out, the same options, or --rebuild to move the "
                         "trials that do not match aside and rerun them)");
      header = mergedHeader(*existing, wanted);  // keeps when, where and on what it started
    }
  }
  StudyStore store(dir, header);
  const std::vector<Defect> defects = store.check();
  if (!defects.empty() && !rebuild)
    throw InputError(defectList(
        dir.string() + " holds records that are not finished trials of this study (use "
                       "--rebuild to move them aside and rerun their trials, or another --out):",
        defects));
  for (const Defect& d : defects) stale_files.push_back(d.file);
  if (!stale_files.empty()) {
    const fs::path stale = staleFolder(dir);
    for (const fs::path& f : stale_files) {
      const fs::path to = stale / f.lexically_relative(dir);
      moveAside(f, to);
      moved.push_back(to);
    }
  }
  // Temporaries of a killed run are never part of the results.
  for (const auto& e : fs::recursive_directory_iterator(dir / "trials", ec))
    if (e.is_regular_file() && frontend::isAtomicTemporary(e.path())) fs::remove(e.path(), ec);

  frontend::writeFileAtomically(file, toJson(header).dump(2) + "\n");
  return store;
}

fs::path StudyStore::recordPath(const TrialSpec& s) const {
  return study::recordPath(dir_, s.problem, s.planner.label(), s.trial);
}

bool StudyStore::finished(const TrialSpec& spec) const {
  const fs::path path = recordPath(spec);
  return fs::exists(path) &&
         std::holds_alternative<TrialRecord>(checkRecordFile(dir_, path, header_));
}

void StudyStore::write(const TrialSpec& spec, const TrialRecord& record) const {
  const fs::path path = recordPath(spec);
  fs::create_directories(path.parent_path());
  frontend::writeFileAtomically(path, toJson(record).dump() + "\n");
}

std::vector<fs::path> StudyStore::trialFiles() const {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "trials", ec))
    if (!e.is_directory() && !frontend::isAtomicTemporary(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Defect> StudyStore::check() const {
  std::vector<Defect> defects;
  for (const fs::path& f : trialFiles()) {
    auto result = checkRecordFile(dir_, f, header_);
    if (auto* d = std::get_if<Defect>(&result)) defects.push_back(std::move(*d));
  }
  return defects;
}

std::vector<TrialRecord> StudyStore::loadAll() const {
  std::vector<TrialRecord> records;
  std::vector<Defect> defects;
  for (const fs::path& f : trialFiles()) {
    auto result = checkRecordFile(dir_, f, header_);
    if (auto* d = std::get_if<Defect>(&result)) {
      defects.push_back(std::move(*d));
    } else {
      records.push_back(std::move(std::get<TrialRecord>(result)));
    }
  }
  if (!defects.empty())
    throw InputError(defectList(dir_.string() + " is not a consistent study:", defects));
  return records;
}

std::vector<fs::path> StudyStore::writeDerived() const {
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
  frontend::writeFileAtomically(dir_ / "results.csv", resultsCsv(all));
  written.push_back(dir_ / "results.csv");
  for (const auto& [problem, recs] : by_problem) {
    LogContext c;
    c.host = header_.host;
    c.cpu = header_.cpu;
    c.started = header_.started;
    // The log quotes the problem file its trials ran on, if it is still that file.
    const StudyProblem& p = header_.problems.at(problem);
    std::string text;
    try {
      text = frontend::readTextFile(p.file);
    } catch (const InputError&) {
    }
    c.problem_text =
        sha256Hex(text) == p.sha256
            ? text
            : "(" + p.file + " is no longer the file the trials ran on, SHA-256 " + p.sha256 + ")";
    c.seed = header_.seed;
    c.budget = header_.budget;
    c.clock = header_.clock;
    c.total_seconds = 0.0;
    for (const TrialRecord* r : recs) c.total_seconds += r->wall_seconds;
    for (const auto& [label, n] : runs[problem]) c.trials = std::max(c.trials, n);
    const fs::path log = dir_ / (fileSafe(problem) + ".log");
    frontend::writeFileAtomically(log, omplLog(problem, recs, c));
    written.push_back(log);
  }
  return written;
}

}  // namespace tie::study
