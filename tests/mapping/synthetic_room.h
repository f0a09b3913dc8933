#pragma once

// A small synthetic world for the mapping tests: wall segments and an ideal lidar.
#include <cmath>
#include <limits>
#include <vector>

#include "mapping/pose2.h"
#include "mapping/sensor_data.h"

namespace asl::mapping::testing {

struct Segment {
  double x0, y0, x1, y1;
};

// A 10 m × 8 m room with an L-shaped inner wall and a box, so no pose is ambiguous.
inline std::vector<Segment> MakeRoom() {
  return {{0, 0, 10, 0},    {10, 0, 10, 8}, {10, 8, 0, 8},       {0, 8, 0, 0},
          {3, 2, 3, 5},     {3, 5, 5.5, 5}, {7, 2, 8, 2},        {8, 2, 8, 3.2},
          {8, 3.2, 7, 3.2}, {7, 3.2, 7, 2}, {1.2, 6.5, 2.0, 7.3}};
}

// Ranges of an ideal 180-beam, 180° lidar at X_WL; misses are reported as range_max.
inline LaserScan Raycast(const std::vector<Segment>& walls, const Pose2& X_WL, int beams = 180,
                         float range_max_m = 30.0f) {
  LaserScan scan;
  scan.angle_min_rad = float(-M_PI / 2);
  scan.angle_increment_rad = float(M_PI / (beams - 1));
  scan.range_max_m = range_max_m;
  scan.ranges_m.resize(size_t(beams));
  for (int i = 0; i < beams; ++i) {
    const double a = X_WL.theta + scan.angle_min_rad + i * double(scan.angle_increment_rad);
    const double dx = std::cos(a), dy = std::sin(a);
    double best = range_max_m;
    for (const Segment& w : walls) {
      const double ex = w.x1 - w.x0, ey = w.y1 - w.y0;
      const double det = dx * (-ey) - dy * (-ex);
      if (std::abs(det) < 1e-12) continue;
      const double rx = w.x0 - X_WL.x, ry = w.y0 - X_WL.y;
      const double t = (rx * (-ey) - ry * (-ex)) / det;
      const double u = (dx * ry - dy * rx) / det;
      if (t > 0 && u >= 0 && u <= 1 && t < best) best = t;
    }
    scan.ranges_m[size_t(i)] = float(best);
  }
  return scan;
}

}  // namespace asl::mapping::testing
