#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/mesh.h"
#include "sim/robot_model.h"
#include "sim/types.h"
#include "sim/world_spec.h"

/// @file
/// The world as triangles for the CPU rasterizer: walls and boxes as boxes (12 triangles),
/// cylinders with `cylinder_segments` sides, meshes from Assimp, the floor as a few large quads,
/// and the robot's URDF visuals. Built once from a WorldSpec (and optionally a RobotModel);
/// per frame the caller moves obstacles and the robot with SetObstaclePoses / SetRobotPose.
/// It knows nothing of Bullet or the Simulator, so it is testable alone and shared by the
/// robot's camera and the GUI's 3D view.

namespace asl::sim {

/// How a world is turned into triangles.
struct RenderSceneOptions {
  /// Sides of a cylinder's tessellation; usually 24 (radial error ~0.4% of the radius, split
  /// evenly inside and outside the true circle).
  int cylinder_segments = 24;
  /// Segments of a sphere (robot visuals) around its axis; rings are half of it. Usually 16.
  int sphere_segments = 16;
  /// The floor is `floor_tiles` x `floor_tiles` quads covering the world's bounds plus
  /// `floor_margin_m`; usually 4 (few triangles, but small enough for tight frustum culling).
  int floor_tiles = 4;
  double floor_margin_m = 2.0;  ///< m beyond the bounds on each side; usually 1-5 m
};

/// What an object of the scene is, so a camera can leave some out (the Kinect omits kRobot).
enum class RenderObjectKind { kFloor, kWall, kObstacle, kRobot };

/// One rigid set of triangles with a single pose.
struct RenderObject {
  RenderObjectKind kind = RenderObjectKind::kObstacle;
  int source_index = -1;  ///< wall or obstacle index in the spec; robot visual index; -1 floor
  std::vector<Eigen::Vector3f> vertices;           ///< in the object frame (m), (num_vertices)
  std::vector<std::array<uint32_t, 3>> triangles;  ///< counter-clockwise from outside
  std::vector<Eigen::Vector3f> normals;            ///< unit, object frame, (num_triangles)
  Color albedo;                                    ///< linear RGB in [0, 1]
  /// Shaded colour of each triangle (Lambert + ambient at the current pose), written as
  /// 8-bit value x 255 (no gamma, as the editor shows world colours); (num_triangles).
  std::vector<std::array<uint8_t, 3>> shaded;
  Eigen::Vector3f sphere_center = Eigen::Vector3f::Zero();  ///< bounding sphere, object frame
  float sphere_radius_m = 0.0f;
  Eigen::Isometry3f X_WO = Eigen::Isometry3f::Identity();  ///< current pose in the world
  /// Robot visuals: the geometry's pose in the robot's root frame (base_footprint).
  Eigen::Isometry3f X_BO = Eigen::Isometry3f::Identity();
};

/// The triangles of a world, posed for one instant. Copyable value; not thread-safe to mutate
/// while a rasterizer reads it (give each thread its own copy).
class RenderScene {
 public:
  /// The world without the robot.
  /// @throws InputError when a mesh obstacle's file cannot be read.
  explicit RenderScene(const WorldSpec& world, const RenderSceneOptions& options = {});
  /// The world and the robot's visuals (drawn by viewer cameras, never by the robot's own).
  /// The robot starts at the identity pose; obstacles at their poses at time 0.
  /// @throws InputError when a mesh cannot be read.
  RenderScene(const WorldSpec& world, const RobotModel& robot,
              const RenderSceneOptions& options = {});

  /// Moves obstacle i to poses[i]; `poses` has one entry per spec obstacle (as
  /// Simulator::obstacle_poses() returns). @pre poses.size() == number of spec obstacles.
  void SetObstaclePoses(std::span<const Pose2> poses);
  /// Moves every obstacle to ObstaclePoseAt(obstacle, time_s).
  void SetObstacleTime(double time_s);
  /// Places the robot's root frame (base_footprint) in the world.
  void SetRobotPose(const Eigen::Isometry3d& X_WB);

  const std::vector<RenderObject>& objects() const { return objects_; }
  const WorldSpec& world() const { return world_; }
  const Lighting& lighting() const { return world_.lighting; }
  /// Whether the robot's visuals are part of the scene.
  bool has_robot() const { return has_robot_; }
  /// Total triangles of the objects of a kind.
  size_t TriangleCount(RenderObjectKind kind) const;

 private:
  void Build(const RobotModel* robot);
  void Shade(RenderObject& object) const;

  WorldSpec world_;
  RenderSceneOptions options_;
  std::vector<RenderObject> objects_;
  std::vector<int> obstacle_objects_;  ///< object index of each spec obstacle
  std::vector<int> robot_objects_;     ///< object indices of the robot's visuals
  bool has_robot_ = false;
};

/// Triangles of primitives, in the primitive's own frame (used by the scene, exposed for tests).
namespace tessellate {
/// A box centred at the origin with full extents `size_m`: 8 vertices, 12 triangles.
TriangleMesh Box(const Eigen::Vector3d& size_m);
/// A cylinder along z centred at the origin (z from -length/2 to +length/2), `segments` sides.
/// Vertices sit slightly outside the circle so that the polygon's error is split evenly.
TriangleMesh Cylinder(double radius_m, double length_m, int segments);
/// A UV sphere centred at the origin.
TriangleMesh Sphere(double radius_m, int segments);
}  // namespace tessellate

}  // namespace asl::sim
