#include "mapping/slam_eval.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <unistd.h>

#include "mapping/carmen_log.h"
#include "mapping/map_io.h"

namespace asl::mapping {
namespace {

std::filesystem::path IntelLog() {
  return std::filesystem::path(ASL_SHARED_DATASETS_DIR) / "carmen" / "intel-corrected.log.gz";
}

TEST(SlamEvalTest, NoiseModelHasTheDocumentedBiasAndSpread) {
  // 1000 straight 0.5 m steps: dx is scaled by 1.02, heading drifts by 0.005 rad per metre
  std::vector<Pose2> reference;
  for (int i = 0; i <= 1000; ++i) reference.push_back({0.5 * i, 0.0, 0.0});
  double sum_dx = 0, sum_dx2 = 0, sum_dt = 0;
  const std::vector<Pose2> odometry = MakeNoisyOdometry(reference, OdometryNoise::kDefault, 3);
  for (size_t i = 1; i < odometry.size(); ++i) {
    const Pose2 d = Between(odometry[i - 1], odometry[i]);
    sum_dx += d.x;
    sum_dx2 += d.x * d.x;
    sum_dt += d.theta;
  }
  const double n = 1000.0, mean_dx = sum_dx / n;
  EXPECT_NEAR(mean_dx, 0.51, 3 * 0.025 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_dx2 / n - mean_dx * mean_dx), 0.05 * 0.5, 0.003);
  EXPECT_NEAR(sum_dt / n, 0.0025, 3 * 0.005 / std::sqrt(n));
  // strong doubles everything; none is the reference itself
  const std::vector<Pose2> exact = MakeNoisyOdometry(reference, OdometryNoise::kNone, 3);
  EXPECT_NEAR(exact.back().x, reference.back().x, 1e-9);
  const std::vector<Pose2> strong = MakeNoisyOdometry(reference, OdometryNoise::kStrong, 3);
  EXPECT_NEAR(Between(strong[0], strong[1]).x,
              0.52 + 2 * (Between(odometry[0], odometry[1]).x - 0.51), 1e-12);
}

// The CI regression test: the first 300 scans of the Intel log, default noise, 30 particles.
TEST(SlamEvalTest, IntelFirst300ScansStayWithinTheAteBound) {
  if (!std::filesystem::exists(IntelLog())) {
    GTEST_SKIP() << "needs " << IntelLog() << " (the shared CARMEN datasets)";
  }
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("asl_slam_eval_test_" + std::to_string(::getpid()));
  SlamEvalOptions options;
  options.log_path = IntelLog();
  options.max_scans = 300;
  options.seed = 1;
  options.out_dir = dir;
  options.noisy_log_path = dir / "noisy.log";
  const SlamEvalResult r = RunSlamEval(options);
  EXPECT_EQ(r.scans, 300);
  EXPECT_LT(r.ate_rmse_m, 0.2);
  EXPECT_GT(r.odom_ate_rmse_m, 1.0);  // the noise is real: odometry alone is far worse
  EXPECT_LT(r.rpe_1m_m, 0.15);
  EXPECT_GT(r.resamplings, 0);
  // 30 particles cost less than 30 maps: they share unchanged patches (~19 maps' worth here;
  // resampled copies share everything, and with half of ROS's rotation noise the filter
  // resamples less often than with ROS's)
  EXPECT_LT(r.peak_map_mb, 30 * r.best_map_mb * 2 / 3);

  // the map files load, and the noisy log holds exactly the odometry that was used
  const TrinaryMap map = ReadPgmYaml(dir / "map.yaml");
  EXPECT_GT(map.width * map.resolution_m, 20.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "map.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "map_trajectory.csv"));
  const CarmenLog noisy = ReadCarmenLog(dir / "noisy.log");
  ASSERT_EQ(noisy.scans.size(), 300u);
  for (size_t i = 0; i < 300; i += 37) {
    EXPECT_DOUBLE_EQ(noisy.scans[i].X_OR.x, r.odometry[i].x);
    EXPECT_DOUBLE_EQ(noisy.scans[i].X_OR.theta, r.odometry[i].theta);
  }
  std::filesystem::remove_all(dir);
}

// The evaluation halves ROS's rotation noise (srt, stt): with ROS's, more particles' matches
// end in a wrong optimum, their weights collapse and the filter resamples more often.
TEST(SlamEvalTest, HalfOfRosRotationNoiseResamplesLessOnIntel) {
  if (!std::filesystem::exists(IntelLog())) {
    GTEST_SKIP() << "needs " << IntelLog() << " (the shared CARMEN datasets)";
  }
  SlamEvalOptions options;
  EXPECT_EQ(options.slam.motion.srr, 0.1);
  EXPECT_EQ(options.slam.motion.srt, 0.1);
  EXPECT_EQ(options.slam.motion.str, 0.1);
  EXPECT_EQ(options.slam.motion.stt, 0.1);
  options.log_path = IntelLog();
  options.max_scans = 300;
  options.seed = 1;
  const SlamEvalResult half = RunSlamEval(options);
  options.slam.motion.srt = 0.2;
  options.slam.motion.stt = 0.2;
  const SlamEvalResult ros = RunSlamEval(options);
  // seed 1: 15 vs 38 resamplings, ATE 0.036 vs 0.076 m
  EXPECT_LT(half.resamplings, 0.7 * ros.resamplings);
  EXPECT_LT(half.ate_rmse_m, 0.1);
}

}  // namespace
}  // namespace asl::mapping
