#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "mapping/occupancy_grid.h"
#include "mapping/pose2.h"

/// @file
/// Map files: ROS map_server PGM+YAML (trinary), a PNG with the trajectory drawn, the
/// trajectory as CSV. Everything is written atomically.

namespace asl::mapping {

/// A trinary map as map_server sees it.
struct TrinaryMap {
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;  ///< cell side (m)
  Pose2 origin;                ///< world pose of the lower-left pixel (m, m, rad)
  /// (width·height), row-major, row 0 at the lowest y: -1 unknown, 0 free, 100 occupied
  std::vector<int8_t> cells;
};

/// Thresholds that turn counted hit fractions into a trinary map.
struct TrinaryOptions {
  /// A cell is occupied when hits/visits >= this (slam_gmapping's occ_thresh), else free.
  double occupied_fraction = 0.25;
};

/// Thresholds a snapshot (visited cells are free or occupied; never-visited cells unknown).
TrinaryMap ToTrinaryMap(const MapSnapshot& snapshot, const TrinaryOptions& options = {});

/// Writes `<stem>.pgm` and `<stem>.yaml` (free 254, occupied 0, unknown 205; occupied_thresh
/// 0.65, free_thresh 0.196, negate 0, origin of the lower-left pixel), both atomically.
/// @throws InputError naming the path when it cannot be written.
void WritePgmYaml(const TrinaryMap& map, const std::filesystem::path& stem);

/// Loads a map_server YAML and the PGM it names (relative to the YAML's folder), applying its
/// thresholds and negate flag (p = (255 − v)/255, or v/255 with negate).
/// @throws InputError naming the file and line or field when either is malformed.
TrinaryMap ReadPgmYaml(const std::filesystem::path& yaml_path);

/// Writes an RGB PNG of the map (white free, black occupied, grey unknown) with `trajectory`
/// drawn in red and, when given, `reference` in blue (world poses, m). Atomic.
void WriteMapPng(const TrinaryMap& map, const std::vector<Pose2>& trajectory,
                 const std::filesystem::path& path, const std::vector<Pose2>& reference = {});

/// Writes "index,time_s,x_m,y_m,theta_rad" rows; `times_s` may be empty (then time is blank).
void WriteTrajectoryCsv(const std::vector<Pose2>& trajectory, const std::vector<double>& times_s,
                        const std::filesystem::path& path);

}  // namespace asl::mapping
