#include "mapping/motion_model.h"

#include <cmath>

namespace asl::mapping {

MotionNoiseSigmas MotionSigmas(const MotionModelOptions& options, const Pose2& increment) {
  const double ax = std::abs(increment.x), ay = std::abs(increment.y);
  const double at = std::abs(increment.theta);
  const double sxy = 0.3 * options.srr;
  return {options.srr * ax + options.str * at + sxy * ay,
          options.srr * ay + options.str * at + sxy * ax,
          options.stt * at + options.srt * std::sqrt(ax * ax + ay * ay)};
}

Pose2 SampleMotion(const MotionModelOptions& options, const Pose2& X_WR, const Pose2& odom_old,
                   const Pose2& odom_new, std::mt19937_64& rng) {
  const Pose2 increment = Between(odom_old, odom_new);
  const MotionNoiseSigmas sigma = MotionSigmas(options, increment);
  std::normal_distribution<double> normal(0.0, 1.0);
  Pose2 noisy = increment;
  noisy.x += sigma.x_m * normal(rng);
  noisy.y += sigma.y_m * normal(rng);
  noisy.theta = NormalizeAngle(noisy.theta + sigma.theta_rad * normal(rng));
  return Compose(X_WR, noisy);
}

}  // namespace asl::mapping
