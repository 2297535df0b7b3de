#pragma once
// One finished trial of a study, as stored (DIR/trials/<problem>/<label>/trial-<k>.json) and as
// every derived output (results.csv, the OMPL logs) reads it.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tie::study {

// The counters at one recorded time point. Counters a planner cannot report (OMPL's SST knows
// nothing of candidate vertices or inclusion) are empty.
struct Snapshot {
  double time = 0.0;
  double best_cost = 0.0;  // +infinity before the first solution
  std::uint64_t iterations = 0, vertices = 0;
  std::optional<std::uint64_t> candidates, rejected_by_inclusion, sampler_calls, fallbacks;
};

struct TrialRecord {
  std::string problem, problem_file, planner, label;
  std::string problem_sha256;             // of the problem file's bytes the trial ran on
  nlohmann::ordered_json planner_config;  // toJson(PlannerConfig) of the planner that ran
  int trial = 0;
  std::uint64_t seed = 0;
  std::optional<double> time_limit;              // the budget: seconds ...
  std::optional<std::uint64_t> iteration_limit;  // ... or iterations
  std::string clock;                             // "cpu" or "wall"
  bool solved = false;
  double best_cost = 0.0;         // +infinity when unsolved
  double first_solution = 0.0;    // time of the first solution; +infinity when unsolved
  double planning_seconds = 0.0;  // time the planner ran, on the study's clock
  double wall_seconds = 0.0;      // wall time of the whole trial, setup included
  // Before the budget starts, on the wall clock and not in the budget: loading and checking the
  // problem and building the reachability library (setup_seconds), of which the library alone
  // (library_seconds: 0 for planners without one; absent from records of an earlier tie).
  double setup_seconds = 0.0;
  std::optional<double> library_seconds = 0.0;
  std::vector<std::pair<std::string, std::string>> settings;  // planner parameters
  std::vector<std::pair<double, double>> improvements;        // (time, best cost)
  // The planner's named counters at the end (PlanStats::counters: the strategy's, and the
  // steering's steer_attempts, steer_found, steer_blocked, steer_lps, goal_connections,
  // refinements when it is on; the TIE sampler's under OMPL), and the kernels' ISA of the process
  // that ran the trial. Both empty in records of an earlier tie.
  std::vector<std::pair<std::string, std::uint64_t>> counters;
  std::string isa;
  std::vector<Snapshot> snapshots;  // at the budget's record points (Budget::recordPoints)
  Snapshot final;

  double fallbackRatio() const;  // fallbacks / sampler calls at the end (0 when none)
};

nlohmann::ordered_json toJson(const TrialRecord& r);
// Throws std::runtime_error naming the missing or malformed field.
TrialRecord recordFromJson(const nlohmann::json& j);

}  // namespace tie::study
