#include "sim/simulator.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "common/error.h"
#include "sim/world_io.h"

// Scenes are designated initialisers that leave most fields at their defaults; GCC 12 warns
// about every omitted field (and then about the strings it thinks uninitialised).
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace asl::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kDeg = M_PI / 180.0;

const RobotModel& Turtlebot() {
  static const RobotModel model = LoadRobotModel(DefaultTurtlebotUrdf());
  return model;
}

// Options for outcome tests: no acceleration limits, perfect odometry.
SimulatorOptions Exact(DriveModel model) {
  return {.drive_model = model,
          .max_linear_accel_mps2 = 0.0,
          .max_angular_accel_radps2 = 0.0,
          .odometry_noise = OdometryNoise::None()};
}

// An empty 20 x 20 m world; the robot starts at the origin facing +x.
WorldSpec EmptyWorld() {
  return {.name = "empty",
          .bounds = {.min_m = {-10.0, -10.0}, .max_m = {10.0, 10.0}},
          .robot_start = {.pose = Pose2{0.0, 0.0, 0.0}}};
}

// A 6 x 6 m room with a bin, a box and a moving column; random spawns in the middle.
WorldSpec Room() {
  WorldSpec world{
      .name = "room",
      .bounds = {.min_m = {-3.5, -3.5}, .max_m = {3.5, 3.5}},
      .robot_start = {
          .region_min_m = {-2.5, -2.5}, .region_max_m = {2.5, 2.5}, .min_clearance_m = 0.2}};
  const double h = 3.0;
  world.walls = {{.start_m = {-h, -h}, .end_m = {h, -h}},
                 {.start_m = {h, -h}, .end_m = {h, h}},
                 {.start_m = {h, h}, .end_m = {-h, h}},
                 {.start_m = {-h, h}, .end_m = {-h, -h}}};
  world.obstacles = {
      {.name = "bin",
       .kind = ObstacleKind::kBin,
       .shape = {.type = ShapeType::kCylinder, .radius_m = 0.2, .height_m = 0.6},
       .pose = {1.5, 1.0, 0.0}},
      {.name = "box",
       .kind = ObstacleKind::kBox,
       .shape = {.type = ShapeType::kBox, .box_size_m = {0.6, 0.4, 0.5}},
       .pose = {-1.2, 1.5, 0.4}},
      {.name = "column",
       .kind = ObstacleKind::kColumn,
       .shape = {.type = ShapeType::kCylinder, .radius_m = 0.15, .height_m = 1.5},
       .motion = Motion{.mode = PathMode::kBackAndForth,
                        .waypoints_m = {{-2.0, -2.0}, {2.0, -2.0}},
                        .speed_mps = 0.4}},
  };
  return world;
}

class BothModels : public ::testing::TestWithParam<DriveModel> {};

INSTANTIATE_TEST_SUITE_P(Sim, BothModels,
                         ::testing::Values(DriveModel::kPlanar, DriveModel::kWheeled),
                         [](const ::testing::TestParamInfo<DriveModel>& model) {
                           return model.param == DriveModel::kPlanar ? "Planar" : "Wheeled";
                         });

TEST_P(BothModels, DrivesOneMetreInTwoSeconds) {
  Simulator sim(EmptyWorld(), Turtlebot(), Exact(GetParam()));
  for (int step = 0; step < 10; ++step) {
    EXPECT_FALSE(sim.Step({.v_mps = 0.5, .omega_radps = 0.0}).collision);
  }
  EXPECT_NEAR(sim.time_s(), 2.0, 1e-12);
  const Pose2 pose = sim.robot_pose();
  if (GetParam() == DriveModel::kPlanar) {
    EXPECT_NEAR(pose.x, 1.0, 1e-9);
  } else {
    // From rest the wheeled robot cannot take the velocity step at once: traction limits it to
    // ~5 m/s^2 while its weight shifts onto the back caster (COM 0.155 m high, 0.145 m ahead
    // of the back caster), i.e. 2.5 cm of lag at most; it stays behind, never ahead.
    EXPECT_LT(pose.x, 1.0);
    EXPECT_GT(pose.x, 1.0 - 0.03);
  }
  EXPECT_NEAR(pose.y, 0.0, 0.02);
  EXPECT_NEAR(pose.theta, 0.0, 1.0 * kDeg);
}

