#pragma once

#include <vector>

#include "mapping/pose2.h"

/// @file
/// The plain, timestamped inputs of mapping/: a planar range scan and an odometry pose. The
/// simulator, a recorded CARMEN log or a real robot driver all convert to these.

namespace asl::mapping {

/// One planar laser scan in the laser frame L (x forward, y left, beams counter-clockwise).
struct LaserScan {
  double time_s = 0.0;          ///< acquisition time (s)
  std::vector<float> ranges_m;  ///< one per beam, (num_beams); beam i at angle_min + i·increment
  float angle_min_rad = 0.0f;   ///< angle of beam 0 in L (rad), usually -pi/2
  float angle_increment_rad = 0.0f;  ///< angle between consecutive beams (rad), e.g. pi/180
  float range_min_m = 0.0f;          ///< readings <= this are invalid (m)
  float range_max_m = 50.0f;         ///< readings >= this mean "no return" and are ignored (m)
};

/// One odometry reading: the robot pose R in the odometry frame O, as integrated by the base.
struct Odometry {
  double time_s = 0.0;  ///< time of the reading (s)
  Pose2 X_OR;           ///< robot pose in the odometry frame (m, m, rad)
};

}  // namespace asl::mapping
