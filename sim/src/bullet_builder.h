#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/robot_model.h"
#include "sim/world_spec.h"

#include "bullet_includes.h"

/// @file
/// Our own URDF-to-Bullet builder (Debian's Bullet has no URDF importer) and the Bullet shapes
/// of a world. Private to sim/: nothing here leaves sim/src.

namespace asl::sim::internal {

/// What a Bullet collision object is; stored in btCollisionObject::getUserIndex(), the index
/// into the spec's walls or obstacles in getUserIndex2().
enum class BodyKind : int { kNone = 0, kFloor = 1, kWall = 2, kObstacle = 3, kRobot = 4 };

/// Collision margin of every shape we make (m). Bullet's default, 4 cm, would round box edges
/// by 4 cm; boxes and cylinders keep their outer size and round edges by this much.
inline constexpr btScalar kShapeMargin = 0.001f;

btVector3 ToBullet(const Eigen::Vector3d& v);
btTransform ToBullet(const Eigen::Isometry3d& transform);
Eigen::Vector3d FromBullet(const btVector3& v);
Eigen::Isometry3d FromBullet(const btTransform& transform);

/// Owns shapes (and the triangle data meshes point into). Shapes outlive every world that uses
/// them, so worlds can be rebuilt cheaply.
struct ShapeStore {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;

  template <typename T, typename... Args>
  T* Make(Args&&... args) {
    auto shape = std::make_unique<T>(std::forward<Args>(args)...);
    T* raw = shape.get();
    shapes.push_back(std::move(shape));
    return raw;
  }
};

/// The shape of one URDF geometry in its own frame (cylinders along z, as URDF has them).
/// Meshes become convex hulls (the robot's bodies are dynamic).
btCollisionShape* MakeLinkShape(const LinkGeometry& geometry, ShapeStore& store);

/// A rigid group of URDF links joined by fixed joints: the robot's base, or one wheel.
struct FusedBody {
  std::vector<int> links;  ///< indices into RobotModel::links
  double mass_kg = 0.0;
  /// Centre of mass in the group's reference frame F (the root for the base, the wheel link
  /// for a wheel).
  Eigen::Vector3d p_Fcm = Eigen::Vector3d::Zero();
  /// Inertia about the centre of mass in F's axes (kg m^2).
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();
  /// The body frame B in F: at the centre of mass, along the principal axes of inertia (the
  /// ones closest to F's axes; F's own axes when the inertia is diagonal in them). Bullet's
  /// bodies take a diagonal inertia, so nothing of the URDF's inertia is dropped.
  Eigen::Isometry3d X_FB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d principal_inertia_kgm2 = Eigen::Vector3d::Zero();  ///< diagonal, in B
  /// Collision shapes in the body frame B; a compound, or null without any.
  btCollisionShape* shape = nullptr;
};

/// The robot split for Bullet: the base (every link rigidly attached to the root) and the two
/// wheels (each with whatever is rigidly attached to it). Other movable joints are held at
/// zero, i.e. treated as fixed.
struct RobotBodies {
  FusedBody base;
  FusedBody wheels[2];             ///< left, right
  int wheel_joints[2] = {-1, -1};  ///< indices into RobotModel::joints
  /// The whole robot fused into one rigid body, shapes in the root frame (the planar model).
  btCollisionShape* planar_shape = nullptr;
  /// Forward speed (m/s) of the robot per rad/s of each wheel, +-wheel radius.
  double forward_per_rad[2] = {0.0, 0.0};
};

/// Builds the robot's bodies and shapes. @throws InputError for a mesh that cannot be read.
RobotBodies BuildRobotBodies(const RobotModel& robot, const RobotFrameNames& names,
                             ShapeStore& store);

/// A wall or obstacle as Bullet sees it.
struct WorldPiece {
  btCollisionShape* shape = nullptr;
  BodyKind kind = BodyKind::kWall;
  int index = -1;
  double z_m = 0.0;  ///< height of the shape's origin above the floor
  bool moving = false;
  /// The piece's horizontal extent from its pose (m): a bound for the swept-disc test.
  double bounding_radius_m = 0.0;
};

/// Shapes of every wall and obstacle in spec order (walls first, then obstacles).
/// @throws InputError when a mesh obstacle's file cannot be read.
std::vector<WorldPiece> BuildWorldPieces(const WorldSpec& world, ShapeStore& store);

/// The world pose of a wall's box (centre, yaw along the wall).
btTransform WallTransform(const Wall& wall);

}  // namespace asl::sim::internal
