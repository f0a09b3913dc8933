#include "link_pose.h"

#include <algorithm>

#include "common/error.h"

namespace asl::sim::internal {

Eigen::Isometry3d LinkPoseInRootFrame(const RobotModel& robot, const std::string& link) {
  const bool known = std::any_of(robot.links.begin(), robot.links.end(),
                                 [&](const RobotLink& l) { return l.name == link; });
  ThrowUnless(known || link == robot.root_link,
              "robot '" + robot.name + "': no link named '" + link +
                  "' (check the URDF or the frame names given to the sensor)");
  Eigen::Isometry3d X_RL = Eigen::Isometry3d::Identity();
  std::string current = link;
  for (size_t depth = 0; current != robot.root_link && depth <= robot.joints.size(); ++depth) {
    const auto joint = std::find_if(robot.joints.begin(), robot.joints.end(),
                                    [&](const RobotJoint& j) { return j.child_link == current; });
    if (joint == robot.joints.end()) break;
    X_RL = joint->X_PC * X_RL;
    current = joint->parent_link;
  }
  return X_RL;
}

}  // namespace asl::sim::internal
