#pragma once

#include <cmath>

namespace asl::mapping {

/// A planar pose (m, m, rad), mapping's own type so that it needs nothing of sim/.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/// Wraps an angle to (-pi, pi].
double NormalizeAngle(double angle_rad);

/// a ⊕ b: b expressed in a's frame, composed onto a.
Pose2 Compose(const Pose2& a, const Pose2& b);

/// a ⊖ b: the pose of a in b's frame (the increment from b to a).
Pose2 Between(const Pose2& b, const Pose2& a);

}  // namespace asl::mapping
