#pragma once

#include <random>

#include "mapping/pose2.h"

/// @file
/// GMapping's odometry motion model: the increment between two odometry poses, expressed in
/// the earlier pose's frame, gets Gaussian noise whose standard deviations grow with it.

namespace asl::mapping {

/// Noise coefficients of the odometry motion model (ROS slam_gmapping names and defaults).
struct MotionModelOptions {
  double srr = 0.1;  ///< translation error from translation (m/m)
  double srt = 0.2;  ///< rotation error from translation (rad/m)
  double str = 0.1;  ///< translation error from rotation (m/rad)
  double stt = 0.2;  ///< rotation error from rotation (rad/rad)
};

/// Standard deviations of the noise added to one increment (dx, dy, dθ) in the earlier pose's
/// frame, exactly as GMapping's MotionModel::drawFromMotion:
///   σx = srr·|dx| + str·|dθ| + 0.3·srr·|dy|,  σy = srr·|dy| + str·|dθ| + 0.3·srr·|dx|,
///   σθ = stt·|dθ| + srt·√(dx²+dy²).
struct MotionNoiseSigmas {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;
};
MotionNoiseSigmas MotionSigmas(const MotionModelOptions& options, const Pose2& increment);

/// Samples the new pose of a particle at `X_WR` given the odometry moved from `odom_old` to
/// `odom_new`: X_WR ⊕ (increment + noise).
Pose2 SampleMotion(const MotionModelOptions& options, const Pose2& X_WR, const Pose2& odom_old,
                   const Pose2& odom_new, std::mt19937_64& rng);

}  // namespace asl::mapping
