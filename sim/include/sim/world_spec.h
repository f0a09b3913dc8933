#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/types.h"

/// @file
/// The static description of a world: a plain, copyable value (our b2WorldDef / mjSpec).
/// It is read from and written to JSON by sim/world_io.h; `Simulator`s are built from it and
/// never change it, so many simulators (one per thread) can share one spec.

namespace asl::sim {

/// What an obstacle is. It decides nothing physical; it names the paper's object classes and
/// gives the editor and the renderer a default colour.
enum class ObstacleKind { kWall, kCabinet, kBin, kBox, kColumn, kPedestrian };

/// The geometric primitive of an obstacle.
enum class ShapeType { kBox, kCylinder, kMesh };

/// An obstacle's shape, in its own frame: centred on its pose in x and y, standing on the floor
/// (z from 0 up to its height).
struct Shape {
  ShapeType type = ShapeType::kBox;
  Eigen::Vector3d box_size_m{0.5, 0.5, 0.8};  ///< box: full extents along x, y, z (m)
  double radius_m = 0.25;                     ///< cylinder: radius (m)
  double height_m = 0.8;                      ///< cylinder: height (m)
  std::string mesh_path;                      ///< mesh: file for Assimp, relative to the world file
  Eigen::Vector3d mesh_scale{1.0, 1.0, 1.0};  ///< mesh: scale per axis applied to the file's units
  bool operator==(const Shape&) const = default;
};

/// A straight wall segment, standing on the floor.
struct Wall {
  Eigen::Vector2d start_m{0.0, 0.0};  ///< one end of the centre line (m, world frame)
  Eigen::Vector2d end_m{1.0, 0.0};    ///< the other end (m); must differ from start_m
  double thickness_m = 0.1;           ///< usually 0.1-0.2 m
  double height_m = 1.0;              ///< usually 0.5-2.5 m; above the camera (0.3 m) to block it
  Color color{0.85f, 0.85f, 0.82f};
  bool operator==(const Wall&) const = default;
};

/// How a dynamic obstacle moves along its waypoints.
enum class PathMode {
  kLoop,          ///< closed polygon: last waypoint joins the first; period = length / speed
  kBackAndForth,  ///< open polyline traversed there and back; period = 2 * length / speed
};

/// A periodic, kinematic motion (the paper's "periodically moving columns"). The obstacle's
/// centre follows the waypoints at constant speed; its yaw stays the obstacle's pose.theta.
struct Motion {
  PathMode mode = PathMode::kBackAndForth;
  std::vector<Eigen::Vector2d> waypoints_m;  ///< at least two, world frame (m)
  /// Speed along the path (m/s). Exactly one of speed and period is given in the file; the
  /// other is derived. Usually 0.2-0.6 m/s (a walking person is about 1.2 m/s).
  double speed_mps = 0.3;
  double phase = 0.0;  ///< where the cycle starts, as a fraction of the period in [0, 1)
  bool operator==(const Motion&) const = default;
};

/// A static or moving obstacle.
struct Obstacle {
  std::string name;  ///< optional, for the editor and messages
  ObstacleKind kind = ObstacleKind::kBox;
  Shape shape;
  Pose2 pose;  ///< centre in the world (m, rad); ignored in x, y while moving (the path decides)
  Color color{0.6f, 0.6f, 0.6f};
  std::optional<Motion> motion;  ///< empty: static
  bool operator==(const Obstacle&) const = default;
};

/// Where the robot starts each episode.
struct RobotStart {
  /// A fixed pose when set; otherwise a random collision-free pose in the spawn region.
  std::optional<Pose2> pose;
  Eigen::Vector2d region_min_m{-1.0, -1.0};  ///< spawn region lower corner (m)
  Eigen::Vector2d region_max_m{1.0, 1.0};    ///< spawn region upper corner (m)
  /// Free space required around the robot's centre beyond its radius (m); usually 0.2-0.5.
  double min_clearance_m = 0.3;
  bool operator==(const RobotStart&) const = default;
};

/// The world's axis-aligned extent; nothing may stand outside it.
struct Bounds {
  Eigen::Vector2d min_m{-5.0, -5.0};
  Eigen::Vector2d max_m{5.0, 5.0};
  bool operator==(const Bounds&) const = default;
};

/// Light for the renderer: Lambert + ambient.
struct Lighting {
  double ambient = 0.35;                        ///< [0, 1], added to every surface
  Eigen::Vector3d direction{-0.4, -0.3, -1.0};  ///< direction the light travels (world frame)
  Color floor_color{0.55f, 0.52f, 0.48f};
  Color sky_color{0.75f, 0.82f, 0.9f};  ///< background where no surface is hit
  bool operator==(const Lighting&) const = default;
};

/// A whole world.
struct WorldSpec {
  static constexpr int kFormatVersion = 1;  ///< the "version" this code reads and writes

  std::string name;  ///< short human name, e.g. "simple"
  Bounds bounds;
  std::vector<Wall> walls;
  std::vector<Obstacle> obstacles;
  RobotStart robot_start;
  Lighting lighting;
  uint64_t seed = 1;  ///< default seed for spawns and obstacle phases; runs may override it

  /// Folder of the file this spec was read from, to resolve mesh paths; empty when built in
  /// code. Not written to files and not compared.
  std::filesystem::path source_dir;

  bool operator==(const WorldSpec& other) const;
};

/// The period of a motion (s): the path length (closed for kLoop, doubled for kBackAndForth)
/// over its speed.
double MotionPeriod(const Motion& motion);

/// The obstacle's pose at simulated time `time_s`: its static pose, or where its path puts it.
/// Pure and deterministic; the simulator and the renderer both use it.
Pose2 ObstaclePoseAt(const Obstacle& obstacle, double time_s);

/// `mesh_path` resolved against the world file's folder (absolute paths are kept).
std::filesystem::path ResolveAssetPath(const WorldSpec& spec, const std::string& path);

/// The name of a kind as written in files ("cabinet"), and back (nullopt when unknown).
const char* ToString(ObstacleKind kind);
std::optional<ObstacleKind> ObstacleKindFromString(const std::string& text);

/// The default colour of a kind (cabinets yellow, bins blue, boxes black, columns gray...).
Color DefaultColor(ObstacleKind kind);

}  // namespace asl::sim
