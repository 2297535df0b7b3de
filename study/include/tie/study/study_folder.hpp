#pragma once
// The study folder as a format with an owner (docs/cli.md, `tie study`).
//
// Ownership: a folder is a tie study iff its study.json is a regular file holding a study header
// of tie (this version's, or an earlier tie's), or it has no study.json but a real trials/ folder
// (a study whose header was deleted: its records are checked one by one as always).
// `tie study --out DIR` writes only into a missing or empty folder or into a tie study; any other
// folder is refused before anything in it is created, locked or changed, so a user's own files
// are never replaced.
//
// Symbolic links: DIR itself may be one (it is the path the user chose, followed once like any
// path prefix), but nothing inside a study may be: every reader and writer refuses a link instead
// of following it. A link inside the folder makes one record reachable by two paths (counted or
// skipped twice), puts records outside the folder its lock protects (two studies linking one
// folder would write it without a common lock), and points at places the nodes of a cluster may
// not see. Refusing is one local rule (lstat, O_NOFOLLOW) that every reader and writer applies
// alike; following consistently would need every one of them to resolve paths the same way.
// The same holds for entries that are neither folders nor regular files (FIFOs, devices,
// sockets): they are never opened.
#include <filesystem>
#include <string>
#include <vector>

#include "tie/study/record_check.hpp"
#include "tie/study/study_header.hpp"

namespace tie::study {

inline constexpr const char* kHeaderFile = "study.json";
inline constexpr const char* kLockFile = "study.lock";
inline constexpr const char* kResultsFile = "results.csv";
inline constexpr const char* kTrialsFolder = "trials";
inline constexpr const char* kStaleFolder = "stale";

// Before a run creates or locks anything in DIR: InputError unless DIR is missing, empty (but for
// what a first run killed before its header leaves: the lock and the header's temporary), a tie
// study, or a study that lost its header (a real trials/ folder: its records are then checked
// against the run's header, each one that does not match refused). Changes nothing.
void claimStudyFolder(const std::filesystem::path& dir);

// What stands at the study's own names in DIR (study.json, study.lock, results.csv, the problems'
// logs, trials/, stale/, slurm/) without being of its kind: a link, a FIFO, a folder where a file
// belongs. These are outside trials/, so a rebuild does not move them: the user removes them.
std::vector<Defect> ownNameDefects(const std::filesystem::path& dir, const StudyHeader& header);

// Everything under DIR/trials: the regular files (candidate records), the temporaries of killed
// writers, and the entries that are links or neither folders nor regular files (not descended
// into, never opened). Sorted.
struct TrialsScan {
  std::vector<std::filesystem::path> files, temporaries;
  std::vector<Defect> defects;
};
TrialsScan scanTrials(const std::filesystem::path& dir);

// True iff every folder of `relative` (a path under dir) that exists is a real folder, not a
// link.
bool noLinkedFolders(const std::filesystem::path& dir, const std::filesystem::path& relative);
// Creates the folders of `relative` under dir one by one; InputError naming one that is a link or
// a file.
void makeStudyFolders(const std::filesystem::path& dir, const std::filesystem::path& relative);

// A file of the study folder (frontend::readRegularFile, up to limits::kStudyFileBytes).
std::string readStudyFile(const std::filesystem::path& file);

// A problem name or planner label that names folders and files of a study: InputError "<what>:
// <why>" unless usable as a folder name (not empty, . or .., without / or control characters) of
// at most limits::kStudyName bytes.
void checkStudyName(const std::string& name, const std::string& what);
// InputError unless the longest path the study writes for these names fits
// limits::kStudyPathBytes.
void checkStudyPaths(const std::filesystem::path& dir, const std::string& problem,
                     const std::string& label, int trials);

}  // namespace tie::study
