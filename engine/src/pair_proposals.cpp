#include "tie/engine/pair_proposals.hpp"

#include <math.h>  // lgamma_r (POSIX)

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tie/engine/ball_sampler.hpp"
#include "tie/engine/ellipsoid_fusion.hpp"
#include "tie/engine/sampler_options.hpp"

namespace tie {

std::string toString(ProposalKind kind) {
  return kind == ProposalKind::automatic ? "auto"
         : kind == ProposalKind::member  ? "member"
                                         : "fused";
}

std::string toString(SamplerKind kind) {
  return kind == SamplerKind::paper ? "paper" : "uniform";
}

double logVolume(const Ellipsoid& e) {
  const double n = e.dimension();
  // lgamma_r, not std::lgamma: lgamma writes the global signgam, a data race when the proposals
  // of a table are fused on several threads (ThreadSanitizer found it); the value is the same.
  int sign = 0;
  return 0.5 * n * std::log(std::numbers::pi) - ::lgamma_r(0.5 * n + 1.0, &sign) + 0.5 * e.logDet();
}

void Proposal::draw(RandomStream& rng, Eigen::VectorXd& x) const {
  if (ellipsoid) {
    Eigen::VectorXd z(ellipsoid->dimension());
    sampleUnitBall(rng, z);
    x = ellipsoid->fromUnitBall(z);
  } else {
    x = sampleBox(rng, box->lower, box->upper);
  }
}

bool Proposal::contains(const Eigen::VectorXd& x) const {
  if (ellipsoid) return ellipsoid->normalizedDistance2(x) <= 1.0;
  return box && box->contains(x);
}

namespace {

// Both shapes for the pair's members (see the header) and the smaller one.
FusedRegion fuseRegion(const ReachSet& F, const ReachSet& B, const Box& bounds) {
  std::vector<const Ellipsoid*> members;
  for (const Ellipsoid& e : F.members()) members.push_back(&e);
  for (const Ellipsoid& e : B.members()) members.push_back(&e);
  FusedRegion r;
  std::optional<Ellipsoid> fused = fuseIntersection(members, &bounds);
  if (!fused) return r;
  // The box: every member's bounding box holds its points up to the membership slack.
  Box box = bounds;
  members.push_back(&*fused);
  for (const Ellipsoid* e : members) {
    const Eigen::MatrixXd Q = e->shape();
    for (Eigen::Index d = 0; d < box.lower.size(); ++d) {
      const double h = std::sqrt(Q(d, d) * (1.0 + kMembershipSlack)) * (1.0 + kFusionInflation);
      box.lower[d] = std::max(box.lower[d], e->center()[d] - h);
      box.upper[d] = std::min(box.upper[d], e->center()[d] + h);
    }
  }
  double log_box = 0.0;
  for (Eigen::Index d = 0; d < box.lower.size(); ++d) {
    if (!(box.upper[d] > box.lower[d])) return r;  // the members' boxes do not meet
    log_box += std::log(box.upper[d] - box.lower[d]);
  }
  const double log_ellipsoid = logVolume(*fused);
  if (log_box < log_ellipsoid) {
    r.shape = FusedRegion::Shape::box;
    r.box = std::move(box);
    r.log_volume = log_box;
  } else {
    r.shape = FusedRegion::Shape::ellipsoid;
    r.ellipsoid = std::move(*fused);
    r.log_volume = log_ellipsoid;
  }
  return r;
}

}  // namespace

ProposalCache::ProposalCache(const ReachLibrary& library, Box state_bounds, ProposalKind kind,
                             std::size_t capacity)
    : library_(&library),
      bounds_(std::move(state_bounds)),
      kind_(kind),
      capacity_(std::max<std::size_t>(capacity, 1)) {
  if (kind == ProposalKind::automatic) {
    throw std::invalid_argument("ProposalCache: ProposalKind::automatic (resolve it first)");
  }
}

Proposal ProposalCache::get(int i, int j) const {
  const ReachSet& F = library_->forward(i);
  const ReachSet& B = library_->backward(j);
  Proposal p;
  if (kind_ == ProposalKind::member) {
    // The paper: sample the smaller set's least-volume member (ties: the forward set).
    p.skip_forward = F.logDet() <= B.logDet();
    const ReachSet& source = p.skip_forward ? F : B;
    p.skip = source.smallestIndex();
    p.ellipsoid = &source.smallest();
    p.log_volume = logVolume(*p.ellipsoid);
    return p;
  }
  const std::uint64_t key = (std::uint64_t(std::uint32_t(i)) << 32) | std::uint32_t(j);
  std::shared_ptr<const FusedRegion> region;
  {
    const std::shared_lock lock(mutex_);
    if (const auto it = fused_.find(key); it != fused_.end()) region = it->second;
  }
  if (!region) {
    region = std::make_shared<const FusedRegion>(fuseRegion(F, B, bounds_));
    const std::unique_lock lock(mutex_);
    if (fused_.size() >= capacity_) fused_.clear();
    // Another thread may have computed the same pair meanwhile: the values are equal.
    fused_.emplace(key, region);
  }
  if (region->shape == FusedRegion::Shape::ellipsoid) p.ellipsoid = &region->ellipsoid;
  if (region->shape == FusedRegion::Shape::box) p.box = &region->box;
  p.log_volume = region->log_volume;
  p.owner = std::move(region);
  return p;
}

bool ProposalCache::accepts(int i, int j, const Proposal& p, const Eigen::VectorXd& x) const {
  if (!bounds_.contains(x)) return false;
  const ReachSet& F = library_->forward(i);
  const ReachSet& B = library_->backward(j);
  if (p.skip < 0) return F.contains(x) && B.contains(x);
  return p.skip_forward ? F.containsExcept(x, p.skip) && B.contains(x)
                        : B.containsExcept(x, p.skip) && F.contains(x);
}

std::size_t ProposalCache::size() const {
  const std::shared_lock lock(mutex_);
  return fused_.size();
}

std::vector<GridPair> gridPairs(const ReachLibrary& library, double T) {
  // near(t) switches at t = (k + 1/2) delta, near(T - t) at t = T - (k + 1/2) delta.
  const double delta = library.delta();
  std::vector<double> cuts{0.0, T};
  for (int k = 0; (k + 0.5) * delta < T; ++k) {
    cuts.push_back((k + 0.5) * delta);
    cuts.push_back(T - (k + 0.5) * delta);
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<GridPair> pairs;
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const double a = cuts[c], b = cuts[c + 1];
    if (!(b > a)) continue;
    const double mid = 0.5 * (a + b);
    const int i = library.nearestIndex(mid), j = library.nearestIndex(T - mid);
    if (!pairs.empty() && pairs.back().i == i && pairs.back().j == j) {
      pairs.back().t_end = b;  // the same pair on both sides of a cut (clamping)
    } else {
      pairs.push_back({i, j, a, b});
    }
  }
  return pairs;
}

}  // namespace tie
