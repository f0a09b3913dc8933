#pragma once

// A Bullet collision world built from a WorldSpec, used by the sensor tests as the reference
// for exact ray distances (rayTest with kF_UseGjkConvexCastRaytest). Test-only code.

#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <Eigen/Core>
#include <btBulletCollisionCommon.h>

#include "sim/world_spec.h"

namespace asl::sim::testing {

/// Collision margin of the reference shapes (m). Bullet keeps the outer size of boxes and
/// cylinders when the margin changes; a margin rounds their edges with this radius.
inline double kMargin = 0.01;

class BulletReference {
 public:
  /// Margins are tiny so that Bullet's rounded edges do not differ from the exact primitives.
  explicit BulletReference(const WorldSpec& world, bool with_floor = true)
      : dispatcher_(&configuration_), world_(&dispatcher_, &broadphase_, &configuration_) {
    if (with_floor) {
      Add(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0),
          btTransform::getIdentity());
    }
    for (const Wall& wall : world.walls) {
      const Eigen::Vector2d d = wall.end_m - wall.start_m;
      const Eigen::Vector2d mid = 0.5 * (wall.start_m + wall.end_m);
      Add(Box({d.norm() + wall.thickness_m, wall.thickness_m, wall.height_m}),
          Pose(mid.x(), mid.y(), 0.5 * wall.height_m, std::atan2(d.y(), d.x())));
    }
    for (const Obstacle& obstacle : world.obstacles) {
      const Pose2 pose = ObstaclePoseAt(obstacle, 0.0);
      if (obstacle.shape.type == ShapeType::kBox) {
        const Eigen::Vector3d& s = obstacle.shape.box_size_m;
        obstacle_objects_.push_back(Add(Box(s), Pose(pose.x, pose.y, 0.5 * s.z(), pose.theta)));
        obstacle_heights_.push_back(0.5 * s.z());
      } else if (obstacle.shape.type == ShapeType::kCylinder) {
        const double r = obstacle.shape.radius_m;
        const double h = obstacle.shape.height_m;
        auto shape = std::make_unique<btCylinderShapeZ>(btVector3(r, r, 0.5 * h));
        shape->setMargin(kMargin);
        obstacle_objects_.push_back(
            Add(std::move(shape), Pose(pose.x, pose.y, 0.5 * h, pose.theta)));
        obstacle_heights_.push_back(0.5 * h);
      } else {
        obstacle_objects_.push_back(nullptr);
        obstacle_heights_.push_back(0.0);
      }
    }
    world_.updateAabbs();
  }

  ~BulletReference() {
    for (auto& object : objects_) world_.removeCollisionObject(object.get());
  }
  BulletReference(const BulletReference&) = delete;
  BulletReference& operator=(const BulletReference&) = delete;

  /// Moves the obstacles (one pose per spec obstacle).
  void SetObstaclePoses(std::span<const Pose2> poses) {
    for (size_t i = 0; i < poses.size(); ++i) {
      if (obstacle_objects_[i] == nullptr) continue;
      obstacle_objects_[i]->setWorldTransform(
          Pose(poses[i].x, poses[i].y, obstacle_heights_[i], poses[i].theta));
    }
    world_.updateAabbs();
  }

  /// Distance from `from` to the first hit along the segment to `to`, or +inf.
  double Ray(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    const btVector3 a(from.x(), from.y(), from.z());
    const btVector3 b(to.x(), to.y(), to.z());
    btCollisionWorld::ClosestRayResultCallback callback(a, b);
    callback.m_flags = btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
    world_.rayTest(a, b, callback);
    if (!callback.hasHit()) return std::numeric_limits<double>::infinity();
    return callback.m_closestHitFraction * (to - from).norm();
  }

 private:
  static std::unique_ptr<btCollisionShape> Box(const Eigen::Vector3d& size) {
    auto shape =
        std::make_unique<btBoxShape>(btVector3(0.5 * size.x(), 0.5 * size.y(), 0.5 * size.z()));
    shape->setMargin(kMargin);
    return shape;
  }
  static btTransform Pose(double x, double y, double z, double yaw) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(x, y, z));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), yaw));
    return t;
  }
  btCollisionObject* Add(std::unique_ptr<btCollisionShape> shape, const btTransform& pose) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    object->setWorldTransform(pose);
    world_.addCollisionObject(object.get());
    shapes_.push_back(std::move(shape));
    objects_.push_back(std::move(object));
    return objects_.back().get();
  }

  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;
  std::vector<btCollisionObject*> obstacle_objects_;
  std::vector<double> obstacle_heights_;
};

}  // namespace asl::sim::testing
