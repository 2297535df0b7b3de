#include "tie/study/study_folder.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "tie/engine/input_error.hpp"
#include "tie/engine/limits.hpp"
#include "tie/frontend/atomic_file.hpp"
#include "tie/frontend/input_files.hpp"
#include "tie/study/json_fields.hpp"
#include "tie/study/slurm_folder.hpp"

namespace tie::study {
namespace fs = std::filesystem;

namespace {

const char* const kLinkRefused =
    "a symbolic link (a study keeps its own files only: what it points to is neither read nor "
    "written)";

// What an entry that is not a real folder or regular file is, for a defect; empty for those.
std::string oddKind(fs::file_type type) {
  switch (type) {
    case fs::file_type::symlink:
      return kLinkRefused;
    case fs::file_type::fifo:
      return "a FIFO, not a regular file";
    case fs::file_type::character:
      return "a character device, not a regular file";
    case fs::file_type::block:
      return "a block device, not a regular file";
    case fs::file_type::socket:
      return "a socket, not a regular file";
    case fs::file_type::directory:
    case fs::file_type::regular:
    case fs::file_type::not_found:
      return "";
    default:
      return "neither a folder nor a regular file";
  }
}

// A header of this tie ("format": "tie study N") or of an earlier one (before headers had a
// format they held the budget, clock, seed, and where and when the study started).
bool isStudyHeaderText(const std::string& text) {
  try {
    const nlohmann::json j = parseDocument(text);
    if (!j.is_object()) return false;
    if (j.contains("format"))
      return j["format"].is_string() &&
             j["format"].get<std::string>().starts_with(std::string("tie study "));
    for (const char* key : {"clock", "seed", "started", "host", "cpu"})
      if (!j.contains(key)) return false;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

fs::file_type entryType(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type();
}

}  // namespace

void claimStudyFolder(const fs::path& dir) {
  const std::string refusal =
      " (tie study writes only into a new or empty folder or into a study folder of its own; "
      "nothing was changed: give another --out)";
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);  // DIR's own link is followed
  if (st.type() == fs::file_type::not_found) return;
  if (ec)
    throw InputError(dir.string() + ": cannot use it as the study folder (" + ec.message() + ")");
  if (!fs::is_directory(st)) throw InputError(dir.string() + ": not a folder" + refusal);
  const fs::path header = dir / kHeaderFile;
  if (entryType(header) != fs::file_type::not_found) {
    // readStudyFile refuses a link or anything but a regular file, naming it.
    if (!isStudyHeaderText(readStudyFile(header)))
      throw InputError(dir.string() + ": not a tie study: its " + kHeaderFile +
                       " is not a study header of tie" + refusal);
    return;
  }
  // A study whose header was lost still has its records: they are checked against the header of
  // this run as always (and refused, naming each, unless they are its trials).
  if (entryType(dir / kTrialsFolder) == fs::file_type::directory) return;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const bool ours = name == kLockFile || (name.starts_with(std::string(kHeaderFile) + ".tmp.") &&
                                            frontend::isAtomicTemporary(e.path()));
    if (!ours)
      throw InputError(dir.string() + ": not empty and not a tie study (it has no " + kHeaderFile +
                       ")" + refusal);
  }
  if (ec) throw InputError(dir.string() + ": cannot list it (" + ec.message() + ")");
}

std::vector<Defect> ownNameDefects(const fs::path& dir, const StudyHeader& header) {
  std::vector<Defect> defects;
  auto expect = [&](const fs::path& p, fs::file_type kind) {
    const fs::file_type t = entryType(p);
    if (t == fs::file_type::not_found || t == kind) return;
    std::string what = oddKind(t);
    if (what.empty())
      what = kind == fs::file_type::directory ? "not a folder" : "a folder, not a regular file";
    defects.push_back({p, "", what + "; it stands where the study keeps its own"});
  };
  for (const char* file : {kHeaderFile, kLockFile, kResultsFile})
    expect(dir / file, fs::file_type::regular);
  for (const auto& [name, problem] : header.problems)
    expect(dir / (fileSafe(name) + ".log"), fs::file_type::regular);
  for (const fs::path& folder :
       {fs::path(kTrialsFolder), fs::path(kStaleFolder), slurmFolder(dir).lexically_relative(dir)})
    expect(dir / folder, fs::file_type::directory);
  return defects;
}

TrialsScan scanTrials(const fs::path& dir) {
  TrialsScan scan;
  std::error_code ec;
  const fs::path root = dir / kTrialsFolder;
  if (entryType(root) != fs::file_type::directory) return scan;  // an odd one: ownNameDefects
  // Links are not followed (the iterator's default): a linked folder is a defect, not a subtree.
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const fs::path& p = it->path();
    const fs::file_type t = it->symlink_status(ec).type();
    if (t == fs::file_type::directory) continue;
    if (t == fs::file_type::regular) {
      (frontend::isAtomicTemporary(p) ? scan.temporaries : scan.files).push_back(p);
      continue;
    }
    const std::string what = oddKind(t);
    scan.defects.push_back({p, "", what.empty() ? "cannot tell what it is" : what});
  }
  if (ec) scan.defects.push_back({root, "", "cannot list it (" + ec.message() + ")"});
  std::sort(scan.files.begin(), scan.files.end());
  std::sort(scan.defects.begin(), scan.defects.end(),
            [](const Defect& a, const Defect& b) { return a.file < b.file; });
  return scan;
}