TEST_P(BothModels, DrivingAtHalfAMetrePerSecondForTwoSecondsCoversOneMetre) {
  Simulator sim(EmptyWorld(), Turtlebot(), Exact(GetParam()));
  for (int step = 0; step < 5; ++step) sim.Step({.v_mps = 0.5, .omega_radps = 0.0});  // run-up
  const Pose2 start = sim.robot_pose();
  for (int step = 0; step < 10; ++step) sim.Step({.v_mps = 0.5, .omega_radps = 0.0});
  const Pose2 end = sim.robot_pose();
  EXPECT_NEAR(std::hypot(end.x - start.x, end.y - start.y), 1.0, 0.02);
  EXPECT_NEAR(WrapAngle(end.theta - start.theta), 0.0, 1.0 * kDeg);
}

TEST_P(BothModels, TurnsAQuarterTurnInTwoSeconds) {
  Simulator sim(EmptyWorld(), Turtlebot(), Exact(GetParam()));
  for (int step = 0; step < 10; ++step) sim.Step({.v_mps = 0.1, .omega_radps = M_PI / 4.0});
  EXPECT_NEAR(sim.robot_pose().theta, M_PI / 2.0, 2.0 * kDeg);
  // On an arc of radius v / omega = 0.127 m: a quarter circle ends at (r, r).
  const double r = 0.1 / (M_PI / 4.0);
  EXPECT_NEAR(sim.robot_pose().x, r, 0.02);
  EXPECT_NEAR(sim.robot_pose().y, r, 0.02);
}

TEST_P(BothModels, FlagsACollisionDrivingIntoAWall) {
  WorldSpec world = EmptyWorld();
  world.walls = {{.start_m = {1.0, -2.0}, .end_m = {1.0, 2.0}, .thickness_m = 0.1}};
  Simulator sim(world, Turtlebot(), Exact(GetParam()));
  int first_collision = -1;
  StepResult hit;
  for (int step = 0; step < 20 && first_collision < 0; ++step) {
    const StepResult result = sim.Step({.v_mps = 0.5, .omega_radps = 0.0});
    if (result.collision) {
      first_collision = step;
      hit = result;
    }
  }
  // The bumper (0.178 m ahead of the centre) meets the wall's face at x = 0.95 after
  // 0.772 m, i.e. in the 8th step (1.4-1.6 s); the wheeled robot, lagging ~2 cm behind a
  // velocity step from rest, may reach it in the 9th.
  if (GetParam() == DriveModel::kPlanar) {
    EXPECT_EQ(first_collision, 7);
  } else {
    EXPECT_TRUE(first_collision == 7 || first_collision == 8) << first_collision;
  }
  EXPECT_NEAR(sim.robot_pose().x + 0.178, 0.95, 0.02);
  ASSERT_TRUE(hit.contact.has_value());
  EXPECT_EQ(hit.contact->wall_index, 0);
  EXPECT_EQ(hit.contact->obstacle_index, -1);
  EXPECT_NEAR(hit.contact->point_W.x(), 0.95, 0.01);
  EXPECT_NEAR(hit.contact->point_W.y(), 0.0, 0.03);
  EXPECT_NEAR(hit.contact->normal_W.x(), -1.0, 0.05);
  // The robot does not pass through the wall.
  for (int step = 0; step < 5; ++step) sim.Step({.v_mps = 0.5, .omega_radps = 0.0});
  EXPECT_LT(sim.robot_pose().x, 0.95 - 0.17);
}

