// The Python module's overhead (docs/python.md, "Speed"): the same Alg. 1 and Alg. 2 calls on
// quadrotor made in C++ with the batched kernels the module runs, and through the module from an
// embedded interpreter (tie_bench_python; needs TIE_BUILD_PYTHON):
//   BM_PyVsCpp/sample/T<k>  library.sample(6, 10**6, threads=k)
//   BM_PyVsCpp/inside/T<k>  library.inside(6, t, x, threads=k) for those 10^6 samples
//   BM_PyTwoPlans           two tie.plan calls (quadrotor, tie, 30 000 iterations) in two Python
//                           threads against one: about 1 when the GIL is released while planning,
//                           2 were it held (counter two_over_one, medians of the wall times)
// Every iteration makes the C++ call and the Python call back to back (in alternating order), so
// both see the same machine; the counters are the median wall times of each (cpp_ms,
// python_ms), their ratio python / cpp, and for one thread the ratio of the medians of the
// calling thread's CPU time (cpu_ratio: the whole call runs on it; robust to other load). The C++
// side is the kernel alone: it writes into buffers allocated (and touched) once and reuses one task
// arena, while the module allocates its result arrays and makes an arena per call; everything the
// module adds counts against it.
#include <pybind11/embed.h>
#include <tbb/task_arena.h>
#include <time.h>

#include <benchmark/benchmark.h>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tie/engine/problem_file.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/batched_sampler.hpp"
#include "tie/kernels/packed_library.hpp"

namespace py = pybind11;

namespace {

constexpr double kCost = 6.0;
constexpr std::size_t kCount = 1'000'000;

std::string quadrotorPath() {
  return std::string(TIE_SOURCE_DIR) + "/problems/quadrotor.yaml";
}

// The C++ side: the kernels, their output buffers and the points for inclusion (the samples of
// one call).
struct CppSide {
  tie::ProblemFile file = tie::loadProblemFile(quadrotorPath());
  tie::Problem& problem = file.problem;
  tie::ReachLibrary library =
      tie::ReachLibrary::build(problem, tie::ReachOptions::fromParams(file.config.tie));
  tie::kernels::PackedLibrary packed{library};
  tie::kernels::BatchedSampler sampler{packed, problem.state_bounds, file.config.tie.n_s};
  tie::kernels::BatchedInclusion inclusion{packed};
  tbb::task_arena arena2{2};
  std::vector<double> x = std::vector<double>(kCount * std::size_t(problem.dimension()));
  std::vector<double> t = std::vector<double>(kCount);
  std::vector<std::uint8_t> fallback = std::vector<std::uint8_t>(kCount);
  std::vector<std::int32_t> attempts = std::vector<std::int32_t>(kCount);
  std::vector<std::uint8_t> keep = std::vector<std::uint8_t>(kCount);
  std::vector<double> points_x, points_t;

  CppSide() {
    sample(1);
    points_x = x;
    points_t = t;
  }
  std::size_t sample(int threads) {
    const tie::kernels::SampleOutputView view(x, problem.dimension(), t, fallback, attempts);
    return threads == 1 ? sampler.sample(kCost, 1, 0, view)
                        : sampler.sampleParallel(kCost, 1, 0, view, &arena2);
  }
  tie::kernels::StatesView pointsView() const {
    return {std::span<const double>(points_x), problem.dimension(), kCount};
  }
  std::size_t inside(int threads) {
    if (threads == 1) {
      inclusion.include(pointsView(), points_t, kCost, keep);
    } else {
      inclusion.includeParallel(pointsView(), points_t, kCost, keep, &arena2);
    }
    return std::size_t(std::count(keep.begin(), keep.end(), std::uint8_t{1}));
  }
};

// The Python side: the module's library and the points (the samples of one call, as arrays).
struct PythonSide {
  py::object library, x, t;

