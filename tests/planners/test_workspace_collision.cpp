// Spatial workspaces (obstacles.workspace3d): the planner's FCL check of the robot box, placed by
// the position states and turned by roll / pitch / yaw, against hand-computed cases, against FCL
// called directly on random poses, and against the separating-axis oracle the plan tests use.
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner_support.hpp"
#include "tie/engine/random_stream.hpp"
#include "tie/planners/workspace_collision.hpp"

namespace tie {
namespace {

constexpr double kQuarter = std::numbers::pi / 2;

// A 9-D state: roll, pitch, yaw at 0, 1, 2 and the position at 3, 4, 5 (so that the index
// mapping is exercised); 6 .. 8 are not geometry.
Workspace3d bodyOf(const Eigen::Vector3d& size) {
  Workspace3d w;
  w.position = {3, 4, 5};
  w.roll = 0;
  w.pitch = 1;
  w.yaw = 2;
  w.robot_size = size;
  return w;
}

Eigen::VectorXd state(const Eigen::Vector3d& position, double roll, double pitch, double yaw) {
  Eigen::VectorXd x = Eigen::VectorXd::Constant(9, 7.0);
  x.head(3) << roll, pitch, yaw;
  x.segment(3, 3) = position;
  return x;
}

WorkspaceBox3d cube(const Eigen::Vector3d& center, double edge) {
  return {center, Eigen::Vector3d::Constant(edge), Eigen::Vector3d::Zero()};
}

struct HandCase {
  const char* what;
  Eigen::Vector3d body_size;
  Eigen::Vector3d position, rpy;  // of the body
  WorkspaceBox3d obstacle;
  bool collides;
};

// Worked out by hand: a rotated box's half-extent along a world axis is sum_i h_i |R_ai|.
const std::vector<HandCase>& handCases() {
  static const std::vector<HandCase> cases = {
      // A rod 2 long along the body x axis; a small cube 0.8 to the side (+y) or above (+z).
      {"level rod misses the cube beside it",
       {2, 0.2, 0.2},
       {0, 0, 0},
       {0, 0, 0},
       cube({0, 0.8, 0}, 0.2),
       false},
      {"yawed rod (x -> y) reaches the cube beside it",
       {2, 0.2, 0.2},
       {0, 0, 0},
       {0, 0, kQuarter},
       cube({0, 0.8, 0}, 0.2),
       true},
      {"pitched rod (x -> -z) misses the cube beside it",
       {2, 0.2, 0.2},
       {0, 0, 0},
       {0, kQuarter, 0},
       cube({0, 0.8, 0}, 0.2),
       false},
      {"pitched rod (x -> -z) reaches the cube below it",
       {2, 0.2, 0.2},
       {0, 0, 0},
       {0, kQuarter, 0},
       cube({0, 0, -0.8}, 0.2),
       true},
      {"yawed rod misses the cube below it",
       {2, 0.2, 0.2},
       {0, 0, 0},
       {0, 0, kQuarter},
       cube({0, 0, -0.8}, 0.2),
       false},
      // A flat plate 1 x 1 x 0.1; rolled by 90 degrees its y axis points up.
      {"level plate misses the cube above it",
       {1, 1, 0.1},
       {0, 0, 0},
       {0, 0, 0},
       cube({0, 0, 0.4}, 0.1),
       false},
      {"rolled plate reaches the cube above it",
       {1, 1, 0.1},
       {0, 0, 0},
       {kQuarter, 0, 0},
       cube({0, 0, 0.4}, 0.1),
       true},
      // The order: Rz(yaw) Ry(pitch) Rx(roll). Roll then pitch (both 90 degrees) sends the body
      // y axis to world x (roll: y -> z, pitch: z -> x); the other order would send it to z.
      {"roll then pitch: a y rod lies along x",
       {0.2, 2, 0.2},
       {0, 0, 0},
       {kQuarter, kQuarter, 0},
       cube({0.8, 0, 0}, 0.2),
       true},
      {"roll then pitch: a y rod does not stand along z",
       {0.2, 2, 0.2},
       {0, 0, 0},
       {kQuarter, kQuarter, 0},
       cube({0, 0, 0.8}, 0.2),
       false},
      // Half-extent of a cube of edge 0.2 yawed by 45 degrees: 0.1 sqrt 2 = 0.1414; a cube of
      // edge 0.2 at x = 0.23 touches it (0.1414 + 0.1 > 0.23) but not unrotated (0.2 < 0.23).
      {"unrotated cubes 0.23 apart are disjoint",
       {0.2, 0.2, 0.2},
       {0, 0, 0},
       {0, 0, 0},
       cube({0.23, 0, 0}, 0.2),
       false},
      {"a yawed cube reaches its neighbour with a corner",
       {0.2, 0.2, 0.2},
       {0, 0, 0},
       {0, 0, kQuarter / 2},
       cube({0.23, 0, 0}, 0.2),
       true},
      // A rotated obstacle: a rod 2 long yawed by 45 degrees covers the diagonal x = y.
      {"a cube on the diagonal of a yawed rod",
       {0.2, 0.2, 0.2},
       {0.6, 0.6, 0},
       {0, 0, 0},
       {{0, 0, 0}, {2, 0.2, 0.2}, {0, 0, kQuarter / 2}},
       true},
      {"a cube off the diagonal of a yawed rod",
       {0.2, 0.2, 0.2},
       {0.6, -0.6, 0},
       {0, 0, 0},
       {{0, 0, 0}, {2, 0.2, 0.2}, {0, 0, kQuarter / 2}},
       false},
      // The position follows the state: the body far away misses, at the box it hits.
      {"translated onto the box",
       {0.5, 0.5, 0.5},
       {3, -2, 1},
       {0, 0, 0},
       cube({3, -2, 1.4}, 0.4),
       true},
      {"translated past the box",
       {0.5, 0.5, 0.5},
       {3, -2, 1},
       {0, 0, 0},
       cube({3, -2, 1.6}, 0.4),
       false},
  };
  return cases;
}

TEST(WorkspaceCollision3d, HandComputedCases) {
  for (const HandCase& c : handCases()) {
    SCOPED_TRACE(c.what);
    Workspace3d w = bodyOf(c.body_size);
    w.boxes = {c.obstacle};
    const WorkspaceCollision fcl_check(w);
    const Eigen::VectorXd x = state(c.position, c.rpy.x(), c.rpy.y(), c.rpy.z());
    EXPECT_EQ(fcl_check.collides(x), c.collides);
    // The oracle of the plan tests agrees, with a clear margin either way.
    const double gap = test::boxSeparation(test::bodyBox(w, x), test::obstacleBox(c.obstacle));
    EXPECT_EQ(gap <= 0, c.collides) << gap;
    EXPECT_GT(std::abs(gap), 1e-3);
  }
}

TEST(WorkspaceCollision3d, RotationIsZYX) {
  for (const double r : {0.3, -1.2})
    for (const double p : {0.7, 2.5})
      for (const double y : {-0.4, 3.0}) {
        const Eigen::Matrix3d diff = rollPitchYawRotation(r, p, y) - test::rpyMatrix(r, p, y);
        EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-14);
      }
}

TEST(WorkspaceCollision3d, NoBoxesNoCollision) {
  const WorkspaceCollision check(bodyOf({1, 1, 1}));
  EXPECT_FALSE(check.collides(state({0, 0, 0}, 0, 0, 0)));
}

fcl::Transform3d pose(const Eigen::Vector3d& center, const Eigen::Matrix3d& rotation) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = center;
  tf.linear() = rotation;
  return tf;
}

