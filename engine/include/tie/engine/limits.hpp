#pragma once
// The table of tie's limits: the largest inputs it accepts, checked before any work starts
// (docs/problem-files.md, "Limits"; docs/cli.md). They keep every run finite in memory and time
// and keep the arithmetic of the reachability library inside double range: the library stores
// grid points x (1 + directions) ellipsoids of n x n factors, forward and backward, and its
// recursion takes grid points x substeps steps per family.
//
// Every front end (the CLI's options, the Python module's arguments, the OMPL planner's
// parameters, the study's axes) translates its input and checks it against these rows, through
// IntegerLimit::check / RealLimit::check or, for text, the CLI's parsers that take a row: no
// front end writes a limit of its own (tools/checks/check_limits.py fails on a literal range in
// one).
#include <cstdint>
#include <string>
#include <string_view>

namespace tie {

// An inclusive range of integers.
struct IntegerLimit {
  std::int64_t min, max;

  constexpr bool contains(std::int64_t v) const { return v >= min && v <= max; }
  // "from 1 to 256"
  std::string rangeText() const;
  // InputError "<name>: must be an integer from <min> to <max>, got <value>" unless contained.
  std::int64_t check(std::int64_t value, std::string_view name) const;
};

// A range of reals, [min, max] or (min, max] (min_open); values must be finite.
struct RealLimit {
  double min, max;
  bool min_open = false;

