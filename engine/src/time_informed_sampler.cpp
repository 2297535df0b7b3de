#include "tie/engine/time_informed_sampler.hpp"

#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/sampler_options.hpp"

namespace tie {

int sampleIntersection(const ReachSet& F, const ReachSet& B, const Box& bounds, int attempts,
                       RandomStream& rng, Eigen::VectorXd& x) {
  // Sample the smaller set, test the other. With intersections of ellipsoids, the member of least
  // volume among both sets is sampled and every other member is tested: rejection sampling of
  // F ∩ B from its tightest single bound, so accepted points are uniform over F ∩ B.
  const bool from_forward = F.logDet() <= B.logDet();
  const ReachSet& source = from_forward ? F : B;
  const ReachSet& other = from_forward ? B : F;
  const Ellipsoid& sampled = source.smallest();
  Eigen::VectorXd z(sampled.dimension());
  for (int attempt = 1; attempt <= attempts; ++attempt) {
    sampleUnitBall(rng, z);
    x = sampled.fromUnitBall(z);
    if (bounds.contains(x) && source.containsExcept(x, source.smallestIndex()) &&
        other.contains(x)) {
      return attempt;
    }
  }
  return 0;
}

TimeInformedSampler::TimeInformedSampler(const ReachLibrary& library, Box state_bounds, int n_s)
    : TimeInformedSampler(library, std::move(state_bounds), n_s, ProposalKind::member) {}

TimeInformedSampler::TimeInformedSampler(const ReachLibrary& library, Box state_bounds, int n_s,
                                         ProposalKind proposal)
    : library_(&library),
      n_s_(n_s),
      proposals_(library, std::move(state_bounds), resolveProposal(SamplerKind::paper, proposal)) {}

InformedSample TimeInformedSampler::sample(double T, std::uint64_t seed, std::uint64_t index) {
  RandomStream rng(seed, index);
  return sample(T, rng);
}

InformedSample TimeInformedSampler::sample(double T, RandomStream& rng) {
  ++calls_;
  InformedSample out;
  out.t = rng.uniform(0.0, T);  // line 2: t ~ U[0, T]
  const int i = library_->nearestIndex(out.t), j = library_->nearestIndex(T - out.t);
  const Box& bounds = proposals_.bounds();
  if (proposals_.kind() == ProposalKind::member) {
    const int attempt =
        sampleIntersection(library_->forward(i), library_->backward(j), bounds, n_s_, rng, out.x);
    out.candidates = attempt > 0 ? attempt : n_s_;
    if (attempt > 0) {
      out.attempts = attempt;
      return out;
    }
  } else if (const Proposal p = proposals_.get(i, j); !p.empty()) {
    // Lines 3-13 with the fused proposal: every member of both sets is tested.
    for (int attempt = 1; attempt <= n_s_; ++attempt) {
      p.draw(rng, out.x);
      out.candidates = attempt;
      if (proposals_.accepts(i, j, p, out.x)) {
        out.attempts = attempt;
        return out;
      }
    }
  }
  // Lines 14-15: uniform fallback over the state space.
  ++fallbacks_;
  out.x = sampleBox(rng, bounds.lower, bounds.upper);
  out.fallback = true;
  out.attempts = n_s_;
  return out;
}

}  // namespace tie
