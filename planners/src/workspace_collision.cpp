#include "tie/planners/workspace_collision.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>
#include <tbb/enumerable_thread_specific.h>

#include <functional>

namespace tie {
namespace {

// The plane is z = 0; every planar box is given unit height, so only planar overlap matters.
fcl::Transform3d planarPose(double x, double y, double angle) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = fcl::Vector3d(x, y, 0.0);
  tf.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return tf;
}

fcl::Transform3d spatialPose(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = position;
  tf.linear() = rotation;
  return tf;
}

}  // namespace

struct WorkspaceCollision::Impl {
  // Obstacle boxes (edge lengths, pose) and the robot body's edge lengths and pose from a state.
  Impl(const std::vector<std::pair<Eigen::Vector3d, fcl::Transform3d>>& boxes,
       const Eigen::Vector3d& robot_size,
       std::function<fcl::Transform3d(const Eigen::Ref<const Eigen::VectorXd>&)> pose)
      : robot_pose(std::move(pose)) {
    std::vector<fcl::CollisionObjectd*> raw;
    for (const auto& [size, tf] : boxes) {
      auto shape = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
      auto object = std::make_unique<fcl::CollisionObjectd>(shape, tf);
      object->computeAABB();
      raw.push_back(object.get());
      obstacles.push_back(std::move(object));
    }
    manager.registerObjects(raw);
    manager.setup();
    robot_shape = std::make_shared<fcl::Boxd>(robot_size.x(), robot_size.y(), robot_size.z());
  }

  std::function<fcl::Transform3d(const Eigen::Ref<const Eigen::VectorXd>&)> robot_pose;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::shared_ptr<fcl::Boxd> robot_shape;
  // One robot object per thread: its pose is set per query, so threads must not share it.
  mutable tbb::enumerable_thread_specific<std::unique_ptr<fcl::CollisionObjectd>> robots;
};

WorkspaceCollision::WorkspaceCollision(const Workspace& workspace) {
  std::vector<std::pair<Eigen::Vector3d, fcl::Transform3d>> boxes;
  for (const auto& b : workspace.boxes) {
    boxes.emplace_back(Eigen::Vector3d(b.size.x(), b.size.y(), 1.0),
                       planarPose(b.center.x(), b.center.y(), b.angle));
  }
  impl_ = std::make_unique<Impl>(
      boxes, Eigen::Vector3d(workspace.robot_size.x(), workspace.robot_size.y(), 1.0),
      [w = workspace](const Eigen::Ref<const Eigen::VectorXd>& x) {
        return planarPose(x[w.x_index], x[w.y_index], w.heading ? x[*w.heading] : 0.0);
      });
}

WorkspaceCollision::WorkspaceCollision(const Workspace3d& workspace) {
  std::vector<std::pair<Eigen::Vector3d, fcl::Transform3d>> boxes;
  for (const auto& b : workspace.boxes) {
    boxes.emplace_back(
        b.size, spatialPose(b.center, rollPitchYawRotation(b.rpy.x(), b.rpy.y(), b.rpy.z())));
  }
  impl_ = std::make_unique<Impl>(boxes, workspace.robot_size,
                                 [w = workspace](const Eigen::Ref<const Eigen::VectorXd>& x) {
                                   return spatialPose(w.bodyPosition(x), w.bodyRotation(x));
                                 });
}

WorkspaceCollision::~WorkspaceCollision() = default;

bool WorkspaceCollision::collides(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (impl_->obstacles.empty()) return false;
  auto& robot = impl_->robots.local();
  if (!robot) robot = std::make_unique<fcl::CollisionObjectd>(impl_->robot_shape);
  robot->setTransform(impl_->robot_pose(x));
  robot->computeAABB();
  fcl::DefaultCollisionData<double> data;
  impl_->manager.collide(robot.get(), &data, fcl::DefaultCollisionFunction<double>);
  return data.result.isCollision();
}

}  // namespace tie
