#include "mapping/frontier.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace asl::mapping {
namespace {

using ::testing::HasSubstr;

constexpr int8_t kUnknown = -1, kFree = 0, kOccupied = 100;
constexpr double kRes = 0.05;  // m

// A w × h map (cells) of `fill`, origin (−1, −1) m so that map and cell frames differ.
TrinaryMap Filled(int w, int h, int8_t fill) {
  TrinaryMap map;
  map.width = w;
  map.height = h;
  map.resolution_m = kRes;
  map.origin = {-1.0, -1.0, 0.0};
  map.cells.assign(size_t(w) * size_t(h), fill);
  return map;
}

void Set(TrinaryMap& map, int x0, int y0, int x1, int y1, int8_t value) {
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x < x1 + 1; ++x) map.cells[size_t(y) * size_t(map.width) + size_t(x)] = value;
  }
}

// The world point of cell (x, y)'s centre.
Eigen::Vector2d Center(const TrinaryMap& map, int x, int y) {
  return {map.origin.x + (x + 0.5) * kRes, map.origin.y + (y + 0.5) * kRes};
}

// A known corridor 1.5 m wide along x, cells 0..79 (4 m), walls above and below, unknown from
// cell 80 on: the frontier is the column x = 79.
TrinaryMap Corridor() {
  TrinaryMap map = Filled(120, 40, kUnknown);
  Set(map, 0, 5, 79, 34, kFree);
  Set(map, 0, 4, 79, 4, kOccupied);
  Set(map, 0, 35, 79, 35, kOccupied);
  Set(map, 0, 5, 0, 34, kOccupied);
  return map;
}

TEST(FrontierTest, CorridorLeadsStraightToTheUnknownEnd) {
  const TrinaryMap map = Corridor();
  const Eigen::Vector2d robot = Center(map, 20, 20);
  const FrontierGuidance g = GuideToFrontier(map, robot);
  ASSERT_TRUE(g.found);
  EXPECT_EQ(g.clusters, 1);
  // from cell 20 to the frontier column 79: 59 cells = 2.95 m (± one diagonal's excess)
  EXPECT_NEAR(g.path_length_m, 59 * kRes, 0.03);
  // the waypoint is 0.8 m ahead along +x (± one cell), on the corridor's row band
  EXPECT_NEAR(g.waypoint_m.x() - robot.x(), 0.8, kRes + 1e-9);
  EXPECT_NEAR(g.waypoint_m.y(), robot.y(), 2 * kRes);
  // the goal is the frontier cell the path ends at: the column x = 79, near the robot's row
  EXPECT_NEAR(g.goal_m.x(), Center(map, 79, 20).x(), 1e-9);
  EXPECT_NEAR(g.goal_m.y(), robot.y(), 2 * kRes);
}

TEST(FrontierTest, ClosedRoomHasNoFrontier) {
  TrinaryMap map = Filled(60, 60, kUnknown);
  Set(map, 10, 10, 49, 49, kOccupied);
  Set(map, 11, 11, 48, 48, kFree);
  const FrontierGuidance g = GuideToFrontier(map, Center(map, 30, 30));
  EXPECT_FALSE(g.found);
  EXPECT_EQ(g.frontier_cells, 0);
}

