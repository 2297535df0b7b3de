#include "tie/study/record_check.hpp"

#include <charconv>

#include "tie/study/json_fields.hpp"
#include "tie/study/study_config.hpp"
#include "tie/study/study_folder.hpp"

namespace tie::study {
namespace fs = std::filesystem;

namespace {

// k of "trial-<k>.json", k a positive decimal without leading zeros; 0 otherwise.
int trialNumber(const std::string& name) {
  constexpr std::string_view prefix = "trial-", suffix = ".json";
  if (!name.starts_with(prefix) || !name.ends_with(suffix)) return 0;
  const std::string_view digits(name.data() + prefix.size(),
                                name.size() - prefix.size() - suffix.size());
  if (digits.empty() || digits.front() == '0') return 0;
  int k = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
  if (ec != std::errc() || end != digits.data() + digits.size() || k < 1) return 0;
  return k;
}

}  // namespace

std::string Defect::text() const {
  return file.string() + ": " + (field.empty() ? "" : field + ": ") + what;
}

fs::path recordPath(const fs::path& dir, const std::string& problem, const std::string& label,
                    int trial) {
  return dir / "trials" / fileSafe(problem) / fileSafe(label) /
         ("trial-" + std::to_string(trial) + ".json");
}

std::variant<TrialRecord, Defect> checkRecordFile(const fs::path& dir, const fs::path& file,
                                                  const StudyHeader& header) {
  auto defect = [&](std::string field, std::string what) {
    return Defect{file, std::move(field), std::move(what)};
  };
  // trials/<problem>/<label>/trial-<k>.json
  const fs::path relative = file.lexically_relative(dir);
  std::vector<std::string> parts;
  for (const fs::path& p : relative) parts.push_back(p.string());
  const int k = parts.size() == 4 && parts[0] == "trials" ? trialNumber(parts[3]) : 0;
  if (k == 0)
    return defect("path",
                  "not where a trial record is kept (trials/<problem>/<label>/trial-<k>.json)");

  TrialRecord r;
  try {
    r = recordFromJson(parseDocument(readStudyFile(file)));
  } catch (const std::exception& e) {
    return defect("", std::string("not a trial record (") + e.what() + ")");
  }
  // The trial its path says.
  if (fileSafe(r.problem) != parts[1])
    return defect("problem",
                  "the record is of problem '" + r.problem + "', its path says '" + parts[1] + "'");
  if (fileSafe(r.label) != parts[2])
    return defect("label",
                  "the record is of planner '" + r.label + "', its path says '" + parts[2] + "'");
  if (r.trial != k)
    return defect("trial", "the record is of trial " + std::to_string(r.trial) +
                               ", its path says trial " + std::to_string(k));
  // The study's header.
  const auto problem = header.problems.find(r.problem);
  if (problem == header.problems.end())
    return defect("problem", "'" + r.problem + "' is not a problem of this study (study.json)");
  if (r.problem_sha256 != problem->second.sha256)
    return defect("problem_sha256", "the trial ran on a problem file with SHA-256 " +
                                        r.problem_sha256 + ", the study's " + r.problem +
                                        " has SHA-256 " + problem->second.sha256);
  const auto planner = header.planners.find(r.label);
  if (planner == header.planners.end())
    return defect("label", "'" + r.label + "' is not a planner of this study (study.json)");
  if (nlohmann::json(r.planner_config) != nlohmann::json(planner->second))
    return defect("planner_config", "the trial ran with " + r.planner_config.dump() +
                                        ", the study's '" + r.label + "' is " +
                                        planner->second.dump());
  const Budget budget{r.time_limit, r.iteration_limit};
  if (budget != header.budget)
    return defect(header.budget.seconds ? "time_limit" : "iteration_limit",
                  "the trial ran with " + budget.describe() + ", the study's budget is " +
                      header.budget.describe());
  if (r.clock != header.clock)
    return defect("clock",
                  "the trial ran on the " + r.clock + " clock, the study's is " + header.clock);
  if (r.seed != header.seedOf(k))
    return defect("seed", "the trial ran with seed " + std::to_string(r.seed) + ", trial " +
                              std::to_string(k) + " of the study has seed " +
                              std::to_string(header.seedOf(k)) + " (--seed " +
                              std::to_string(header.seed) + ")");
  return r;
}

std::string defectList(const std::string& intro, const std::vector<Defect>& defects) {
  std::string s = intro;
  for (const Defect& d : defects) s += "\n  " + d.text();
  return s;
}

}  // namespace tie::study
