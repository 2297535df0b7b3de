// docs/api.md, "Using the OMPL adapters": a user's own OMPL control problem for the planar
// quadrotor (problems/quadrotor.yaml, docs/problems.md) with their own state space, propagator,
// validity checker, goal and time objective -- no tie problem file, no
// tie::ompl_adapter::makeSimpleSetup. It is planned with tie::ompl_adapter::TimeInformedSST, then
// ompl::tools::Benchmark compares TimeInformedSST (uniform and tie exploration) with OMPL's own
// control::SST and writes a log that ompl_benchmark_statistics converts (CTest
// example_ompl_quadrotor does, and checks the database).
//
//   ompl_quadrotor [--plan-time S] [--plan-seed S] [--time S] [--runs N] [--log FILE] [--seed S]
//
// --plan-time: the single planning query (default 5 s); --plan-seed: TimeInformedSST's seed for it
// (default: drawn from ompl::RNG); --time / --runs: the benchmark's time per run (default 5 s) and
// runs per planner (default 10; 0 skips the benchmark); --log: the benchmark log (default
// ompl_quadrotor.log); --seed: ompl::RNG's seed (default: OMPL's own). Exit status 0 iff the plan
// is an exact solution whose PathControl passes check() and whose duration is the reported cost,
// and the benchmark (if run) recorded every planner. scripts/compare_ompl_adapter.sh uses the plan.
// The regions between "doc:begin NAME" and "doc:end NAME" are quoted in docs/api.md.
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "tie/ompl/time_informed_sst.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

// doc:begin setup
// The planar quadrotor linearised about hover: state [x, z, u, w, q, theta] plus elapsed time
// (OMPL 1.5.2's SST measures cost on states, so a time-optimal problem carries time as a state
// coordinate); inputs [f_t, tau_y] in [-1, 1]^2; g = 9.81, m = I_y = 1.
constexpr int kModel = 6;      // model coordinates
constexpr int kTime = kModel;  // index of the time coordinate
constexpr double kG = 9.81;

// Nearest neighbours and the goal distance ignore the time coordinate.
class QuadrotorSpace : public ob::RealVectorStateSpace {
 public:
  QuadrotorSpace() : ob::RealVectorStateSpace(kModel + 1) {
    ob::RealVectorBounds bounds(kModel + 1);
    const std::array<double, kModel> high = {4, 3, 3, 3, 2, 0.6};
    for (int i = 0; i < kModel; ++i) bounds.setLow(i, -high[i]), bounds.setHigh(i, high[i]);
    bounds.setLow(kTime, 0.0);
    bounds.setHigh(kTime, 1e4);
    setBounds(bounds);
  }
  double distance(const ob::State* a, const ob::State* b) const override {
    const double *x = a->as<StateType>()->values, *y = b->as<StateType>()->values;
    double s = 0.0;
    for (int i = 0; i < kModel; ++i) s += (x[i] - y[i]) * (x[i] - y[i]);
    return std::sqrt(s);
  }
};

// The exact motion under a constant input (the dynamics are a chain of integrators, so the
// solution is a polynomial in the duration).
class QuadrotorPropagator : public oc::StatePropagator {
 public:
  using oc::StatePropagator::StatePropagator;
  void propagate(const ob::State* from, const oc::Control* control, double t,
                 ob::State* to) const override {
    const double* s = from->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* c = control->as<oc::RealVectorControlSpace::ControlType>()->values;
    double* r = to->as<ob::RealVectorStateSpace::StateType>()->values;
    const double x = s[0], z = s[1], u = s[2], w = s[3], q = s[4], th = s[5], f = c[0], tau = c[1];
    r[0] = x + u * t - kG * (th * t * t / 2 + q * t * t * t / 6 + tau * t * t * t * t / 24);
    r[1] = z + w * t + f * t * t / 2;
    r[2] = u - kG * (th * t + q * t * t / 2 + tau * t * t * t / 6);
    r[3] = w + f * t;
    r[4] = q + tau * t;
    r[5] = th + q * t + tau * t * t / 2;
    r[kTime] = s[kTime] + t;
  }
};