TEST_P(BothModels, NeverCollidesInFreeSpace) {
  // Circles of radius <= 0.5 m around the origin, 1 m clear of the bin and 2 m of the walls.
  WorldSpec world = Room();
  world.obstacles.resize(2);
  world.robot_start.pose = Pose2{0.0, -0.5, 0.0};
  Simulator sim(world, Turtlebot(), Exact(GetParam()));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(0.1, 0.5);
  for (int step = 0; step < 150; ++step) {
    const StepResult result = sim.Step({.v_mps = speed(rng), .omega_radps = M_PI / 3.0});
    ASSERT_FALSE(result.collision) << "step " << step;
    ASSERT_FALSE(result.failure) << "step " << step;
  }
}

TEST_P(BothModels, MovingObstacleIsWhereItsPathSays) {
  WorldSpec world = Room();
  Simulator sim(world, Turtlebot(), SimulatorOptions{.drive_model = GetParam(), .seed = 3});
  const State start = sim.GetState();
  const double period = MotionPeriod(*world.obstacles[2].motion);
  EXPECT_GT(start.obstacle_time_offsets_s[2], 0.0);  // a random phase...
  EXPECT_LT(start.obstacle_time_offsets_s[2], period);
  EXPECT_EQ(start.obstacle_time_offsets_s[0], 0.0);  // ...for moving obstacles only
  for (int step = 0; step < 25; ++step) {
    const std::vector<Pose2> poses = sim.obstacle_poses();
    ASSERT_EQ(poses.size(), 3u);
    for (size_t i = 0; i < poses.size(); ++i) {
      EXPECT_EQ(poses[i], ObstaclePoseAt(world.obstacles[i],
                                         sim.time_s() + start.obstacle_time_offsets_s[i]));
    }
    sim.Step({.v_mps = 0.1, .omega_radps = M_PI / 3.0});
  }
}

TEST_P(BothModels, MovingColumnHitsAStandingRobotWhenItsPathSays) {
  // A column (r 0.2) sweeps along y = 0 from x = -2 at 0.5 m/s; the robot stands at the origin.
  // Its edge reaches the robot's back (0.178 m behind the centre) when the centre is at
  // x = -0.378, after (2 - 0.378) / 0.5 = 3.24 s: in the 17th step (3.2-3.4 s).
  WorldSpec world = EmptyWorld();
  world.obstacles = {{.kind = ObstacleKind::kColumn,
                      .shape = {.type = ShapeType::kCylinder, .radius_m = 0.2, .height_m = 1.0},
                      .motion = Motion{.mode = PathMode::kBackAndForth,
                                       .waypoints_m = {{-2.0, 0.0}, {2.0, 0.0}},
                                       .speed_mps = 0.5}}};
  SimulatorOptions options = Exact(GetParam());
  options.v_min_mps = 0.0;
  options.randomize_obstacle_phases = false;
  Simulator sim(world, Turtlebot(), options);
  int first_collision = -1;
  for (int step = 0; step < 25 && first_collision < 0; ++step) {
    const StepResult result = sim.Step({});
    if (result.collision) {
      first_collision = step;
      ASSERT_TRUE(result.contact.has_value());
      EXPECT_EQ(result.contact->obstacle_index, 0);
      EXPECT_EQ(result.contact->wall_index, -1);
      EXPECT_NEAR(result.contact->normal_W.x(), 1.0, 0.1);
    }
  }
  EXPECT_EQ(first_collision, 16);
}