  PythonSide() {
    const py::module_ tie = py::module_::import("tie");
    library = tie.attr("ReachLibrary").attr("build")(tie.attr("load_problem")(quadrotorPath()));
    const py::dict s = library.attr("sample")(kCost, kCount);
    x = s["x"];
    t = s["t"];
  }
  std::size_t sample(int threads) {
    const py::dict out = library.attr("sample")(kCost, kCount, py::arg("threads") = threads);
    return out["fallback"].attr("sum")().cast<std::size_t>();
  }
  std::size_t inside(int threads) {
    const py::object keep = library.attr("inside")(kCost, t, x, py::arg("threads") = threads);
    return keep.attr("sum")().cast<std::size_t>();
  }
};

CppSide& cpp() {
  static CppSide side;
  return side;
}

std::optional<PythonSide>& python() {
  static std::optional<PythonSide> side;
  return side;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// CPU time of the calling thread: for one thread, the whole call (kernel, allocation, page
// faults) without the time other load on the machine takes the core away.
double threadCpuMilliseconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

struct Times {
  std::vector<double> wall, cpu;
};

template <class Call>
void measure(const Call& call, std::size_t& result, Times& times) {
  const double cpu = threadCpuMilliseconds();
  const auto start = std::chrono::steady_clock::now();
  result = call();
  times.wall.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  times.cpu.push_back(threadCpuMilliseconds() - cpu);
}

void pyVsCpp(benchmark::State& state, bool sampling, int threads) {
  CppSide& c = cpp();
  if (!python()) python().emplace();
  PythonSide& p = *python();
  const auto cppCall = [&] { return sampling ? c.sample(threads) : c.inside(threads); };
  const auto pythonCall = [&] { return sampling ? p.sample(threads) : p.inside(threads); };
  Times cpp_times, python_times;
  std::size_t cpp_result = 0, python_result = 0;
  for (auto _ : state) {
    if (cpp_times.wall.size() % 2 == 0) {
      measure(cppCall, cpp_result, cpp_times);
      measure(pythonCall, python_result, python_times);
    } else {
      measure(pythonCall, python_result, python_times);
      measure(cppCall, cpp_result, cpp_times);
    }
    if (cpp_result != python_result) state.SkipWithError("C++ and Python answers differ");
  }
  state.counters["cpp_ms"] = median(cpp_times.wall);
  state.counters["python_ms"] = median(python_times.wall);
  state.counters["ratio"] = median(python_times.wall) / median(cpp_times.wall);
  if (threads == 1) {  // all of the call runs on this thread
    state.counters["cpu_ratio"] = median(python_times.cpu) / median(cpp_times.cpu);
  }
  state.counters[sampling ? "fallbacks" : "kept"] = double(cpp_result);
}

// k plans in k Python threads at once; returns the wall seconds. Every plan is the same plan
// (fixed seed and iteration budget), which the function checks.
constexpr const char* kTwoPlans = R"(
import threading, time
import tie
_problem = tie.load_problem(PROBLEM)
def plans_at_once(k):
    results = []
    threads = [threading.Thread(target=lambda: results.append(
        tie.plan(_problem, "tie", iterations=30000, seed=4))) for _ in range(k)]
    start = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    seconds = time.monotonic() - start
    if any(r.stats.to_dict() != results[0].stats.to_dict() for r in results):
        raise RuntimeError("concurrent plans differ")
    return seconds
)";

void pyTwoPlans(benchmark::State& state) {
  py::dict scope;
  scope["PROBLEM"] = quadrotorPath();
  py::exec(kTwoPlans, scope);
  const py::object plansAtOnce = scope["plans_at_once"];
  std::vector<double> one, two;
  for (auto _ : state) {  // alternating, so both see the same machine
    one.push_back(plansAtOnce(1).cast<double>());
    two.push_back(plansAtOnce(2).cast<double>());
  }
  state.counters["one_ms"] = 1e3 * median(one);
  state.counters["two_ms"] = 1e3 * median(two);
  state.counters["two_over_one"] = median(two) / median(one);
}

}  // namespace

int main(int argc, char** argv) {
  const py::scoped_interpreter interpreter;
  py::module_::import("sys").attr("path").attr("insert")(0, TIE_PYTHON_DIR);
  for (const int threads : {1, 2}) {
    for (const bool sampling : {true, false}) {
      const std::string name = std::string("BM_PyVsCpp/") + (sampling ? "sample" : "inside") +
                               "/T" + std::to_string(threads);
      benchmark::RegisterBenchmark(name.c_str(), pyVsCpp, sampling, threads)
          ->Iterations(20)
          ->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RegisterBenchmark("BM_PyTwoPlans", pyTwoPlans)
      ->Iterations(10)
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  python().reset();  // before the interpreter ends
  return 0;
}
