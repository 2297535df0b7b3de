// The Python module's overhead (docs/python.md, "Speed"): the same Alg. 1 and Alg. 2 calls on
// quadrotor made in C++ with the batched kernels the module runs, and through the module from an
// embedded interpreter (tie_bench_python; needs TIE_BUILD_PYTHON):
//   BM_PyVsCpp/sample/T<k>  library.sample(6, 10**6, threads=k)
//   BM_PyVsCpp/inside/T<k>  library.inside(6, t, x, threads=k) for those 10^6 samples
// Every iteration makes the C++ call and the Python call back to back (in alternating order), so
// both see the same machine; the counters are the median wall times of each (cpp_ms,
// python_ms) and their ratio python / cpp. The C++ side is the kernel alone: it writes into
// buffers allocated (and touched) once and reuses one task arena, while the module allocates its
// result arrays and makes an arena per call; everything the module adds counts against it.
#include <pybind11/embed.h>
#include <tbb/task_arena.h>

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
  tie::Problem problem = tie::loadProblem(quadrotorPath());
  tie::ReachLibrary library = tie::ReachLibrary::build(problem);
  tie::kernels::PackedLibrary packed{library};
  tie::kernels::BatchedSampler sampler{packed, problem.state_bounds, problem.tie.n_s};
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
    const tie::kernels::SampleBatchView view{x.data(), t.data(), fallback.data(), attempts.data(),
                                             kCount};
    return threads == 1 ? sampler.sample(kCost, 1, 0, view)
                        : sampler.sampleParallel(kCost, 1, 0, view, &arena2);
  }
  std::size_t inside(int threads) {
    if (threads == 1) {
      inclusion.include(points_x, points_t, kCost, keep);
    } else {
      inclusion.includeParallel(points_x, points_t, kCost, keep, &arena2);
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

template <class Call>
double millisecondsOf(const Call& call, std::size_t& result) {
  const auto start = std::chrono::steady_clock::now();
  result = call();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void pyVsCpp(benchmark::State& state, bool sampling, int threads) {
  CppSide& c = cpp();
  if (!python()) python().emplace();
  PythonSide& p = *python();
  const auto cppCall = [&] { return sampling ? c.sample(threads) : c.inside(threads); };
  const auto pythonCall = [&] { return sampling ? p.sample(threads) : p.inside(threads); };
  std::vector<double> cpp_ms, python_ms;
  std::size_t cpp_result = 0, python_result = 0;
  for (auto _ : state) {
    if (cpp_ms.size() % 2 == 0) {
      cpp_ms.push_back(millisecondsOf(cppCall, cpp_result));
      python_ms.push_back(millisecondsOf(pythonCall, python_result));
    } else {
      python_ms.push_back(millisecondsOf(pythonCall, python_result));
      cpp_ms.push_back(millisecondsOf(cppCall, cpp_result));
    }
    if (cpp_result != python_result) state.SkipWithError("C++ and Python answers differ");
  }
  state.counters["cpp_ms"] = median(cpp_ms);
  state.counters["python_ms"] = median(python_ms);
  state.counters["ratio"] = median(python_ms) / median(cpp_ms);
  state.counters[sampling ? "fallbacks" : "kept"] = double(cpp_result);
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
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  python().reset();  // before the interpreter ends
  return 0;
}