TEST_P(BothModels, SameSeedSameCommandsGiveABitIdenticalTrajectory) {
  const auto run = [](DriveModel model, uint64_t seed) {
    Simulator sim(Room(), Turtlebot(), SimulatorOptions{.drive_model = model, .seed = seed});
    std::mt19937_64 commands(seed);
    std::uniform_real_distribution<double> v(0.0, 0.6);
    std::uniform_real_distribution<double> omega(-1.2, 1.2);
    uint64_t hash = 1469598103934665603ull;  // FNV-1a over the poses' bits
    const auto mix = [&hash](double value) {
      uint64_t bits = 0;
      std::memcpy(&bits, &value, sizeof bits);
      for (int byte = 0; byte < 8; ++byte) {
        hash ^= (bits >> (8 * byte)) & 0xffu;
        hash *= 1099511628211ull;
      }
    };
    for (int step = 0; step < 100; ++step) {
      const StepResult result = sim.Step({v(commands), omega(commands)});
      for (double value :
           {sim.robot_pose().x, sim.robot_pose().y, sim.robot_pose().theta, sim.odometry_pose().x,
            sim.odometry_pose().y, sim.odometry_pose().theta, result.collision ? 1.0 : 0.0}) {
        mix(value);
      }
      if (result.collision) sim.Reset(seed + step);
    }
    return hash;
  };
  const DriveModel model = GetParam();
  const uint64_t serial = run(model, 11);
  // The golden trajectory of this scene. If physics, the URDF or this scene changed on
  // purpose, update the constant; otherwise determinism broke (x86-64, no FMA contraction).
  const uint64_t golden =
      model == DriveModel::kPlanar ? 15360219393436776008ull : 18414367700412638011ull;
  EXPECT_EQ(serial, golden);
  EXPECT_EQ(run(model, 11), serial);
  EXPECT_NE(run(model, 12), serial);
  // Simulators in different threads are independent.
  uint64_t threaded[2] = {0, 0};
  std::thread a([&] { threaded[0] = run(model, 11); });
  std::thread b([&] { threaded[1] = run(model, 11); });
  a.join();
  b.join();
  EXPECT_EQ(threaded[0], serial);
  EXPECT_EQ(threaded[1], serial);
}

TEST_P(BothModels, SetStateRestoresTheState) {
  Simulator sim(Room(), Turtlebot(), SimulatorOptions{.drive_model = GetParam(), .seed = 5});
  const auto drive = [&sim](int steps) {
    std::vector<Pose2> poses;
    for (int step = 0; step < steps; ++step) {
      sim.Step({0.3, 0.4});
      poses.push_back(sim.robot_pose());
      poses.push_back(sim.odometry_pose());
    }
    return poses;
  };
  drive(5);
  const State saved = sim.GetState();
  const std::vector<Pose2> original = drive(10);
  sim.SetState(saved);
  const State restored = sim.GetState();
  EXPECT_EQ(restored.time_s, saved.time_s);
  EXPECT_EQ(restored.X_WR, saved.X_WR);
  EXPECT_EQ(restored.odometry, saved.odometry);
  EXPECT_EQ(restored.p_WBcm, saved.p_WBcm);
  EXPECT_EQ(restored.wheel_rate_radps, saved.wheel_rate_radps);
  EXPECT_EQ(restored.rng, saved.rng);
  const std::vector<Pose2> again = drive(10);
  sim.SetState(saved);
  EXPECT_EQ(drive(10), again);  // a restored run is a function of the state and the commands
  for (size_t i = 0; i < again.size(); ++i) {
    if (GetParam() == DriveModel::kPlanar) {
      EXPECT_EQ(again[i], original[i]);
    } else {
      // Only Bullet's contact warm-starting differs from the run that was not restored: a few
      // millimetres after 2 s of driving.
      EXPECT_NEAR(again[i].x, original[i].x, 5e-3);
      EXPECT_NEAR(again[i].y, original[i].y, 5e-3);
      EXPECT_NEAR(again[i].theta, original[i].theta, 5e-3);
    }
  }
}

