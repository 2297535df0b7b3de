#pragma once
// Entry points between the Eigen translation units (construction, exact engine fallbacks) and the
// Eigen-free hot-loop translation units (simd_*.cpp, possibly compiled for AVX-512).
#include <atomic>
#include <cstddef>
#include <cstdint>

#include <span>

#include "tie/kernels/batch.hpp"
#include "tie/kernels/membership.hpp"
#include "tie/kernels/packed_library.hpp"

namespace tie::kernels::detail {

// ---- batch.cpp: a kernel's checks of the views it is given (std::invalid_argument) ----
// The states have the library's dimension.
void checkDimension(const char* kernel, const StatesView& states, const PackedLibrary& lib);
// A span has `expected` entries (`per`: what one entry stands for, for the message).
void checkEntries(const char* kernel, const char* name, std::size_t size, std::size_t expected,
                  const char* per);

// ---- exact_fallback.cpp (Eigen, the engine's own code) ----
// Ellipsoid::contains of member m of forward/backward set k at x (n values). Used only for points
// whose kernel d2 is within exactWindow() of the threshold.
bool engineContains(const ReachLibrary& lib, bool forward, int k, int member, const double* x);
// The whole sample from the scalar oracle (TimeInformedSampler::sample): used only when a normal
// vector is exactly zero (probability ~2^-106), where RandomStream redraws.
void oracleSample(const ReachLibrary& lib, const double* lower, const double* upper, int n_s,
                  bool fused, double T, std::uint64_t seed, std::uint64_t index, double* x,
                  double* t, std::uint8_t* fallback, std::int32_t* attempts);

// ---- exact_math.cpp (the engine's rounding: its libm calls and Eigen's own kernels) ----
// RandomStream::normal for `count` pairs (u1 from uniformOpenZero, u2 from uniform).
void exactPairs(const double* u1, const double* u2, int count, double* c, double* s);
// VectorXd::squaredNorm of z[0 .. n).
double eigenSquaredNorm(const double* z, int n);
double scaleToBall(double w, double inv_n, double norm2);  // pow(w, 1/n) / sqrt(norm2)
// x = q + L z exactly as Ellipsoid::fromUnitBall (L column-major, columns P apart; any n).
void exactAffine(const double* q, const double* L, int n, int P, const double* z, double* x);

// ---- batch.cpp: which compiled dimension a kernel runs ----
// The hot loops are compiled for n = 2, 4, 6, 8, 10, 12 and for any n <= 64 (N = 0, rows padded
// to a multiple of 8). useFixedDimensions(false) sends every n whose rows are padded to a multiple
// of 8 (n >= 5) to the dynamic path: for tests of that path and for tie_bench to measure what the
// fixed sizes buy. Default true.
void useFixedDimensions(bool on);
int dispatchedDimension(const PackedLibrary& lib);  // lib.dimension(), or 0 for the dynamic path

// ---- simd_*.cpp ----
// Points [begin, end) of `points` against every ellipsoid of ids: out[e * points.count() + i].
void membershipRange(const PackedLibrary& lib, const StatesView& points, std::size_t begin,
                     std::size_t end, std::span<const EllipsoidRef> ids,
                     std::span<std::uint8_t> out);
// keep[i] for the vertices [begin, end) (state i of states, cost-to-come t[i]).
void inclusionRange(const PackedLibrary& lib, const StatesView& states, std::span<const double> t,
                    double T, std::size_t begin, std::size_t end, std::span<std::uint8_t> keep);
// The paper sampler's (kf, kb) pairs whose attempts provably all fail: a direct-mapped cache of
// `mask + 1` entries (a power of two), each (key << 2) | state with key = kf (K + 1) + kb + 1 and
// state 1 = doomed (the sampled member is provably disjoint from a member of the other set or
// from the state bounds: every attempt fails, the sample is a fallback), 2 = not provably. A pure
// function of the pair, filled lazily; racing threads write the same value, and a collision only
// evicts (recomputed when met again). Bounded, unlike a (K + 1)^2 table.
struct DoomedCache {
  std::atomic<std::uint64_t>* entries;
  std::size_t mask;
};

struct ProposalTable;
struct PackedProposal;
struct ProposalSource;  // sampler_tables.cpp: the engine's ProposalCache and the packed library

enum class SamplerMode { paper_member, paper_fused, uniform };

struct SamplerParams {
  const PackedLibrary* lib;
  const double* lower;
  const double* upper;
  int n_s;
  DoomedCache doomed;  // paper_member
  SamplerMode mode = SamplerMode::paper_member;
  const ProposalTable* table = nullptr;    // paper_fused, uniform: the table of this T
  const ProposalSource* source = nullptr;  // paper_fused: pairs the table lacks
  int max_candidates = 0;                  // uniform
};
// Samples [begin, end) of the batch (global stream index first + j); returns the fallback count.
std::size_t samplerRange(const SamplerParams& p, double T, std::uint64_t seed, std::uint64_t first,
                         std::size_t begin, std::size_t end, const SampleOutputView& out);
// The same for SamplerMode::paper_fused and uniform (simd_sampler_sequential.cpp).
std::size_t sequentialRange(const SamplerParams& p, double T, std::uint64_t seed,
                            std::uint64_t first, std::size_t begin, std::size_t end,
                            const SampleOutputView& out);

// ---- sampler_tables.cpp (Eigen, the engine's ProposalCache) ----
// The proposal of pair (kf, kb) for a pair the table of T does not hold (rounding at the edge of
// a grid cell): computed through the engine's cache, packed into storage of the calling thread,
// valid until its next call on that thread.
const PackedProposal& proposalOutsideTable(const ProposalSource& source, int kf, int kb);

// Approximations used by the sampler's prefilter, exposed for the accuracy test:
// log(u) for u in (0, 1]; (rho cos, rho sin) of 2 pi u2 with rho = sqrt(-2 log u1); w^(1/n).
void approxBoxMuller(const double* u1, const double* u2, double* c, double* s, std::size_t count);
void approxRoot(const double* w, double inv_n, double* r, std::size_t count);

}  // namespace tie::kernels::detail
