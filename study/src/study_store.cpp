#include "tie/study/study_store.hpp"

#include <algorithm>
#include <ctime>
#include <map>
#include <sstream>

#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/frontend/atomic_file.hpp"
#include "tie/study/json_fields.hpp"
#include "tie/study/sha256.hpp"
#include "tie/study/study_folder.hpp"
#include "tie/study/study_outputs.hpp"
#include "tie/study/study_problems.hpp"

namespace tie::study {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

StudyHeader readHeader(const fs::path& file) {
  try {
    return headerFromJson(parseDocument(readStudyFile(file)));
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
  fs::path folder = dir / kStaleFolder / stamp;
  std::error_code ec;
  for (int n = 2; fs::symlink_status(folder, ec).type() != fs::file_type::not_found; ++n)
    folder = dir / kStaleFolder / (stamp + ("-" + std::to_string(n)));
  return folder;
}

// Moves the entry itself (a link is moved, not what it points to).
void moveAside(const fs::path& dir, const fs::path& from, const fs::path& to) {
  makeStudyFolders(dir, to.parent_path().lexically_relative(dir));
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec)
    throw InputError(from.string() + ": cannot move it to " + to.string() + " (" + ec.message() +
                     ")");
}

// The lines of a CSV text but its header, sorted: two files with the same rows in any order
// compare equal, and a row written twice does not.
std::vector<std::string> sortedRows(const std::string& text) {
  std::vector<std::string> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) rows.push_back(line);
  std::sort(rows.begin(), rows.end());
  return rows;
}

std::vector<const TrialRecord*> pointers(const std::vector<TrialRecord>& records) {
  std::vector<const TrialRecord*> all;
  for (const TrialRecord& r : records) all.push_back(&r);
  return all;
}

}  // namespace

StudyStore::StudyStore(fs::path dir, StudyHeader header)
    : dir_(std::move(dir)), header_(std::move(header)) {}

StudyStore StudyStore::open(const fs::path& dir) {
  const fs::path file = dir / kHeaderFile;
  std::error_code ec;
  if (fs::symlink_status(file, ec).type() == fs::file_type::not_found)
    throw InputError(file.string() + ": no study header here (is " + dir.string() +
                     " a study folder?)");
  return StudyStore(dir, readHeader(file));
}

