#pragma once
// The largest inputs tie accepts, checked before any work starts (docs/problem-files.md,
// "Limits"; README's CLI reference). They keep every run finite in memory and time and keep the
// arithmetic of the reachability library inside double range: the library stores
// grid points x (1 + directions) ellipsoids of n x n factors, forward and backward, and its
// recursion takes grid points x substeps steps per family.
#include <cstdint>

namespace tie {

// State and control dimension.
inline constexpr int kMaxDimension = 64;
// Magnitude of every real entry of a problem (matrices, vectors, bounds, radii, steps): the
// library squares and multiplies them, so larger values overflow or make its Cholesky fail.
inline constexpr double kMaxMagnitude = 1e15;
// The Gronwall bound on how far the reachable sets extend over the library's horizon H,
// e^(||A|| H) (|start| + |goal.center| + goal.radius) + (e^(||A|| H) - 1) / ||A|| (||B|| u_max +
// |c|): the library squares it (shapes), so it must stay far inside double range.
inline constexpr double kMaxReachRadius = 1e130;
// Grid points of the library, ceil(horizon / delta) + 1.
inline constexpr std::int64_t kMaxGridPoints = 100'000;
// Direction-tight ellipsoids per grid point.
inline constexpr int kMaxDirections = 1000;
// Recursion steps per grid interval.
inline constexpr int kMaxSubsteps = 10'000;
// Stored factor entries, grid points x (1 + directions) x n^2 (each set is stored forward and
// backward, as a factor and its inverse: 32 bytes per entry, 512 MiB at the limit).
inline constexpr std::int64_t kMaxLibraryEntries = std::int64_t(1) << 24;
// Recursion steps of one library, grid points x substeps x (1 + directions).
inline constexpr std::int64_t kMaxRecursionSteps = 10'000'000;
// Attempts per time-informed sample (tie.n_s, --n-s).
inline constexpr int kMaxAttempts = 100'000;
// Propagation steps per control (planner.max_steps).
inline constexpr int kMaxStepsPerControl = 100'000;
// Steps of one ZohSteering search (max_steps, tie bound --max-steps): the search may solve an LP
// for every N up to it.
inline constexpr int kMaxSteerSteps = 5000;
// Matrix entries of the steering LP at max_steps, max_steps x n x (n + 2 m + 1) (CLP keeps a
// row and a column copy, about 24 bytes per entry: 100 MiB at the limit).
inline constexpr std::int64_t kMaxSteerEntries = std::int64_t(1) << 22;

}  // namespace tie
