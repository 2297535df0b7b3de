#pragma once
// Batched Alg. 1, the state both group drivers share: the sampler's constants, one sample's slot
// (its grid pair, sampled set, error margins, member hints) and its set-up before the first
// attempt (simd_sampler_slot.cpp). A file of its own because the drivers (lane layout and dynamic
// dimension) and the per-attempt tests all read it and nothing else of each other.
#ifndef TIE_ISA_NS
#error "sampler_slot.hpp belongs to the ISA region: include it after isa_begin.hpp"
#endif

#include "simd.hpp"

namespace tie::kernels::detail::TIE_ISA_NS {

inline constexpr int kGroup = 64;        // samples evaluated together, attempt by attempt
inline constexpr double kEpsZ = 1e-10;   // bound on ||z_approx - z|| in the unit ball
inline constexpr double kRound = 1e-13;  // relative rounding allowance of a length-n dot product
inline constexpr int kMaxPairs = 33;     // pairs one attempt touches, n <= 64

// Everything a group needs from BatchedSampler, plus derived membership thresholds.
struct Sampler {
  const PackedLibrary& lib;
  const double* lo;
  const double* hi;
  int n_s, n, P;
  double inv_n, thr, win, sqrt_thr_win, sqrt_thr_mwin;
  const SamplerParams& params;  // mode (paper_member or paper_fused), doomed cache, table
};

struct Slot {
  std::size_t j = 0;  // position in the output batch (its stream is first + j)
  double t = 0.0;
  int kf = 0, kb = 0;
  // The set tested with a skip (member proposals: the one sampled from; fused: forward, nothing
  // skipped) and the other set.
  bool from_forward = true;
  int src_k = 0, src_skip = 0;
  // The sampled ellipsoid x = q + L z: its centre q (P values) and factor L (n x P, column-major).
  const double* sampled_center = nullptr;
  const double* sampled_factor = nullptr;
  double point_error = 0.0;  // bound on |x_approx - x| (2-norm)
  // The squared radii of both sets' bounding balls (their tightest member's), inflated by
  // point_error.
  double forward_ball2 = 0.0, backward_ball2 = 0.0;
  // A member of that set certainly rejects the exact point when its d2 at the approximate point
  // exceeds *_lim, and certainly holds it when below *_in_lim (memberLimits).
  double forward_lim = 0.0, forward_in_lim = 0.0, backward_lim = 0.0, backward_in_lim = 0.0;
  int hint_other = -1, hint_src = -1;  // members that rejected the previous attempt
};

// std::lround for x >= 0 (ReachLibrary::nearestIndex), without the libm call: x - trunc(x) is
// exact.
inline int nearestStep(double x) {
  const double r = std::trunc(x);
  return static_cast<int>(r) + (x - r >= 0.5 ? 1 : 0);
}

// The set-up of sample j: t from word 0 of block 0 of its stream (word0), the grid pair, the
// sampled ellipsoid, the error margins; writes out.t()[j]. kDraw: the attempts follow; kDoomed:
// every attempt provably fails (the sample is a fallback); kAlone: the pair's fused proposal is
// a box or empty, whose draws the drivers do not lay out: sampleAlone does the sample.
enum SlotStart { kDraw, kDoomed, kAlone };
SlotStart initSlot(const Sampler& s, double T, std::size_t j, std::uint64_t word0, Slot& sl,
                   const SampleOutputView& out);
// Sample j of the batch on its own (simd_sampler_sequential.cpp); 1 for a fallback.
std::size_t sampleAlone(const SamplerParams& p, double T, std::uint64_t seed, std::uint64_t first,
                        std::size_t j, const SampleOutputView& out);

// The packed proposal of pair (kf, kb) in the paper table of p (or computed outside it, rare).
inline const PackedProposal& paperProposal(const SamplerParams& p, int kf, int kb) {
  const ProposalTable& tab = *p.table;
  if (kf + 1 < int(tab.first_of_kf.size())) {
    for (int e = tab.first_of_kf[std::size_t(kf)]; e < tab.first_of_kf[std::size_t(kf) + 1]; ++e) {
      if (tab.pairs[std::size_t(e)].kb == kb) return tab.pairs[std::size_t(e)];
    }
  }
  return proposalOutsideTable(*p.source, kf, kb);
}

// True if no attempt of a sample with grid pair (kf, kb) can succeed (see the definition).
bool provablyDoomed(const Sampler& s, int kf, int kb);

}  // namespace tie::kernels::detail::TIE_ISA_NS
