#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sim/types.h"
#include "sim/world_spec.h"

/// @file
/// Ground truth for scoring maps and coverage: the world rasterized at the lidar's height into
/// an occupancy grid, and the free area the robot can reach from its spawn for its radius.

namespace asl::sim {

/// How the ground truth is computed.
struct GroundTruthOptions {
  double resolution_m = 0.05;  ///< cell size (m); usually the SLAM map's, 0.05
  /// Height of the cut that is "occupied" (m): the lidar's height, Lidar::height_m(); the
  /// Turtlebot2's laser_link is 0.4398 m above the floor.
  double scan_height_m = 0.44;
  double robot_radius_m = 0.178;  ///< for reachability (m); the Turtlebot2's footprint radius
  /// Obstacles lower than this still block the robot (m): the footprint is cut at several
  /// heights from 0.01 m up to it. Usually the robot's height, 0.45 m for a Turtlebot2.
  double robot_height_m = 0.45;
  /// Moving obstacles are not part of a static map; include them (at time 0) only if wanted.
  bool include_moving_obstacles = false;
  /// Where reachability starts. Unset: the world's fixed start pose, or else the free cell
  /// nearest the centre of its spawn region.
  std::optional<Eigen::Vector2d> spawn_m;
};

/// A grid over the world's bounds. Cell (ix, iy) covers [origin + (ix, iy) * resolution,
/// origin + (ix + 1, iy + 1) * resolution); rows run along +x, row iy = 0 is the lowest y.
struct GroundTruthGrid {
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m{0.0, 0.0};  ///< world position of cell (0, 0)'s lower corner
  int width = 0;                       ///< cells along x
  int height = 0;                      ///< cells along y
  /// 1 where any geometry at scan height overlaps the cell, (height x width), row-major.
  std::vector<uint8_t> occupied;
  /// 1 where the robot's centre can get to from the spawn without its disc touching anything
  /// (4-connected through cells whose centre has clearance > robot radius).
  std::vector<uint8_t> reachable;
  /// Distance from each cell centre to the nearest footprint geometry (m), (height x width).
  std::vector<float> clearance_m;
  Eigen::Vector2d spawn_m{0.0, 0.0};  ///< where reachability started

  size_t Index(int ix, int iy) const { return static_cast<size_t>(iy) * width + ix; }
  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  /// The centre of a cell (m).
  Eigen::Vector2d CellCenter(int ix, int iy) const {
    return origin_m + resolution_m * Eigen::Vector2d(ix + 0.5, iy + 0.5);
  }
  /// The cell containing a world point (may be outside the grid).
  Eigen::Vector2i CellOf(const Eigen::Vector2d& p_m) const {
    const Eigen::Vector2d q = (p_m - origin_m) / resolution_m;
    return {static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))};
  }
  bool IsOccupied(const Eigen::Vector2d& p_m) const;
  bool IsReachable(const Eigen::Vector2d& p_m) const;
  size_t OccupiedCount() const;
  size_t ReachableCount() const;
  /// Area of the reachable cells (m^2).
  double ReachableArea_m2() const;
};

/// Computes the ground truth of a world.
/// @throws InputError when the options are out of range, a mesh cannot be read, or no
/// reachable spawn exists.
GroundTruthGrid ComputeGroundTruth(const WorldSpec& world, const GroundTruthOptions& options = {});

}  // namespace asl::sim
