#include "sim/camera.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/assert.h"
#include "common/error.h"

namespace asl::sim {
namespace {

CameraIntrinsics KinectIntrinsics(const KinectOptions& o) {
  ThrowUnless(o.width > 0 && o.height > 0, "KinectOptions: width and height must be > 0");
  ThrowUnless(std::isfinite(o.min_depth_m) && std::isfinite(o.max_depth_m) &&
                  o.min_depth_m >= 0.0 && o.max_depth_m > o.min_depth_m,
              "KinectOptions: need 0 <= min_depth_m < max_depth_m (Kinect v1: 0.4 and 4.0 m)");
  ThrowUnless(std::isfinite(o.near_clip_m) && o.near_clip_m > 0.0 &&
                  o.near_clip_m <= std::max(o.min_depth_m, 1e-3),
              "KinectOptions: near_clip_m must be in (0, min_depth_m] (usually 0.05 m)");
  ThrowUnless(std::isfinite(o.depth_noise_stddev_m) && o.depth_noise_stddev_m >= 0.0 &&
                  std::isfinite(o.color_noise_stddev) && o.color_noise_stddev >= 0.0,
              "KinectOptions: noise standard deviations must be finite and >= 0");
  CameraIntrinsics k = CameraIntrinsics::FromFieldOfView(o.width, o.height, o.horizontal_fov_deg,
                                                         o.vertical_fov_deg);
  k.near_m = o.near_clip_m;
  // nothing beyond the depth range is measured, but colour still sees it: keep the far plane
  // well beyond so distant walls are drawn in the RGB image
  k.far_m = std::max(100.0, 2.0 * o.max_depth_m);
  return k;
}

CameraIntrinsics ViewerIntrinsics(const ViewerOptions& o) {
  ThrowUnless(o.width > 0 && o.height > 0 && o.vertical_fov_deg > 0.0 && o.vertical_fov_deg < 170.0,
              "ViewerOptions: width, height > 0 and vertical_fov_deg in (0, 170) are required");
  const double half_v = 0.5 * o.vertical_fov_deg * M_PI / 180.0;
  const double half_h = std::atan(std::tan(half_v) * o.width / o.height);
  CameraIntrinsics k = CameraIntrinsics::FromFieldOfView(
      o.width, o.height, 2.0 * half_h * 180.0 / M_PI, o.vertical_fov_deg);
  k.near_m = o.near_clip_m;
  k.far_m = o.far_clip_m;
  return k;
}

}  // namespace

KinectCamera::KinectCamera(const Eigen::Isometry3d& X_BC, const KinectOptions& options)
    : options_(options), X_BC_(X_BC), rasterizer_(KinectIntrinsics(options)), rng_(options.seed) {}

KinectCamera::KinectCamera(const RobotModel& robot, const KinectOptions& options,
                           const RobotFrameNames& names)
    : KinectCamera(robot.LinkPoseInRoot(names.camera_link), options) {}

const RgbdImage& KinectCamera::Capture(const RenderScene& scene, const Eigen::Isometry3d& X_WB) {
  rasterizer_.Render(scene, X_WB * X_BC_, RasterFilter{.draw_robot = false}, image_);

  // depth: noise on what is measured, then the sensor's range
  const auto min_depth = static_cast<float>(options_.min_depth_m);
  const auto max_depth = static_cast<float>(options_.max_depth_m);
  const float invalid = options_.invalid_depth_m;
  float* __restrict depth = image_.depth_m.data();
  const size_t pixels = image_.depth_m.size();
  if (options_.depth_noise_stddev_m > 0.0) {
    std::normal_distribution<float> noise(0.0f, static_cast<float>(options_.depth_noise_stddev_m));
    for (size_t i = 0; i < pixels; ++i) {
      if (std::isfinite(depth[i])) depth[i] += noise(rng_);
    }
  }
  // (infinity, the sky, fails the range test too)
  for (size_t i = 0; i < pixels; ++i) {
    depth[i] = (depth[i] >= min_depth && depth[i] <= max_depth) ? depth[i] : invalid;
  }

  // colour noise, rounded and clamped to 8 bits
  if (options_.color_noise_stddev > 0.0) {
    std::normal_distribution<float> noise(0.0f, static_cast<float>(options_.color_noise_stddev));
    for (uint8_t& channel : image_.rgb) {
      const float value = std::round(channel + noise(rng_));
      channel = static_cast<uint8_t>(std::clamp(value, 0.0f, 255.0f));
    }
  }
  return image_;
}

ViewerCamera::ViewerCamera(const ViewerOptions& options) : rasterizer_(ViewerIntrinsics(options)) {}

Eigen::Isometry3d ViewerCamera::LookAt(const Eigen::Vector3d& eye_m,
                                       const Eigen::Vector3d& target_m) {
  const Eigen::Vector3d forward = target_m - eye_m;
  ASL_DEMAND(forward.norm() > 1e-9);
  const Eigen::Vector3d z = forward.normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());  // image right
  ASL_DEMAND(x.norm() > 1e-9);
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // image down
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x;
  X_WC.linear().col(1) = y;
  X_WC.linear().col(2) = z;
  X_WC.translation() = eye_m;
  return X_WC;
}

Eigen::Isometry3d ViewerCamera::OrbitPose(const OrbitView& view) {
  const double elevation = std::clamp(view.elevation_rad, -1.55, 1.55);
  const Eigen::Vector3d direction(std::cos(elevation) * std::cos(view.azimuth_rad),
                                  std::cos(elevation) * std::sin(view.azimuth_rad),
                                  std::sin(elevation));
  return LookAt(view.target_m + std::max(view.distance_m, 1e-3) * direction, view.target_m);
}

Eigen::Isometry3d ViewerCamera::FollowPose(const FollowView& view, const Pose2& X_WR) {
  const Eigen::Vector2d heading(std::cos(X_WR.theta), std::sin(X_WR.theta));
  const Eigen::Vector2d p(X_WR.x, X_WR.y);
  const Eigen::Vector2d eye = p - view.distance_m * heading;
  const Eigen::Vector2d target = p + view.look_ahead_m * heading;
  return LookAt({eye.x(), eye.y(), view.height_m}, {target.x(), target.y(), view.target_height_m});
}

OrbitView ViewerCamera::Overview(const WorldSpec& world) {
  const Eigen::Vector2d center = 0.5 * (world.bounds.min_m + world.bounds.max_m);
  const double extent = (world.bounds.max_m - world.bounds.min_m).norm();
  OrbitView view;
  view.target_m = {center.x(), center.y(), 0.0};
  view.elevation_rad = 0.9;
  view.distance_m = 1.1 * extent;
  return view;
}

const RgbdImage& ViewerCamera::Render(const RenderScene& scene, const Eigen::Isometry3d& X_WC) {
  rasterizer_.Render(scene, X_WC, RasterFilter{.draw_robot = true}, image_);
  return image_;
}

}  // namespace asl::sim
