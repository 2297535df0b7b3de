#pragma once
// What the batched samplers draw from, for one cost T: the grid pairs' proposals of the engine's
// ProposalCache (pair_proposals.hpp) packed for the kernels, and for the uniform sampler the
// pairs of S(T) in t order with their cumulative proposal volumes and the structure of arrays
// over pairs that its coverage test (is x in an earlier pair's F ∩ B?) scans. Built once per T by
// sampler_tables.cpp (Eigen, the engine's own objects) before the parallel phase; read-only in
// it. Eigen-free, so that the vector sources can read it (isa_prelude.hpp).
#include <cstdint>
#include <vector>

#include "tie/kernels/aligned.hpp"

namespace tie::kernels::detail {

// One grid pair's proposal (tie::Proposal): an ellipsoid x = q + L z, a box, or nothing (the
// fusion certified F_kf ∩ B_kb ∩ bounds empty).
struct PackedProposal {
  enum Shape : std::uint8_t { kEmpty, kEllipsoid, kBox };
  Shape shape = kEmpty;
  int kf = 0, kb = 0;
  // Member proposals: member `skip` of forward(kf) (skip_forward) or backward(kb) is the sampled
  // one and needs no test; -1 for fused proposals (every member of both sets is tested).
  bool skip_forward = false;
  int skip = -1;
  const double* q = nullptr;   // ellipsoid: centre (P values, zero padded)
  const double* L = nullptr;   // ellipsoid: factor, column-major, columns P apart
  const double* lo = nullptr;  // box: n values each
  const double* hi = nullptr;
  double factor_norm = 0.0;  // ellipsoid: ||L||_F and max_i |q_i| (the prefilter's margins)
  double center_abs_max = 0.0;
};

struct ProposalTable {
  double T = 0.0;
  // paper + fused: the pairs Alg. 1 can meet for T, sorted by (kf, kb), those of forward index
  // kf at [first_of_kf[kf], first_of_kf[kf + 1]). uniform: the pairs of S(T) (gridPairs) in t
  // order.
  std::vector<PackedProposal> pairs;
  std::vector<int> first_of_kf;
  // uniform: UniformPairTable::cumulative() (its total is the last entry), and the t each pair
  // reports (the middle of its interval).
  std::vector<double> cumulative;
  std::vector<double> t_mid;
  // uniform, the coverage test: pair p in lane p (padded_pairs = pairs rounded up to 16; padding
  // lanes never pass). For F = forward(kf) and B = backward(kb) of the pair: centres [n][Qp],
  // bounding-box half-widths [n][Qp], member 0's L^-1 lower triangle [n(n+1)/2][Qp] (as in
  // PackedSets), the tightest bounding ball and the inner ball [Qp].
  int padded_pairs = 0;
  AlignedVector<double> f_center, b_center, f_half, b_half, f_first, b_first;
  AlignedVector<double> f_outer2, b_outer2, f_inner2, b_inner2;
  // Storage of the fused ellipsoids' and boxes' numbers.
  AlignedVector<double> storage;

  bool empty() const { return cumulative.empty() || !(cumulative.back() > 0.0); }
};

}  // namespace tie::kernels::detail
