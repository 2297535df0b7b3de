#pragma once
// A study's folder (the format and its owner: study_folder.hpp, docs/cli.md). The trial
// records are the truth; everything else is derived from them:
//   DIR/study.json                        the header every record must match (study_header.hpp)
//   DIR/trials/<problem>/<label>/trial-<k>.json   one finished trial, written atomically
//   DIR/results.csv                       the rows of every record: appended as each trial
//                                         finishes (in that order), rewritten (sorted) only by
//                                         --collect, or by a run that finds it out of step with
//                                         the records (a run killed between a record and its rows)
//   DIR/<problem>.log                     written at the end of a run and by --collect
//   DIR/stale/<time>/...                  records moved aside by --rebuild
//   DIR/slurm/                            the Slurm executor's scripts, task list and outputs
// A trial is finished iff its record passes record_check.hpp's checks, so rerunning the same
// command skips it, a kill loses only the trials that were running, and a record that does not
// belong (copied, edited, of another budget or problem file, behind a link) is refused, never
// counted.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tie/study/record_check.hpp"
#include "tie/study/study_config.hpp"
#include "tie/study/study_header.hpp"
#include "tie/study/trial_record.hpp"

namespace tie::study {

class StudyStore {
 public:
  // An existing study (--verify, --collect, --run-task): InputError naming DIR/study.json when it
  // is missing, not a regular file or malformed. Changes nothing.
  static StudyStore open(const std::filesystem::path& dir);

  // The folder a run writes `wanted`'s trials into. The caller has claimed it
  // (claimStudyFolder), created it and holds its lock (study_lock.hpp). An existing header must
  // agree with `wanted` (headerConflict) and every record with the merged header; the study's own
  // names must be of their kind (ownNameDefects); otherwise InputError naming study.json and the
  // field, or every bad entry, and nothing is changed. With `rebuild`, a conflicting header is
  // replaced and every entry under trials/ that is not a finished trial of it (a record of another
  // configuration, a link, a FIFO) is moved to DIR/stale/<UTC time>/ (their new paths in `moved`),
  // so that its trial runs again; so is a header that cannot be read (or is of an earlier tie).
  // Temporaries of killed writers are removed, and results.csv is rederived if it is not exactly
  // the records' rows.
  static StudyStore openForRun(const std::filesystem::path& dir, const StudyHeader& wanted,
                               bool rebuild, std::vector<std::filesystem::path>& moved);

  const std::filesystem::path& dir() const { return dir_; }
  const StudyHeader& header() const { return header_; }

  std::filesystem::path recordPath(const TrialSpec& spec) const;
  // Its record, if it exists (in real folders, not behind a link) and passes every check.
  std::optional<TrialRecord> load(const TrialSpec& spec) const;
  bool finished(const TrialSpec& spec) const { return load(spec).has_value(); }
  // InputError naming the file when it cannot be written (or would be larger than a study's
  // files may be).
  void write(const TrialSpec& spec, const TrialRecord& record) const;
  // Removes a trial's record (a run that could not add its rows to results.csv).
  void remove(const TrialSpec& spec) const;
  // Appends the record's rows to results.csv: all of them or, on failure, none (InputError).
  void appendResults(const TrialRecord& record) const;

  // Everything in the folder that is not as a study keeps it: the entries at its own names, every
  // entry under trials/ that is not a finished trial of this study (temporaries of a writer at
  // work are not entries of the study and are skipped).
  std::vector<Defect> check() const;
  // Every record; InputError listing every defect if there is one.
  std::vector<TrialRecord> loadAll() const;
  // Why results.csv is not exactly the rows of `records` (in any order), if it is not.
  std::optional<Defect> resultsDefect(const std::vector<TrialRecord>& records) const;
  // --collect: rewrites results.csv (sorted) and one log per problem from all records; returns the
  // files written.
  std::vector<std::filesystem::path> writeDerived() const;
  // The end of a run: one log per problem of `records` (results.csv is kept up to date by
  // appendResults); returns results.csv and the logs.
  std::vector<std::filesystem::path> writeLogs(const std::vector<TrialRecord>& records) const;

 private:
  StudyStore(std::filesystem::path dir, StudyHeader header);
  struct Scan {
    std::vector<TrialRecord> records;
    std::vector<Defect> defects;
    std::vector<std::filesystem::path> temporaries;
  };
  // Every entry under trials/ checked, and the study's own names.
  Scan scan() const;

  std::filesystem::path dir_;
  StudyHeader header_;
};

}  // namespace tie::study
