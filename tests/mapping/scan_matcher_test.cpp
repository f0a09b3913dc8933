#include "mapping/scan_matcher.h"

#include <cmath>

#include <gtest/gtest.h>

#include "mapping/occupancy_grid.h"

#include "synthetic_room.h"

namespace asl::mapping {
namespace {

// A map of the synthetic room drawn from scans at a few known poses.
OccupancyGrid MapOfRoom(const std::vector<testing::Segment>& room) {
  OccupancyGrid grid(0.05);
  for (const Pose2& pose : {Pose2{2.0, 1.0, 0.3}, Pose2{5.0, 3.5, 1.6}, Pose2{8.5, 6.0, -2.5},
                            Pose2{1.5, 4.0, -0.8}, Pose2{6.0, 6.5, 3.0}, Pose2{9.0, 1.0, 2.2}}) {
    const LaserScan scan = testing::Raycast(room, pose);
    for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const float r = scan.ranges_m[i];
      if (r >= scan.range_max_m) continue;
      const double a = pose.theta + scan.angle_min_rad + double(i) * scan.angle_increment_rad;
      grid.IntegrateBeam({pose.x, pose.y}, {pose.x + r * std::cos(a), pose.y + r * std::sin(a)},
                         true);
    }
  }
  return grid;
}

struct Offset {
  double dx_m, dy_m, dtheta_rad;
};

class ScanMatcherOffsetTest : public ::testing::TestWithParam<Offset> {};

TEST_P(ScanMatcherOffsetTest, RecoversAKnownOffset) {
  const std::vector<testing::Segment> room = testing::MakeRoom();
  const OccupancyGrid grid = MapOfRoom(room);
  const ScanMatcherOptions options;
  const Pose2 truth{4.6, 2.8, 0.9};
  const LaserScan scan = testing::Raycast(room, truth);
  const PreparedScan prepared = PrepareScan(scan, {}, 80.0, options, grid.resolution_m());
  ASSERT_GT(prepared.hit_x.size(), 150u);

  const Offset o = GetParam();
  const Pose2 start{truth.x + o.dx_m, truth.y + o.dy_m, truth.theta + o.dtheta_rad};
  const MatchResult match = OptimizePose(grid, start, prepared, options);
  EXPECT_NEAR(match.X_WR.x, truth.x, 0.02);
  EXPECT_NEAR(match.X_WR.y, truth.y, 0.02);
  EXPECT_NEAR(NormalizeAngle(match.X_WR.theta - truth.theta), 0.0, 0.5 * M_PI / 180);
  // the score at the found pose beats the score at the start, and most beams match
  EXPECT_GT(match.score, ScanScore(grid, start, prepared, options));
  EXPECT_GT(match.score, 0.8 * double(prepared.hit_x.size()));
}

INSTANTIATE_TEST_SUITE_P(TenCentimetresThreeDegrees, ScanMatcherOffsetTest,
                         ::testing::Values(Offset{0.1, 0.0, 3 * M_PI / 180},
                                           Offset{-0.07, 0.07, -3 * M_PI / 180},
                                           Offset{0.0, -0.1, 3 * M_PI / 180}));

TEST(ScanMatcherTest, SubCellRefinementLandsCloser) {
  const std::vector<testing::Segment> room = testing::MakeRoom();
  const OccupancyGrid grid = MapOfRoom(room);
  ScanMatcherOptions plain;
  ScanMatcherOptions refined;
  refined.refine_iterations = 5;
  double plain_error = 0.0, refined_error = 0.0;
  for (const Pose2& truth : {Pose2{4.6, 2.8, 0.9}, Pose2{6.1, 4.2, -1.3}, Pose2{2.2, 6.0, 2.5}}) {
    const PreparedScan prepared =
        PrepareScan(testing::Raycast(room, truth), {}, 80.0, plain, grid.resolution_m());
    const Pose2 start{truth.x + 0.06, truth.y - 0.04, truth.theta + 0.03};
    const MatchResult a = OptimizePose(grid, start, prepared, plain);
    const MatchResult b = OptimizePose(grid, start, prepared, refined);
    EXPECT_GE(b.score, 0.98 * a.score);  // the score is nearly flat inside a cell
    plain_error += std::hypot(a.X_WR.x - truth.x, a.X_WR.y - truth.y);
    refined_error += std::hypot(b.X_WR.x - truth.x, b.X_WR.y - truth.y);
  }
  EXPECT_LT(refined_error / 3, 0.012);
  EXPECT_LT(refined_error, 0.7 * plain_error);
}

TEST(ScanMatcherTest, LikelihoodIsHighestAtTheTruePose) {
  const std::vector<testing::Segment> room = testing::MakeRoom();
  const OccupancyGrid grid = MapOfRoom(room);
  const ScanMatcherOptions options;
  const Pose2 truth{4.6, 2.8, 0.9};
  const PreparedScan prepared =
      PrepareScan(testing::Raycast(room, truth), {}, 80.0, options, grid.resolution_m());
  const ScanLikelihood at_truth = ScanScoreAndLikelihood(grid, truth, prepared, options);
  const ScanLikelihood off = ScanScoreAndLikelihood(grid, {4.7, 2.8, 0.95}, prepared, options);
  EXPECT_GT(at_truth.log_likelihood, off.log_likelihood);
  EXPECT_GT(at_truth.matched_beams, off.matched_beams);
  // no map, no match: every beam gets GMapping's null likelihood -0.5 / lsigma
  const ScanLikelihood empty =
      ScanScoreAndLikelihood(OccupancyGrid(0.05), truth, prepared, options);
  EXPECT_EQ(empty.matched_beams, 0);
  EXPECT_NEAR(empty.log_likelihood, -0.5 / options.lsigma * double(prepared.hit_x.size()), 1e-6);
}

TEST(ScanMatcherTest, FreeInFrontRuleRejectsTheBackOfAThickWall) {
  // a wall two cells thick (columns 20 and 21); a beam from the left ends in column 21, whose
  // cell in front along the beam (column 20) is occupied
  OccupancyGrid grid(0.05);
  for (int iy = 0; iy < 10; ++iy) {
    for (int ix : {20, 21}) grid.AddHit(ix, iy, grid.CellCenter(ix, iy));
  }
  const Eigen::Vector2d end = grid.CellCenter(21, 5);
  const Pose2 robot{0.3, end.y(), 0.0};
  LaserScan scan;
  scan.ranges_m = {float(end.x() - robot.x)};
  ScanMatcherOptions options;
  options.kernel_size = 0;  // only the endpoint's own cell
  const PreparedScan prepared = PrepareScan(scan, {}, 80.0, options, grid.resolution_m());
  ASSERT_EQ(prepared.hit_x.size(), 1u);
  EXPECT_EQ(ScanScore(grid, robot, prepared, options), 0.0);
  EXPECT_EQ(ScanScoreAndLikelihood(grid, robot, prepared, options).matched_beams, 0);
  options.require_free_in_front = false;  // openslam_gmapping's effective behaviour
  EXPECT_NEAR(ScanScore(grid, robot, prepared, options), 1.0, 1e-4);
  EXPECT_EQ(ScanScoreAndLikelihood(grid, robot, prepared, options).matched_beams, 1);
}

TEST(ScanMatcherTest, PrepareScanDropsNoReturnAndSkipsBeams) {
  LaserScan scan;
  scan.angle_min_rad = 0.0f;
  scan.angle_increment_rad = 0.1f;
  scan.range_max_m = 50.0f;
  scan.ranges_m = {1.0f, 50.0f, 2.0f, 0.0f, 3.0f, 81.9f};
  ScanMatcherOptions options;
  EXPECT_EQ(PrepareScan(scan, {}, 80.0, options, 0.05).hit_x.size(), 3u);
  options.lskip = 1;  // every second beam: indices 1, 3, 5 (all invalid here)
  EXPECT_EQ(PrepareScan(scan, {}, 80.0, options, 0.05).hit_x.size(), 0u);
  options.lskip = 0;
  // a laser mounted 0.2 m ahead of the robot centre moves every endpoint
  const PreparedScan shifted = PrepareScan(scan, {0.2, 0.0, 0.0}, 80.0, options, 0.05);
  EXPECT_NEAR(shifted.hit_x[0], 1.2, 1e-6);
}

}  // namespace
}  // namespace asl::mapping
