#pragma once
// A study's folder. The trial records are the truth; everything else is derived from them:
//   DIR/study.json                        the header every record must match (study_header.hpp)
//   DIR/trials/<problem>/<label>/trial-<k>.json   one finished trial, written atomically
//   DIR/results.csv, DIR/<problem>.log    regenerated (atomically) from all records
//   DIR/stale/<time>/...                  records moved aside by --rebuild
//   DIR/slurm/                            the Slurm executor's scripts, task list and outputs
// A trial is finished iff its record passes record_check.hpp's checks, so rerunning the same
// command skips it, a kill loses only the trials that were running, and a record that does not
// belong (copied, edited, of another budget or problem file) is refused, never counted.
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
  // is missing or malformed. Changes nothing.
  static StudyStore open(const std::filesystem::path& dir);

  // The folder a run writes `wanted`'s trials into, created if needed (InputError if it cannot
  // be). An existing header must agree with `wanted` (headerConflict) and every record with the
  // merged header; otherwise InputError naming study.json and the field, or every bad record,
  // and nothing is changed. With `rebuild`, a conflicting header is replaced and every record that
  // does not match it is moved to DIR/stale/<UTC time>/ (their new paths in `moved`), so that its
  // trial runs again; so is a header that cannot be read (or is of an earlier tie). Temporaries of
  // killed writers are removed. The caller holds the folder's lock (study_lock.hpp).
  static StudyStore openForRun(const std::filesystem::path& dir, const StudyHeader& wanted,
                               bool rebuild, std::vector<std::filesystem::path>& moved);

  const std::filesystem::path& dir() const { return dir_; }
  const StudyHeader& header() const { return header_; }

  std::filesystem::path recordPath(const TrialSpec& spec) const;
  // Its record exists and passes every check.
  bool finished(const TrialSpec& spec) const;
  void write(const TrialSpec& spec, const TrialRecord& record) const;

  // Every file under trials/ that is not a finished trial of this study (temporaries of a
  // writer at work are not files of the study and are skipped).
  std::vector<Defect> check() const;
  // Every record; InputError listing every defect if there is one.
  std::vector<TrialRecord> loadAll() const;
  // Rewrites results.csv and one log per problem from all records; returns the files written.
  std::vector<std::filesystem::path> writeDerived() const;

 private:
  StudyStore(std::filesystem::path dir, StudyHeader header);
  // Every regular file under trials/ but temporaries, sorted.
  std::vector<std::filesystem::path> trialFiles() const;

  std::filesystem::path dir_;
  StudyHeader header_;
};

}  // namespace tie::study
