#include "mapping/metrics.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace asl::mapping {
namespace {

std::vector<Pose2> Loop() {
  std::vector<Pose2> path;
  for (int i = 0; i < 200; ++i) {
    const double a = 2 * M_PI * i / 200.0;
    path.push_back({5 * std::cos(a), 3 * std::sin(a), a + M_PI / 2});
  }
  return path;
}

TEST(MetricsTest, AteIsZeroForARigidlyMovedCopy) {
  const std::vector<Pose2> reference = Loop();
  std::vector<Pose2> moved;
  const Pose2 T{3.0, -2.0, 0.8};
  for (const Pose2& p : reference) moved.push_back(Compose(T, p));
  EXPECT_NEAR(AbsoluteTrajectoryErrorRmse(moved, reference), 0.0, 1e-9);
  const Pose2 back = AlignSE2(moved, reference);
  const Pose2 expected = Between(T, Pose2{});  // T⁻¹
  EXPECT_NEAR(back.x, expected.x, 1e-9);
  EXPECT_NEAR(back.y, expected.y, 1e-9);
  EXPECT_NEAR(NormalizeAngle(back.theta - expected.theta), 0.0, 1e-9);
}

TEST(MetricsTest, AteOfAConstantOffsetAfterAlignmentIsTheNoise) {
  // alternating ±0.1 m perpendicular error cannot be aligned away: RMSE 0.1 m
  const std::vector<Pose2> reference = Loop();
  std::vector<Pose2> estimate;
  for (size_t i = 0; i < reference.size(); ++i) {
    const double e = (i % 2 == 0) ? 0.1 : -0.1;
    estimate.push_back(Compose(reference[i], {0.0, e, 0.0}));
  }
  EXPECT_NEAR(AbsoluteTrajectoryErrorRmse(estimate, reference), 0.1, 2e-3);
}

TEST(MetricsTest, RelativePoseErrorOfAScaledPath) {
  // a straight path with estimates 10% too long: every 1 m segment is 0.1 m too long
  std::vector<Pose2> reference, estimate;
  for (int i = 0; i <= 100; ++i) {  // 0.125 m steps: 8 of them make exactly 1 m
    reference.push_back({0.125 * i, 0.0, 0.0});
    estimate.push_back({0.1375 * i, 0.0, 0.0});
  }
  const RelativePoseError rpe = ComputeRelativePoseError(estimate, reference, 1.0);
  EXPECT_NEAR(rpe.translation_rmse_m, 0.1, 1e-9);
  EXPECT_NEAR(rpe.rotation_rmse_rad, 0.0, 1e-12);
  EXPECT_EQ(rpe.segments, 93);
  EXPECT_EQ(ComputeRelativePoseError(estimate, reference, 50.0).segments, 0);
  EXPECT_EQ(ComputeRelativePoseError(estimate, reference, 12.5).segments, 1);
}

}  // namespace
}  // namespace asl::mapping
