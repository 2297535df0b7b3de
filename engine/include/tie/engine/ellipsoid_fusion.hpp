#pragma once
// Fusion of ellipsoids: one ellipsoid of small volume that contains the intersection of several.
//
// For two ellipsoids E_k = {x : q_k(x) <= r_k}, q_k(x) = (x - c_k)^T P_k (x - c_k), every
// lambda in [0, 1] gives
//     E_1 ∩ E_2  ⊆  E_lambda = {x : lambda q_1(x) + (1 - lambda) q_2(x) <= lambda r_1 + (1 -
//     lambda) r_2}
// (a convex combination of two inequalities that both hold). E_lambda is again an ellipsoid:
// with P = lambda P_1 + (1 - lambda) P_2, centre c = P^-1 (lambda P_1 c_1 + (1 - lambda) P_2 c_2)
// and kappa = lambda (1 - lambda) (c_1 - c_2)^T P_1 P^-1 P_2 (c_1 - c_2),
//     E_lambda = {x : (x - c)^T P (x - c) <= r},  r = lambda r_1 + (1 - lambda) r_2 - kappa.
// r <= 0 certifies that E_1 ∩ E_2 is empty. lambda is chosen to minimise the volume,
// (n/2) log r - (1/2) log det P, by a 1-D search (the function is unimodal on [0, 1]); lambda = 1
// gives E_1 back, so fusing never grows the volume. Fusing the members of a set one by one gives
// an ellipsoid that contains their intersection (docs/reachability.md, "Fused proposals").
//
// The state bounds then cut the result face by face with the ellipsoid method's deep cut: the
// least-volume ellipsoid containing E ∩ {a^T x <= b} is known in closed form (for the depth
// alpha = (a^T c - b) / sqrt(a^T Q a) in (-1/n, 1); alpha >= 1 means E misses the half-space).
// Members that only shave caps off the running ellipsoid cannot shrink any single ellipsoid
// around the intersection, so in high dimension the proposal stays looser than the intersection
// of many similar members; the bounds, which often cut off most of a set, are where cuts pay.
//
// Containment is exact in real arithmetic; against rounding, every fused ellipsoid is inflated by
// kFusionInflation (relative, on the quadratic form), far above the rounding error of the
// formulas and far below anything a volume comparison notices.
#include <Eigen/Dense>
#include <optional>
#include <span>

#include "tie/engine/ellipsoid.hpp"
#include "tie/engine/problem.hpp"

namespace tie {

inline constexpr double kFusionInflation = 1e-9;

// {x : (x - center)^T precision (x - center) <= rhs}; precision may be singular (a slab).
struct QuadraticRegion {
  Eigen::VectorXd center;
  Eigen::MatrixXd precision;
  double rhs = 1.0;
};

// Slab i of a box, {(x_i - m_i)^2 <= w_i^2}: a region with a singular precision.
QuadraticRegion slabOf(const Box& box, int i);
// E as a region with its membership slack: {q_E(x) <= 1 + kMembershipSlack}, the points every
// membership test of the engine accepts.
QuadraticRegion regionOf(const Ellipsoid& e);

// The least-volume E_lambda for a (positive definite) and b; nullopt when some lambda certifies
// that a ∩ b is empty. `a` itself is returned (lambda = 1) when no fusion is smaller.
std::optional<QuadraticRegion> fuse(const QuadraticRegion& a, const QuadraticRegion& b);

// E(center, shape) replaced by an ellipsoid containing E ∩ box (deepest face first, until no face
// cuts); false when the box certainly misses E.
bool cutByBox(Eigen::VectorXd& center, Eigen::MatrixXd& shape, const Box& box);

// An ellipsoid that contains the intersection of `members` and of `bounds` (if given), built by
// fusing the members one at a time, the least-volume member first, then cutting by the bounds;
// nullopt when the fusion certifies the intersection is empty.
std::optional<Ellipsoid> fuseIntersection(std::span<const Ellipsoid* const> members,
                                          const Box* bounds);

}  // namespace tie
