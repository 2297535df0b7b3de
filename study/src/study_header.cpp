#include "tie/study/study_header.hpp"

#include <stdexcept>

#include "tie/study/json_fields.hpp"

namespace tie::study {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

}  // namespace

nlohmann::ordered_json toJson(const StudyHeader& h) {
  ordered_json problems = ordered_json::object(), planners = ordered_json::object();
  for (const auto& [name, p] : h.problems)
    problems[name] = {{"file", p.file}, {"sha256", p.sha256}};
  for (const auto& [label, config] : h.planners) planners[label] = config;
  return {{"format", kStudyFormat},
          {"time_limit", h.budget.seconds ? ordered_json(*h.budget.seconds) : ordered_json()},
          {"iterations", h.budget.iterations ? ordered_json(*h.budget.iterations) : ordered_json()},
          {"clock", h.clock},
          {"seed", h.seed},
          {"started", h.started},
          {"host", h.host},
          {"cpu", h.cpu},
          {"isa", h.isa},
          {"problems", problems},
          {"planners", planners}};
}

StudyHeader headerFromJson(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("format"))
    throw std::runtime_error(
        "field 'format': missing (a study of an earlier tie, whose records "
        "cannot be checked)");
  if (j.at("format") != kStudyFormat)
    throw std::runtime_error("field 'format': " + j.at("format").dump() + ", expected \"" +
                             kStudyFormat + "\"");
  StudyHeader h;
  if (const json& t = field(j, "time_limit"); !t.is_null())
    h.budget.seconds = realValue(t, fieldName("time_limit"));
  if (const json& n = field(j, "iterations"); !n.is_null())
    h.budget.iterations = unsignedValue(n, fieldName("iterations"));
  if (h.budget.seconds.has_value() == h.budget.iterations.has_value())
    throw std::runtime_error("fields 'time_limit' and 'iterations': exactly one must be set");
  h.clock = textValue(field(j, "clock"), fieldName("clock"));
  if (h.clock != "cpu" && h.clock != "wall")
    throw std::runtime_error("field 'clock': not cpu or wall");
  h.seed = unsignedValue(field(j, "seed"), fieldName("seed"));
  h.started = textValue(field(j, "started"), fieldName("started"));
  h.host = textValue(field(j, "host"), fieldName("host"));
  h.cpu = textValue(field(j, "cpu"), fieldName("cpu"));
  if (j.contains("isa")) h.isa = textValue(j["isa"], fieldName("isa"));
  const json& problems = field(j, "problems");
  if (!problems.is_object()) throw std::runtime_error("field 'problems': not an object");
  for (const auto& [name, p] : problems.items()) {
    const std::string what = "problems." + name;
    h.problems[name] = {textValue(field(p, "file"), what + ".file"),
                        textValue(field(p, "sha256"), what + ".sha256")};
  }
  const json& planners = field(j, "planners");
  if (!planners.is_object()) throw std::runtime_error("field 'planners': not an object");
  for (const auto& [label, config] : planners.items()) {
    const PlannerConfig c = plannerConfigFromJson(config);
    if (c.label() != label)
      throw std::runtime_error("planners." + label + ": the configuration's label is '" +
                               c.label() + "'");
    h.planners[label] = config;  // as stored: compared as stored
  }
  return h;
}

std::optional<HeaderConflict> headerConflict(const StudyHeader& existing,
                                             const StudyHeader& wanted) {
  auto ran = [](const std::string& was, const std::string& now) {
    return "this folder holds a study run with " + was + ", not " + now;
  };
  if (existing.budget != wanted.budget)
    return HeaderConflict{"budget", ran(existing.budget.describe(), wanted.budget.describe())};
  if (existing.clock != wanted.clock)
    return HeaderConflict{"clock", ran("--clock " + existing.clock, "--clock " + wanted.clock)};
  if (existing.seed != wanted.seed)
    return HeaderConflict{"seed", ran("--seed " + std::to_string(existing.seed),
                                      "--seed " + std::to_string(wanted.seed))};
  for (const auto& [name, p] : wanted.problems) {
    for (const auto& [other, q] : existing.problems)
      if (other != name && fileSafe(other) == fileSafe(name))
        return HeaderConflict{"problems." + name,
                              "'" + name + "' (" + p.file + ") would share the folder trials/" +
                                  fileSafe(name) + " with this folder's problem '" + other + "' (" +
                                  q.file + ")"};
    const auto it = existing.problems.find(name);
    if (it != existing.problems.end() && it->second.sha256 != p.sha256)
      return HeaderConflict{"problems." + name, "this folder's trials of " + name +
                                                    " ran on a problem file with "
                                                    "SHA-256 " +
                                                    it->second.sha256 + " (" + it->second.file +
                                                    "), " + p.file + " has SHA-256 " + p.sha256};
  }
  for (const auto& [label, config] : wanted.planners) {
    const auto it = existing.planners.find(label);
    if (it != existing.planners.end() && json(it->second) != json(config))
      return HeaderConflict{"planners." + label, "this folder's trials of '" + label +
                                                     "' ran with " + it->second.dump() +
                                                     ", this run's is " + config.dump()};
  }
  return std::nullopt;
}

StudyHeader mergedHeader(const StudyHeader& existing, const StudyHeader& wanted) {
  StudyHeader h = existing;
  h.budget = wanted.budget;
  h.clock = wanted.clock;
  h.seed = wanted.seed;
  for (const auto& [name, p] : wanted.problems) h.problems[name] = p;
  for (const auto& [label, config] : wanted.planners) h.planners[label] = config;
  return h;
}

}  // namespace tie::study
