#pragma once

#include <vector>

#include "mapping/occupancy_grid.h"
#include "mapping/pose2.h"
#include "mapping/sensor_data.h"

/// @file
/// GMapping's scan matcher: a scan is scored against a particle's own grid by looking, for
/// every beam endpoint, for the nearest occupied cell (whose cell in front along the beam is
/// free) in a (2k+1)² kernel, and the pose is improved by hill climbing with step halving.

namespace asl::mapping {

/// Scan matcher settings (ROS slam_gmapping names and defaults).
struct ScanMatcherOptions {
  double sigma = 0.05;         ///< endpoint matching: score += exp(-d²/sigma), d in m (m²)
  int kernel_size = 1;         ///< search window half-width (cells), usually 1
  double lstep_m = 0.05;       ///< initial translation step of the hill climbing (m)
  double astep_rad = 0.05;     ///< initial rotation step (rad)
  int iterations = 5;          ///< step halvings before giving up (GMapping's "iterations")
  double lsigma = 0.075;       ///< beam likelihood: log p += -d²/lsigma (m²)
  int lskip = 0;               ///< use every (lskip+1)-th beam for matching and likelihood
  double max_urange_m = 80.0;  ///< beams at least this long are not matched (m)
  /// Require the cell √2 cells in front of a matched cell (along the beam) to be free or
  /// unknown. The paper's rule; openslam_gmapping computes that offset with world2map() of a
  /// relative point, which adds the map's half size, so in practice its test always passes.
  bool require_free_in_front = true;
  /// Sub-cell refinement after the hill climbing: this many rounds of weighted point-to-point
  /// alignment of the endpoints to the matched cell means (kept only when the score rises).
  /// 0 is GMapping's matcher.
  int refine_iterations = 0;
};

/// The beams of one scan prepared for matching: endpoint and "one cell in front" point of every
/// used beam, in the robot frame R (m). Built once per scan and shared by all particles.
struct PreparedScan {
  std::vector<float> hit_x, hit_y;    ///< endpoints p_RH, (num_used)
  std::vector<float> free_x, free_y;  ///< points √2 cells before the endpoint along the beam
  std::vector<float> range_m;         ///< range of every used beam
  Pose2 X_RL;                         ///< laser in robot frame
};

/// Extracts the usable beams (range_min < r < range_max, r <= max_range, not skipped by lskip,
/// r < max_urange) of a scan taken by a laser at `X_RL` on the robot.
PreparedScan PrepareScan(const LaserScan& scan, const Pose2& X_RL, double max_range_m,
                         const ScanMatcherOptions& options, double resolution_m);

/// GMapping's score of the scan at robot pose X_WR (higher is better; at most the beam count).
double ScanScore(const OccupancyGrid& grid, const Pose2& X_WR, const PreparedScan& scan,
                 const ScanMatcherOptions& options);

/// Score and log-likelihood of the scan at X_WR (GMapping's likelihoodAndScore): every beam
/// with a match adds -d²/lsigma, every beam without one adds -0.5/lsigma.
struct ScanLikelihood {
  double score = 0.0;
  double log_likelihood = 0.0;
  int matched_beams = 0;
};
ScanLikelihood ScanScoreAndLikelihood(const OccupancyGrid& grid, const Pose2& X_WR,
                                      const PreparedScan& scan, const ScanMatcherOptions& options);

/// Hill climbing from `initial` (GMapping's ScanMatcher::optimize).
struct MatchResult {
  Pose2 X_WR;           ///< best pose found
  double score = 0.0;   ///< its score
  int evaluations = 0;  ///< score evaluations spent
};
MatchResult OptimizePose(const OccupancyGrid& grid, const Pose2& initial, const PreparedScan& scan,
                         const ScanMatcherOptions& options);

}  // namespace asl::mapping