TEST_P(BothModels, RandomSpawnsAreCollisionFreeAndKeepTheClearance) {
  const WorldSpec world = Room();
  Simulator sim(world, Turtlebot(), SimulatorOptions{.drive_model = GetParam()});
  const double radius = Turtlebot().footprint_radius_m + world.robot_start.min_clearance_m;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    sim.Reset(seed);
    const Pose2 spawn = sim.robot_pose();
    EXPECT_EQ(sim.odometry_pose(), spawn);
    EXPECT_GE(spawn.x, world.robot_start.region_min_m.x());
    EXPECT_LE(spawn.x, world.robot_start.region_max_m.x());
    EXPECT_LE(std::abs(spawn.x), 3.0 - 0.05 - radius + 1e-9);  // the walls' inner faces
    EXPECT_LE(std::abs(spawn.y), 3.0 - 0.05 - radius + 1e-9);
    EXPECT_GE(std::hypot(spawn.x - 1.5, spawn.y - 1.0), 0.2 + radius - 1e-9);  // the bin
    EXPECT_GE(std::abs(spawn.y + 2.0), 0.15 + radius - 1e-9);                  // the column's path
    EXPECT_FALSE(sim.Step({0.1, 0.0}).collision) << "seed " << seed;
  }
}

TEST_P(BothModels, MeshObstaclesCollide) {
  // A 0.4 x 0.4 x 0.5 m box written as an OBJ (z from 0 up), static ahead of the robot at
  // x = 1 (its face at x = 0.8) and, as a convex hull, moving across y = 3 far away.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("asl_simulator_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream obj(dir / "box.obj");
    for (int i = 0; i < 8; ++i) {
      obj << "v " << ((i & 1) ? 0.2 : -0.2) << ' ' << ((i & 2) ? 0.2 : -0.2) << ' '
          << ((i & 4) ? 0.5 : 0.0) << '\n';
    }
    obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  }
  WorldSpec world = EmptyWorld();
  world.source_dir = dir;
  const Shape mesh{.type = ShapeType::kMesh, .mesh_path = "box.obj"};
  world.obstacles = {{.kind = ObstacleKind::kBox, .shape = mesh, .pose = {1.0, 0.0, 0.0}},
                     {.kind = ObstacleKind::kBox,
                      .shape = mesh,
                      .motion = Motion{.waypoints_m = {{-2.0, 3.0}, {2.0, 3.0}}}}};
  Simulator sim(world, Turtlebot(), Exact(GetParam()));
  std::filesystem::remove_all(dir);  // the shapes are built; the files are not needed any more
  std::optional<Contact> contact;
  for (int step = 0; step < 15 && !contact; ++step) {
    contact = sim.Step({.v_mps = 0.5, .omega_radps = 0.0}).contact;
  }
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->obstacle_index, 0);
  EXPECT_NEAR(contact->point_W.x(), 0.8, 0.01);
  EXPECT_NEAR(sim.robot_pose().x + 0.178, 0.8, 0.02);
}

TEST(SimulatorTest, AFlippedRobotIsAFailure) {
  Simulator sim(EmptyWorld(), Turtlebot(), Exact(DriveModel::kWheeled));
  EXPECT_FALSE(sim.Step({0.2, 0.0}).failure);
  State upside_down = sim.GetState();
  upside_down.q_WB =
      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())) * upside_down.q_WB;
  upside_down.p_WBcm.z() = 0.5;
  sim.SetState(upside_down);
  EXPECT_TRUE(sim.Step({0.2, 0.0}).failure);
  sim.Reset(2);
  EXPECT_FALSE(sim.Step({0.2, 0.0}).failure);
}

TEST(SimulatorTest, WheeledRobotRestsLevelOnItsWheelsAndFrontCaster) {
  Simulator sim(EmptyWorld(), Turtlebot(), Exact(DriveModel::kWheeled));
  for (int step = 0; step < 5; ++step) sim.Step({0.2, 0.0});
  const Eigen::Isometry3d X_WB = sim.robot_pose_3d();
  EXPECT_NEAR(X_WB.translation().z(), 0.0, 0.003);
  EXPECT_LT(std::acos(std::min(1.0, X_WB.linear()(2, 2))), 1.5 * kDeg);
}