TEST(FrontierTest, PathGoesAroundAWallAndKeepsItsClearance) {
  // a 4 × 4 m known room, unknown beyond its right side from y ≥ 2.5 m (a doorway of 1.5 m);
  // an inner wall from the top down to y = 1 m at x = 2 m separates the robot from it
  TrinaryMap map = Filled(100, 100, kUnknown);
  Set(map, 0, 0, 80, 80, kOccupied);
  Set(map, 1, 1, 79, 79, kFree);
  Set(map, 80, 50, 80, 79, kUnknown);   // the doorway: the wall is open there
  Set(map, 40, 20, 41, 79, kOccupied);  // the inner wall, x = 2 m, from y = 1 m up
  const Eigen::Vector2d robot = Center(map, 20, 60);
  FrontierOptions options;
  options.clearance_m = 0.3;
  const FrontierGuidance g = GuideToFrontier(map, robot, options);
  ASSERT_TRUE(g.found);
  // the straight line is 3 m; around the wall's end (0.3 m clearance) it is about
  // hypot(1.0, 2.5) + hypot(1.95, 2.1) ≈ 5.56 m
  EXPECT_GT(g.path_length_m, 5.0);
  EXPECT_LT(g.path_length_m, 6.2);
  // the first waypoint heads down towards the wall's end, not right into the wall
  EXPECT_LT(g.waypoint_m.y(), robot.y() - 0.4);
  EXPECT_LT(g.waypoint_m.x(), Center(map, 40, 0).x() - options.clearance_m + 1e-9);
}

TEST(FrontierTest, IgnoresSmallClustersAndStartsNextToAWall) {
  TrinaryMap map = Filled(60, 60, kUnknown);
  Set(map, 10, 10, 49, 49, kOccupied);
  Set(map, 11, 11, 48, 48, kFree);
  Set(map, 49, 30, 49, 31, kUnknown);  // a 2-cell hole in the wall
  FrontierOptions options;
  options.clearance_m = 0.0;  // so that the hole's free neighbours are traversable
  EXPECT_FALSE(GuideToFrontier(map, Center(map, 30, 30), options).found);
  options.min_frontier_cells = 2;
  EXPECT_TRUE(GuideToFrontier(map, Center(map, 30, 30), options).found);
  Set(map, 49, 20, 49, 40, kUnknown);  // a 21-cell gap: a real way out
  // the robot stands 0.1 m from the left wall, inside the clearance: the path starts nearby
  const FrontierGuidance g = GuideToFrontier(map, Center(map, 13, 30));
  ASSERT_TRUE(g.found);
  EXPECT_GT(g.waypoint_m.x(), Center(map, 13, 30).x());
}

TEST(FrontierTest, ExcludedFrontiersAreSkippedForTheNextNearest) {
  // the corridor, plus a second opening in its lower wall at x = 0.5-2.0 m (cells 10-39)
  TrinaryMap map = Corridor();
  Set(map, 10, 0, 39, 4, kUnknown);
  const Eigen::Vector2d robot = Center(map, 25, 20);
  const FrontierGuidance near = GuideToFrontier(map, robot);
  ASSERT_TRUE(near.found);
  EXPECT_EQ(near.clusters, 2);
  EXPECT_LT(near.waypoint_m.y(), robot.y() - 0.3);  // down towards the opening below
  // give up on the opening: the path now leads along the corridor to its far end
  const Eigen::Vector2d opening = Center(map, 25, 5);
  const FrontierGuidance far = GuideToFrontier(map, robot, {}, {opening});
  ASSERT_TRUE(far.found);
  EXPECT_EQ(far.clusters, 1);
  EXPECT_NEAR(far.path_length_m, (79 - 25) * kRes, 0.03);
  EXPECT_GT(far.waypoint_m.x(), robot.x() + 0.7);
}

TEST(FrontierTest, RejectsBadOptions) {
  const TrinaryMap map = Corridor();
  FrontierOptions options;
  options.lookahead_m = 0.0;
  EXPECT_THAT(
      [&] {
        GuideToFrontier(map, {0, 0}, options);
      },
      ::testing::ThrowsMessage<InputError>(HasSubstr("lookahead_m")));
  options = {};
  options.clearance_m = -1.0;
  EXPECT_THAT(
      [&] {
        GuideToFrontier(map, {0, 0}, options);
      },
      ::testing::ThrowsMessage<InputError>(HasSubstr("clearance_m")));
}

// A plan towards `goal_m` with a path of `length_m`, as GuideToFrontier would report it.
FrontierGuidance Plan(Eigen::Vector2d goal_m, double length_m) {
  FrontierGuidance plan;
  plan.found = true;
  plan.goal_m = goal_m;
  plan.path_length_m = length_m;
  return plan;
}

