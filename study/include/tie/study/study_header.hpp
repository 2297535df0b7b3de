#pragma once
// DIR/study.json: what every trial of a study folder must agree on. A record counts as a
// finished trial only if it matches this header (study/include/tie/study/record_check.hpp):
//   * the budget (--time or --iterations), the clock and the seed of trial 1;
//   * for every problem, the SHA-256 of the problem file's bytes its trials ran on;
//   * for every planner label, the planner's full configuration (toJson(PlannerConfig)).
// A study grows: later runs may add problems, planners and trials; they never change what an
// existing entry means (that is refused, or with --rebuild the old trials are moved aside).
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tie/study/study_config.hpp"

namespace tie::study {

inline constexpr const char* kStudyFormat = "tie study 2";

struct StudyProblem {
  std::string file;    // the path it was given by (absolute)
  std::string sha256;  // of its bytes
  bool operator==(const StudyProblem&) const = default;
};

struct StudyHeader {
  Budget budget;
  std::string clock;  // "cpu" or "wall"
  std::uint64_t seed = 0;
  std::string started, host, cpu;  // of the first run
  // The kernels' ISA of the first run ("avx512", ...; empty in headers of an earlier tie). Not
  // compared: every ISA computes the same bits, so trials may run on mixed nodes (each record
  // names its own).
  std::string isa;
  std::map<std::string, StudyProblem> problems;            // name -> its file
  std::map<std::string, nlohmann::ordered_json> planners;  // label -> configuration

  std::uint64_t seedOf(int trial) const { return seed + std::uint64_t(trial - 1); }
};

nlohmann::ordered_json toJson(const StudyHeader& h);
// Throws std::runtime_error naming the field that is missing or malformed (an older format too).
StudyHeader headerFromJson(const nlohmann::json& j);

// What an existing header and the one a run wants disagree on, first field first: "budget",
// "clock", "seed", "problems.<name>", "planners.<label>"; nullopt when the run fits the study
// (it may add problems and planners). `text` says how.
struct HeaderConflict {
  std::string field, text;
};
std::optional<HeaderConflict> headerConflict(const StudyHeader& existing,
                                             const StudyHeader& wanted);

// `existing` with what `wanted` adds (problems, planners), or, for a rebuild, `wanted`'s budget,
// clock, seed and entries replacing the conflicting ones.
StudyHeader mergedHeader(const StudyHeader& existing, const StudyHeader& wanted);

}  // namespace tie::study