bool noLinkedFolders(const fs::path& dir, const fs::path& relative) {
  fs::path p = dir;
  for (const fs::path& part : relative) {
    p /= part;
    const fs::file_type t = entryType(p);
    if (t == fs::file_type::not_found) return true;
    if (t != fs::file_type::directory) return false;
  }
  return true;
}

void makeStudyFolders(const fs::path& dir, const fs::path& relative) {
  fs::path p = dir;
  for (const fs::path& part : relative) {
    p /= part;
    std::error_code ec;
    fs::create_directory(p, ec);  // no error if it exists, whatever it is: told apart below
    const fs::file_type t = entryType(p);
    if (t == fs::file_type::directory) continue;
    if (ec) throw InputError(p.string() + ": cannot create the folder (" + ec.message() + ")");
    const std::string what = oddKind(t);
    throw InputError(p.string() + ": cannot write the study's records there: " +
                     (what.empty() ? "not a folder" : what));
  }
}

std::string readStudyFile(const fs::path& file) {
  return frontend::readRegularFile(file.string(), limits::kStudyFileBytes);
}

void checkStudyName(const std::string& name, const std::string& what) {
  bool ok = !name.empty() && name != "." && name != "..";
  for (const char c : name) ok = ok && c != '/' && (unsigned char)c >= 0x20 && c != 0x7f;
  if (!ok)
    throw InputError(what +
                     ": not usable as a study folder name (it must be non-empty, not . or .., "
                     "without / or control characters)");
  if (!limits::kStudyName.contains(std::int64_t(name.size())))
    throw InputError(what + ": " + std::to_string(name.size()) + " bytes, a study allows at most " +
                     std::to_string(limits::kStudyName.max) +
                     " (it names a folder and a file of the study)");
}

void checkStudyPaths(const fs::path& dir, const std::string& problem, const std::string& label,
                     int trials) {
  // The longest: a record moved aside by a rebuild, as its writer's temporary, of the last trial.
  const fs::path longest = dir / kStaleFolder / "00000000T000000Z-00000" / kTrialsFolder /
                           fileSafe(problem) / fileSafe(label) /
                           ("trial-" + std::to_string(trials) + ".json.tmp.4194304");
  if (std::int64_t(longest.string().size()) > limits::kStudyPathBytes)
    throw InputError("--out: " + dir.string() + ": the study's paths would reach " +
                     std::to_string(longest.string().size()) + " bytes (problem '" + problem +
                     "', planner '" + label + "'), above the system's limit of " +
                     std::to_string(limits::kStudyPathBytes) + ": use a shorter folder path");
}

}  // namespace tie::study
