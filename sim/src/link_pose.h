#pragma once

#include <string>

#include <Eigen/Geometry>

#include "sim/robot_model.h"

namespace asl::sim::internal {

/// Pose of `link` in the robot's root frame with every joint at zero, walked up the joint
/// list. Sensors use it so that they need nothing but the RobotModel value.
/// @throws InputError naming the link when the model has no such link.
Eigen::Isometry3d LinkPoseInRootFrame(const RobotModel& robot, const std::string& link);

}  // namespace asl::sim::internal
