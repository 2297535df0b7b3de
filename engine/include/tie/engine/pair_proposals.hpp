#pragma once
// What Alg. 1 draws from for a grid pair (F_i, B_j) = (forward(i), backward(j)):
//   member: the member ellipsoid of least volume among both sets (the paper's choice; accepted
//           draws are tested against every other member),
//   fused:  the smaller of two regions that contain F_i ∩ B_j ∩ state bounds: the ellipsoid
//           fused from all members of both sets and the bounds (ellipsoid_fusion.hpp; never
//           larger than the member proposal), and the box = state bounds ∩ the bounding boxes of
//           every member and of the fused ellipsoid. Where many shallow constraints (the faces of
//           the bounds, members that shave caps) cut the sets, no single ellipsoid can follow
//           them and the box wins (eightd's decoupled axes); elsewhere the ellipsoid does.
//           Accepted draws are tested against every member of both sets and the bounds. Either
//           shape can certify that the pair's intersection is empty.
// Either way an accepted draw is uniform over F_i ∩ B_j ∩ bounds: rejection from a region that
// contains it.
//
// ProposalCache computes fused proposals lazily, once per pair, and is safe to use from several
// threads. It is bounded: beyond `capacity` pairs it forgets them all and starts again (a fused
// proposal is a pure function of the pair, so forgetting costs time, never changes a sample).
#include <cstdint>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "tie/engine/ellipsoid.hpp"
#include "tie/engine/problem.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/engine/reach_library.hpp"

namespace tie {

// What a sampler draws from per grid pair: the paper's least-volume member, a region fused from
// all members and the bounds, or (automatic, when none is chosen) the sampler's own default,
// which resolveProposal in sampler_options.hpp decides.
enum class ProposalKind { member, fused, automatic };
std::string toString(ProposalKind kind);  // "member", "fused", "auto"

// A fused proposal as computed once per pair.
struct FusedRegion {
  enum class Shape { empty, ellipsoid, box };
  Shape shape = Shape::empty;
  Ellipsoid ellipsoid;  // Shape::ellipsoid
  Box box;              // Shape::box
  double log_volume = 0.0;
};

struct Proposal {
  // What to draw from: an ellipsoid (uniform: x = q + L z, z uniform in the unit ball: n
  // normals, then one uniform for the radius) or a box (n uniforms); neither for a pair whose
  // intersection is certified empty.
  const Ellipsoid* ellipsoid = nullptr;
  const Box* box = nullptr;
  double log_volume = 0.0;  // log of the region's volume
  // Member proposals: the sampled member is forward(i).members()[skip] (skip_forward) or
  // backward(j)'s, and needs no test. -1 for fused proposals (every member is tested).
  bool skip_forward = false;
  int skip = -1;
  std::shared_ptr<const FusedRegion> owner;  // keeps a fused region alive

  bool empty() const { return ellipsoid == nullptr && box == nullptr; }
  // A point uniform in the region (not empty()).
  void draw(RandomStream& rng, Eigen::VectorXd& x) const;
  // x in the region (closed, no slack).
  bool contains(const Eigen::VectorXd& x) const;
};

// log of the volume of E(q, Q): log V_n + (1/2) log det Q, V_n the unit ball's volume.
double logVolume(const Ellipsoid& e);

class ProposalCache {
 public:
  static constexpr std::size_t kDefaultCapacity = 1 << 14;

  ProposalCache(const ReachLibrary& library, Box state_bounds, ProposalKind kind,
                std::size_t capacity = kDefaultCapacity);

  ProposalKind kind() const { return kind_; }
  const ReachLibrary& library() const { return *library_; }
  const Box& bounds() const { return bounds_; }

  // The proposal of pair (i, j), 0 <= i, j <= library().lastIndex(). Thread-safe.
  Proposal get(int i, int j) const;
  // x in F_i ∩ B_j ∩ bounds, testing what `proposal` (of that pair) leaves to test.
  bool accepts(int i, int j, const Proposal& proposal, const Eigen::VectorXd& x) const;

  std::size_t size() const;  // fused pairs held now

 private:
  const ReachLibrary* library_;
  Box bounds_;
  ProposalKind kind_;
  std::size_t capacity_;
  mutable std::shared_mutex mutex_;
  mutable std::unordered_map<std::uint64_t, std::shared_ptr<const FusedRegion>> fused_;
};

// The grid pairs of Alg. 1 for cost T: the distinct (near(t), near(T - t)), t in [0, T], in
// increasing t, each with the interval of t that maps to it (pairs met only at a single t, where
// two roundings switch at once, have probability zero under Alg. 1 and are left out).
struct GridPair {
  int i = 0, j = 0;
  double t_begin = 0.0, t_end = 0.0;
};
std::vector<GridPair> gridPairs(const ReachLibrary& library, double T);

}  // namespace tie
