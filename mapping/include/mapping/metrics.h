#pragma once

#include <vector>

#include "mapping/pose2.h"

/// @file
/// Trajectory error metrics: absolute trajectory error after the best rigid SE(2) alignment,
/// and relative pose error over fixed travelled distances.

namespace asl::mapping {

/// The rigid SE(2) transform T minimising Σ |T ⊕ p_i − q_i|² over positions (Umeyama without
/// scale). @pre the vectors have the same size.
Pose2 AlignSE2(const std::vector<Pose2>& estimate, const std::vector<Pose2>& reference);

/// RMSE (m) of the position error of `estimate` against `reference` (paired by index) after
/// AlignSE2. 0 for empty input. @pre same size.
double AbsoluteTrajectoryErrorRmse(const std::vector<Pose2>& estimate,
                                   const std::vector<Pose2>& reference);

/// Relative pose error over segments of `segment_length_m` of travel along the reference: for
/// every start i, j is the first index at which the reference path length from i reaches the
/// length; the error is |trans((ref_i⁻¹ ref_j)⁻¹ (est_i⁻¹ est_j))|. Returns the RMSE (m) and the
/// segment count; {0, 0} when the path is shorter than one segment.
struct RelativePoseError {
  double translation_rmse_m = 0.0;
  double rotation_rmse_rad = 0.0;
  int segments = 0;
};
RelativePoseError ComputeRelativePoseError(const std::vector<Pose2>& estimate,
                                           const std::vector<Pose2>& reference,
                                           double segment_length_m);

}  // namespace asl::mapping