// Inside the state bounds, and the 0.5 x 0.1 body (turned by theta) clear of the two walls.
class QuadrotorValidity : public ob::StateValidityChecker {
 public:
  using ob::StateValidityChecker::StateValidityChecker;
  bool isValid(const ob::State* state) const override {
    if (!si_->satisfiesBounds(state)) return false;
    const double* s = state->as<ob::RealVectorStateSpace::StateType>()->values;
    struct Wall {
      double cx, cz, hx, hz;  // centre and half sizes
    };
    for (const Wall& wall : {Wall{0, 1.25, 0.25, 1.75}, Wall{0, -2.25, 0.25, 0.75}})
      if (overlaps(s[0], s[1], s[5], wall.cx, wall.cz, wall.hx, wall.hz)) return false;
    return true;
  }

 private:
  // Separating-axis test of the body rectangle against an axis-aligned wall.
  static bool overlaps(double x, double z, double th, double cx, double cz, double hx, double hz) {
    const double a = 0.25, b = 0.05, c = std::abs(std::cos(th)), s = std::abs(std::sin(th));
    const double dx = cx - x, dz = cz - z;
    const double along = std::abs(dx * std::cos(th) + dz * std::sin(th));
    const double across = std::abs(-dx * std::sin(th) + dz * std::cos(th));
    return std::abs(dx) <= hx + a * c + b * s && std::abs(dz) <= hz + a * s + b * c &&
           along <= a + hx * c + hz * s && across <= b + hx * s + hz * c;
  }
};

// Cost = elapsed time.
class TimeObjective : public ob::OptimizationObjective {
 public:
  explicit TimeObjective(const ob::SpaceInformationPtr& si) : ob::OptimizationObjective(si) {
    description_ = "Time";
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    return ob::Cost(b->as<ob::RealVectorStateSpace::StateType>()->values[kTime] -
                    a->as<ob::RealVectorStateSpace::StateType>()->values[kTime]);
  }
};

std::shared_ptr<oc::SimpleSetup> quadrotorSetup() {
  auto space = std::make_shared<QuadrotorSpace>();
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(-1.0);
  bounds.setHigh(1.0);
  controls->setBounds(bounds);
  auto setup = std::make_shared<oc::SimpleSetup>(controls);
  const oc::SpaceInformationPtr& si = setup->getSpaceInformation();
  si->setStatePropagator(std::make_shared<QuadrotorPropagator>(si));
  si->setStateValidityChecker(std::make_shared<QuadrotorValidity>(si));
  si->setPropagationStepSize(0.05);
  si->setMinMaxControlDuration(1, 20);
  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i <= kTime; ++i) start[i] = goal[i] = 0.0;
  start[0] = -2.5;
  goal[0] = 2.5;
  setup->setStartState(start);
  auto goal_state = std::make_shared<ob::GoalState>(si);  // the ball of radius 1 about goal
  goal_state->setState(goal);
  goal_state->setThreshold(1.0);
  setup->setGoal(goal_state);
  setup->getProblemDefinition()->setOptimizationObjective(std::make_shared<TimeObjective>(si));
  return setup;
}
// doc:end setup

// doc:begin planner
// TimeInformedSST needs the linear model x' = A x + B u + c the propagator integrates (for the
// reachability library) and reads the rest from the setup: bounds, step, control durations, the
// validity checker, the GoalState's centre and threshold.
std::shared_ptr<tie::ompl_adapter::TimeInformedSST> timeInformedSST(
    const oc::SpaceInformationPtr& si, const std::string& strategy) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(kModel, kModel), B = Eigen::MatrixXd::Zero(kModel, 2);
  A(0, 2) = 1;    // x' = u
  A(1, 3) = 1;    // z' = w
  A(2, 5) = -kG;  // u' = -g theta
  A(5, 4) = 1;    // theta' = q
  B(3, 0) = 1;    // w' = f_t / m
  B(4, 1) = 1;    // q' = tau_y / I_y
  auto planner =
      std::make_shared<tie::ompl_adapter::TimeInformedSST>(si, A, B, Eigen::VectorXd::Zero(kModel));
  planner->setName("TimeInformedSST_" + strategy);
  planner->setStrategy(strategy);  // "uniform", "ip" or "tie"
  planner->setHorizon(20.0);       // library horizon [s] (problems/quadrotor.yaml)
  return planner;
}
// doc:end planner

