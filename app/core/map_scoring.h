#pragma once

#include <vector>

#include "mapping/map_io.h"
#include "sim/ground_truth.h"

/// @file
/// Scores a SLAM map against the simulator's ground truth. This is glue between sim/ and
/// mapping/ (neither knows the other), so it lives in app/core.
///
/// Definitions (cells of the ground-truth grid, usually 0.05 m):
/// - the reference free space F: cells not occupied at scan height and connected (4-neighbour)
///   to the spawn through such cells, i.e. the inside of the rooms the robot starts in;
/// - the reference surfaces O: occupied cells with a neighbour in F (what a lidar can see);
/// - the map's classes are looked up at each cell centre (the SLAM map and the world share a
///   frame: the SLAM starts from the odometry pose, which the simulator zeroes at the spawn).
/// - map IoU = |map free ∩ F| / |map free ∪ F| over the grid: 1 for a complete and correct map,
///   lowered both by unexplored space and by free space where the world is not free;
/// - occupied precision: the share of map-occupied cells within one cell of O; occupied
///   recall: the share of O within one cell of a map-occupied cell;
/// - coverage: the share of the robot-reachable cells (GroundTruthGrid::reachable) that the map
///   knows (free or occupied); explored area: map-free cells inside F times the cell area.

namespace asl::app {

struct MapScore {
  double iou = 0.0;                 ///< free-space IoU against F, [0, 1]
  double occupied_precision = 0.0;  ///< [0, 1]
  double occupied_recall = 0.0;     ///< [0, 1]
  double coverage = 0.0;            ///< of the reachable area, [0, 1]
  double explored_m2 = 0.0;         ///< known-free area inside F (m²)
  double reachable_m2 = 0.0;        ///< the reachable area (m²)
};

/// The reference free space F of `truth` (1 = in F), (height × width).
std::vector<uint8_t> ReferenceFreeSpace(const sim::GroundTruthGrid& truth);

/// Scores `map` against `truth`. `reference_free` is ReferenceFreeSpace(truth) (computed once
/// by callers that score often).
MapScore ScoreMap(const mapping::TrinaryMap& map, const sim::GroundTruthGrid& truth,
                  const std::vector<uint8_t>& reference_free);

}  // namespace asl::app
