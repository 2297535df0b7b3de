#include "trial_record.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tie::cli::study {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr double kInf = std::numeric_limits<double>::infinity();

// JSON has no infinity: an unknown or absent cost is null.
ordered_json number(double x) {
  return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr);
}
double number(const json& j) {
  return j.is_null() ? kInf : j.get<double>();
}
ordered_json count(const std::optional<std::uint64_t>& c) {
  return c ? ordered_json(*c) : ordered_json(nullptr);
}
std::optional<std::uint64_t> count(const json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<std::uint64_t>();
}

// [time, best, iterations, vertices, candidates, rejected, sampler_calls, fallbacks]
ordered_json toJson(const Snapshot& s) {
  return ordered_json::array({s.time, number(s.best_cost), s.iterations, s.vertices,
                              count(s.candidates), count(s.rejected_by_inclusion),
                              count(s.sampler_calls), count(s.fallbacks)});
}
Snapshot snapshotFromJson(const json& j) {
  if (!j.is_array() || j.size() != 8) throw std::runtime_error("snapshot: expected 8 values");
  Snapshot s;
  s.time = j[0].get<double>();
  s.best_cost = number(j[1]);
  s.iterations = j[2].get<std::uint64_t>();
  s.vertices = j[3].get<std::uint64_t>();
  s.candidates = count(j[4]);
  s.rejected_by_inclusion = count(j[5]);
  s.sampler_calls = count(j[6]);
  s.fallbacks = count(j[7]);
  return s;
}

const json& field(const json& j, const char* name) {
  if (!j.contains(name)) throw std::runtime_error(std::string("missing field '") + name + "'");
  return j.at(name);
}

}  // namespace

double TrialRecord::fallbackRatio() const {
  const std::uint64_t calls = final.sampler_calls.value_or(0);
  return calls ? double(final.fallbacks.value_or(0)) / double(calls) : 0.0;
}

nlohmann::ordered_json toJson(const TrialRecord& r) {
  ordered_json settings = ordered_json::array(), improvements = ordered_json::array(),
               snapshots = ordered_json::array();
  for (const auto& [k, v] : r.settings) settings.push_back({k, v});
  for (const auto& [t, c] : r.improvements) improvements.push_back({t, c});
  for (const Snapshot& s : r.snapshots) snapshots.push_back(toJson(s));
  return {{"problem", r.problem},
          {"problem_file", r.problem_file},
          {"planner", r.planner},
          {"label", r.label},
          {"trial", r.trial},
          {"seed", r.seed},
          {"time_limit", r.time_limit},
          {"clock", r.clock},
          {"solved", r.solved},
          {"best_cost", number(r.best_cost)},
          {"first_solution", number(r.first_solution)},
          {"planning_seconds", r.planning_seconds},
          {"wall_seconds", r.wall_seconds},
          {"setup_seconds", r.setup_seconds},
          {"settings", settings},
          {"improvements", improvements},
          {"snapshots", snapshots},
          {"final", toJson(r.final)}};
}

TrialRecord recordFromJson(const nlohmann::json& j) {
  TrialRecord r;
  r.problem = field(j, "problem").get<std::string>();
  r.problem_file = field(j, "problem_file").get<std::string>();
  r.planner = field(j, "planner").get<std::string>();
  r.label = field(j, "label").get<std::string>();
  r.trial = field(j, "trial").get<int>();
  r.seed = field(j, "seed").get<std::uint64_t>();
  r.time_limit = field(j, "time_limit").get<double>();
  r.clock = field(j, "clock").get<std::string>();
  r.solved = field(j, "solved").get<bool>();
  r.best_cost = number(field(j, "best_cost"));
  r.first_solution = number(field(j, "first_solution"));
  r.planning_seconds = field(j, "planning_seconds").get<double>();
  r.wall_seconds = field(j, "wall_seconds").get<double>();
  r.setup_seconds = field(j, "setup_seconds").get<double>();
  for (const json& kv : field(j, "settings"))
    r.settings.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
  for (const json& tc : field(j, "improvements"))
    r.improvements.emplace_back(tc.at(0).get<double>(), tc.at(1).get<double>());
  for (const json& s : field(j, "snapshots")) r.snapshots.push_back(snapshotFromJson(s));
  r.final = snapshotFromJson(field(j, "final"));
  return r;
}

}  // namespace tie::cli::study