TEST(SimulatorTest, CommandsAreClampedToTheConfiguredRanges) {
  Simulator sim(EmptyWorld(), Turtlebot(), Exact(DriveModel::kPlanar));
  sim.Step({.v_mps = 3.0, .omega_radps = 0.0});
  EXPECT_NEAR(sim.robot_pose().x, 0.5 * 0.2, 1e-9);
  EXPECT_EQ(sim.actual_command().v_mps, 0.5);
  sim.Step({.v_mps = -1.0, .omega_radps = 10.0});
  EXPECT_EQ(sim.actual_command().v_mps, 0.1);
  EXPECT_EQ(sim.actual_command().omega_radps, M_PI / 3.0);
  EXPECT_THAT([&] { sim.Step({.v_mps = std::nan(""), .omega_radps = 0.0}); },
              ThrowsMessage<InputError>(HasSubstr("must be finite")));
}

TEST(SimulatorTest, AccelerationLimitsRampTheSpeed) {
  SimulatorOptions options = Exact(DriveModel::kPlanar);
  options.max_linear_accel_mps2 = 1.0;
  Simulator sim(EmptyWorld(), Turtlebot(), options);
  sim.Step({.v_mps = 0.5, .omega_radps = 0.0});
  EXPECT_NEAR(sim.actual_command().v_mps, 0.2, 1e-12);
  // 48 substeps at speeds k * a * dt: a * dt^2 * 48 * 49 / 2.
  EXPECT_NEAR(sim.robot_pose().x, 1.0 / (240.0 * 240.0) * 48.0 * 49.0 / 2.0, 1e-12);
}

TEST(SimulatorTest, OdometryNoiseHasTheConfiguredSigma) {
  SimulatorOptions options = Exact(DriveModel::kPlanar);
  options.odometry_noise = {.translation_per_m = 0.05,
                            .translation_per_rad = 0.01,
                            .rotation_per_rad = 0.04,
                            .rotation_per_m = 0.03};
  Simulator sim(EmptyWorld(), Turtlebot(), options);
  const OdometryNoise& n = options.odometry_noise;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> v(0.1, 0.5);
  std::uniform_real_distribution<double> omega(-M_PI / 3.0, M_PI / 3.0);
  // The noise of each step divided by the sigma the options give for that step's increment
  // must be standard normal.
  double sum[3] = {0, 0, 0};
  double sum2[3] = {0, 0, 0};
  constexpr int kSteps = 4000;
  for (int step = 0; step < kSteps; ++step) {
    if (step % 500 == 0) sim.Reset(step + 1, {0.0, 0.0, 0.0});  // stay near the origin
    const State before = sim.GetState();
    sim.Step({v(rng), omega(rng)});
    const State after = sim.GetState();
    const auto between = [](const Pose2& a, const Pose2& b) {
      const double c = std::cos(a.theta);
      const double s = std::sin(a.theta);
      return Pose2{c * (b.x - a.x) + s * (b.y - a.y), -s * (b.x - a.x) + c * (b.y - a.y),
                   WrapAngle(b.theta - a.theta)};
    };
    const Pose2 u = between(before.X_WR, after.X_WR);
    const Pose2 measured = between(before.odometry, after.odometry);
    const double d = std::hypot(u.x, u.y);
    const double sigma_xy = n.translation_per_m * d + n.translation_per_rad * std::abs(u.theta);
    const double sigma_theta = n.rotation_per_rad * std::abs(u.theta) + n.rotation_per_m * d;
    const double z[3] = {(measured.x - u.x) / sigma_xy, (measured.y - u.y) / sigma_xy,
                         WrapAngle(measured.theta - u.theta) / sigma_theta};
    for (int k = 0; k < 3; ++k) {
      sum[k] += z[k];
      sum2[k] += z[k] * z[k];
    }
  }
  for (int k = 0; k < 3; ++k) {
    const double mean = sum[k] / kSteps;
    const double stddev = std::sqrt(sum2[k] / kSteps - mean * mean);
    EXPECT_NEAR(mean, 0.0, 0.06) << "component " << k;    // 4 standard errors
    EXPECT_NEAR(stddev, 1.0, 0.05) << "component " << k;  // 4.5 standard errors
  }
}

