#include "rl/exploration_reward.h"

#include <cmath>

#include <gtest/gtest.h>

namespace asl::rl {
namespace {

constexpr double kControlPeriod_s = 0.2;

// Drives a unicycle (v, ω) for `steps` control steps and counts the detector's firings.
int CountFirings(SpinDetector& detector, double v_mps, double omega_radps, int steps) {
  double x = 0.0, y = 0.0, theta = 0.0;
  int firings = 0;
  for (int i = 0; i <= steps; ++i) {
    firings += detector.Update(i * kControlPeriod_s, x, y, theta) ? 1 : 0;
    x += v_mps * std::cos(theta) * kControlPeriod_s;
    y += v_mps * std::sin(theta) * kControlPeriod_s;
    theta = std::remainder(theta + omega_radps * kControlPeriod_s, 2.0 * M_PI);
  }
  return firings;
}

TEST(SpinDetectorTest, FiresOnARobotCirclingAtTheLargestTurnRate) {
  SpinDetector detector;
  // ω = π/3: a full turn every 6 s, so in 60 s about 10 full turns, caught once per turn
  const int firings = CountFirings(detector, 0.1, M_PI / 3.0, 300);
  EXPECT_GE(firings, 8);
  EXPECT_LE(firings, 10);
}

TEST(SpinDetectorTest, FiresOnTheSpotAndOnAWideSlowCircle) {
  SpinDetector on_the_spot;
  EXPECT_GE(CountFirings(on_the_spot, 0.0, -M_PI / 3.0, 100), 2);  // clockwise too
  SpinDetector wide;
  // v = 0.5, ω = π/3: radius 0.48 m, the circle stays within 1 m of its start
  EXPECT_GE(CountFirings(wide, 0.5, M_PI / 3.0, 100), 2);
}

TEST(SpinDetectorTest, NeverFiresOnAStraightRunOrAGentleCurve) {
  SpinDetector straight;
  EXPECT_EQ(CountFirings(straight, 0.1, 0.0, 2000), 0);
  SpinDetector curve;
  // ω = 0.3 rad/s at 0.5 m/s: radius 1.7 m, it leaves the 1 m neighbourhood before a full turn
  EXPECT_EQ(CountFirings(curve, 0.5, 0.3, 2000), 0);
  SpinDetector slow_turn;
  // ω = 0.5 rad/s turns only 5 rad in 10 s: never a full turn inside the window
  EXPECT_EQ(CountFirings(slow_turn, 0.1, 0.5, 2000), 0);
}

// Drives a closed patrol of a `side_m` square at 0.5 m/s, turning left on the spot-ish
// (v = 0.1, ω = π/3) at each corner: what a robot following the walls of a room does.
int CountSquarePatrolFirings(SpinDetector& detector, double side_m, int laps) {
  double x = 0.0, y = 0.0, theta = 0.0, time_s = 0.0;
  int firings = 0;
  const auto drive = [&](double v_mps, double omega_radps, int steps) {
    for (int i = 0; i < steps; ++i) {
      firings += detector.Update(time_s, x, y, theta) ? 1 : 0;
      x += v_mps * std::cos(theta) * kControlPeriod_s;
      y += v_mps * std::sin(theta) * kControlPeriod_s;
      theta = std::remainder(theta + omega_radps * kControlPeriod_s, 2.0 * M_PI);
      time_s += kControlPeriod_s;
    }
  };
  for (int corner = 0; corner < 4 * laps; ++corner) {
    drive(0.5, 0.0, static_cast<int>(side_m / (0.5 * kControlPeriod_s)));
    drive(0.1, M_PI / 3.0, 7);  // 7 × 0.2 s × π/3 ≈ 84°: about a right angle
  }
  return firings;
}

TEST(SpinDetectorTest, AWiderDetectorCatchesTheLoopsThatTheDefaultLetsThrough) {
  // The loop PPO policies settle into on simple.json: 0.5 m/s at ω ≈ 0.43 rad/s, radius
  // 1.16 m, a full turn every 14.6 s. The default (10 s, 1 m) cannot see it.
  SpinDetector default_detector;
  EXPECT_EQ(CountFirings(default_detector, 0.5, 0.43, 2000), 0);
  const SpinDetectorOptions wide{.window_s = 30.0, .max_extent_m = 4.0};
  SpinDetector wide_detector(wide);
  // 400 s: 27 full turns, caught once per turn (each needs a fresh 2π after a firing)
  const int firings = CountFirings(wide_detector, 0.5, 0.43, 2000);
  EXPECT_GE(firings, 24);
  EXPECT_LE(firings, 28);
  // ... and still never a straight run, nor a patrol of a 6 m square (a room's walls)
  SpinDetector straight(wide);
  EXPECT_EQ(CountFirings(straight, 0.5, 0.0, 2000), 0);
  SpinDetector patrol(wide);
  EXPECT_EQ(CountSquarePatrolFirings(patrol, 6.0, 5), 0);
  // the patrol turns a full 2π per lap: only its size keeps it from counting, so a small
  // square patrol (1.5 m) is caught
  SpinDetector small_patrol(wide);
  EXPECT_GE(CountSquarePatrolFirings(small_patrol, 1.5, 5), 3);
}

TEST(SpinDetectorTest, ResetForgetsTheHistory) {
  SpinDetector detector;
  EXPECT_EQ(CountFirings(detector, 0.0, M_PI / 3.0, 25), 0);  // 5 s: not yet a full turn
  detector.Reset();
  EXPECT_EQ(CountFirings(detector, 0.0, M_PI / 3.0, 25), 0);
}

TEST(RewardTest, FollowsEquationTwo) {
  const RewardOptions options;
  const StepReward motion = ComputeReward(options, 0.5, 0.0, false, false);
  EXPECT_EQ(motion.kind, RewardCase::kMotion);
  EXPECT_NEAR(motion.reward, 0.1, 1e-12);  // 500 such steps are worth 50
  EXPECT_NEAR(ComputeReward(options, 0.3, M_PI / 3.0, false, false).reward, 0.2 * 0.3 * 0.5, 1e-12);
  const StepReward spin = ComputeReward(options, 0.1, 1.0, false, true);
  EXPECT_EQ(spin.kind, RewardCase::kSpin);
  EXPECT_DOUBLE_EQ(spin.reward, -0.5);
  const StepReward crash = ComputeReward(options, 0.5, 0.0, true, true);
  EXPECT_EQ(crash.kind, RewardCase::kCollision);
  EXPECT_DOUBLE_EQ(crash.reward, -10.0);
}

}  // namespace
}  // namespace asl::rl
