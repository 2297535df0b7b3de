#pragma once
// When a file under DIR/trials/ counts as a finished trial of a study: it is at
// trials/<problem>/<label>/trial-<k>.json, it parses as a trial record, it names the trial its
// path says (problem, label, trial k), and it matches the study's header (the problem file's
// SHA-256, the planner's configuration, the budget, the clock, and the seed of trial k). Anything
// else is a defect naming the file and the field, and is never counted, shown or skipped.
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "tie/study/study_header.hpp"
#include "tie/study/trial_record.hpp"

namespace tie::study {

struct Defect {
  std::filesystem::path file;
  std::string field;  // the record's field, "path", or empty when the file is not a record at all
  std::string what;
  std::string text() const;  // "FILE: FIELD: WHAT"
};

// The record at `file` (somewhere under `dir`/trials), or why it is not a finished trial.
std::variant<TrialRecord, Defect> checkRecordFile(const std::filesystem::path& dir,
                                                  const std::filesystem::path& file,
                                                  const StudyHeader& header);

// "DIR/trials/<fileSafe(problem)>/<fileSafe(label)>/trial-<k>.json".
std::filesystem::path recordPath(const std::filesystem::path& dir, const std::string& problem,
                                 const std::string& label, int trial);

// One message for a list of defects: `intro`, then one line per defect.
std::string defectList(const std::string& intro, const std::vector<Defect>& defects);

}  // namespace tie::study
