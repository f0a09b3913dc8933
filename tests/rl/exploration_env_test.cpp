#include "rl/exploration_env.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/robot_model.h"
#include "sim/world_spec.h"

namespace asl::rl {
namespace {

// A 10 x 10 m room (walls at ±5 m, 0.1 m thick) with the robot at `start`.
sim::WorldSpec EmptyRoom(const sim::Pose2& start) {
  sim::WorldSpec world;
  world.name = "empty room";
  world.bounds = {.min_m = {-6, -6}, .max_m = {6, 6}};
  const Eigen::Vector2d corners[] = {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  for (int i = 0; i < 4; ++i) {
    world.walls.push_back({.start_m = corners[i], .end_m = corners[(i + 1) % 4], .height_m = 2.0});
  }
  world.robot_start.pose = start;
  return world;
}

class ExplorationEnvTest : public ::testing::Test {
 protected:
  const sim::RobotModel robot_ = sim::LoadRobotModel(sim::DefaultTurtlebotUrdf());
};

TEST_F(ExplorationEnvTest, ObservationsHaveTheSpecsShapeAndRange) {
  ExplorationEnvOptions options;
  options.use_depth = true;
  options.include_state = true;
  ExplorationEnv env(EmptyRoom({0, 0, 0}), robot_, options);
  const ObservationSpec spec = env.observation_spec();
  EXPECT_EQ(spec.channels, 4);
  EXPECT_EQ(spec.height, 60);
  EXPECT_EQ(spec.width, 80);
  EXPECT_EQ(spec.state_size, 2);
  Observation obs;
  obs.Resize(spec);
  env.Reset(1, obs);
  for (float value : obs.image) {
    ASSERT_GE(value, 0.0f);
    ASSERT_LE(value, 1.0f);
  }
  // the wall 5 m ahead is beyond the Kinect's 4 m: the centre pixel's depth reads invalid (0);
  // the floor a metre ahead at the bottom of the image is valid and nearer than 4 m
  const size_t pixels = 60 * 80;
  const float* depth = obs.image.data() + 3 * pixels;
  EXPECT_EQ(depth[30 * 80 + 40], 0.0f);
  EXPECT_GT(depth[59 * 80 + 40], 0.1f);
  EXPECT_LT(depth[59 * 80 + 40], 1.0f);
  Action forward;
  forward.continuous = {1.0f, 0.0f};
  env.Step(forward, obs);
  EXPECT_FLOAT_EQ(obs.state[0], 1.0f);  // last v = 0.5 m/s is the top of the range
  EXPECT_FLOAT_EQ(obs.state[1], 0.0f);
}

TEST_F(ExplorationEnvTest, ActionsMapOntoThePapersRanges) {
  ExplorationEnv env(EmptyRoom({0, 0, 0}), robot_, {});
  Action action;
  action.continuous = {0.0f, 0.0f};
  EXPECT_NEAR(env.CommandFor(action).v_mps, 0.3, 1e-12);
  action.continuous = {5.0f, -5.0f};  // stored unclipped, applied clipped
  EXPECT_NEAR(env.CommandFor(action).v_mps, 0.5, 1e-12);
  EXPECT_NEAR(env.CommandFor(action).omega_radps, -M_PI / 3.0, 1e-12);
  action.continuous = {-1.0f, 0.5f};
  EXPECT_NEAR(env.CommandFor(action).v_mps, 0.1, 1e-12);
  EXPECT_NEAR(env.CommandFor(action).omega_radps, M_PI / 6.0, 1e-7);
  EXPECT_EQ(env.num_discrete_actions(), 15);
  Action discrete;
  discrete.discrete = 14;
  EXPECT_NEAR(env.CommandFor(discrete).v_mps, 0.5, 1e-12);
  EXPECT_NEAR(env.CommandFor(discrete).omega_radps, M_PI / 3.0, 1e-12);
}

TEST_F(ExplorationEnvTest, DrivingIntoAWallEndsTheEpisodeWithTheCollisionReward) {
  // the bumper (radius 0.178 m) 1 m from the wall's face (x = 4.95): 10 steps of 0.1 m at
  // 0.5 m/s, plus about one for the acceleration limit (1 m/s²)
  ExplorationEnv env(EmptyRoom({4.95 - 0.178 - 1.0, 0, 0}), robot_, {});
  Observation obs;
  obs.Resize(env.observation_spec());
  env.Reset(3, obs);
  Action forward;
  forward.continuous = {1.0f, 0.0f};
  double total = 0.0;
  StepResult result;
  int steps = 0;
  while (steps < 50) {
    result = env.Step(forward, obs);
    total += result.reward;
    ++steps;
    if (result.terminated || result.truncated) break;
  }
  EXPECT_TRUE(result.terminated);
  EXPECT_TRUE(result.collision);
  EXPECT_FALSE(result.truncated);
  EXPECT_DOUBLE_EQ(result.reward, -10.0);
  EXPECT_GE(steps, 10);
  EXPECT_LE(steps, 12);
  // what was hit, for the evaluation's report: the wall at x = 5 (index 1), dead ahead
  EXPECT_EQ(result.info.collided_with, "wall 1");
  EXPECT_NEAR(result.info.collision_bearing_deg, 0.0, 10.0);
  // the steps before paid α·v = 0.2 · 0.5 each (the acceleration limit slows the first one)
  EXPECT_NEAR(total + 10.0, 0.1 * (steps - 1), 0.02);
}

TEST_F(ExplorationEnvTest, ACollisionNamesTheMovingObstacleAndTheSideItCameFrom) {
  // A pillar (0.3 m box) walks at 0.3 m/s along y = 1.5 -> -1.5 through x = 0.2 and the robot
  // creeps along +x at 0.1 m/s from x = 0: the pillar meets the robot's left side (+90°).
  sim::WorldSpec world = EmptyRoom({0, 0, 0});
  sim::Obstacle pillar;
  pillar.name = "pillar";
  pillar.shape.box_size_m = {0.3, 0.3, 1.0};
  pillar.motion = sim::Motion{.waypoints_m = {{0.2, 1.5}, {0.2, -1.5}}, .speed_mps = 0.3};
  world.obstacles.push_back(pillar);
  ExplorationEnvOptions options;
  options.simulator.randomize_obstacle_phases = false;
  ExplorationEnv env(world, robot_, options);
  Observation obs;
  obs.Resize(env.observation_spec());
  env.Reset(1, obs);
  Action slowest;
  slowest.continuous = {-1.0f, 0.0f};
  StepResult result;
  for (int step = 0; step < 50 && !result.terminated; ++step) result = env.Step(slowest, obs);
  ASSERT_TRUE(result.collision);
  EXPECT_EQ(result.info.collided_with, "pillar (moving)");
  EXPECT_NEAR(result.info.collision_bearing_deg, 90.0, 35.0);
}

TEST_F(ExplorationEnvTest, TheCameraSeesAsWideAsItsFieldOfView) {
  // A 0.3 m pillar 2 m away at 37° to the left spans 33-41°: outside the Kinect's ±28.5°
  // (57° horizontal field of view), inside ±43.5° of an 87° camera.
  const double bearing = 37.0 * M_PI / 180.0;
  sim::WorldSpec room = EmptyRoom({0, 0, 0});
  sim::WorldSpec with_pillar = room;
  sim::Obstacle pillar;
  pillar.shape.box_size_m = {0.3, 0.3, 1.0};
  pillar.pose = {2.0 * std::cos(bearing), 2.0 * std::sin(bearing), 0.0};
  with_pillar.obstacles.push_back(pillar);
  for (const double fov_deg : {57.0, 87.0}) {
    ExplorationEnvOptions options;
    options.use_depth = true;
    options.camera.horizontal_fov_deg = fov_deg;
    ExplorationEnv empty_env(room, robot_, options);
    ExplorationEnv pillar_env(with_pillar, robot_, options);
    Observation empty_obs, pillar_obs;
    empty_obs.Resize(empty_env.observation_spec());
    pillar_obs.Resize(pillar_env.observation_spec());
    empty_env.Reset(1, empty_obs);
    pillar_env.Reset(1, pillar_obs);
    int changed = 0;
    for (size_t i = 0; i < empty_obs.image.size(); ++i) {
      changed += std::abs(empty_obs.image[i] - pillar_obs.image[i]) > 1e-3f;
    }
    if (fov_deg == 57.0) {
      EXPECT_EQ(changed, 0) << "the pillar is outside the Kinect's view";
    } else {
      // it covers ~8° of 87° in width (~7 of 80 columns) and about half the image's height
      EXPECT_GT(changed, 100) << "the pillar is inside an 87° view";
    }
  }
}

TEST_F(ExplorationEnvTest, RangeSectorsReadTheNearestSurfaceAllAroundTheRobot) {
  // 8 sectors of 45°, 4 beams each (5.6° and 16.9° either side of a sector's centre), after
  // (v, ω). The walls' inner faces are 4.95 m away along the axes; a 0.3 m pillar stands 1.5 m
  // behind the robot (its face 1.35 m away).
  sim::WorldSpec world = EmptyRoom({0, 0, 0});
  sim::Obstacle pillar;
  pillar.shape.box_size_m = {0.3, 0.3, 1.0};
  pillar.pose = {-1.5, 0.0, 0.0};
  world.obstacles.push_back(pillar);
  ExplorationEnvOptions options;
  options.include_state = true;
  options.range_sectors = 8;
  options.range_max_m = 12.0;
  ExplorationEnv env(world, robot_, options);
  ASSERT_EQ(env.observation_spec().state_size, 2 + 8);
  Observation obs;
  obs.Resize(env.observation_spec());
  env.Reset(1, obs);
  const float* sectors = obs.state.data() + 2;
  // ahead (0), left (2), right (6): the wall, nearest on the beam 5.6° off the axis
  const double axis_m = 4.95 / std::cos(5.625 * M_PI / 180.0);
  for (int i : {0, 2, 6}) EXPECT_NEAR(sectors[i] * 12.0, axis_m, 0.04) << "sector " << i;
  // behind (4): the pillar's face, 1.35 m on the centre beams (its half-width 0.15 m is
  // 1.35·tan(6.3°): the beams at ±5.6° hit it)
  EXPECT_NEAR(sectors[4] * 12.0, 1.35 / std::cos(5.625 * M_PI / 180.0), 0.04);
  // the diagonals (1, 3, 5, 7): nearest on the beam 16.9° off the diagonal, 28.1° off an axis
  const double diagonal_m = 4.95 / std::cos(28.125 * M_PI / 180.0);
  for (int i : {1, 3, 5, 7}) EXPECT_NEAR(sectors[i] * 12.0, diagonal_m, 0.04) << "sector " << i;

  // scaled by a shorter range: the walls are beyond it (1), the pillar is not
  options.range_max_m = 2.0;
  ExplorationEnv short_env(world, robot_, options);
  short_env.Reset(1, obs);
  for (int i : {0, 1, 2, 3, 5, 6, 7}) EXPECT_EQ(sectors[i], 1.0f) << "sector " << i;
  EXPECT_NEAR(sectors[4] * 2.0, 1.35 / std::cos(5.625 * M_PI / 180.0), 0.04);
}

TEST_F(ExplorationEnvTest, RangeSectorsFollowAMovingObstacle) {
  // the pillar of the collision test above walks at 0.3 m/s towards the robot's left side:
  // after 2 s (10 steps) the left sector reads it 0.6 m nearer; no state but the sectors, of
  // the last two scans (newest first)
  sim::WorldSpec world = EmptyRoom({0, 0, 0});
  sim::Obstacle pillar;
  pillar.shape.box_size_m = {0.3, 0.3, 1.0};
  pillar.motion = sim::Motion{.waypoints_m = {{0.2, 1.5}, {0.2, -1.5}}, .speed_mps = 0.3};
  world.obstacles.push_back(pillar);
  ExplorationEnvOptions options;
  options.simulator.randomize_obstacle_phases = false;
  options.range_sectors = 8;
  options.range_history = 2;
  ExplorationEnv env(world, robot_, options);
  ASSERT_EQ(env.observation_spec().state_size, 8 * 2);
  Observation obs;
  obs.Resize(env.observation_spec());
  env.Reset(1, obs);
  const float before = obs.state[2];
  // a new episode: the older slot holds the first scan too
  for (int i = 0; i < 8; ++i) EXPECT_EQ(obs.state[8 + i], obs.state[i]) << "sector " << i;
  Action slowest;
  slowest.continuous = {-1.0f, 0.0f};
  for (int step = 0; step < 10; ++step) {
    const std::vector<float> previous(obs.state.begin(), obs.state.begin() + 8);
    ASSERT_FALSE(env.Step(slowest, obs).collision);
    for (int i = 0; i < 8; ++i) ASSERT_EQ(obs.state[8 + i], previous[i]) << "sector " << i;
    // 0.06 m nearer each step (0.3 m/s · 0.2 s), within the lidar's noise
    EXPECT_NEAR((obs.state[8 + 2] - obs.state[2]) * options.range_max_m, 0.06, 0.04);
  }
  EXPECT_NEAR((before - obs.state[2]) * options.range_max_m, 0.6, 0.04);
  EXPECT_EQ(obs.state[6], 1.0f);  // nothing within 2 m on the right

  // the next episode starts with both slots its own first scan again
  env.Reset(1, obs);
  EXPECT_NEAR(obs.state[2], before, 0.02f);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(obs.state[8 + i], obs.state[i]) << "sector " << i;
}

TEST_F(ExplorationEnvTest, RangeSectorsOutOfRangeAreRefused) {
  ExplorationEnvOptions options;
  options.range_sectors = kMaxRangeSectors + 1;
  EXPECT_THROW(ExplorationEnv(EmptyRoom({0, 0, 0}), robot_, options), InputError);
  options.range_sectors = 16;
  options.range_max_m = 0.2;
  EXPECT_THROW(ExplorationEnv(EmptyRoom({0, 0, 0}), robot_, options), InputError);
  options.range_max_m = 2.0;
  options.range_history = 0;
  EXPECT_THROW(ExplorationEnv(EmptyRoom({0, 0, 0}), robot_, options), InputError);
  options.range_history = kMaxRangeHistory + 1;
  EXPECT_THROW(ExplorationEnv(EmptyRoom({0, 0, 0}), robot_, options), InputError);
  options.range_history = 2;
  options.range_sectors = 0;  // a history of no sectors
  EXPECT_THROW(ExplorationEnv(EmptyRoom({0, 0, 0}), robot_, options), InputError);
}

TEST_F(ExplorationEnvTest, CirclingIsPenalisedAndTheTimeLimitTruncates) {
  ExplorationEnv env(EmptyRoom({0, 0, 0}), robot_, {});
  Observation obs;
  obs.Resize(env.observation_spec());
  env.Reset(5, obs);
  Action circle;
  circle.continuous = {-1.0f, 1.0f};  // v = 0.1 m/s, ω = π/3 rad/s: a 0.1 m circle
  int spins = 0, steps = 0;
  StepResult result;
  do {
    result = env.Step(circle, obs);
    spins += result.info.simple_rotation ? 1 : 0;
    ++steps;
  } while (!result.terminated && !result.truncated);
  EXPECT_EQ(steps, 500);
  EXPECT_TRUE(result.truncated);
  EXPECT_FALSE(result.collision);
  // a full turn every 6 s = 30 steps: about 16 firings in 100 s
  EXPECT_GE(spins, 14);
  EXPECT_LE(spins, 17);
}

TEST_F(ExplorationEnvTest, ASpinWindowTooShortForAFullTurnIsRefused) {
  // at |ω| ≤ π/3 rad/s a full turn takes 6 s: a 5 s window could never give r_s
  ExplorationEnvOptions options;
  options.reward.spin.window_s = 5.0;
  try {
    ExplorationEnv env(EmptyRoom({0, 0, 0}), robot_, options);
    FAIL() << "a detector that can never fire was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("spin_window_s"), std::string::npos) << error.what();
  }
}

TEST_F(ExplorationEnvTest, StepsReportTheTruePositionForTheGroundCovered) {
  ExplorationEnv env(EmptyRoom({1.0, -2.0, 0.0}), robot_, {});
  Observation obs;
  obs.Resize(env.observation_spec());
  env.Reset(3, obs);
  Action straight;
  straight.continuous = {1.0f, 0.0f};  // 0.5 m/s straight ahead along +x
  StepResult result;
  // first reach full speed (the drive limits acceleration), then time 10 steps
  for (int i = 0; i < 20; ++i) result = env.Step(straight, obs);
  const double x0_m = result.info.x_m;
  EXPECT_GT(x0_m, 1.0);
  for (int i = 0; i < 10; ++i) result = env.Step(straight, obs);
  // 10 steps × 0.2 s × 0.5 m/s = 1 m further along +x, ± 2 cm
  EXPECT_NEAR(result.info.x_m - x0_m, 1.0, 0.02);
  EXPECT_NEAR(result.info.y_m, -2.0, 0.02);
}

TEST_F(ExplorationEnvTest, NewGroundShapingPaysForNewSquaresOnlyAndSaysHowMuch) {
  ExplorationEnvOptions options;
  options.reward.new_ground_reward = 0.1;
  ExplorationEnv env(EmptyRoom({0.25, 0.25, 0.0}), robot_, options);  // a square's centre
  Observation obs;
  obs.Resize(env.observation_spec());
  env.Reset(1, obs);
  const RewardOptions eq2;  // the paper's reward, for the unshaped part
  Action straight;
  straight.continuous = {1.0f, 0.0f};
  int paid = 0;
  StepResult result;
  for (int i = 0; i < 40; ++i) {
    result = env.Step(straight, obs);
    ASSERT_FALSE(result.collision);
    if (result.info.shaping_reward != 0.0) {
      EXPECT_DOUBLE_EQ(result.info.shaping_reward, 0.1);
      ++paid;
    }
    // what is left is eq. (2)'s α·v·cos ω
    EXPECT_NEAR(result.reward - result.info.shaping_reward,
                0.2 * result.info.v_mps * std::cos(result.info.omega_radps), 1e-12);
  }
  // along y = 0.25 from x = 0.25 the robot enters a new 0.5 m square every 0.5 m driven
  const double driven_m = result.info.x_m - 0.25;
  EXPECT_EQ(paid, static_cast<int>(std::floor((0.25 + driven_m) / 0.5)));
  EXPECT_GE(paid, 6);
  // circling on the spot (radius 0.1 m) stays in the squares it has already paid for
  Action circle;
  circle.continuous = {-1.0f, 1.0f};
  int paid_circling = 0;
  for (int i = 0; i < 100; ++i) {
    paid_circling += env.Step(circle, obs).info.shaping_reward != 0.0 ? 1 : 0;
  }
  EXPECT_LE(paid_circling, 3);
  // a new episode starts a new count: the same squares pay again
  env.Reset(1, obs);
  int paid_again = 0;
  for (int i = 0; i < 10; ++i) paid_again += env.Step(straight, obs).info.shaping_reward != 0.0;
  EXPECT_GE(paid_again, 1);
}

TEST_F(ExplorationEnvTest, TheSameSeedGivesTheSameEpisode) {
  sim::WorldSpec world = EmptyRoom({0, 0, 0});
  world.robot_start.pose.reset();
  world.robot_start.region_min_m = {-4, -4};
  world.robot_start.region_max_m = {4, 4};
  ExplorationEnv a(world, robot_, {});
  ExplorationEnv b(world, robot_, {});
  Observation obs_a, obs_b;
  obs_a.Resize(a.observation_spec());
  obs_b.Resize(b.observation_spec());
  a.Reset(42, obs_a);
  b.Reset(42, obs_b);
  EXPECT_EQ(obs_a.image, obs_b.image);
  Action action;
  for (int i = 0; i < 20; ++i) {
    action.continuous = {std::sin(0.3f * i), std::cos(0.7f * i)};
    const StepResult ra = a.Step(action, obs_a);
    const StepResult rb = b.Step(action, obs_b);
    ASSERT_EQ(ra.reward, rb.reward);
    ASSERT_EQ(obs_a.image, obs_b.image);
    if (ra.terminated) break;
  }
  Observation obs_c;
  obs_c.Resize(a.observation_spec());
  b.Reset(43, obs_c);
  a.Reset(42, obs_a);
  EXPECT_NE(obs_a.image, obs_c.image);  // another seed spawns elsewhere
}

}  // namespace
}  // namespace asl::rl
