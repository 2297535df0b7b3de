// tie.plan and tie.strategies. A plan is assembled by the same code as `tie plan`'s
// (frontend::makePlanSetup) and returned as the same document (frontend::planDocument) converted to
// Python, with the path as numpy arrays; so for a fixed seed and iteration budget it equals the
// CLI's.
//
// The GIL is released while the library is built and while the planner runs. The planner's stop
// predicate (checked once per round) takes the GIL back at most every kSignalCheck to run
// PyErr_CheckSignals, so Ctrl-C ends a plan after at most that long plus one round, raising
// KeyboardInterrupt; the progress callback runs with the GIL at every improvement, and an
// exception it raises ends the plan and propagates.
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <string>

#include "arguments.hpp"
#include "bindings.hpp"
#include "tie/engine/input_reporter.hpp"
#include "tie/frontend/json_document.hpp"
#include "tie/frontend/plan_request.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie::python {
namespace {

constexpr auto kSignalCheck = std::chrono::milliseconds(20);

py::object fromJson(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::null:
      return py::none();
    case nlohmann::ordered_json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::ordered_json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::ordered_json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::ordered_json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::ordered_json::value_t::array: {
      py::list out;
      for (const auto& item : j) out.append(fromJson(item));
      return out;
    }
    case nlohmann::ordered_json::value_t::object: {
      py::dict out;
      for (const auto& [key, item] : j.items()) out[py::str(key)] = fromJson(item);
      return out;
    }
    default:
      throw std::logic_error("tie.plan: unexpected JSON value");
  }
}

// `tie plan`'s document with "controls" as {"u": (K, m), "steps": (K,)}, "states" as (S, n) and
// "progress" as (P, 2) arrays.
py::dict planDict(const Problem& problem, const std::string& strategy, std::uint64_t seed,
                  const frontend::PlanRun& run) {
  const PlanResult& result = run.result;
  py::dict doc = fromJson(frontend::planDocument(problem, strategy, seed, run)).cast<py::dict>();
  std::vector<Eigen::VectorXd> u;
  py::array_t<std::int64_t> steps(static_cast<py::ssize_t>(result.controls.size()));
  for (std::size_t i = 0; i < result.controls.size(); ++i) {
    u.push_back(result.controls[i].u);
    steps.mutable_data()[i] = result.controls[i].steps;
  }
  py::dict controls;
  controls["u"] = rowsToArray(u, problem.system.controlDimension());
  controls["steps"] = steps;
  doc["controls"] = controls;
  doc["states"] = rowsToArray(result.states, problem.dimension());
  py::array_t<double> progress({static_cast<py::ssize_t>(result.progress.size()), py::ssize_t(2)});
  for (std::size_t i = 0; i < result.progress.size(); ++i) {
    progress.mutable_data()[2 * i] = result.progress[i].first;
    progress.mutable_data()[2 * i + 1] = frontend::planCost(result.progress[i].second, result.step);
  }
  doc["progress"] = progress;
  return doc;
}

// Keyword arguments: a parameter of the configuration (configParameters(): "step", "n_s", ...,
// over the problem's own) or an option of the strategy (each value one of the option's values,
// StrategyOption::parse: the CLI's messages).
void keywordArguments(const StrategyInfo& strategy, const py::kwargs& given,
                      frontend::PlanRequest& request) {
  for (const auto& [key, value] : given) {
    const std::string name = py::str(key);
    const ConfigParameter* parameter = nullptr;
    for (const ConfigParameter& c : configParameters())
      if (c.name == name) parameter = &c;
    if (parameter) {
      const py::handle v = value;
      if (parameter->integer) {
        request.parameters[name] = double(
            intArgument(v, name.c_str(), std::numeric_limits<std::int64_t>::min(), kNoMaximum));
      } else {
        if (!PyFloat_Check(v.ptr()) && !PyLong_Check(v.ptr()))
          throw py::type_error(name + ": expected a number");
        request.parameters[name] = v.cast<double>();
      }
      parameter->checkValue(input::Reporter("plan"), request.parameters[name]);
      continue;
    }
    const StrategyOption* option = nullptr;
    for (const StrategyOption& o : strategyOptionTable())
      if (o.key == name) option = &o;
    if (!option) {
      std::string known;
      for (const ConfigParameter& c : configParameters())
        known += (known.empty() ? "" : ", ") + std::string(c.name);
      for (const StrategyOption& o : strategyOptionTable()) known += ", " + o.key;
      throw py::type_error("plan() got an unexpected keyword argument '" + name +
                           "' (parameters and strategy options: " + known + ")");
    }
    if (!strategy.reads(option->key)) fail(strategy.lacksOption(*option));
    request.options.set(*option, optionArgument(*option, value));
  }
}

// What the planner's callbacks need while the GIL is released: the Python error that ended the
// run (a signal's KeyboardInterrupt, or what the progress callback raised), if any.
struct PythonHooks {
  std::optional<py::function> progress;
  std::exception_ptr error;
  std::chrono::steady_clock::time_point next_check;

