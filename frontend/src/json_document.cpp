#include "tie/frontend/json_document.hpp"

#include <string>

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

nlohmann::ordered_json planDocument(const Problem& problem, std::string_view strategy,
                                    std::uint64_t seed, const PlanResult& result) {
  nlohmann::ordered_json controls = nlohmann::ordered_json::array(),
                         states = nlohmann::ordered_json::array(),
                         progress = nlohmann::ordered_json::array();
  for (const auto& c : result.controls)
    controls.push_back({{"u", toJson(c.u)}, {"steps", c.steps}});
  for (const auto& x : result.states) states.push_back(toJson(x));
  for (const auto& [s, c] : result.progress) progress.push_back({s, c});
  const auto& st = result.stats;
  // The planner's counters, then the strategy's own by name, then how it ran.
  nlohmann::ordered_json stats = {{"iterations", st.iterations},
                                  {"vertices", st.vertices},
                                  {"candidates", st.candidates},
                                  {"rejected_by_inclusion", st.rejected_by_inclusion}};
  for (const auto& [name, value] : st.counters) stats[name] = value;
  stats["threads"] = st.threads;
  stats["batch"] = st.batch;
  return {{"problem", problem.name},
          {"strategy", std::string(strategy)},
          {"seed", seed},
          {"solved", result.solved},
          {"cost",
           result.solved ? nlohmann::ordered_json(result.cost) : nlohmann::ordered_json(nullptr)},
          {"step", result.step},
          {"controls", controls},
          {"states", states},
          {"progress", progress},
          {"stats", stats}};
}

}  // namespace tie::frontend