  constexpr bool contains(double v) const {
    return (min_open ? v > min : v >= min) && v <= max;  // false for nan; +-inf are outside
  }
  // "> 0 and at most 1e6", "from 0 to 1"
  std::string rangeText() const;
  // InputError "<name>: must be <rangeText()>, got <value>" unless contained.
  double check(double value, std::string_view name) const;
};

namespace limits {

// ---- problems (docs/problem-files.md, "Limits") ----
// State and control dimension.
inline constexpr IntegerLimit kDimension{1, 64};
// Magnitude of every real entry of a problem (matrices, vectors, bounds, radii, steps): the
// library squares and multiplies them, so larger values overflow or make its Cholesky fail.
inline constexpr double kMagnitude = 1e15;
// The Gronwall bound on how far the reachable sets extend over the library's horizon H,
// e^(||A|| H) (|start| + |goal.center| + goal.radius) + (e^(||A|| H) - 1) / ||A|| (||B|| u_max +
// |c|): the library squares it (shapes), so it must stay far inside double range.
inline constexpr double kReachRadius = 1e130;
// Problem files are read up to this size (16 MiB: far above any sensible problem).
inline constexpr std::int64_t kProblemFileBytes = std::int64_t{16} << 20;

// ---- the reachability library and the samplers ----
// Grid points of the library, ceil(horizon / delta) + 1.
inline constexpr std::int64_t kGridPoints = 100'000;
// Direction-tight ellipsoids per grid point (tie.directions, --directions, directions=).
inline constexpr IntegerLimit kDirections{0, 1000};
// Recursion steps per grid interval (--substeps).
inline constexpr IntegerLimit kSubsteps{1, 10'000};
// Stored factor entries, grid points x (1 + directions) x n^2 (each set is stored forward and
// backward, as a factor and its inverse: 32 bytes per entry, 512 MiB at the limit).
inline constexpr std::int64_t kLibraryEntries = std::int64_t(1) << 24;
// Recursion steps of one library, grid points x substeps x (1 + directions).
inline constexpr std::int64_t kRecursionSteps = 10'000'000;
// Attempts per time-informed sample (tie.n_s, --n-s, n_s=).
inline constexpr IntegerLimit kAttempts{1, 100'000};
// Samples drawn by one call (tie sample --count, ReachLibrary.sample's count).
inline constexpr IntegerLimit kSamples{1, 10'000'000};
// Points decided by one call of Alg. 2 (tie inside's rows, ReachLibrary.inside's states).
inline constexpr IntegerLimit kPoints{1, 10'000'000};
// A points file of `tie inside` is read up to this size (1 GiB).
inline constexpr std::int64_t kPointsFileBytes = std::int64_t{1} << 30;

// ---- planning ----
// Propagation steps per control (planner.min_steps, planner.max_steps).
inline constexpr IntegerLimit kStepsPerControl{1, 100'000};
// Samples per planner round (--batch, batch=).
inline constexpr IntegerLimit kBatch{1, 1 << 16};
// Worker threads of a run (--threads, threads=).
inline constexpr IntegerLimit kThreads{1, 256};
// Iteration (sample) budget of a run.
inline constexpr IntegerLimit kIterations{1, 1'000'000'000'000};
// Time budget of a run, seconds.
inline constexpr RealLimit kSeconds{0.0, 1e6, true};
// Vertices of a planner's tree (ids are 32-bit), and the memory its tree and witnesses may take:
// a run stops (PlanResult::stopped says why) when the next round could exceed either. The
// memory estimate per vertex is BatchSST's vertexBytes(n, m) (about 8 (2n + m) + 64 bytes).
inline constexpr std::int64_t kVertices = std::int64_t{1} << 30;
inline constexpr std::int64_t kTreeBytes = std::int64_t{8} << 30;

// ---- steering (zoh_steering.hpp) ----
// Steps of one ZohSteering search (max_steps, tie bound --max-steps): the search may solve an LP
// for every N up to it.
inline constexpr IntegerLimit kSteerSteps{0, 5000};
// Matrix entries of the steering LP at max_steps, max_steps x n x (n + 2 m + 1) (CLP keeps a
// row and a column copy, about 24 bytes per entry: 100 MiB at the limit).
inline constexpr std::int64_t kSteerEntries = std::int64_t(1) << 22;

// ---- studies ----
// Arrays and objects nested inside each other in a study's JSON files (a task list nests five).
inline constexpr std::int64_t kJsonDepth = 32;
// A file of a study folder that tie reads back (the header, a trial record, the task list,
// results.csv for --verify) is read up to this size (256 MiB): a record of the longest time
// budget holds 2e6 snapshots, about 200 MB; a larger file is not one tie wrote.
inline constexpr std::int64_t kStudyFileBytes = std::int64_t{256} << 20;
// Bytes of a problem name or planner label in a study: each names a folder (trials/<problem>/,
// trials/<problem>/<label>/) and the problem a file, "<problem>.log" and its temporary
// "<problem>.log.tmp.<pid>", all within a file name's 255 bytes (NAME_MAX).
inline constexpr IntegerLimit kStudyName{1, 200};
// Bytes of the longest path a study writes (PATH_MAX is 4096 with the terminating zero): the
// study folder's own path bounds what is left for the names under it.
inline constexpr std::int64_t kStudyPathBytes = 4095;
// Trials per planner and problem.
inline constexpr IntegerLimit kTrials{1, 100'000};
// Trials run at once by the local executor.
inline constexpr IntegerLimit kJobs{1, 256};
// Slurm array tasks running at once (%N of sbatch --array).
inline constexpr IntegerLimit kSlurmRunning{1, 100'000};
// A Slurm task's time limit, seconds: one minute to 365 days.
inline constexpr IntegerLimit kSlurmSeconds{60, 365 * 86'400};
// Array tasks of one Slurm submission (trials are grouped into at most this many tasks).
inline constexpr IntegerLimit kSlurmTasks{1, 1000};
// The index of one task (tie study --run-task, what an array task runs): any int, then checked
// against the study's task list.
inline constexpr IntegerLimit kSlurmTaskIndex{0, 2'147'483'647};

}  // namespace limits

// The names the engine's checks have always used for the problem limits.
inline constexpr int kMaxDimension = int(limits::kDimension.max);
inline constexpr double kMaxMagnitude = limits::kMagnitude;
inline constexpr double kMaxReachRadius = limits::kReachRadius;
inline constexpr std::int64_t kMaxGridPoints = limits::kGridPoints;
inline constexpr int kMaxDirections = int(limits::kDirections.max);
inline constexpr int kMaxSubsteps = int(limits::kSubsteps.max);
inline constexpr std::int64_t kMaxLibraryEntries = limits::kLibraryEntries;
inline constexpr std::int64_t kMaxRecursionSteps = limits::kRecursionSteps;
inline constexpr int kMaxAttempts = int(limits::kAttempts.max);
inline constexpr int kMaxStepsPerControl = int(limits::kStepsPerControl.max);
inline constexpr int kMaxSteerSteps = int(limits::kSteerSteps.max);
inline constexpr std::int64_t kMaxSteerEntries = limits::kSteerEntries;

}  // namespace tie
