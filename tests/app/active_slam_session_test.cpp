#include "app/core/active_slam_session.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "mapping/map_io.h"
#include "rl/exploration_run.h"
#include "sim/world_io.h"

namespace asl::app {
namespace {

const std::filesystem::path kSimpleWorld =
    std::filesystem::path(ASL_SOURCE_DIR) / "assets/worlds/simple.json";
const std::filesystem::path kUnknownWorld =
    std::filesystem::path(ASL_SOURCE_DIR) / "assets/worlds/unknown.json";
const std::filesystem::path kShippedPolicy =
    std::filesystem::path(ASL_SOURCE_DIR) / "assets/policies/rppo_simple_to_complex.ckpt";

// A session in unknown.json driven by the shipped policy, as `asl explore` sets it up.
std::unique_ptr<ActiveSlamSession> ShippedPolicySession(ActiveSlamOptions options) {
  static const sim::WorldSpec world = sim::LoadWorld(kUnknownWorld);
  static const sim::RobotModel robot = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
  std::unique_ptr<rl::Policy> policy = rl::Policy::Load(kShippedPolicy);
  options.env = rl::EnvOptionsForPolicy(*policy, kShippedPolicy);
  return std::make_unique<ActiveSlamSession>(world, robot, std::move(policy), options);
}

// Steers towards `target` (m): turn in place-ish when the heading is off, else drive.
sim::VelocityCommand Steer(const sim::Pose2& pose, const Eigen::Vector2d& target) {
  const double heading = std::atan2(target.y() - pose.y, target.x() - pose.x);
  const double error = std::remainder(heading - pose.theta, 2.0 * M_PI);
  const double omega = std::clamp(2.0 * error, -M_PI / 3.0, M_PI / 3.0);
  return {std::abs(error) < 0.3 ? 0.3 : 0.1, omega};
}

// The scripted loop of the mapping issue: teleop around simple.json's free middle twice, then
// the map must match the ground truth (IoU >= 0.8) and the SLAM trajectory the true one
// (ATE <= 0.05 m).
TEST(ActiveSlamSessionTest, AScriptedLoopInTheSimpleWorldMapsItAccurately) {
  sim::WorldSpec world = sim::LoadWorld(kSimpleWorld);
  world.robot_start.pose = sim::Pose2{-2.5, -1.0, 0.0};
  const sim::RobotModel robot = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
  ActiveSlamOptions options;
  options.max_time_s = 1000.0;
  options.coverage_patience_s = 1000.0;
  options.seed = 7;
  ActiveSlamSession session(world, robot, nullptr, options);

  const std::vector<Eigen::Vector2d> loop = {{1.8, -1.0}, {1.8, 1.2}, {-2.5, 1.2}, {-2.5, -1.0}};
  size_t next = 0;
  int laps = 0, steps = 0;
  while (laps < 2 && steps < 2000) {
    const sim::Pose2 pose = session.env().simulator().robot_pose();
    if (std::hypot(loop[next].x() - pose.x, loop[next].y() - pose.y) < 0.15) {
      next = (next + 1) % loop.size();
      laps += next == 0 ? 1 : 0;
    }
    const ActiveSlamStep step = session.Step(Steer(pose, loop[next]));
    ASSERT_FALSE(step.collision) << "at t = " << step.time_s;
    ++steps;
  }
  ASSERT_EQ(laps, 2) << "the scripted loop did not finish";
  const nlohmann::json metrics = session.Metrics();
  std::printf("%s\n", metrics.dump().c_str());
  EXPECT_GE(metrics["map_iou"].get<double>(), 0.8) << metrics.dump();
  EXPECT_LE(metrics["ate_rmse_m"].get<double>(), 0.05) << metrics.dump();
  EXPECT_GE(metrics["coverage"].get<double>(), 0.9) << metrics.dump();
  EXPECT_EQ(metrics["collisions"].get<int>(), 0);

  // the files it writes load back
  const auto folder = std::filesystem::temp_directory_path() / "asl_active_slam_test";
  std::filesystem::remove_all(folder);
  session.WriteOutputs(folder);
  const mapping::TrinaryMap map = mapping::ReadPgmYaml(folder / "map.yaml");
  EXPECT_GT(map.width, 100);
  for (const char* file : {"map.png", "trajectory_estimated.csv", "trajectory_true.csv",
                           "velocities.csv", "metrics.json"}) {
    EXPECT_TRUE(std::filesystem::exists(folder / file)) << file;
  }
  std::filesystem::remove_all(folder);
}

TEST(ActiveSlamSessionTest, StopsAtTheTimeLimit) {
  const sim::WorldSpec world = sim::LoadWorld(kSimpleWorld);
  const sim::RobotModel robot = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
  ActiveSlamOptions options;
  options.max_time_s = 3.0;
  ActiveSlamSession session(world, robot, nullptr, options);
  int steps = 0;
  while (!session.done() && steps < 100) {
    session.Step(sim::VelocityCommand{0.1, 0.5});
    ++steps;
  }
  EXPECT_EQ(steps, 15);  // 3 s of 0.2 s control steps
  EXPECT_EQ(session.stop_reason(), "time limit reached");
}

// Teleop reaches the simulator directly: v < 0 backs the robot up along its heading, (0, 0)
// stands still, and the SLAM's record holds the command as applied.
TEST(ActiveSlamSessionTest, TeleopCanStandStillAndReverse) {
  sim::WorldSpec world = sim::LoadWorld(kSimpleWorld);
  world.robot_start.pose = sim::Pose2{0.0, 0.0, 0.0};
  const sim::RobotModel robot = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
  ActiveSlamOptions options;
  ActiveSlamSession session(world, robot, nullptr, options);
  const sim::Pose2 start = session.env().simulator().robot_pose();

  // no key: 1 s standing still
  for (int i = 0; i < 5; ++i) {
    const ActiveSlamStep step = session.Step(sim::VelocityCommand{0.0, 0.0});
    EXPECT_EQ(step.command.v_mps, 0.0);
    EXPECT_EQ(step.command.omega_radps, 0.0);
  }
  const sim::Pose2 still = session.env().simulator().robot_pose();
  EXPECT_LT(std::hypot(still.x - start.x, still.y - start.y), 1e-3);
  EXPECT_LT(std::abs(std::remainder(still.theta - start.theta, 2 * M_PI)), 1e-3);

  // Down: 2 s at -0.2 m/s backs up by 0.4 m, minus the 1 m/s² ramp (2 cm)
  for (int i = 0; i < 10; ++i) {
    const ActiveSlamStep step = session.Step(sim::VelocityCommand{-0.2, 0.0});
    EXPECT_NEAR(step.command.v_mps, -0.2, 1e-6);
    ASSERT_FALSE(step.collision);
  }
  const sim::Pose2 back = session.env().simulator().robot_pose();
  const double along_heading_m =
      (back.x - still.x) * std::cos(still.theta) + (back.y - still.y) * std::sin(still.theta);
  EXPECT_NEAR(along_heading_m, -0.38, 0.03);
  EXPECT_NEAR(session.steps().back().command.v_mps, -0.2, 1e-6);

  // beyond the teleop limits the command is clamped to them
  const ActiveSlamStep fast = session.Step(sim::VelocityCommand{-5.0, 9.0});
  EXPECT_NEAR(fast.command.v_mps, -options.teleop_max_reverse_mps, 1e-6);
  EXPECT_NEAR(fast.command.omega_radps, options.teleop_max_omega_radps, 1e-6);
}

// The hybrid (frontier planner on the SLAM map, policy near obstacles, shield) explores the
// unknown world: the bounds (coverage >= 90 %, IoU >= 0.8, no collision in 5 minutes),
// and it ends because nothing reachable is left unmapped. Seed 1 circled for a minute in front
// of a frontier beside a wall (76 %) before the guidance gave up goals it made no progress
// towards; seed 18 then stalled in a pocket between a box, a cabinet and the wall, where the
// policy drives alone, and gave up the real frontiers (76 %) until the guide first drove alone
// for a while (FrontierGuidanceOptions::progress, recovery_s).
class FrontierGuidanceSeedTest : public ::testing::TestWithParam<uint64_t> {};

TEST_P(FrontierGuidanceSeedTest, FrontierGuidanceMapsTheUnknownWorld) {
  ActiveSlamOptions options;
  options.seed = GetParam();
  const auto session = ShippedPolicySession(options);
  while (!session->done()) session->Step();
  const nlohmann::json metrics = session->Metrics();
  std::printf("%s\n", metrics.dump().c_str());
  EXPECT_GE(metrics["coverage"].get<double>(), 0.9) << metrics.dump();
  EXPECT_GE(metrics["map_iou"].get<double>(), 0.8) << metrics.dump();
  EXPECT_EQ(metrics["collisions"].get<int>(), 0) << metrics.dump();
  EXPECT_LE(metrics["simulated_s"].get<double>(), 300.0);
  EXPECT_EQ(session->stop_reason().rfind("explored", 0), 0u) << session->stop_reason();
  EXPECT_EQ(metrics["guidance"], "frontier");
  EXPECT_EQ(metrics["weights"], "trained");
}

INSTANTIATE_TEST_SUITE_P(Seeds, FrontierGuidanceSeedTest, ::testing::Values(1u, 2u, 18u),
                         [](const ::testing::TestParamInfo<uint64_t>& param_info) {
                           return "seed" + std::to_string(param_info.param);
                         });

// The policy alone (the paper's setting) maps much less of it in the same minute.
TEST(ActiveSlamSessionTest, ThePolicyAloneCoversLessInTheSameTime) {
  ActiveSlamOptions options;
  options.seed = 2;
  options.max_time_s = 60.0;
  options.guidance.stop_when_explored = false;
  const auto guided = ShippedPolicySession(options);
  options.guidance.enabled = false;
  const auto alone = ShippedPolicySession(options);
  while (!guided->done()) guided->Step();
  while (!alone->done()) alone->Step();
  const double guided_coverage = guided->Metrics()["coverage"].get<double>();
  const double alone_coverage = alone->Metrics()["coverage"].get<double>();
  std::printf("coverage after 60 s: guided %.3f, policy alone %.3f\n", guided_coverage,
              alone_coverage);
  EXPECT_GE(guided_coverage, alone_coverage + 0.1);
  EXPECT_EQ(alone->Metrics()["policy_share"].get<double>(), 1.0);
}

}  // namespace
}  // namespace asl::app
