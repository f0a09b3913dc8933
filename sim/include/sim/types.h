#pragma once

#include <compare>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace asl::sim {

/// A planar pose: position in metres, heading (yaw, counter-clockwise from +x) in radians.
/// REP-103: x forward, y left, z up.
struct Pose2 {
  double x = 0.0;      ///< m
  double y = 0.0;      ///< m
  double theta = 0.0;  ///< rad, usually wrapped to (-pi, pi]
  bool operator==(const Pose2&) const = default;
};

/// A linear RGB colour, each channel in [0, 1].
struct Color {
  float r = 0.6f;
  float g = 0.6f;
  float b = 0.6f;
  bool operator==(const Color&) const = default;
};

/// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad);

/// The 3-D transform of a planar pose (rotation about z, at height z_m).
Eigen::Isometry3d ToIsometry(const Pose2& pose, double z_m = 0.0);

}  // namespace asl::sim