TEST(SimulatorTest, NoOdometryNoiseFollowsGroundTruth) {
  Simulator sim(EmptyWorld(), Turtlebot(), Exact(DriveModel::kWheeled));
  for (int step = 0; step < 20; ++step) sim.Step({0.4, 0.5});
  EXPECT_NEAR(sim.odometry_pose().x, sim.robot_pose().x, 1e-9);
  EXPECT_NEAR(sim.odometry_pose().y, sim.robot_pose().y, 1e-9);
  EXPECT_NEAR(sim.odometry_pose().theta, sim.robot_pose().theta, 1e-9);
}

TEST(SimulatorTest, InvalidOptionsNameTheField) {
  SimulatorOptions options;
  options.control_period_s = 0.21;
  EXPECT_THAT([&] { Simulator(EmptyWorld(), Turtlebot(), options); },
              ThrowsMessage<InputError>(HasSubstr("SimulatorOptions.control_period_s")));
  options = {};
  options.v_max_mps = 0.05;
  EXPECT_THAT([&] { Simulator(EmptyWorld(), Turtlebot(), options); },
              ThrowsMessage<InputError>(HasSubstr("SimulatorOptions.v_max_mps")));
  options = {};
  options.odometry_noise.rotation_per_m = -1.0;
  EXPECT_THAT([&] { Simulator(EmptyWorld(), Turtlebot(), options); },
              ThrowsMessage<InputError>(HasSubstr("odometry_noise.rotation_per_m")));
}

TEST(SimulatorTest, AnInvalidWorldBuiltInCodeIsAnInputError) {
  WorldSpec world = EmptyWorld();
  world.walls = {{.start_m = {1.0, 1.0}, .end_m = {1.0, 1.0}}};  // zero length
  EXPECT_THAT([&] { Simulator(world, Turtlebot(), SimulatorOptions{}); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("world 'empty'"), HasSubstr("walls[0]"))));
}

TEST(SimulatorTest, NoRoomToSpawnIsAnInputError) {
  WorldSpec world = Room();
  world.robot_start.region_min_m = {1.45, 0.95};  // inside the bin
  world.robot_start.region_max_m = {1.55, 1.05};
  EXPECT_THAT([&] { Simulator(world, Turtlebot(), SimulatorOptions{}); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("world 'room'"), HasSubstr("no collision-free spawn"))));
}

TEST(SimulatorTest, EveryShippedWorldLoadsAndRuns) {
  const std::filesystem::path folder = DefaultAssetsDir() / "worlds";
  int worlds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".json") continue;
    ++worlds;
    const WorldSpec world = LoadWorld(entry.path());
    for (DriveModel model : {DriveModel::kPlanar, DriveModel::kWheeled}) {
      Simulator sim(world, Turtlebot(), SimulatorOptions{.drive_model = model});
      for (uint64_t seed = 1; seed <= 5; ++seed) {
        sim.Reset(seed);
        EXPECT_FALSE(sim.Step({0.1, 0.0}).collision) << entry.path() << " seed " << seed;
      }
    }
  }
  EXPECT_GE(worlds, 3);
}

TEST(SimulatorTest, PhysicsOnlyBaselineSteps) {
  PhysicsOnlyWorld physics(Room(), Turtlebot(), SimulatorOptions{});
  for (int step = 0; step < 5; ++step) physics.Step();
  // The robot settles (its base's centre of mass 0.155 m up) and stays there.
  const double settled_m = physics.base_height_m();
  EXPECT_NEAR(settled_m, 0.155, 0.01);
  for (int step = 0; step < 20; ++step) physics.Step();
  EXPECT_NEAR(physics.base_height_m(), settled_m, 0.001);
}

}  // namespace
}  // namespace asl::sim
