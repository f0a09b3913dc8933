#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/rasterizer.h"
#include "sim/render_scene.h"
#include "sim/robot_model.h"
#include "sim/types.h"

/// @file
/// The two cameras drawn by the rasterizer: the robot's Kinect v1 (RGB-D, mounted at the
/// URDF's camera_rgb_optical_frame, never drawing the robot's own body) and a free viewer
/// camera (orbit or follow) for the GUI's 3D view, which draws the robot.

namespace asl::sim {

/// The robot's Kinect v1.
struct KinectOptions {
  int width = 80;   ///< pixels; the policy uses 80 x 60, displays 320 x 240 or 640 x 480
  int height = 60;  ///< pixels
  double horizontal_fov_deg = 57.0;  ///< full horizontal field of view (Kinect v1: 57)
  double vertical_fov_deg = 43.0;    ///< full vertical field of view (Kinect v1: 43)
  double min_depth_m = 0.4;  ///< nearer surfaces read `invalid_depth_m` (Kinect v1: 0.4-0.8)
  double max_depth_m = 4.0;  ///< farther surfaces (and the sky) read `invalid_depth_m`
  /// The depth of pixels with no valid reading (too near, too far, nothing hit). 0 is what a
  /// Kinect's raw depth reports and keeps RL inputs finite; NaN is the ROS float convention.
  float invalid_depth_m = 0.0f;
  double depth_noise_stddev_m = 0.0;  ///< Gaussian noise on valid depths (m); 0 = off, ~0.005
  double color_noise_stddev = 0.0;    ///< Gaussian noise per channel in 8-bit units; 0 = off
  uint64_t seed = 1;                  ///< seeds the noise
  double near_clip_m = 0.05;          ///< the rasterizer's near plane (m), < min_depth_m
};

/// The robot's RGB-D camera. Owns a rasterizer and its image; one per thread.
class KinectCamera {
 public:
  /// A camera whose optical frame is `X_BC` in the robot's root frame (base_footprint).
  /// @throws InputError when the options are out of range.
  KinectCamera(const Eigen::Isometry3d& X_BC, const KinectOptions& options = {});
  /// A camera at the robot model's camera link (`names.camera_link`).
  /// @throws InputError when the link is missing or the options are out of range.
  KinectCamera(const RobotModel& robot, const KinectOptions& options = {},
               const RobotFrameNames& names = {});

  /// Renders what the camera sees with the robot's root at `X_WB`; the scene's obstacles must
  /// already be posed. The robot's own visuals are never drawn. The returned image stays valid
  /// until the next call. Depth is z along the optical axis (m); see KinectOptions for invalid
  /// pixels and noise.
  const RgbdImage& Capture(const RenderScene& scene, const Eigen::Isometry3d& X_WB);

  /// Restarts the noise stream.
  void Reseed(uint64_t seed) { rng_.seed(seed); }

  const CameraIntrinsics& intrinsics() const { return rasterizer_.intrinsics(); }
  const KinectOptions& options() const { return options_; }
  /// The optical frame in the robot's root frame.
  const Eigen::Isometry3d& X_BC() const { return X_BC_; }
  const RasterStats& stats() const { return rasterizer_.stats(); }

 private:
  KinectOptions options_;
  Eigen::Isometry3d X_BC_;
  Rasterizer rasterizer_;
  RgbdImage image_;
  std::mt19937_64 rng_;
};

/// An orbiting view: the camera looks at `target_m` from `distance_m` away.
struct OrbitView {
  Eigen::Vector3d target_m{0.0, 0.0, 0.0};  ///< the point looked at (world, m)
  double azimuth_rad = -2.3;   ///< direction from the target to the camera, CCW from +x
  double elevation_rad = 0.7;  ///< above the horizontal, in (-pi/2, pi/2)
  double distance_m = 9.0;     ///< from the target (m), > 0
};

/// A view that follows the robot from behind and above.
struct FollowView {
  double distance_m = 2.2;    ///< behind the robot, horizontally (m)
  double height_m = 1.4;      ///< above the floor (m)
  double look_ahead_m = 1.0;  ///< the target is this far ahead of the robot (m)
  double target_height_m = 0.2;
};

/// The GUI's free camera.
struct ViewerOptions {
  int width = 640;                 ///< pixels
  int height = 480;                ///< pixels
  double vertical_fov_deg = 50.0;  ///< full vertical field of view; the horizontal follows
  double near_clip_m = 0.05;
  double far_clip_m = 100.0;
};

/// A free camera that draws everything, including the robot. One per thread.
class ViewerCamera {
 public:
  /// @throws InputError when the options are out of range.
  explicit ViewerCamera(const ViewerOptions& options = {});

  /// The optical frame of a camera at `eye_m` looking at `target_m`, with world +z up in the
  /// image. @pre eye and target differ and the view is not vertical.
  static Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye_m, const Eigen::Vector3d& target_m);
  /// The optical frame of an orbit view.
  static Eigen::Isometry3d OrbitPose(const OrbitView& view);
  /// The optical frame of a follow view of a robot at `X_WR`.
  static Eigen::Isometry3d FollowPose(const FollowView& view, const Pose2& X_WR);
  /// An orbit view that frames the whole world.
  static OrbitView Overview(const WorldSpec& world);

  /// Renders the scene (robot included when the scene has it) from optical frame `X_WC`.
  const RgbdImage& Render(const RenderScene& scene, const Eigen::Isometry3d& X_WC);

  const CameraIntrinsics& intrinsics() const { return rasterizer_.intrinsics(); }

 private:
  Rasterizer rasterizer_;
  RgbdImage image_;
};

}  // namespace asl::sim