StudyStore StudyStore::openForRun(const fs::path& dir, const StudyHeader& wanted, bool rebuild,
                                  std::vector<fs::path>& moved) {
  const fs::path file = dir / kHeaderFile;
  StudyHeader header = wanted;
  std::vector<fs::path> stale_files;  // moved aside with a rebuild
  std::error_code ec;
  if (fs::symlink_status(file, ec).type() != fs::file_type::not_found) {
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
  // The study's own names are never moved: what stands there is the user's to remove.
  if (const std::vector<Defect> own = ownNameDefects(dir, header); !own.empty())
    throw InputError(defectList(dir.string() + " has entries a study cannot use at the names of "
                                               "its own files (remove or rename them):",
                                own));
  Scan scan = store.scan();
  if (!scan.defects.empty() && !rebuild)
    throw InputError(defectList(
        dir.string() + " holds records that are not finished trials of this study (use "
                       "--rebuild to move them aside and rerun their trials, or another --out):",
        scan.defects));
  for (const Defect& d : scan.defects) stale_files.push_back(d.file);
  if (!stale_files.empty()) {
    const fs::path stale = staleFolder(dir);
    for (const fs::path& f : stale_files) {
      const fs::path to = stale / f.lexically_relative(dir);
      moveAside(dir, f, to);
      moved.push_back(to);
    }
  }
  // Temporaries of a killed run are never part of the results.
  for (const fs::path& t : scan.temporaries) fs::remove(t, ec);

  frontend::writeFileAtomically(file, toJson(header).dump(2) + "\n");
  makeStudyFolders(dir, kTrialsFolder);
  // A run killed between a record and its rows left results.csv behind the records: it is
  // rederived once here, so that appending keeps it equal to them.
  if (fs::symlink_status(dir / kResultsFile, ec).type() == fs::file_type::not_found ||
      store.resultsDefect(scan.records))
    frontend::writeFileAtomically(dir / kResultsFile, resultsCsv(pointers(scan.records)));
  return store;
}

fs::path StudyStore::recordPath(const TrialSpec& s) const {
  return study::recordPath(dir_, s.problem, s.planner.label(), s.trial);
}

std::optional<TrialRecord> StudyStore::load(const TrialSpec& spec) const {
  const fs::path path = recordPath(spec);
  std::error_code ec;
  if (!noLinkedFolders(dir_, path.parent_path().lexically_relative(dir_)) ||
      fs::symlink_status(path, ec).type() != fs::file_type::regular)
    return std::nullopt;
  auto result = checkRecordFile(dir_, path, header_);
  if (auto* r = std::get_if<TrialRecord>(&result)) return std::move(*r);
  return std::nullopt;
}

void StudyStore::write(const TrialSpec& spec, const TrialRecord& record) const {
  const fs::path path = recordPath(spec);
  makeStudyFolders(dir_, path.parent_path().lexically_relative(dir_));
  const std::string text = toJson(record).dump() + "\n";
  // What could not be read back is not written.
  if (std::int64_t(text.size()) > limits::kStudyFileBytes)
    throw InputError(path.string() + ": cannot write: the record would have " +
                     std::to_string(text.size()) + " bytes, more than a study's files may have (" +
                     std::to_string(limits::kStudyFileBytes) + ")");
  frontend::writeFileAtomically(path, text);
}

void StudyStore::remove(const TrialSpec& spec) const {
  std::error_code ec;
  fs::remove(recordPath(spec), ec);
}

void StudyStore::appendResults(const TrialRecord& record) const {
  frontend::appendToFile(dir_ / kResultsFile, resultsRows(record));
}

StudyStore::Scan StudyStore::scan() const {
  Scan s;
  TrialsScan trials = scanTrials(dir_);
  s.defects = std::move(trials.defects);
  s.temporaries = std::move(trials.temporaries);
  for (const fs::path& f : trials.files) {
    auto result = checkRecordFile(dir_, f, header_);
    if (auto* d = std::get_if<Defect>(&result)) {
      s.defects.push_back(std::move(*d));
    } else {
      s.records.push_back(std::move(std::get<TrialRecord>(result)));
    }
  }
  std::sort(s.defects.begin(), s.defects.end(),
            [](const Defect& a, const Defect& b) { return a.file < b.file; });
  return s;
}

std::vector<Defect> StudyStore::check() const {
  std::vector<Defect> defects = ownNameDefects(dir_, header_);
  for (Defect& d : scan().defects) defects.push_back(std::move(d));
  return defects;
}

std::vector<TrialRecord> StudyStore::loadAll() const {
  Scan s = scan();
  std::vector<Defect> defects = ownNameDefects(dir_, header_);
  defects.insert(defects.end(), s.defects.begin(), s.defects.end());
  if (!defects.empty())
    throw InputError(defectList(dir_.string() + " is not a consistent study:", defects));
  return std::move(s.records);
}

std::optional<Defect> StudyStore::resultsDefect(const std::vector<TrialRecord>& records) const {
  const fs::path csv = dir_ / kResultsFile;
  std::error_code ec;
  if (fs::symlink_status(csv, ec).type() == fs::file_type::not_found) return std::nullopt;
  std::string text;
  try {
    text = readStudyFile(csv);
  } catch (const InputError& e) {
    return Defect{csv, "", e.what()};
  }
  const std::string expected = resultsCsv(pointers(records));
  if (!text.starts_with(std::string(kResultsCsvHeader) + "\n") || !text.ends_with("\n") ||
      sortedRows(text) != sortedRows(expected))
    return Defect{csv, "",
                  "not derived from the current records (rederive it with tie study --out " +
                      dir_.string() + " --collect)"};
  return std::nullopt;
}

std::vector<fs::path> StudyStore::writeDerived() const {
  const std::vector<TrialRecord> records = loadAll();
  frontend::writeFileAtomically(dir_ / kResultsFile, resultsCsv(pointers(records)));
  return writeLogs(records);
}

std::vector<fs::path> StudyStore::writeLogs(const std::vector<TrialRecord>& records) const {
  std::map<std::string, std::vector<const TrialRecord*>> by_problem;
  std::map<std::string, std::map<std::string, int>> runs;  // problem -> label -> runs
  for (const TrialRecord& r : records) {
    by_problem[r.problem].push_back(&r);
    ++runs[r.problem][r.label];
  }
  std::vector<fs::path> written{dir_ / kResultsFile};
  for (const auto& [problem, recs] : by_problem) {
    LogContext c;
    c.host = header_.host;
    c.cpu = header_.cpu;
    c.started = header_.started;
    // The log quotes the problem file its trials ran on, if it is still that file.
    const StudyProblem& p = header_.problems.at(problem);
    std::string text;
    try {
      text = readProblemText(p.file);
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