  // The stop predicate: true once a Python error is pending.
  bool stop() {
    if (error) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now < next_check) return false;
    next_check = now + kSignalCheck;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() == 0) return false;
    error = std::make_exception_ptr(py::error_already_set());
    return true;
  }

  void improved(const PlanResult& result) {
    if (!progress || error) return;
    py::gil_scoped_acquire gil;
    try {
      (*progress)(result.progress.back().first,
                  frontend::planCost(result.progress.back().second, result.step));
    } catch (py::error_already_set&) {
      error = std::current_exception();
    }
  }
};

py::dict plan(const std::shared_ptr<ProblemFile>& file, const std::string& strategy,
              std::optional<double> time, const std::optional<py::object>& iterations,
              py::handle seed, py::handle threads, py::handle batch,
              const std::optional<py::function>& progress, const py::kwargs& keywords) {
  const Problem& problem = file->problem;
  frontend::PlanRequest request;
  request.strategy = strategy;
  keywordArguments(findStrategy(strategy), keywords, request);
  if (time && iterations) fail("give time or iterations, not both");
  if (time) request.time = limits::kSeconds.check(*time, "time");
  if (iterations)
    request.iterations = std::uint64_t(intArgument(*iterations, "iterations", limits::kIterations));
  request.seed = seedArgument(seed);
  request.threads = int(intArgument(threads, "threads", limits::kThreads));
  request.batch = int(intArgument(batch, "batch", limits::kBatch));

  PlanSetup setup = frontend::makePlanSetup(problem, file->config, request);
  PythonHooks hooks{progress, nullptr, {}};
  setup.settings().stop = [&hooks] { return hooks.stop(); };
  frontend::PlanRun run;
  {
    py::gil_scoped_release released;
    // The library is built first, before the planning clock starts (setup_seconds).
    run = frontend::runPlan(setup, [&hooks](BatchSST& planner, double) {
      planner.onImprovement([&hooks](const PlanResult& r) { hooks.improved(r); });
    });
  }
  if (hooks.error) std::rethrow_exception(hooks.error);
  return planDict(problem, strategy, request.seed, run);
}

py::dict strategies() {
  py::dict out;
  for (const StrategyInfo& s : strategyTable()) {
    py::dict options;
    for (const StrategyOption& o : s.options) {
      py::list values;
      for (const std::string& v : o.values) values.append(py::str(v));
      py::dict option;
      option["description"] = o.description;
      option["values"] = values;
      option["default"] = o.defaultValue();
      options[py::str(o.key)] = option;
    }
    py::dict info;
    info["description"] = s.description;
    info["sampling"] = s.sampling;
    info["inclusion"] = s.inclusion;
    info["propagation"] = s.propagation;
    info["uses_library"] = s.uses_library;
    info["options"] = options;
    out[py::str(s.name)] = info;
  }
  return out;
}

}  // namespace

void addPlan(py::module_& m) {
  m.def("plan", &plan, py::arg("problem"), py::arg("strategy"), py::kw_only(),
        py::arg("time") = py::none(), py::arg("iterations") = py::none(), py::arg("seed") = 1,
        py::arg("threads") = 1, py::arg("batch") = 1, py::arg("progress") = py::none(), R"doc(
Plans with the batch-aware SST and the exploration strategy `strategy` (tie.strategies()), like
`tie plan PROBLEM --strategy strategy ...`. The budget is `time` seconds or `iterations` samples
(one of them; neither: 5 s). For a fixed seed and iterations the plan is the CLI's, for every
`threads`. batch: samples per round (1 = classic SST). Any parameter of the configuration
(problem.config: step, ..., n_s, horizon, directions) is a keyword argument over the problem's
own, and so are the strategy's options, with the CLI's values, e.g. tau_grid="paper",
tree_recheck="off". progress(seconds, best_cost), if given, is called at
every improvement; an exception it raises ends the plan and propagates.

Returns `tie plan`'s JSON document as a dict: "problem", "strategy", "seed", "solved", "cost"
(None if unsolved), "step", "controls" {"u": (K, m), "steps": (K,) int64}, "states" (S, n) (the
start, then the state after every step), "progress" (P, 2) rows (seconds, best cost), "stats"
{"iterations", "vertices", "candidates", "rejected_by_inclusion", then the strategy's counters
(tie: "sampler_calls", "fallbacks" and, with its steering on, "steer_attempts", "steer_found",
"steer_blocked", "steer_lps", "goal_connections", "refinements"), "threads", "batch"}.

The GIL is released while it plans, so Python threads can plan concurrently; Ctrl-C ends it
within 20 ms plus one round (KeyboardInterrupt).
)doc");
  m.def("strategies", &strategies, R"doc(
The exploration strategies of the registry, as the CLI lists them: {name: {"description",
"uses_library", "options": {key: {"description", "values", "default"}}}}.
)doc");
}

}  // namespace tie::python
