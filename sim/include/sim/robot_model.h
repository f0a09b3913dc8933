#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/types.h"

/// @file
/// The robot as described by its URDF: links with inertia, visuals and collisions, and joints.
/// A plain value read by `LoadRobotModel` (urdfdom); the simulator builds Bullet bodies from it
/// and the renderer draws its visuals. Nothing here depends on Bullet.

namespace asl::sim {

/// A geometric element of a link (URDF <visual> or <collision>).
struct LinkGeometry {
  enum class Type { kBox, kCylinder, kSphere, kMesh };
  Type type = Type::kBox;
  Eigen::Vector3d box_size_m{0.1, 0.1, 0.1};  ///< box: full extents (m)
  double radius_m = 0.05;                     ///< cylinder, sphere (m)
  double length_m = 0.1;                      ///< cylinder: along its local z (m)
  std::filesystem::path mesh_path;            ///< mesh: resolved absolute path
  Eigen::Vector3d mesh_scale{1.0, 1.0, 1.0};
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  ///< geometry in its link frame
  Color color;                                             ///< visual colour (URDF material)
};

/// A URDF link.
struct RobotLink {
  std::string name;
  double mass_kg = 0.0;
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();  ///< inertial frame in link frame
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();  ///< about the inertial frame
  std::vector<LinkGeometry> visuals;
  std::vector<LinkGeometry> collisions;
};

/// A URDF joint (fixed, continuous or revolute are the kinds a Turtlebot2 needs).
struct RobotJoint {
  enum class Type { kFixed, kContinuous, kRevolute };
  std::string name;
  Type type = Type::kFixed;
  std::string parent_link;
  std::string child_link;
  Eigen::Isometry3d X_PC = Eigen::Isometry3d::Identity();  ///< child frame in parent frame
  Eigen::Vector3d axis{0.0, 0.0, 1.0};                     ///< in the child frame
};

/// The whole robot.
struct RobotModel {
  std::string name;
  std::string root_link;  ///< the URDF's root, "base_footprint" for a Turtlebot2
  std::vector<RobotLink> links;
  std::vector<RobotJoint> joints;

  // Drive geometry derived from the joints named below (see LoadRobotModel).
  double wheel_radius_m = 0.035;
  double wheel_separation_m = 0.230;
  /// The radius of the robot's footprint (m): the largest horizontal extent of any collision
  /// geometry from the root frame's z axis.
  double footprint_radius_m = 0.178;

  /// Index of a link by name, or -1.
  int FindLink(const std::string& name) const;
  /// Pose of a link's frame in the root frame with every movable joint at zero.
  /// @throws InputError when there is no such link.
  Eigen::Isometry3d LinkPoseInRoot(const std::string& link_name) const;
  /// Total mass (kg).
  double TotalMass() const;
};

/// Names the simulator and the sensors look for in the URDF.
struct RobotFrameNames {
  std::string left_wheel_joint = "wheel_left_joint";
  std::string right_wheel_joint = "wheel_right_joint";
  std::string camera_link = "camera_rgb_optical_frame";  ///< z forward, x right, y down
  std::string lidar_link = "laser_link";                 ///< x forward, z up
};

/// Reads a URDF with urdfdom; mesh paths are resolved relative to the URDF's folder
/// (`package://` URIs are resolved against the folder too).
/// @throws InputError naming the file and the element when it is unreadable, has no root,
/// lacks a wheel joint, or names a mesh that does not exist.
RobotModel LoadRobotModel(const std::filesystem::path& urdf_path,
                          const RobotFrameNames& names = {});

/// The Turtlebot2 that ships in assets/robots/turtlebot2/, found relative to the executable or
/// the source tree; see DefaultAssetsDir().
std::filesystem::path DefaultTurtlebotUrdf();

/// The assets/ folder: $ASL_ASSETS_DIR if set, else next to the executable (../share/asl/assets
/// or ../assets), else the source tree's assets/ (compiled in).
/// @throws InputError when none exists.
std::filesystem::path DefaultAssetsDir();

}  // namespace asl::sim
