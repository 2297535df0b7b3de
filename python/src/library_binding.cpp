// tie.ReachLibrary: the reachability library of a problem with Algorithm 1 (library.sample) and
// Algorithm 2 (library.inside) through the batched kernels, which give the scalar engine's answers
// bit for bit (kernels/include/tie/kernels/batched_sampler.hpp, batched_inclusion.hpp): so
// library.sample equals `tie sample` and library.inside `tie inside`. The kernels write straight
// into the numpy arrays returned (no per-sample Python object, no copy) and read float64
// C-contiguous inputs in place; the GIL is released while the library is built and while the
// kernels run.
#include <pybind11/stl.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <tuple>
#include <vector>

#include "arguments.hpp"
#include "bindings.hpp"
#include "tie/engine/input_reporter.hpp"
#include "tie/engine/limits.hpp"
#include "tie/engine/reach_library.hpp"
#include "tie/engine/sampler_options.hpp"
#include "tie/kernels/batched_inclusion.hpp"
#include "tie/kernels/batched_sampler.hpp"
#include "tie/kernels/packed_library.hpp"
#include "tie/planners/strategy_registry.hpp"

namespace tie::python {
namespace {

// One library with what the kernels need. Not movable: the packed library refers to `library`.
class Library {
 public:
  Library(ProblemFile file, const ReachOptions& options)
      : problem_(std::move(file.problem)),
        config_(std::move(file.config)),
        library_(ReachLibrary::build(problem_, options)),
        packed_(library_),
        inclusion_(packed_) {}
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;

  const Problem& problem() const { return problem_; }
  const PlanConfig& config() const { return config_; }
  const ReachLibrary& library() const { return library_; }
  const kernels::BatchedInclusion& inclusion() const { return inclusion_; }

  // The batched sampler for these options, made on first use. Samplers are safe to share
  // between threads (their caches are atomic or locked).
  const kernels::BatchedSampler& sampler(const SamplerOptions& o) const {
    const std::lock_guard lock(mutex_);
    auto& slot = samplers_[{int(o.sampler), int(o.proposal), o.n_s}];
    if (!slot) slot = std::make_unique<kernels::BatchedSampler>(packed_, problem_.state_bounds, o);
    return *slot;
  }

 private:
  Problem problem_;
  PlanConfig config_;
  ReachLibrary library_;
  kernels::PackedLibrary packed_;
  kernels::BatchedInclusion inclusion_;
  mutable std::mutex mutex_;
  mutable std::map<std::tuple<int, int, int>, std::unique_ptr<kernels::BatchedSampler>> samplers_;
};

using LibraryPtr = std::shared_ptr<Library>;

// Runs a kernel without the GIL (so it must touch no Python object): serial() for one thread,
// parallel(arena) with an arena of `threads` threads otherwise.
template <class Serial, class Parallel>
void runKernel(int threads, const Serial& serial, const Parallel& parallel) {
  py::gil_scoped_release released;
  if (threads <= 1) {
    serial();
  } else {
    tbb::task_arena arena(threads);
    parallel(&arena);
  }
}

LibraryPtr build(const std::shared_ptr<ProblemFile>& problem, std::optional<double> delta,
                 std::optional<double> horizon, const std::optional<py::object>& directions,
                 const std::optional<py::object>& substeps, const std::string& method) {
  ReachOptions options = ReachOptions::fromParams(problem->config.tie);
  options.method = parseReachMethod(method, "method");
  // Finite here; the library checks the rest (delta > 0, horizon > delta).
  for (const auto& [value, name] : {std::pair{delta, "delta"}, std::pair{horizon, "horizon"}}) {
    if (value && !std::isfinite(*value)) {
      fail(std::string(name) + ": must be a finite number, got " + input::numberText(*value));
    }
  }
  if (delta) options.delta = *delta;
  if (horizon) options.horizon = *horizon;
  if (directions) {
    if (options.method == ReachMethod::sphere) {
      fail("directions: applies to method 'ellipsoid' only (the sphere has none)");
    }
    options.directions = int(intArgument(*directions, "directions", limits::kDirections));
  }
  if (substeps) options.substeps = int(intArgument(*substeps, "substeps", limits::kSubsteps));
  py::gil_scoped_release released;
  return std::make_shared<Library>(*problem, options);
}

// The shape L L^T of a member from its Cholesky factor, summed in a fixed order (only the
// q <= min(i, j) terms of the lower-triangular L), so exactly symmetric and the same in every run.
// `tie reach` prints the same matrices up to their last bits: Eigen's product rounds differently
// depending on the alignment of the buffers it finds.
py::array_t<double> shapeArray(const Ellipsoid& e) {
  const Eigen::MatrixXd& L = e.chol();
  const Eigen::Index n = L.rows();
  py::array_t<double> out({n, n});
  auto S = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      double sum = 0.0;
      for (Eigen::Index q = 0; q <= j; ++q) sum += L(i, q) * L(j, q);
      S(i, j) = S(j, i) = sum;
    }
  }
  return out;
}

