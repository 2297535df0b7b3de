#include "tie/study/trial_record.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tie/study/json_fields.hpp"

namespace tie::study {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr double kInf = std::numeric_limits<double>::infinity();

// JSON has no infinity: an unknown or absent cost is null.
ordered_json number(double x) {
  return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr);
}
double number(const json& j, const std::string& what) {
  return j.is_null() ? kInf : realValue(j, what);
}
ordered_json count(const std::optional<std::uint64_t>& c) {
  return c ? ordered_json(*c) : ordered_json(nullptr);
}
std::optional<std::uint64_t> count(const json& j, const std::string& what) {
  if (j.is_null()) return std::nullopt;
  return unsignedValue(j, what);
}

// [time, best, iterations, vertices, candidates, rejected, sampler_calls, fallbacks]
ordered_json toJson(const Snapshot& s) {
  return ordered_json::array({s.time, number(s.best_cost), s.iterations, s.vertices,
                              count(s.candidates), count(s.rejected_by_inclusion),
                              count(s.sampler_calls), count(s.fallbacks)});
}
Snapshot snapshotFromJson(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 8) throw std::runtime_error(what + ": not an array of 8 values");
  Snapshot s;
  s.time = realValue(j[0], what + " time");
  s.best_cost = number(j[1], what + " best cost");
  s.iterations = unsignedValue(j[2], what + " iterations");
  s.vertices = unsignedValue(j[3], what + " vertices");
  s.candidates = count(j[4], what + " candidates");
  s.rejected_by_inclusion = count(j[5], what + " rejected_by_inclusion");
  s.sampler_calls = count(j[6], what + " sampler_calls");
  s.fallbacks = count(j[7], what + " fallbacks");
  return s;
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
  ordered_json counters = ordered_json::object();
  for (const auto& [name, value] : r.counters) counters[name] = value;
  return {{"problem", r.problem},
          {"problem_file", r.problem_file},
          {"problem_sha256", r.problem_sha256},
          {"planner", r.planner},
          {"label", r.label},
          {"planner_config", r.planner_config},
          {"trial", r.trial},
          {"seed", r.seed},
          {"time_limit", r.time_limit ? ordered_json(*r.time_limit) : ordered_json(nullptr)},
          {"iteration_limit", count(r.iteration_limit)},
          {"clock", r.clock},
          {"solved", r.solved},
          {"best_cost", number(r.best_cost)},
          {"first_solution", number(r.first_solution)},
          {"planning_seconds", r.planning_seconds},
          {"wall_seconds", r.wall_seconds},
          {"setup_seconds", r.setup_seconds},
          {"library_seconds",
           r.library_seconds ? ordered_json(*r.library_seconds) : ordered_json(nullptr)},
          {"settings", settings},
          {"counters", counters},
          {"isa", r.isa},
          {"improvements", improvements},
          {"snapshots", snapshots},
          {"final", toJson(r.final)}};
}

TrialRecord recordFromJson(const nlohmann::json& j) {
  auto str = [&](const char* name) { return textValue(field(j, name), fieldName(name)); };
  auto seconds = [&](const char* name) { return realValue(field(j, name), fieldName(name)); };
  TrialRecord r;
  r.problem = str("problem");
  r.problem_file = str("problem_file");
  r.problem_sha256 = str("problem_sha256");
  r.planner = str("planner");
  r.label = str("label");
  r.planner_config = field(j, "planner_config");
  r.trial = intValue(field(j, "trial"), fieldName("trial"), 1, std::numeric_limits<int>::max());
  r.seed = unsignedValue(field(j, "seed"), fieldName("seed"));
  if (const json& t = field(j, "time_limit"); !t.is_null())
    r.time_limit = realValue(t, fieldName("time_limit"));
  r.iteration_limit = count(field(j, "iteration_limit"), fieldName("iteration_limit"));
  r.clock = str("clock");
  r.solved = boolValue(field(j, "solved"), fieldName("solved"));
  r.best_cost = number(field(j, "best_cost"), fieldName("best_cost"));
  r.first_solution = number(field(j, "first_solution"), fieldName("first_solution"));
  r.planning_seconds = seconds("planning_seconds");
  r.wall_seconds = seconds("wall_seconds");
  r.setup_seconds = seconds("setup_seconds");
  r.library_seconds.reset();
  if (j.contains("library_seconds") && !j["library_seconds"].is_null())
    r.library_seconds = seconds("library_seconds");
  for (const json& kv : arrayValue(field(j, "settings"), fieldName("settings"))) {
    if (!kv.is_array() || kv.size() != 2)
      throw std::runtime_error("field 'settings': not a list of [key, value]");
    r.settings.emplace_back(textValue(kv[0], "settings key"), textValue(kv[1], "settings value"));
  }
  if (j.contains("counters")) {
    if (!j["counters"].is_object()) throw std::runtime_error("field 'counters': not an object");
    for (const auto& [name, value] : j["counters"].items())
      r.counters.emplace_back(name, unsignedValue(value, "counters." + name));
  }
  if (j.contains("isa")) r.isa = textValue(j["isa"], fieldName("isa"));
  for (const json& tc : arrayValue(field(j, "improvements"), fieldName("improvements"))) {
    if (!tc.is_array() || tc.size() != 2)
      throw std::runtime_error("field 'improvements': not a list of [time, cost]");
    r.improvements.emplace_back(realValue(tc[0], "improvement time"),
                                realValue(tc[1], "improvement cost"));
  }
  for (const json& s : arrayValue(field(j, "snapshots"), fieldName("snapshots")))
    r.snapshots.push_back(snapshotFromJson(s, "snapshot"));
  r.final = snapshotFromJson(field(j, "final"), fieldName("final"));
  return r;
}

}  // namespace tie::study
