#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/rasterizer.h"
#include "sim/robot_model.h"
#include "sim/types.h"
#include "sim/world_spec.h"

/// @file
/// The 2D lidar: exact ray casting against the world's cross-section at the lidar's height
/// (wall and box rectangles, cylinder circles, mesh triangles sliced into segments), plus the
/// Kinect "fake laser" (depthimage_to_laserscan) that turns a band of depth rows into a scan.
/// Readings follow REP 117: +infinity is "no return" (nothing within max range), -infinity is
/// "too close" (nearer than min range); both are outside [range_min_m, range_max_m], which is
/// how mapping/ tells them from valid readings.

namespace asl::sim {

/// One planar scan in the lidar frame L (x forward, y left, beams counter-clockwise).
struct LaserScan {
  double time_s = 0.0;               ///< when it was taken (s, simulated)
  std::vector<float> ranges_m;       ///< one per beam, (num_beams); see the file comment
  float angle_min_rad = 0.0f;        ///< angle of beam 0 in L (rad)
  float angle_increment_rad = 0.0f;  ///< between consecutive beams (rad)
  float range_min_m = 0.0f;          ///< valid readings are >= this (m)
  float range_max_m = 0.0f;          ///< valid readings are <= this (m)

  /// The angle of beam i in L (rad).
  double Angle(int i) const { return angle_min_rad + static_cast<double>(angle_increment_rad) * i; }
  /// Whether reading i is a valid return.
  bool IsValid(int i) const { return ranges_m[i] >= range_min_m && ranges_m[i] <= range_max_m; }
};

/// The lidar's settings (defaults: a 360-degree scanner such as an RPLidar A2).
struct LidarOptions {
  int num_beams = 360;           ///< usually 180-1080
  double angle_min_rad = -M_PI;  ///< first beam, CCW from the lidar's x axis
  /// Angular span (rad). With a full circle (2 pi) the beams are 2 pi / num_beams apart and
  /// the last does not repeat the first; otherwise span / (num_beams - 1) apart.
  double fov_rad = 2.0 * M_PI;
  double min_range_m = 0.15;     ///< nearer hits read -infinity
  double max_range_m = 12.0;     ///< no hit within it reads +infinity
  double noise_stddev_m = 0.01;  ///< Gaussian noise on the range of each hit (m); 0 = off
  uint64_t seed = 1;             ///< seeds the noise
};

namespace internal {
struct PlanarSection;
}  // namespace internal

/// A lidar mounted level on the robot. Holds the world's cross-section at its height (built
/// once) and a noise generator; one per thread.
class Lidar {
 public:
  /// A lidar whose frame is `X_BL` in the robot's root frame. It must be level (its z axis up).
  /// @throws InputError when the options are out of range, the mount is tilted, or a mesh
  /// obstacle's file cannot be read.
  Lidar(const WorldSpec& world, const Eigen::Isometry3d& X_BL, const LidarOptions& options = {});
  /// A lidar at the robot model's lidar link (`names.lidar_link`).
  Lidar(const WorldSpec& world, const RobotModel& robot, const LidarOptions& options = {},
        const RobotFrameNames& names = {});
  ~Lidar();
  Lidar(Lidar&&) noexcept;
  Lidar& operator=(Lidar&&) noexcept;

  /// A scan with the robot at `X_WR` and obstacle i at obstacle_poses[i] (one per spec
  /// obstacle, as Simulator::obstacle_poses() gives). Only what crosses the lidar's height
  /// is seen; the robot itself is not.
  LaserScan Scan(const Pose2& X_WR, std::span<const Pose2> obstacle_poses, double time_s = 0.0);
  /// The same into `scan`, reusing its storage.
  void Scan(const Pose2& X_WR, std::span<const Pose2> obstacle_poses, double time_s,
            LaserScan& scan);
  /// The exact distance from `origin_m` along world angle `angle_rad` to the first surface at
  /// the lidar's height, or +infinity beyond `max_range_m` (no noise, no min range).
  /// Call SetObstaclePoses (or Scan) first for moving obstacles.
  double CastRay(const Eigen::Vector2d& origin_m, double angle_rad, double max_range_m) const;
  /// Poses the obstacles for CastRay.
  void SetObstaclePoses(std::span<const Pose2> obstacle_poses);

  void Reseed(uint64_t seed) { rng_.seed(seed); }
  /// The height of the scan plane above the floor (m).
  double height_m() const { return X_BL_.translation().z(); }
  const Eigen::Isometry3d& X_BL() const { return X_BL_; }
  const LidarOptions& options() const { return options_; }

 private:
  LidarOptions options_;
  Eigen::Isometry3d X_BL_;
  std::unique_ptr<internal::PlanarSection> section_;
  std::mt19937_64 rng_;
};

/// The Kinect "fake laser" of a stock Turtlebot2 (depthimage_to_laserscan).
struct FakeLaserOptions {
  int scan_height_rows = 10;  ///< rows around the optical centre whose minimum is kept
  double range_min_m = 0.45;  ///< nearer readings are dropped (depthimage_to_laserscan: 0.45)
  double range_max_m = 4.0;   ///< farther readings are dropped (the Kinect's max depth)
};

/// Turns a band of rows of a depth image into a scan, as depthimage_to_laserscan does: for each
/// column the nearest valid range sqrt(x^2 + z^2) over the rows, at the column's angle
/// atan((cx - u - 0.5) / fx) (positive to the left). Beams are spread uniformly between the
/// image's edge columns, one per column; the scan's frame is the camera's with x forward
/// (the optical z) and y left (minus the optical x). Depths <= 0 or non-finite are no reading.
/// Columns without a valid reading read +infinity.
LaserScan DepthImageToLaserScan(const RgbdImage& image, const CameraIntrinsics& intrinsics,
                                const FakeLaserOptions& options = {}, double time_s = 0.0);

}  // namespace asl::sim