py::list setMembers(const ReachSet& set) {
  py::list members;
  for (const Ellipsoid& e : set.members())
    members.append(py::make_tuple(toArray(e.center()), shapeArray(e)));
  return members;
}

int gridIndex(const Library& lib, py::handle k) {
  return int(intArgument(k, "k", 0, lib.library().lastIndex()));
}

// The arguments of library.sample, checked. New sampler options (e.g. the kind of proposal) are
// new keyword arguments and new fields here.
struct SampleRequest {
  double cost = 0.0;
  std::size_t count = 0;
  std::uint64_t seed = 1;
  SamplerOptions options;  // sampler, proposal, n_s
  int threads = 1;
};

// sampler= / proposal=: the registry's options of those keys (their values and messages, as
// `tie sample --sampler` / `--proposal`) into the sampler TIE would draw with.
SamplerOptions samplerChoice(const py::handle& sampler, const py::handle& proposal, int n_s) {
  StrategyOptions choice;
  for (const auto& [key, value] : {std::pair{"sampler", sampler}, {"proposal", proposal}}) {
    const StrategyOption& option = findStrategyOption(key);
    choice.set(option, optionArgument(option, value));
  }
  return timeInformedSamplerOptions(choice, n_s);
}

py::dict sample(const Library& lib, const SampleRequest& r) {
  const auto count = static_cast<py::ssize_t>(r.count);
  const int n = lib.library().dimension();
  py::array_t<double> x({count, py::ssize_t(n)});
  py::array_t<double> t(count);
  py::array_t<bool> fallback(count);
  py::array_t<std::int32_t> attempts(count);
  const bool uniform = r.options.sampler == SamplerKind::uniform;
  py::array_t<std::int32_t> candidates(uniform ? count : 0);
  static_assert(sizeof(bool) == sizeof(std::uint8_t));  // numpy's bool is one byte, 0 or 1
  const kernels::SampleOutputView view(
      std::span<double>(x.mutable_data(), r.count * std::size_t(n)), n,
      std::span<double>(t.mutable_data(), r.count),
      std::span<std::uint8_t>(reinterpret_cast<std::uint8_t*>(fallback.mutable_data()), r.count),
      std::span<std::int32_t>(attempts.mutable_data(), r.count),
      uniform ? std::span<std::int32_t>(candidates.mutable_data(), r.count)
              : std::span<std::int32_t>());
  const kernels::BatchedSampler& sampler = lib.sampler(r.options);
  runKernel(
      r.threads, [&] { sampler.sample(r.cost, r.seed, 0, view); },
      [&](tbb::task_arena* arena) { sampler.sampleParallel(r.cost, r.seed, 0, view, arena); });
  py::dict out;
  out["x"] = x;
  out["t"] = t;
  out["fallback"] = fallback;
  out["attempts"] = attempts;
  if (uniform) out["candidates"] = candidates;
  return out;
}

std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// The shapes of library.inside's arrays: t (N,), x (N, n).
void checkShapes(const DoubleArray& t, const DoubleArray& x, int n) {
  if (t.ndim() != 1) fail("t: expected a 1-D array of costs-to-come, got shape " + shapeText(t));
  if (x.ndim() != 2 || x.shape(1) != n) {
    fail("x: expected an array of shape (N, " + std::to_string(n) + "), got shape " + shapeText(x));
  }
  if (x.shape(0) != t.shape(0)) {
    fail("t and x: " + std::to_string(t.shape(0)) + " costs-to-come for " +
         std::to_string(x.shape(0)) + " states");
  }
}

// Their values, as `tie inside` checks its rows: finite numbers, t >= 0. Checked on the copies
// the call owns and then uses: the kernels run with the GIL released, when another Python thread
// may write to the caller's arrays, so what was checked must be what is used.
void checkValues(const std::vector<double>& tv, const std::vector<double>& xv, int n) {
  for (std::size_t i = 0; i < tv.size(); ++i) {
    if (!std::isfinite(tv[i]) || tv[i] < 0.0) {
      fail("t[" + std::to_string(i) + "]: the cost-to-come must be >= 0 and finite, got " +
           input::numberText(tv[i]));
    }
  }
  for (std::size_t i = 0; i < xv.size(); ++i) {
    if (!std::isfinite(xv[i])) {
      fail("x[" + std::to_string(i / std::size_t(n)) + ", " + std::to_string(i % std::size_t(n)) +
           "]: must be a finite number, got " + input::numberText(xv[i]));
    }
  }
}