// Random bodies, obstacles and states: the planner's answer is FCL's narrow phase called on each
// pair of boxes directly, and the separating-axis oracle's wherever the boxes are not within 1e-6
// of touching.
TEST(WorkspaceCollision3d, RandomPosesAgreeWithFclAndTheOracle) {
  RandomStream rng(2026, 13);
  int collisions = 0, free = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Workspace3d w = bodyOf({rng.uniform(0.1, 1.5), rng.uniform(0.1, 1.5), rng.uniform(0.05, 1)});
    for (int k = 0; k < 4; ++k) {
      w.boxes.push_back(
          {Eigen::Vector3d(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)),
           Eigen::Vector3d(rng.uniform(0.1, 1.5), rng.uniform(0.1, 1.5), rng.uniform(0.1, 1.5)),
           Eigen::Vector3d(rng.uniform(-3.2, 3.2), rng.uniform(-1.6, 1.6),
                           rng.uniform(-3.2, 3.2))});
    }
    const WorkspaceCollision check(w);
    const fcl::Boxd body_shape(w.robot_size.x(), w.robot_size.y(), w.robot_size.z());
    for (int q = 0; q < 20; ++q) {
      const Eigen::VectorXd x =
          state({rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5)},
                rng.uniform(-3.2, 3.2), rng.uniform(-1.6, 1.6), rng.uniform(-3.2, 3.2));
      const test::OrientedBox body = test::bodyBox(w, x);
      bool direct = false, oracle = false, near_contact = false;
      for (const WorkspaceBox3d& b : w.boxes) {
        const fcl::Boxd box_shape(b.size.x(), b.size.y(), b.size.z());
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(&body_shape, pose(body.center, body.axes), &box_shape,
                     pose(b.center, rollPitchYawRotation(b.rpy.x(), b.rpy.y(), b.rpy.z())), request,
                     result);
        direct = direct || result.isCollision();
        const double gap = test::boxSeparation(body, test::obstacleBox(b));
        oracle = oracle || gap <= 0;
        near_contact = near_contact || std::abs(gap) < 1e-6;
      }
      EXPECT_EQ(check.collides(x), direct) << "trial " << trial << " pose " << q;
      if (!near_contact) {
        EXPECT_EQ(direct, oracle) << "trial " << trial << " pose " << q;
      }
      (direct ? collisions : free) += 1;
    }
  }
  // Both answers occur often, so neither side of the comparison is vacuous.
  EXPECT_GT(collisions, 400);
  EXPECT_GT(free, 400);
}

}  // namespace
}  // namespace tie