TEST(FrontierProgressTest, GivesUpAGoalThePathDoesNotShortenTowards) {
  FrontierProgressOptions options;
  options.timeout_s = 10.0;
  options.min_progress_m = 0.25;
  FrontierProgress progress(options);
  const Eigen::Vector2d goal(2.0, 1.0);
  // circling in front of it: the path stays about 0.6 m long, the goal moves by a cell or two
  for (int t = 0; t < 10; ++t) {
    const Eigen::Vector2d jitter(0.05 * (t % 3), -0.05 * (t % 2));
    EXPECT_FALSE(progress.Stalled(Plan(goal + jitter, 0.6 + 0.1 * (t % 2)), t)) << "t = " << t;
  }
  EXPECT_TRUE(progress.Stalled(Plan(goal, 0.6), 10.0));
  // after giving up, the next plan starts over (a fresh 10 s for the next goal)
  EXPECT_FALSE(progress.Stalled(Plan({-3.0, 0.0}, 4.0), 11.0));
  EXPECT_FALSE(progress.Stalled(Plan({-3.0, 0.0}, 4.0), 20.0));
  EXPECT_TRUE(progress.Stalled(Plan({-3.0, 0.0}, 4.0), 21.0));
}

TEST(FrontierProgressTest, ProgressOrANewGoalRestartsTheClock) {
  FrontierProgressOptions options;
  options.timeout_s = 10.0;
  options.min_progress_m = 0.25;
  options.same_goal_m = 0.5;
  FrontierProgress progress(options);
  const Eigen::Vector2d goal(2.0, 1.0);
  EXPECT_FALSE(progress.Stalled(Plan(goal, 3.0), 0.0));
  // slow but steady: 0.3 m shorter every 8 s is progress
  for (int k = 1; k <= 5; ++k) {
    EXPECT_FALSE(progress.Stalled(Plan(goal, 3.0 - 0.3 * k), 8.0 * k)) << "k = " << k;
  }
  // less than min_progress_m is not: given up 10 s after the last real progress (t = 40 s)
  EXPECT_FALSE(progress.Stalled(Plan(goal, 1.4), 49.0));
  EXPECT_TRUE(progress.Stalled(Plan(goal, 1.4), 50.0));
  // a goal 0.6 m away from the tracked one is another frontier: its own clock
  EXPECT_FALSE(progress.Stalled(Plan(goal, 2.0), 51.0));
  EXPECT_FALSE(progress.Stalled(Plan(goal + Eigen::Vector2d(0.6, 0.0), 2.0), 60.0));
  EXPECT_FALSE(progress.Stalled(Plan(goal + Eigen::Vector2d(0.6, 0.0), 2.0), 69.0));
  // no frontier at all (explored, or none reachable) forgets the goal
  EXPECT_FALSE(progress.Stalled(FrontierGuidance{}, 69.5));
  EXPECT_FALSE(progress.Stalled(Plan(goal + Eigen::Vector2d(0.6, 0.0), 2.0), 75.0));
  EXPECT_FALSE(progress.Stalled(Plan(goal + Eigen::Vector2d(0.6, 0.0), 2.0), 84.0));
  EXPECT_TRUE(progress.Stalled(Plan(goal + Eigen::Vector2d(0.6, 0.0), 2.0), 85.0));
}

TEST(FrontierProgressTest, RejectsBadOptions) {
  FrontierProgressOptions options;
  options.timeout_s = 0.0;
  EXPECT_THAT([&] { FrontierProgress{options}; },
              ::testing::ThrowsMessage<InputError>(HasSubstr("timeout_s")));
  options = {};
  options.min_progress_m = -0.1;
  EXPECT_THAT([&] { FrontierProgress{options}; },
              ::testing::ThrowsMessage<InputError>(HasSubstr("min_progress_m")));
}

}  // namespace
}  // namespace asl::mapping
