#include "mapping/motion_model.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace asl::mapping {
namespace {

TEST(MotionModelTest, SigmasFollowGMappingFormulas) {
  const MotionModelOptions o{.srr = 0.1, .srt = 0.2, .str = 0.1, .stt = 0.2};
  const MotionNoiseSigmas s = MotionSigmas(o, {0.3, -0.4, 0.5});
  EXPECT_NEAR(s.x_m, 0.1 * 0.3 + 0.1 * 0.5 + 0.03 * 0.4, 1e-12);
  EXPECT_NEAR(s.y_m, 0.1 * 0.4 + 0.1 * 0.5 + 0.03 * 0.3, 1e-12);
  EXPECT_NEAR(s.theta_rad, 0.2 * 0.5 + 0.2 * 0.5, 1e-12);
}

TEST(MotionModelTest, SampledIncrementsHaveTheFormulaMeanAndSpread) {
  const MotionModelOptions o{.srr = 0.1, .srt = 0.2, .str = 0.1, .stt = 0.2};
  const Pose2 odom_old{1.0, 2.0, 0.7};
  const Pose2 increment{0.4, 0.1, 0.3};
  const Pose2 odom_new = Compose(odom_old, increment);
  const Pose2 start{-3.0, 5.0, -2.0};  // particle pose, unrelated to the odometry frame
  const MotionNoiseSigmas expected = MotionSigmas(o, increment);
  std::mt19937_64 rng(42);
  const int n = 40000;
  double sum[3] = {0, 0, 0}, sum_sq[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const Pose2 d = Between(start, SampleMotion(o, start, odom_old, odom_new, rng));
    const double e[3] = {d.x - increment.x, d.y - increment.y,
                         NormalizeAngle(d.theta - increment.theta)};
    for (int k = 0; k < 3; ++k) {
      sum[k] += e[k];
      sum_sq[k] += e[k] * e[k];
    }
  }
  const double sigma[3] = {expected.x_m, expected.y_m, expected.theta_rad};
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / n;
    const double sd = std::sqrt(sum_sq[k] / n - mean * mean);
    EXPECT_NEAR(mean, 0.0, 4.0 * sigma[k] / std::sqrt(double(n))) << "component " << k;
    EXPECT_NEAR(sd / sigma[k], 1.0, 0.02) << "component " << k;
  }
}

TEST(MotionModelTest, NoMotionMeansNoNoise) {
  std::mt19937_64 rng(1);
  const Pose2 p{1, 2, 3};
  const Pose2 q = SampleMotion({}, p, {5, 5, 1}, {5, 5, 1}, rng);
  EXPECT_DOUBLE_EQ(q.x, p.x);
  EXPECT_DOUBLE_EQ(q.y, p.y);
  EXPECT_NEAR(NormalizeAngle(q.theta - p.theta), 0.0, 1e-12);
}

}  // namespace
}  // namespace asl::mapping
