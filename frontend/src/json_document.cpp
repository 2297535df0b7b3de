#include "tie/frontend/json_document.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tie/engine/input_reporter.hpp"

namespace tie::frontend {

nlohmann::ordered_json toJson(const Eigen::VectorXd& v) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

nlohmann::ordered_json toJson(const Eigen::MatrixXd& m) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) out.push_back(toJson(Eigen::VectorXd(m.row(r))));
  return out;
}

nlohmann::ordered_json toJson(const Ellipsoid& e) {
  return {{"center", toJson(e.center())}, {"shape", toJson(e.shape())}};
}

namespace {

// Beyond this many decimals a step is no short decimal (0.1 / 3): its costs stay as summed.
constexpr int kShortStepDecimals = 15;

// The decimals of the step as written in its shortest round-trip text ("0.05": 2, "1e-05": 5).
int stepDecimals(double step) {
  const std::string text = input::numberText(step);
  const std::size_t exponent = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, exponent);
  const std::size_t dot = mantissa.find('.');
  int decimals = dot == std::string::npos ? 0 : int(mantissa.size() - dot - 1);
  if (exponent != std::string::npos) decimals -= std::stoi(text.substr(exponent + 1));
  return std::max(decimals, 0);
}

}  // namespace

double planCost(double cost, double step) {
  if (!std::isfinite(cost) || !std::isfinite(step) || !(step > 0.0)) return cost;
  const int decimals = stepDecimals(step);
  if (decimals > kShortStepDecimals) return cost;
  const double steps = std::round(cost / step);
  if (std::abs(steps * step - cost) > 1e-9 * std::max(1.0, std::abs(cost))) return cost;
  // The cost in units of 10^-decimals is an integer; divided by the (exact) power of ten it is
  // the double nearest to the decimal value, as long as the integer itself is exact.
  const double scale = std::pow(10.0, decimals);
  const double units = steps * std::round(step * scale);
  if (units > 9007199254740992.0) return cost;  // 2^53
  return units / scale;
}

std::string costText(double cost, double step) {
  if (!std::isfinite(cost)) return "none";
  const int decimals =
      step > 0.0 && std::isfinite(step) ? stepDecimals(step) : kShortStepDecimals + 1;
  if (decimals > kShortStepDecimals) return input::numberText(cost);
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, planCost(cost, step));
  return text;
}

nlohmann::ordered_json planDocument(const Problem& problem, std::string_view strategy,
                                    std::uint64_t seed, const PlanRun& run) {
  const PlanResult& result = run.result;
  nlohmann::ordered_json controls = nlohmann::ordered_json::array(),
                         states = nlohmann::ordered_json::array(),
                         progress = nlohmann::ordered_json::array();
  for (const auto& c : result.controls)
    controls.push_back({{"u", toJson(c.u)}, {"steps", c.steps}});
  for (const auto& x : result.states) states.push_back(toJson(x));
  for (const auto& [s, c] : result.progress) progress.push_back({s, planCost(c, result.step)});
  const auto& st = result.stats;
  // The planner's counters, then the strategy's own by name, then how it ran.
  nlohmann::ordered_json stats = {{"iterations", st.iterations},
                                  {"vertices", st.vertices},
                                  {"candidates", st.candidates},
                                  {"rejected_by_inclusion", st.rejected_by_inclusion}};
  for (const auto& [name, value] : st.counters) stats[name] = value;
  stats["threads"] = st.threads;
  stats["batch"] = st.batch;
  nlohmann::ordered_json doc = {
      {"problem", problem.name},
      {"strategy", std::string(strategy)},
      {"seed", seed},
      {"solved", result.solved},
      {"interrupted", run.interrupted},
      {"cost", result.solved ? nlohmann::ordered_json(planCost(result.cost, result.step))
                             : nlohmann::ordered_json(nullptr)},
      {"step", result.step},
      {"controls", controls},
      {"states", states},
      {"setup_seconds", run.setup_seconds},
      {"progress", progress},
      {"stats", stats}};
  // Why the run ended before its budget, when the planner stopped it (the vertex cap).
  if (!result.stopped.empty()) doc["stopped"] = result.stopped;
  return doc;
}

}  // namespace tie::frontend
