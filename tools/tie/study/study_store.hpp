#pragma once
// A study's folder. The trial records are the truth; everything else is derived from them:
//   DIR/study.json                        what the budget means (time, clock, seed); checked on
//                                         resume, so that one folder never mixes budgets
//   DIR/trials/<problem>/<label>/trial-<k>.json   one finished trial, written atomically
//   DIR/results.csv, DIR/<problem>.log    regenerated (atomically) after every finished trial
// A trial is finished iff its record exists, so rerunning the same command skips it, and a kill
// loses only the trials that were running.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "study_config.hpp"
#include "trial_record.hpp"

namespace tie::cli::study {

struct StudyHeader {
  double time_limit = 0.0;
  std::string clock;
  std::uint64_t seed = 0;
  std::string started, host, cpu;
};

class StudyStore {
 public:
  // Creates the folder (or opens an existing study there). Throws InputError when the folder
  // holds a study with a different time limit, clock or seed.
  StudyStore(std::filesystem::path dir, const StudyHeader& header);

  const StudyHeader& header() const { return header_; }
  std::filesystem::path recordPath(const TrialSpec& spec) const;
  bool finished(const TrialSpec& spec) const;
  void write(const TrialSpec& spec, const TrialRecord& record) const;

  // Reads every record (InputError naming a file that is not a record).
  std::vector<TrialRecord> loadAll() const;
  // Rewrites results.csv and one log per problem from all records; returns the files written.
  std::vector<std::filesystem::path> writeDerived(
      const std::map<std::string, std::string>& problem_texts) const;

 private:
  std::filesystem::path dir_;
  StudyHeader header_;
};

}  // namespace tie::cli::study
