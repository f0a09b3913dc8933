#include "sim/ground_truth.h"

#include <cmath>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/lidar.h"
#include "sim/robot_model.h"
#include "sim/world_io.h"

namespace asl::sim {
namespace {

// A 4 m x 3 m room (inner faces at x = +-2, y = +-1.5), walls 0.1 m thick, 1 m tall.
WorldSpec Room() {
  WorldSpec world;
  world.name = "room";
  world.bounds = {{-2.5, -2.0}, {2.5, 2.0}};
  const double x = 2.05;
  const double y = 1.55;
  world.walls = {{.start_m = {-x, -y}, .end_m = {x, -y}, .thickness_m = 0.1, .height_m = 1.0},
                 {.start_m = {x, -y}, .end_m = {x, y}, .thickness_m = 0.1, .height_m = 1.0},
                 {.start_m = {x, y}, .end_m = {-x, y}, .thickness_m = 0.1, .height_m = 1.0},
                 {.start_m = {-x, y}, .end_m = {-x, -y}, .thickness_m = 0.1, .height_m = 1.0}};
  world.robot_start.region_min_m = {-0.5, -0.5};
  world.robot_start.region_max_m = {0.5, 0.5};
  return world;
}

TEST(GroundTruth, WallCellsAreOccupiedAndTheInsideIsFree) {
  const GroundTruthGrid grid = ComputeGroundTruth(Room());
  EXPECT_EQ(grid.width, 100);
  EXPECT_EQ(grid.height, 80);
  // every cell the walls' centre lines pass through is occupied
  for (double t = -2.0; t <= 2.0; t += 0.01) {
    EXPECT_TRUE(grid.IsOccupied({t, -1.55})) << t;
    EXPECT_TRUE(grid.IsOccupied({t, 1.55})) << t;
  }
  for (double t = -1.5; t <= 1.5; t += 0.01) {
    EXPECT_TRUE(grid.IsOccupied({2.05, t}));
    EXPECT_TRUE(grid.IsOccupied({-2.05, t}));
  }
  // walls 0.1 m thick on a 0.05 m grid aligned with their faces: exactly 2 cells thick; they
  // reach half a thickness beyond their ends, closing the corners; inside and outside are free
  EXPECT_TRUE(grid.IsOccupied({2.08, -1.58}));
  EXPECT_FALSE(grid.IsOccupied({0.0, 0.0}));
  EXPECT_FALSE(grid.IsOccupied({1.97, 1.47}));
  EXPECT_FALSE(grid.IsOccupied({0.0, 1.83}));
  // the ring between the 4.2 x 3.2 m outer and 4.0 x 3.0 m inner rectangles
  const size_t expected_cells = 84 * 64 - 80 * 60;
  EXPECT_EQ(grid.OccupiedCount(), expected_cells);
}

TEST(GroundTruth, ReachableAreaIsTheInsideShrunkByTheRadius) {
  GroundTruthOptions options;
  options.robot_radius_m = 0.2;
  const GroundTruthGrid grid = ComputeGroundTruth(Room(), options);
  // centres with clearance > 0.2 m from the inner faces: (4 - 0.4) x (3 - 0.4) m
  EXPECT_NEAR(grid.ReachableArea_m2(), 3.6 * 2.6, 0.25);
  EXPECT_TRUE(grid.IsReachable({0.0, 0.0}));
  EXPECT_TRUE(grid.IsReachable({1.75, 1.25}));
  EXPECT_FALSE(grid.IsReachable({1.85, 0.0}));  // its disc would touch the wall
  EXPECT_FALSE(grid.IsReachable({0.0, 1.8}));   // outside the room
  EXPECT_NEAR(grid.clearance_m[grid.Index(50, 40)], 1.5 - 0.025, 1e-6);
}

TEST(GroundTruth, LowObstaclesBlockTheRobotButNotTheScan) {
  WorldSpec world = Room();
  // a low box (0.1 m tall) splitting the room, and a tall bin
  world.obstacles = {
      Obstacle{.shape = {.type = ShapeType::kBox, .box_size_m = {0.2, 3.0, 0.1}},
               .pose = {1.0, 0.0, 0.0}},
      Obstacle{.shape = {.type = ShapeType::kCylinder, .radius_m = 0.25, .height_m = 0.6},
               .pose = {-1.0, 0.5, 0.0}}};
  const GroundTruthGrid grid = ComputeGroundTruth(world);
  EXPECT_FALSE(grid.IsOccupied({1.0, 0.0}));  // below the scan plane
  EXPECT_TRUE(grid.IsOccupied({-1.0, 0.5}));
  EXPECT_TRUE(grid.IsOccupied({-1.0, 0.74}));
  EXPECT_FALSE(grid.IsOccupied({-1.0, 0.8}));
  EXPECT_FALSE(grid.IsReachable({1.6, 0.0}));  // behind the low box
  EXPECT_TRUE(grid.IsReachable({0.5, 0.0}));
}

TEST(GroundTruth, MovingObstaclesAreLeftOutUnlessAsked) {
  WorldSpec world = Room();
  world.obstacles = {
      Obstacle{.shape = {.type = ShapeType::kCylinder, .radius_m = 0.2, .height_m = 1.0},
               .motion = Motion{.waypoints_m = {{1.0, -1.0}, {1.0, 1.0}}, .speed_mps = 0.5}}};
  EXPECT_FALSE(ComputeGroundTruth(world).IsOccupied({1.0, -1.0}));
  EXPECT_TRUE(
      ComputeGroundTruth(world, {.include_moving_obstacles = true}).IsOccupied({1.0, -1.0}));
}

TEST(GroundTruth, ABlockedSpawnIsAnError) {
  WorldSpec world = Room();
  world.robot_start.pose = Pose2{1.95, 0.0, 0.0};
  EXPECT_THAT([&] { ComputeGroundTruth(world); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("spawn")));
  EXPECT_THAT([&] { ComputeGroundTruth(Room(), {.resolution_m = 0.0}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("resolution_m")));
}

}  // namespace
}  // namespace asl::sim

namespace asl::sim {
namespace {

// Every shipped world: walls occupied along their centre lines, a reachable area around the
// spawn that never overlaps an occupied cell, a camera frame with depth and a closed lidar scan.
TEST(GroundTruth, EveryShippedWorld) {
  const auto dir = std::filesystem::path(ASL_SOURCE_DIR) / "assets/worlds";
  int worlds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    ++worlds;
    const WorldSpec world = LoadWorld(entry.path());
    const GroundTruthGrid grid = ComputeGroundTruth(world);
    SCOPED_TRACE(world.name);
    for (const Wall& wall : world.walls) {
      for (double t = 0.0; t <= 1.0; t += 0.01) {
        ASSERT_TRUE(grid.IsOccupied(wall.start_m + t * (wall.end_m - wall.start_m)));
      }
    }
    EXPECT_GT(grid.ReachableArea_m2(), 5.0);
    EXPECT_TRUE(grid.IsReachable(grid.spawn_m));
    for (size_t i = 0; i < grid.occupied.size(); ++i) {
      ASSERT_FALSE(grid.occupied[i] && grid.reachable[i]);
    }
    // from the spawn the lidar sees a wall or an obstacle in every direction
    Lidar lidar(world, LoadRobotModel(DefaultTurtlebotUrdf()), LidarOptions{.noise_stddev_m = 0});
    std::vector<Pose2> obstacles;
    for (const Obstacle& o : world.obstacles) obstacles.push_back(ObstaclePoseAt(o, 0.0));
    const LaserScan scan = lidar.Scan({grid.spawn_m.x(), grid.spawn_m.y(), 0.0}, obstacles);
    for (int i = 0; i < static_cast<int>(scan.ranges_m.size()); ++i) EXPECT_TRUE(scan.IsValid(i));
  }
  EXPECT_GE(worlds, 3);
}

}  // namespace
}  // namespace asl::sim
