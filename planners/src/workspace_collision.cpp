#include "tie/planners/workspace_collision.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>
#include <tbb/enumerable_thread_specific.h>

namespace tie {
namespace {

// The plane is z = 0; every box is given unit height, so only planar overlap matters.
fcl::Transform3d planarPose(double x, double y, double angle) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = fcl::Vector3d(x, y, 0.0);
  tf.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return tf;
}

}  // namespace

struct WorkspaceCollision::Impl {
  Workspace workspace;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::shared_ptr<fcl::Boxd> robot_shape;
  // One robot object per thread: its pose is set per query, so threads must not share it.
  mutable tbb::enumerable_thread_specific<std::unique_ptr<fcl::CollisionObjectd>> robots;
};

WorkspaceCollision::WorkspaceCollision(const Workspace& workspace)
    : impl_(std::make_unique<Impl>()) {
  impl_->workspace = workspace;
  std::vector<fcl::CollisionObjectd*> raw;
  for (const auto& b : workspace.boxes) {
    auto shape = std::make_shared<fcl::Boxd>(b.size.x(), b.size.y(), 1.0);
    auto object = std::make_unique<fcl::CollisionObjectd>(
        shape, planarPose(b.center.x(), b.center.y(), b.angle));
    object->computeAABB();
    raw.push_back(object.get());
    impl_->obstacles.push_back(std::move(object));
  }
  impl_->manager.registerObjects(raw);
  impl_->manager.setup();
  impl_->robot_shape =
      std::make_shared<fcl::Boxd>(workspace.robot_size.x(), workspace.robot_size.y(), 1.0);
}

WorkspaceCollision::~WorkspaceCollision() = default;

bool WorkspaceCollision::collides(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (impl_->obstacles.empty()) return false;
  const Workspace& w = impl_->workspace;
  auto& robot = impl_->robots.local();
  if (!robot) robot = std::make_unique<fcl::CollisionObjectd>(impl_->robot_shape);
  const double angle = w.heading ? x[*w.heading] : 0.0;
  robot->setTransform(planarPose(x[w.x_index], x[w.y_index], angle));
  robot->computeAABB();
  fcl::DefaultCollisionData<double> data;
  impl_->manager.collide(robot.get(), &data, fcl::DefaultCollisionFunction<double>);
  return data.result.isCollision();
}

}  // namespace tie
