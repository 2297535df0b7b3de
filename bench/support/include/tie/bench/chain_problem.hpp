#pragma once
// A problem of any even dimension built in code, for the kernels at dimensions no shipped problem
// has (the compile-time sizes n = 10, 12 and the dynamic path): n / 2 independent double
// integrators (chains of two integrators, x' = v, v' = u, u in [-1, 1]), positions in [-5, 5],
// velocities in [-3, 3], from (-2, 0, ..., 0) to the unit ball around (2, 0, ..., 0), library
// horizon 10 s. Like eightd without its damping, so n = 8 compares the two.
#include "tie/engine/problem.hpp"
#include "tie/engine/reach_library.hpp"

namespace tie::bench {

// Throws std::invalid_argument unless n is even and in [2, kMaxDimension].
Problem chainOfIntegrators(int n);
// Its library options: a 10 s horizon, the rest the defaults.
ReachOptions chainReachOptions();

}  // namespace tie::bench
