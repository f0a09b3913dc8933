#pragma once

#include <vector>

#include <Eigen/Core>

#include "mapping/map_io.h"

/// @file
/// Frontier-based exploration goals on a trinary map (Yamauchi's frontiers): where the known
/// free space borders the unknown, and the shortest collision-free way there. Active SLAM uses
/// it to tell a local driving policy which way the unmapped part of the world lies.

namespace asl::mapping {

struct FrontierOptions {
  /// Cells closer than this to an occupied cell are not traversable (m): the robot's radius
  /// plus a margin. The Turtlebot2's footprint radius is 0.177 m.
  double clearance_m = 0.30;
  /// Frontier clusters (8-connected) with fewer cells are ignored: single cells at the edge of
  /// a scan's fan are noise, not a way into unknown space.
  int min_frontier_cells = 8;
  /// The waypoint lies this far along the shortest path to the nearest frontier (m), or at the
  /// frontier when it is closer.
  double lookahead_m = 0.8;
  /// When the robot's own cell is not traversable (it drove close to a wall), the path starts
  /// at the nearest traversable cell within this distance (m).
  double max_start_search_m = 1.0;
  /// Frontier cells within this distance of an excluded point are ignored (m).
  double exclusion_radius_m = 0.5;
};

struct FrontierGuidance {
  bool found = false;                ///< a traversable path to a frontier exists
  Eigen::Vector2d waypoint_m{0, 0};  ///< map frame: lookahead_m along that path (m)
  Eigen::Vector2d goal_m{0, 0};      ///< map frame: the frontier cell that path ends at (m)
  double path_length_m = 0.0;        ///< length of the shortest path to the nearest frontier (m)
  int frontier_cells = 0;            ///< frontier cells in the clusters kept
  int clusters = 0;                  ///< frontier clusters kept
};

/// The nearest frontier (by path length over traversable cells, 8-connected) seen from
/// `robot_m` (map frame, m), and the waypoint `lookahead_m` along the way there. A frontier
/// cell is a traversable free cell with an unknown 4-neighbour. `excluded_m` (map frame, m):
/// frontiers given up on, e.g. ones the robot reached without the lidar seeing past them (an
/// unknown cell behind a grazing wall); the cells within exclusion_radius_m of them are not
/// frontiers. Linear in the map's cells (plus cells × excluded points).
/// @throws InputError for options out of range (clearance < 0, lookahead <= 0, ...).
FrontierGuidance GuideToFrontier(const TrinaryMap& map, const Eigen::Vector2d& robot_m,
                                 const FrontierOptions& options = {},
                                 const std::vector<Eigen::Vector2d>& excluded_m = {});

/// When to give up a frontier the robot is not getting closer to: a driver that cannot follow
/// the path (a turn it cannot make beside a wall, a gap the lidar sees but the robot does not
/// fit through) would otherwise circle in front of it for as long as the frontier stays.
struct FrontierProgressOptions {
  /// Give the goal up after this long without `min_progress_m` of progress (s).
  double timeout_s = 15.0;
  /// The path to the goal must get this much shorter (m) to count as progress.
  double min_progress_m = 0.25;
  /// Goals this close to the one being tracked (m) count as the same frontier.
  double same_goal_m = 0.5;
};

/// Tracks the progress towards the frontier goal over successive plans.
class FrontierProgress {
 public:
  /// @throws InputError for options out of range (timeout <= 0, negative distances).
  explicit FrontierProgress(const FrontierProgressOptions& options = {});

  /// Feeds the plan made at `now_s` (s); true when its goal has seen no progress for
  /// timeout_s, and should be given up. A plan without a frontier, or with a new goal, starts
  /// over.
  bool Stalled(const FrontierGuidance& plan, double now_s);

 private:
  FrontierProgressOptions options_;
  bool tracking_ = false;
  Eigen::Vector2d goal_m_{0, 0};
  double best_path_length_m_ = 0.0;
  double best_since_s_ = 0.0;
};

}  // namespace asl::mapping
