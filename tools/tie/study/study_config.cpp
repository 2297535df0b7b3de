#include "study_config.hpp"

#include <algorithm>

namespace tie::cli::study {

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
      s += " " + std::string(o.label) + "=" + std::string(o.format(options));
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
        for (const int value : it->second) {
          PlannerConfig v = c;
          option.set(v.options, value);
          v.varied.emplace_back(option.key);
          expanded.push_back(v);
        }
      configs = std::move(expanded);
    }
    out.insert(out.end(), configs.begin(), configs.end());
  }
  return out;
}

}  // namespace tie::cli::study
