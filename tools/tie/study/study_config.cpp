#include "study_config.hpp"

namespace tie::cli::study {

std::string PlannerConfig::label() const {
  std::string s = base;
  if (n_s) s += " n_s=" + std::to_string(*n_s);
  if (directions) s += " directions=" + std::to_string(*directions);
  if (batch) s += " batch=" + std::to_string(*batch);
  if (threads) s += " threads=" + std::to_string(*threads);
  if (tau_grid) s += " grid=" + *tau_grid;
  if (tree_recheck) s += " recheck=" + *tree_recheck;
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
    for (const auto& n_s : axisValues(axes.n_s, reach))
      for (const auto& dirs : axisValues(axes.directions, reach))
        for (const auto& batch : axisValues(axes.batch, ours))
          for (const auto& threads : axisValues(axes.threads, ours))
            for (const auto& grid : axisValues(axes.tau_grid, base == "tie"))
              for (const auto& recheck : axisValues(axes.tree_recheck, base == "tie")) {
                PlannerConfig c = proto;
                c.n_s = n_s;
                c.directions = dirs;
                c.batch = batch;
                c.threads = threads;
                c.tau_grid = grid;
                c.tree_recheck = recheck;
                out.push_back(c);
              }
  }
  return out;
}

}  // namespace tie::cli::study
