#pragma once
// The engine's own arithmetic, for what the hot loops must not decide or round by themselves
// (exact_fallback.cpp, exact_math.cpp: compiled like the engine, baseline ISA, Eigen). Eigen-free
// declarations, so that the vector sources can call them.
#include <cstdint>

namespace tie {
class ReachLibrary;
}

namespace tie::kernels::detail {

// ---- exact_fallback.cpp ----
// Ellipsoid::contains of member m of forward/backward set k at x (n values). Used only for points
// whose kernel d2 is within exactWindow() of the threshold.
bool engineContains(const ReachLibrary& lib, bool forward, int k, int member, const double* x);
// The whole sample from the scalar oracle (TimeInformedSampler::sample): used only when a normal
// vector is exactly zero (probability ~2^-106), where RandomStream redraws.
void oracleSample(const ReachLibrary& lib, const double* lower, const double* upper, int n_s,
                  bool fused, double T, std::uint64_t seed, std::uint64_t index, double* x,
                  double* t, std::uint8_t* fallback, std::int32_t* attempts);

// ---- exact_math.cpp: the engine's rounding, its libm calls and Eigen's own kernels ----
// RandomStream::normal for `count` pairs (u1 from uniformOpenZero, u2 from uniform).
void exactPairs(const double* u1, const double* u2, int count, double* c, double* s);
// VectorXd::squaredNorm of z[0 .. n).
double eigenSquaredNorm(const double* z, int n);
double scaleToBall(double w, double inv_n, double norm2);  // pow(w, 1/n) / sqrt(norm2)
// x = q + L z exactly as Ellipsoid::fromUnitBall (L column-major, columns P apart; any n).
void exactAffine(const double* q, const double* L, int n, int P, const double* z, double* x);

}  // namespace tie::kernels::detail
