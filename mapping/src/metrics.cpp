#include "mapping/metrics.h"

#include <cmath>

#include "common/assert.h"

namespace asl::mapping {

Pose2 AlignSE2(const std::vector<Pose2>& estimate, const std::vector<Pose2>& reference) {
  ASL_DEMAND(estimate.size() == reference.size());
  if (estimate.empty()) return {};
  const double n = double(estimate.size());
  double mpx = 0, mpy = 0, mqx = 0, mqy = 0;
  for (size_t i = 0; i < estimate.size(); ++i) {
    mpx += estimate[i].x;
    mpy += estimate[i].y;
    mqx += reference[i].x;
    mqy += reference[i].y;
  }
  mpx /= n;
  mpy /= n;
  mqx /= n;
  mqy /= n;
  // the rotation maximising Σ q'·R p' is atan2(Σ p'×q', Σ p'·q')
  double dot = 0, cross = 0;
  for (size_t i = 0; i < estimate.size(); ++i) {
    const double px = estimate[i].x - mpx, py = estimate[i].y - mpy;
    const double qx = reference[i].x - mqx, qy = reference[i].y - mqy;
    dot += px * qx + py * qy;
    cross += px * qy - py * qx;
  }
  const double theta = std::atan2(cross, dot);
  const double c = std::cos(theta), s = std::sin(theta);
  return {mqx - (c * mpx - s * mpy), mqy - (s * mpx + c * mpy), theta};
}

double AbsoluteTrajectoryErrorRmse(const std::vector<Pose2>& estimate,
                                   const std::vector<Pose2>& reference) {
  ASL_DEMAND(estimate.size() == reference.size());
  if (estimate.empty()) return 0.0;
  const Pose2 T = AlignSE2(estimate, reference);
  double sum = 0.0;
  for (size_t i = 0; i < estimate.size(); ++i) {
    const Pose2 p = Compose(T, estimate[i]);
    sum += (p.x - reference[i].x) * (p.x - reference[i].x) +
           (p.y - reference[i].y) * (p.y - reference[i].y);
  }
  return std::sqrt(sum / double(estimate.size()));
}

RelativePoseError ComputeRelativePoseError(const std::vector<Pose2>& estimate,
                                           const std::vector<Pose2>& reference,
                                           double segment_length_m) {
  ASL_DEMAND(estimate.size() == reference.size());
  RelativePoseError result;
  const size_t n = reference.size();
  std::vector<double> along(n, 0.0);
  for (size_t i = 1; i < n; ++i) {
    along[i] = along[i - 1] +
               std::hypot(reference[i].x - reference[i - 1].x, reference[i].y - reference[i - 1].y);
  }
  double sum_t = 0.0, sum_r = 0.0;
  size_t j = 0;
  for (size_t i = 0; i < n; ++i) {
    if (j < i) j = i;
    while (j < n && along[j] - along[i] < segment_length_m) ++j;
    if (j >= n) break;
    const Pose2 d_ref = Between(reference[i], reference[j]);
    const Pose2 d_est = Between(estimate[i], estimate[j]);
    const Pose2 e = Between(d_ref, d_est);
    sum_t += e.x * e.x + e.y * e.y;
    sum_r += e.theta * e.theta;
    ++result.segments;
  }
  if (result.segments > 0) {
    result.translation_rmse_m = std::sqrt(sum_t / result.segments);
    result.rotation_rmse_rad = std::sqrt(sum_r / result.segments);
  }
  return result;
}

}  // namespace asl::mapping
