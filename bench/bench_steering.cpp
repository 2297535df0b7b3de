// ZohSteering (docs/steering.md): steer calls per second from random states of the planner's
// kind (ends of random control sequences from the start, as tree vertices are) to the goal and
// to a nearby reachable state with a tolerance (path shortcutting), and minimumTime calls. One
// ZohSteering per benchmark, kept warm across calls as a planner would keep it.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "tie/engine/linear_system.hpp"
#include "tie/engine/problem_file.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/zoh_steering.hpp"

namespace {

struct Workload {
  tie::Problem problem;
  double step = 0.0;  // the problem file's planner.step
  std::vector<Eigen::VectorXd> starts;
  std::vector<tie::SteerTarget> near;  // a state 20 to 40 steps on, tolerance 0.1
};

tie::ProblemFile loadNamed(const std::string& name) {
  const std::string dir =
      name == "kinopax_double_integrator" ? "/tests/data/steering/" : "/problems/";
  return tie::loadProblemFile(std::string(TIE_SOURCE_DIR) + dir + name + ".yaml");
}

Eigen::VectorXd randomControl(const tie::ControlSet& U, tie::RandomStream& rng) {
  Eigen::VectorXd u(U.lower.size());
  for (Eigen::Index j = 0; j < u.size(); ++j) u[j] = rng.uniform(U.lower[j], U.upper[j]);
  return u;
}

// The end of `steps` steps of random controls held 5 steps each from x, or x itself when the
// sequence leaves the bounds.
Eigen::VectorXd wander(const tie::Problem& p, const tie::ZeroOrderHold& zoh, Eigen::VectorXd x,
                       int steps, tie::RandomStream& rng) {
  Eigen::VectorXd u;
  for (int k = 0; k < steps; ++k) {
    if (k % 5 == 0) u = randomControl(p.system.controls, rng);
    const Eigen::VectorXd next = zoh.apply(x, u);
    if (!p.state_bounds.contains(next)) return x;
    x = next;
  }
  return x;
}

Workload makeWorkload(const std::string& name) {
  const tie::ProblemFile file = loadNamed(name);
  Workload w{file.problem, file.config.planner.step, {}, {}};
  const tie::ZeroOrderHold zoh(w.problem.system, w.step);
  tie::RandomStream rng(5, 0);
  while (w.starts.size() < 64) {
    const Eigen::VectorXd x =
        wander(w.problem, zoh, w.problem.start, 10 + static_cast<int>(rng.uniform() * 30), rng);
    const Eigen::VectorXd y =
        wander(w.problem, zoh, x, 20 + static_cast<int>(rng.uniform() * 20), rng);
    if ((y - x).norm() < 1e-9) continue;
    w.starts.push_back(x);
    w.near.push_back(tie::SteerTarget::ball(y, 0.1));
  }
  return w;
}

void BM_Steer(benchmark::State& state, std::string name, bool to_goal) {
  const Workload w = makeWorkload(name);
  const tie::Problem& p = w.problem;
  tie::ZohSteering steering(p.system, w.step, p.state_bounds);
  const tie::SteerTarget goal = tie::SteerTarget::goal(p.goal);
  const int max_steps = to_goal ? 120 : 60;
  std::size_t i = 0;
  long found = 0, calls = 0, steps = 0;
  const long lps_before = steering.lpSolves();
  for (auto _ : state) {
    const std::size_t k = i++ % w.starts.size();
    const tie::SteerResult r = steering.steer(w.starts[k], to_goal ? goal : w.near[k], max_steps);
    found += r.found;
    steps += r.found ? r.steps : 0;
    ++calls;
  }
  state.SetItemsProcessed(calls);
  state.counters["found"] = double(found) / double(calls);
  state.counters["steps"] = found ? double(steps) / double(found) : 0.0;
  state.counters["lps_per_call"] = double(steering.lpSolves() - lps_before) / double(calls);
}

void BM_MinimumTime(benchmark::State& state, std::string name) {
  const Workload w = makeWorkload(name);
  const tie::Problem& p = w.problem;
  tie::ZohSteering steering(p.system, w.step, p.state_bounds);
  const tie::SteerTarget goal = tie::SteerTarget::goal(p.goal);
  std::size_t i = 0;
  long calls = 0;
  double gap = 0.0;
  const long lps_before = steering.lpSolves();
  for (auto _ : state) {
    const tie::MinimumTime b = steering.minimumTime(w.starts[i++ % w.starts.size()], goal, 120);
    gap += std::isfinite(b.upper) ? b.upper - b.lower : 0.0;
    ++calls;
  }
  state.SetItemsProcessed(calls);
  state.counters["mean_gap_s"] = gap / double(calls);
  state.counters["lps_per_call"] = double(steering.lpSolves() - lps_before) / double(calls);
}

const bool steering_benchmarks_registered = [] {
  for (const char* p : {"quadrotor_free", "kinopax_double_integrator", "quadrotor3d"}) {
    for (const bool goal : {true, false}) {
      const std::string name = std::string("BM_Steer/") + p + (goal ? "/goal" : "/near");
      benchmark::RegisterBenchmark(name.c_str(), BM_Steer, p, goal)
          ->Unit(benchmark::kMicrosecond)
          ->UseRealTime()
          ->MinTime(1.0);
    }
    benchmark::RegisterBenchmark((std::string("BM_MinimumTime/") + p).c_str(), BM_MinimumTime, p)
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime()
        ->MinTime(1.0);
  }
  return true;
}();

}  // namespace
