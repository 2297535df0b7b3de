#include "tie/study/study_config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tie/study/json_fields.hpp"

namespace tie::study {

std::vector<std::string> studyPlannerNames() {
  std::vector<std::string> names = strategyNames();
  for (const OmplPlannerInfo& o : kOmplPlanners) names.emplace_back(o.name);
  return names;
}

bool PlannerConfig::usesReachLibrary() const {
  for (const OmplPlannerInfo& o : kOmplPlanners)
    if (base == o.name) return o.uses_library;
  return findStrategy(base).uses_library;
}

std::string PlannerConfig::label() const {
  std::string s = base;
  if (n_s) s += " n_s=" + std::to_string(*n_s);
  if (directions) s += " directions=" + std::to_string(*directions);
  if (batch) s += " batch=" + std::to_string(*batch);
  if (threads) s += " threads=" + std::to_string(*threads);
  for (const StrategyOption& o : strategyOptionTable()) {
    if (std::find(varied.begin(), varied.end(), o.key) != varied.end())
      s += " " + o.label + "=" + options.value(o);
  }
  return s;
}

std::string fileSafe(const std::string& label) {
  std::string s = label;
  for (char& c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '+' || c == '=' || c == '.';
    if (!ok) c = '_';
  }
  return s;
}

const char* clockName(ClockKind clock) {
  return clock == ClockKind::process_cpu ? "cpu" : "wall";
}

std::string Budget::describe() const {
  return seconds ? "--time " + numberText(*seconds)
                 : "--iterations " + std::to_string(iterations.value_or(0));
}

std::vector<double> Budget::recordPoints() const {
  std::vector<double> points;
  if (seconds) {
    for (int k = 1; double(k) * 0.5 < *seconds - 1e-9; ++k) points.push_back(double(k) * 0.5);
    points.push_back(*seconds);
  } else {
    const std::uint64_t n = iterations.value_or(0);
    for (std::uint64_t k = 1; k <= 20; ++k) {
      const std::uint64_t p = (k * (n / 20)) + (k * (n % 20) + 19) / 20;  // ceil(k n / 20)
      if (p > 0 && (points.empty() || double(p) > points.back())) points.push_back(double(p));
    }
  }
  return points;
}

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

ordered_json optional(const std::optional<int>& v) {
  return v ? ordered_json(*v) : ordered_json(nullptr);
}
std::optional<int> optional(const json& j, const char* key) {
  const json& v = field(j, key);
  if (v.is_null()) return std::nullopt;
  return intValue(v, fieldName(key), 0, 1 << 20);
}

}  // namespace

nlohmann::ordered_json toJson(const PlannerConfig& c) {
  ordered_json options = ordered_json::object();
  if (!c.isOmpl()) {
    for (const StrategyOption& o : strategyOptionTable())
      if (findStrategy(c.base).reads(o.key)) options[o.key] = c.options.value(o);
  }
  return {{"base", c.base},
          {"n_s", optional(c.n_s)},
          {"directions", optional(c.directions)},
          {"batch", optional(c.batch)},
          {"threads", optional(c.threads)},
          {"options", options},
          {"varied", c.varied}};
}

PlannerConfig plannerConfigFromJson(const nlohmann::json& j) {
  PlannerConfig c;
  try {
    c.base = textValue(field(j, "base"), fieldName("base"));
    const std::vector<std::string> names = studyPlannerNames();
    if (std::find(names.begin(), names.end(), c.base) == names.end())
      throw std::runtime_error("unknown planner '" + c.base + "'");
    c.n_s = optional(j, "n_s");
    c.directions = optional(j, "directions");
    c.batch = optional(j, "batch");
    c.threads = optional(j, "threads");
    const json& options = field(j, "options");
    if (!options.is_object()) throw std::runtime_error("field 'options': not an object");
    for (const auto& [key, value] : options.items()) {
      c.options.set(findStrategyOption(key), textValue(value, "option " + key));
    }
    for (const json& key : arrayValue(field(j, "varied"), fieldName("varied")))
      c.varied.push_back(textValue(key, "varied option"));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("planner configuration: ") + e.what());
  }
  return c;
}

nlohmann::ordered_json toJson(const TrialSpec& s) {
  return {{"problem", s.problem},
          {"problem_file", s.problem_file},
          {"problem_sha256", s.problem_sha256},
          {"planner", toJson(s.planner)},
          {"trial", s.trial},
          {"seed", s.seed}};
}

TrialSpec trialSpecFromJson(const nlohmann::json& j) {
  TrialSpec s;
  s.problem = textValue(field(j, "problem"), fieldName("problem"));
  s.problem_file = textValue(field(j, "problem_file"), fieldName("problem_file"));
  s.problem_sha256 = textValue(field(j, "problem_sha256"), fieldName("problem_sha256"));
  s.planner = plannerConfigFromJson(field(j, "planner"));
  s.trial = intValue(field(j, "trial"), fieldName("trial"), 1, std::numeric_limits<int>::max());
  s.seed = unsignedValue(field(j, "seed"), fieldName("seed"));
  return s;
}

namespace {

// Values of one axis for a planner: the axis's values if it applies, else "not varied".
template <class T>
std::vector<std::optional<T>> axisValues(const std::vector<T>& values, bool applies) {
  std::vector<std::optional<T>> out;
  if (!applies || values.empty()) {
    out.emplace_back();
  } else {
    for (const T& v : values) out.emplace_back(v);
  }
  return out;
}

}  // namespace

std::vector<PlannerConfig> expandPlanners(const std::vector<std::string>& bases,
                                          const StudyAxes& axes) {
  std::vector<PlannerConfig> out;
  for (const std::string& base : bases) {
    PlannerConfig proto;
    proto.base = base;
    const bool ours = !proto.isOmpl(), reach = proto.usesReachLibrary();
    std::vector<PlannerConfig> configs;
    for (const auto& n_s : axisValues(axes.n_s, reach))
      for (const auto& dirs : axisValues(axes.directions, reach))
        for (const auto& batch : axisValues(axes.batch, ours))
          for (const auto& threads : axisValues(axes.threads, ours)) {
            PlannerConfig c = proto;
            c.n_s = n_s;
            c.directions = dirs;
            c.batch = batch;
            c.threads = threads;
            configs.push_back(c);
          }
    // Then every registry option the strategy reads, in table order (the last varies fastest).
    for (const StrategyOption& option : strategyOptionTable()) {
      const auto it = axes.options.find(std::string(option.key));
      if (!ours || it == axes.options.end() || it->second.empty() ||
          !findStrategy(base).reads(option.key))
        continue;
      std::vector<PlannerConfig> expanded;
      for (const PlannerConfig& c : configs)
        for (const std::string& value : it->second) {
          PlannerConfig v = c;
          v.options.set(option, value);
          v.varied.emplace_back(option.key);
          expanded.push_back(v);
        }
      configs = std::move(expanded);
    }
    out.insert(out.end(), configs.begin(), configs.end());
  }
  return out;
}

}  // namespace tie::study
