#include "sim/lidar.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

#include "planar_section.h"

namespace asl::sim {
namespace {

constexpr float kNoReturn = std::numeric_limits<float>::infinity();
constexpr float kTooClose = -std::numeric_limits<float>::infinity();

void Validate(const LidarOptions& o, const Eigen::Isometry3d& X_BL) {
  ThrowUnless(o.num_beams >= 1 && o.num_beams <= 100000,
              "LidarOptions: num_beams must be in [1, 100000] (usually 360)");
  ThrowUnless(std::isfinite(o.angle_min_rad) && std::isfinite(o.fov_rad) && o.fov_rad > 0.0 &&
                  o.fov_rad <= 2.0 * M_PI + 1e-9,
              "LidarOptions: fov_rad must be in (0, 2 pi] and angle_min_rad finite");
  ThrowUnless(std::isfinite(o.min_range_m) && std::isfinite(o.max_range_m) &&
                  o.min_range_m >= 0.0 && o.max_range_m > o.min_range_m,
              "LidarOptions: need 0 <= min_range_m < max_range_m (usually 0.15 and 12 m)");
  ThrowUnless(std::isfinite(o.noise_stddev_m) && o.noise_stddev_m >= 0.0,
              "LidarOptions: noise_stddev_m must be finite and >= 0 (usually 0.01 m)");
  const Eigen::Vector3d z_axis = X_BL.linear().col(2);
  ThrowUnless(z_axis.z() > std::cos(1e-3),
              "lidar: the lidar frame must be level (its z axis up within 1 mrad); a tilted 2D "
              "lidar does not scan a horizontal plane");
}

double Increment(const LidarOptions& o) {
  const bool full_circle = o.fov_rad >= 2.0 * M_PI - 1e-9;
  if (full_circle || o.num_beams == 1) return o.fov_rad / o.num_beams;
  return o.fov_rad / (o.num_beams - 1);
}

}  // namespace

Lidar::Lidar(const WorldSpec& world, const Eigen::Isometry3d& X_BL, const LidarOptions& options)
    : options_(options), X_BL_(X_BL), rng_(options.seed) {
  Validate(options, X_BL);
  section_ = std::make_unique<internal::PlanarSection>(
      internal::BuildSection(world, internal::SectionOptions{.heights_m = {X_BL.translation().z()},
                                                             .include_moving_obstacles = true}));
}

Lidar::Lidar(const WorldSpec& world, const RobotModel& robot, const LidarOptions& options,
             const RobotFrameNames& names)
    : Lidar(world, robot.LinkPoseInRoot(names.lidar_link), options) {}

Lidar::~Lidar() = default;
Lidar::Lidar(Lidar&&) noexcept = default;
Lidar& Lidar::operator=(Lidar&&) noexcept = default;

void Lidar::SetObstaclePoses(std::span<const Pose2> obstacle_poses) {
  section_->SetObstaclePoses(obstacle_poses);
}

double Lidar::CastRay(const Eigen::Vector2d& origin_m, double angle_rad, double max_range_m) const {
  return section_->CastRay(origin_m, {std::cos(angle_rad), std::sin(angle_rad)}, max_range_m);
}

LaserScan Lidar::Scan(const Pose2& X_WR, std::span<const Pose2> obstacle_poses, double time_s) {
  LaserScan scan;
  Scan(X_WR, obstacle_poses, time_s, scan);
  return scan;
}

void Lidar::Scan(const Pose2& X_WR, std::span<const Pose2> obstacle_poses, double time_s,
                 LaserScan& scan) {
  section_->SetObstaclePoses(obstacle_poses);
  // the lidar's planar pose: the mount's offset and yaw on top of the robot's
  const Eigen::Vector2d offset = X_BL_.translation().head<2>();
  const double mount_yaw = std::atan2(X_BL_.linear()(1, 0), X_BL_.linear()(0, 0));
  const double c = std::cos(X_WR.theta);
  const double s = std::sin(X_WR.theta);
  const Eigen::Vector2d origin(X_WR.x + c * offset.x() - s * offset.y(),
                               X_WR.y + s * offset.x() + c * offset.y());
  const double yaw = X_WR.theta + mount_yaw;

  const double increment = Increment(options_);
  scan.time_s = time_s;
  scan.angle_min_rad = static_cast<float>(options_.angle_min_rad);
  scan.angle_increment_rad = static_cast<float>(increment);
  scan.range_min_m = static_cast<float>(options_.min_range_m);
  scan.range_max_m = static_cast<float>(options_.max_range_m);
  scan.ranges_m.resize(options_.num_beams);

  std::normal_distribution<double> noise(0.0, options_.noise_stddev_m);
  const bool noisy = options_.noise_stddev_m > 0.0;
  for (int i = 0; i < options_.num_beams; ++i) {
    const double angle = yaw + options_.angle_min_rad + increment * i;
    const double range =
        section_->CastRay(origin, {std::cos(angle), std::sin(angle)}, options_.max_range_m);
    if (!std::isfinite(range)) {
      scan.ranges_m[i] = kNoReturn;
      continue;
    }
    const double measured = noisy ? range + noise(rng_) : range;
    if (measured < options_.min_range_m) {
      scan.ranges_m[i] = kTooClose;
    } else if (measured > options_.max_range_m) {
      scan.ranges_m[i] = kNoReturn;
    } else {
      scan.ranges_m[i] = static_cast<float>(measured);
    }
  }
}

LaserScan DepthImageToLaserScan(const RgbdImage& image, const CameraIntrinsics& k,
                                const FakeLaserOptions& options, double time_s) {
  ThrowUnless(options.scan_height_rows >= 1 && options.range_min_m >= 0.0 &&
                  options.range_max_m > options.range_min_m,
              "FakeLaserOptions: need scan_height_rows >= 1 and 0 <= range_min_m < range_max_m");
  ThrowUnless(image.width == k.width && image.height == k.height,
              "DepthImageToLaserScan: the image's size differs from the intrinsics'");
  // column u's centre looks along x_C = (u + 0.5 - cx) / fx; its angle in the scan frame is
  // positive to the left
  const auto column_angle = [&](int u) { return std::atan2(k.cx - (u + 0.5), k.fx); };
  const double angle_max = column_angle(0);
  const double angle_min = column_angle(k.width - 1);
  const int beams = k.width;
  const double increment = beams > 1 ? (angle_max - angle_min) / (beams - 1) : 0.0;

  LaserScan scan;
  scan.time_s = time_s;
  scan.angle_min_rad = static_cast<float>(angle_min);
  scan.angle_increment_rad = static_cast<float>(increment);
  scan.range_min_m = static_cast<float>(options.range_min_m);
  scan.range_max_m = static_cast<float>(options.range_max_m);
  scan.ranges_m.assign(beams, kNoReturn);

  // the band of rows centred on the optical centre, clamped to the image
  const int first = std::clamp(static_cast<int>(std::lround(k.cy - 0.5 * options.scan_height_rows)),
                               0, k.height - 1);
  const int last = std::min(k.height, first + options.scan_height_rows);
  for (int u = 0; u < k.width; ++u) {
    const double ray_x = (u + 0.5 - k.cx) / k.fx;
    const double angle = column_angle(u);
    const int beam =
        increment > 0.0 ? std::clamp(static_cast<int>(std::lround((angle - angle_min) / increment)),
                                     0, beams - 1)
                        : 0;
    for (int v = first; v < last; ++v) {
      const double depth = image.Depth(u, v);
      if (!std::isfinite(depth) || depth <= 0.0) continue;
      const double range = depth * std::sqrt(1.0 + ray_x * ray_x);  // hypot(x, z)
      if (range < options.range_min_m || range > options.range_max_m) continue;
      float& stored = scan.ranges_m[beam];
      if (!std::isfinite(stored) || range < stored) stored = static_cast<float>(range);
    }
  }
  return scan;
}

}  // namespace asl::sim