double argument(int argc, char** argv, const std::string& name, double fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return std::atof(argv[i + 1]);
  return fallback;
}
std::string argument(int argc, char** argv, const std::string& name, const char* fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return argv[i + 1];
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  const double plan_time = argument(argc, argv, "--plan-time", 5.0);
  const double run_time = argument(argc, argv, "--time", 5.0);
  const auto runs = static_cast<unsigned>(argument(argc, argv, "--runs", 10.0));
  const std::string log = argument(argc, argv, "--log", "ompl_quadrotor.log");
  if (const double seed = argument(argc, argv, "--seed", -1.0); seed >= 0)
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
  const double plan_seed = argument(argc, argv, "--plan-seed", -1.0);

  // doc:begin plan
  auto setup = quadrotorSetup();
  auto planner = timeInformedSST(setup->getSpaceInformation(), "tie");
  if (plan_seed >= 0) planner->setSeed(static_cast<std::uint64_t>(plan_seed));  // reproducible
  setup->setPlanner(planner);
  const ob::PlannerStatus status = setup->solve(plan_time);
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    oc::PathControl& path = setup->getSolutionPath();  // duration = planner->bestCost()
    std::printf("%s: %.2f s in %zu controls, check() %s\n", planner->getName().c_str(),
                path.length(), path.getControlCount(), path.check() ? "passes" : "FAILS");
  }
  // doc:end plan
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    std::fprintf(stderr, "no exact solution in %.1f s (%s)\n", plan_time,
                 status.asString().c_str());
    return 1;
  }
  oc::PathControl& path = setup->getSolutionPath();
  if (!path.check() || std::abs(path.length() - planner->bestCost()) > 1e-9) {
    std::fprintf(stderr, "the path does not re-propagate, or its duration is not the cost\n");
    return 1;
  }
  std::printf("samples %llu, vertices %llu\n",
              static_cast<unsigned long long>(planner->lastResult().stats.iterations),
              static_cast<unsigned long long>(planner->lastResult().stats.vertices));
  if (runs == 0) return 0;

  // doc:begin benchmark
  ompl::tools::Benchmark benchmark(*setup, "quadrotor");
  benchmark.addPlanner(timeInformedSST(setup->getSpaceInformation(), "uniform"));
  benchmark.addPlanner(timeInformedSST(setup->getSpaceInformation(), "tie"));
  auto sst = std::make_shared<oc::SST>(setup->getSpaceInformation());  // the same SST settings
  sst->setSelectionRadius(0.2);
  sst->setPruningRadius(0.1);
  sst->setGoalBias(0.05);
  benchmark.addPlanner(sst);
  ompl::tools::Benchmark::Request request(run_time, /*maxMem=*/4096.0, runs);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  benchmark.benchmark(request);
  benchmark.saveResultsToFile(log.c_str());  // ompl_benchmark_statistics LOG -d DB converts it
  // doc:end benchmark
  const auto& planners = benchmark.getRecordedExperimentData().planners;
  for (const auto& p : planners) {
    int solved = 0;
    for (const auto& run : p.runs)
      solved += run.count("solved BOOLEAN") && run.at("solved BOOLEAN") == "1";
    std::printf("%-32s %d of %zu runs solved\n", p.name.c_str(), solved, p.runs.size());
  }
  return planners.size() == 3 ? 0 : 1;
}
