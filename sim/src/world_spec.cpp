#include "sim/world_spec.h"

#include <cmath>

#include "common/assert.h"

namespace asl::sim {
namespace {

// Length of the polyline through the waypoints, closed when `closed`.
double PathLength(const std::vector<Eigen::Vector2d>& points, bool closed) {
  double length = 0.0;
  for (size_t i = 0; i + 1 < points.size(); ++i) length += (points[i + 1] - points[i]).norm();
  if (closed && points.size() > 1) length += (points.front() - points.back()).norm();
  return length;
}

// The point at arc length `s` (0 <= s <= length) along the polyline.
Eigen::Vector2d PointAlong(const std::vector<Eigen::Vector2d>& points, bool closed, double s) {
  const size_t segments = closed ? points.size() : points.size() - 1;
  for (size_t i = 0; i < segments; ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % points.size()];
    const double segment = (b - a).norm();
    if (s <= segment || i + 1 == segments) {
      return segment > 0.0 ? Eigen::Vector2d(a + (b - a) * std::min(1.0, s / segment)) : a;
    }
    s -= segment;
  }
  return points.back();
}

}  // namespace

double WrapAngle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * M_PI);
  if (wrapped <= -M_PI) wrapped += 2.0 * M_PI;
  return wrapped;
}

Eigen::Isometry3d ToIsometry(const Pose2& pose, double z_m) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = Eigen::AngleAxisd(pose.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  transform.translation() = Eigen::Vector3d(pose.x, pose.y, z_m);
  return transform;
}

bool WorldSpec::operator==(const WorldSpec& other) const {
  return name == other.name && bounds == other.bounds && walls == other.walls &&
         obstacles == other.obstacles && robot_start == other.robot_start &&
         lighting == other.lighting && seed == other.seed;
}

double MotionPeriod(const Motion& motion) {
  ASL_ASSERT(motion.waypoints_m.size() >= 2 && motion.speed_mps > 0.0);
  const bool closed = motion.mode == PathMode::kLoop;
  const double length = PathLength(motion.waypoints_m, closed);
  return (closed ? length : 2.0 * length) / motion.speed_mps;
}

Pose2 ObstaclePoseAt(const Obstacle& obstacle, double time_s) {
  if (!obstacle.motion) return obstacle.pose;
  const Motion& motion = *obstacle.motion;
  const bool closed = motion.mode == PathMode::kLoop;
  const double length = PathLength(motion.waypoints_m, closed);
  if (length <= 0.0)
    return {motion.waypoints_m.front().x(), motion.waypoints_m.front().y(), obstacle.pose.theta};
  const double period = MotionPeriod(motion);
  // fraction of the cycle in [0, 1), then arc length along the path
  double cycle = std::fmod(time_s / period + motion.phase, 1.0);
  if (cycle < 0.0) cycle += 1.0;
  double s = 0.0;
  if (closed) {
    s = cycle * length;
  } else {
    s = cycle < 0.5 ? 2.0 * cycle * length : 2.0 * (1.0 - cycle) * length;
  }
  const Eigen::Vector2d p = PointAlong(motion.waypoints_m, closed, s);
  return {p.x(), p.y(), obstacle.pose.theta};
}

std::filesystem::path ResolveAssetPath(const WorldSpec& spec, const std::string& path) {
  const std::filesystem::path file(path);
  if (file.is_absolute() || spec.source_dir.empty()) return file;
  return spec.source_dir / file;
}

const char* ToString(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::kWall:
      return "wall";
    case ObstacleKind::kCabinet:
      return "cabinet";
    case ObstacleKind::kBin:
      return "bin";
    case ObstacleKind::kBox:
      return "box";
    case ObstacleKind::kColumn:
      return "column";
    case ObstacleKind::kPedestrian:
      return "pedestrian";
  }
  return "box";
}

std::optional<ObstacleKind> ObstacleKindFromString(const std::string& text) {
  for (ObstacleKind kind : {ObstacleKind::kWall, ObstacleKind::kCabinet, ObstacleKind::kBin,
                            ObstacleKind::kBox, ObstacleKind::kColumn, ObstacleKind::kPedestrian}) {
    if (text == ToString(kind)) return kind;
  }
  return std::nullopt;
}

Color DefaultColor(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::kWall:
      return {0.85f, 0.85f, 0.82f};
    case ObstacleKind::kCabinet:
      return {0.95f, 0.8f, 0.1f};
    case ObstacleKind::kBin:
      return {0.1f, 0.3f, 0.9f};
    case ObstacleKind::kBox:
      return {0.05f, 0.05f, 0.05f};
    case ObstacleKind::kColumn:
      return {0.5f, 0.5f, 0.5f};
    case ObstacleKind::kPedestrian:
      return {0.8f, 0.35f, 0.25f};
  }
  return {};
}

}  // namespace asl::sim