py::array_t<bool> inside(const Library& lib, double cost, const DoubleArray& t,
                         const DoubleArray& x, int threads) {
  const int n = lib.library().dimension();
  checkShapes(t, x, n);
  const std::vector<double> tv(t.data(), t.data() + t.shape(0));
  const std::vector<double> xv(x.data(), x.data() + x.shape(0) * n);
  checkValues(tv, xv, n);
  const auto count = static_cast<std::size_t>(t.shape(0));
  py::array_t<bool> keep(t.shape(0));
  const kernels::StatesView states(std::span<const double>(xv.data(), xv.size()), n, count);
  const std::span<const double> cost_to_come(tv.data(), count);
  const std::span<std::uint8_t> out(reinterpret_cast<std::uint8_t*>(keep.mutable_data()), count);
  runKernel(
      threads, [&] { lib.inclusion().include(states, cost_to_come, cost, out); },
      [&](tbb::task_arena* arena) {
        lib.inclusion().includeParallel(states, cost_to_come, cost, out, arena);
      });
  return keep;
}

}  // namespace

void addLibrary(py::module_& m) {
  py::class_<Library, LibraryPtr>(m, "ReachLibrary", R"doc(
The reachability library of a problem: sets F_k ⊇ X_f(t_k) (reachable from the start at t_k) and
B_k ⊇ X_b(t_k) (reaching the goal in t_k) on the grid t_k = k * delta, k = 0 .. K, each the
intersection of its member ellipsoids (docs/reachability.md). Made by ReachLibrary.build; sample()
is Algorithm 1, inside() Algorithm 2, both on the batched kernels with the engine's answers bit for
bit (so equal to `tie sample` and `tie inside`). Safe to use from several threads at once.
)doc")
      .def_static("build", &build, py::arg("problem"), py::kw_only(), py::arg("delta") = py::none(),
                  py::arg("horizon") = py::none(), py::arg("directions") = py::none(),
                  py::arg("substeps") = py::none(), py::arg("method") = "ellipsoid", R"doc(
Builds the library of `problem` (what `tie reach` prints). delta, horizon and directions default
to the problem's tie parameters, substeps (recursion steps per grid interval) to 10; method is
"ellipsoid" or "sphere" (the paper's hypersphere bound; no directions). The GIL is released while
it is built. ValueError for a bad value, with the engine's message.
)doc")
      .def("__repr__",
           [](const Library& l) {
             const ReachLibrary& lib = l.library();
             return "<tie.ReachLibrary of '" + l.problem().name +
                    "': " + toString(lib.options().method) + ", " +
                    std::to_string(lib.lastIndex() + 1) + " grid points of " +
                    input::numberText(lib.delta()) + " s to " + input::numberText(lib.horizon()) +
                    " s, n=" + std::to_string(lib.dimension()) + ">";
           })
      .def_property_readonly(
          "delta", [](const Library& l) { return l.library().delta(); }, "The grid spacing.")
      .def_property_readonly(
          "size", [](const Library& l) { return l.library().lastIndex() + 1; },
          "The number of grid points K + 1; forward(k) and backward(k) exist for k < size.")
      .def_property_readonly(
          "horizon", [](const Library& l) { return l.library().horizon(); },
          "The last grid time K * delta.")
      .def_property_readonly(
          "dimension", [](const Library& l) { return l.library().dimension(); },
          "The state dimension n.")
      .def_property_readonly(
          "method", [](const Library& l) { return toString(l.library().options().method); },
          "\"ellipsoid\" or \"sphere\".")
      .def_property_readonly(
          "goal_inflation", [](const Library& l) { return l.library().goalInflation(); },
          "The radius added to the goal ball for the sound tau grid (backward(0) is that ball).")
      .def_property_readonly(
          "problem",
          [](const Library& l) {
            return std::make_shared<ProblemFile>(ProblemFile{l.problem(), l.config()});
          },
          "The problem it was built for (a copy).")
      .def(
          "forward",
          [](const Library& l, py::handle k) {
            return setMembers(l.library().forward(gridIndex(l, k)));
          },
          py::arg("k"), R"doc(
F_k as its member ellipsoids E(center, shape) = {x : (x - center)^T shape^-1 (x - center) <= 1}:
a list of (center (n,), shape (n, n)) arrays, the trace-weighted member first: the sets
`tie reach` prints (the shapes L L^T up to their last bits, which `tie reach` rounds depending
on memory alignment; here they are summed in a fixed order, exactly symmetric).
)doc")
      .def(
          "backward",
          [](const Library& l, py::handle k) {
            return setMembers(l.library().backward(gridIndex(l, k)));
          },
          py::arg("k"), "B_k as its member ellipsoids, like forward(k).")
      .def(
          "sample",
          [](const Library& l, py::handle cost, py::handle count, py::handle seed,
             const std::optional<py::object>& n_s, py::handle threads, py::handle sampler,
             py::handle proposal) {
            SampleRequest r;
            r.cost = costArgument(numberArgument(cost, "cost"), "cost");
            r.count = std::size_t(intArgument(count, "count", limits::kSamples));
            r.seed = seedArgument(seed);
            r.options = samplerChoice(
                sampler, proposal,
                n_s ? int(intArgument(*n_s, "n_s", limits::kAttempts)) : l.config().tie.n_s);
            r.threads = int(intArgument(threads, "threads", limits::kThreads));
            return sample(l, r);
          },
          py::arg("cost"), py::arg("count"), py::kw_only(), py::arg("seed") = 1,
          py::arg("n_s") = py::none(), py::arg("threads") = 1, py::arg("sampler") = "paper",
          py::arg("proposal") = "member", R"doc(
`count` samples of the time-informed set for best cost `cost` (> 0): sample i uses the random
stream (seed, i), so the result is bit-identical to `tie sample PROBLEM --cost cost --count count
--seed seed --n-s n_s --sampler sampler --proposal proposal` for every `threads`.
sampler: "paper" (Algorithm 1) or "uniform" (exactly uniform over Alg. 1's support);
proposal: "member" (the paper's least-volume member) or "fused" (a region fused from all members
and the bounds). n_s (attempts before the uniform fallback) defaults to the problem's tie.n_s.
Returns a dict of numpy arrays:
  "x" (count, n) float64 the samples; "t" (count,) float64 the sampled times;
  "fallback" (count,) bool, True for a uniform sample of the state bounds (after n_s failed
  attempts; for the uniform sampler after its guard of 100 000 points);
  "attempts" (count,) int32, the successful attempt (1-based), n_s for a fallback;
  "candidates" (count,) int32, uniform sampler only: the points drawn from proposals.
The kernels write into these arrays directly, without the GIL.
)doc")
      .def(
          "lower_bound",
          [](const Library& l, const py::object& start_argument) {
            if (start_argument.is_none()) return l.library().lowerBound(l.problem().start);
            const std::optional<DoubleArray> start = arrayArgument(start_argument, "start");
            if (start->ndim() != 1 || start->shape(0) != l.library().dimension()) {
              fail("start: expected a state of shape (" + std::to_string(l.library().dimension()) +
                   ",), got shape " + shapeText(*start));
            }
            const Eigen::VectorXd x =
                Eigen::Map<const Eigen::VectorXd>(start->data(), start->shape(0));
            for (Eigen::Index i = 0; i < x.size(); ++i) {
              if (!std::isfinite(x[i]))
                fail("start[" + std::to_string(i) + "]: must be a finite number, got " +
                     input::numberText(x[i]));
            }
            return l.library().lowerBound(x);
          },
          py::arg("start") = py::none(), R"doc(
The library's lower bound on the cost from `start` (default: the problem's start) to the goal:
delta * min{k : start in backward(k)}, the smallest best cost for which Algorithm 2 keeps the
start itself; -1 if no backward set contains it. ReachLibrary::lowerBound.
)doc")
      .def(
          "inside",
          [](const Library& l, py::handle cost, py::handle t, py::handle x, py::handle threads) {
            return inside(l, costArgument(numberArgument(cost, "cost"), "cost"),
                          arrayArgument(t, "t"), arrayArgument(x, "x"),
                          int(intArgument(threads, "threads", limits::kThreads)));
          },
          py::arg("cost"), py::arg("t"), py::arg("x"), py::kw_only(), py::arg("threads") = 1,
          R"doc(
Algorithm 2 (sound tau grid) for N candidate vertices: x (N, n) the states, t (N,) their
costs-to-come (>= 0). Returns an (N,) bool array, True where the vertex is kept: t <= cost and
x in B_k for some k = 0 .. ceil((cost - t) / delta) (kept too when that reaches past the
library), the same answers as `tie inside`. float64 C-contiguous arrays are read in place, others
converted once; the GIL is released while the kernel runs.
)doc");
}

}  // namespace tie::python
