#include "mapping/pose2.h"

namespace asl::mapping {

double NormalizeAngle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * M_PI);
  if (wrapped <= -M_PI) wrapped += 2.0 * M_PI;
  return wrapped;
}

Pose2 Compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, NormalizeAngle(a.theta + b.theta)};
}

Pose2 Between(const Pose2& b, const Pose2& a) {
  const double c = std::cos(b.theta), s = std::sin(b.theta);
  const double dx = a.x - b.x, dy = a.y - b.y;
  return {c * dx + s * dy, -s * dx + c * dy, NormalizeAngle(a.theta - b.theta)};
}

}  // namespace asl::mapping
