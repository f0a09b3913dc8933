#include "mapping/gmapping.h"

#include <cmath>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "mapping/metrics.h"
#include "mapping/slam_eval.h"

#include "synthetic_room.h"

namespace asl::mapping {
namespace {

using ::testing::HasSubstr;

// A loop through the synthetic room: straight legs in 0.2 m steps, turns in place.
std::vector<Pose2> RoomLoop() {
  const std::vector<std::pair<double, double>> corners = {{1.5, 1.2}, {9.2, 1.2}, {9.2, 6.8},
                                                          {2.3, 6.8}, {2.2, 1.3}, {5.0, 1.2}};
  std::vector<Pose2> path;
  for (size_t c = 0; c + 1 < corners.size(); ++c) {
    const auto [x0, y0] = corners[c];
    const auto [x1, y1] = corners[c + 1];
    const double heading = std::atan2(y1 - y0, x1 - x0);
    if (!path.empty()) {
      // turn in place in four steps
      const double from = path.back().theta;
      const double turn = NormalizeAngle(heading - from);
      for (int k = 1; k <= 4; ++k) path.push_back({x0, y0, NormalizeAngle(from + turn * k / 4)});
    }
    const int steps = int(std::ceil(std::hypot(x1 - x0, y1 - y0) / 0.2));
    for (int k = path.empty() ? 0 : 1; k <= steps; ++k) {
      const double t = double(k) / steps;
      path.push_back({x0 + t * (x1 - x0), y0 + t * (y1 - y0), heading});
    }
  }
  return path;
}

struct RoomRun {
  double ate_m = 0.0;
  double odom_ate_m = 0.0;
  MapSnapshot snapshot;
  int resamplings = 0;
};

RoomRun RunRoom(GMappingOptions options, OdometryNoise noise, uint64_t seed) {
  const std::vector<testing::Segment> room = testing::MakeRoom();
  const std::vector<Pose2> truth = RoomLoop();
  const std::vector<Pose2> odometry = MakeNoisyOdometry(truth, noise, seed);
  options.seed = seed;
  GMapping slam(options);
  for (size_t i = 0; i < truth.size(); ++i) {
    LaserScan scan = testing::Raycast(room, truth[i]);
    scan.time_s = 0.2 * double(i);
    slam.ProcessScan(scan, {.time_s = scan.time_s, .X_OR = odometry[i]});
  }
  RoomRun run;
  const std::vector<Pose2> estimate = slam.BestTrajectory();
  EXPECT_EQ(estimate.size(), truth.size());
  run.ate_m = AbsoluteTrajectoryErrorRmse(estimate, truth);
  run.odom_ate_m = AbsoluteTrajectoryErrorRmse(odometry, truth);
  run.snapshot = slam.Snapshot();
  run.resamplings = slam.resamplings();
  return run;
}

GMappingOptions EveryScan() {
  GMappingOptions options;
  options.linear_update_m = 0.0;
  options.angular_update_rad = 0.0;
  options.particles = 20;
  return options;
}

TEST(GMappingTest, MapsTheSyntheticRoomUnderStrongOdometryNoise) {
  const RoomRun run = RunRoom(EveryScan(), OdometryNoise::kStrong, 11);
  EXPECT_LT(run.ate_m, 0.05);
  EXPECT_GT(run.odom_ate_m, 3.0 * run.ate_m);
  // the map spans the room (10 m × 8 m, walls included) and no more than a little beyond
  const double width_m = run.snapshot.width * run.snapshot.resolution_m;
  const double height_m = run.snapshot.height * run.snapshot.resolution_m;
  EXPECT_GT(width_m, 9.5);
  EXPECT_LT(width_m, 11.0);
  EXPECT_GT(height_m, 7.5);
  EXPECT_LT(height_m, 9.0);
  EXPECT_EQ(run.snapshot.particle_poses.size(), 20u);
}

TEST(GMappingTest, ImprovedProposalSamplingAlsoMapsTheRoom) {
  GMappingOptions options = EveryScan();
  options.proposal_samples = 8;
  const RoomRun run = RunRoom(options, OdometryNoise::kStrong, 12);
  EXPECT_LT(run.ate_m, 0.05);
  EXPECT_GT(run.odom_ate_m, 3.0 * run.ate_m);
}

// The scans of the room loop and their noisy odometry, as RunRoom feeds them.
struct RoomInput {
  std::vector<LaserScan> scans;
  std::vector<Pose2> odometry;
};

RoomInput MakeRoomInput(OdometryNoise noise, uint64_t seed) {
  const std::vector<testing::Segment> room = testing::MakeRoom();
  const std::vector<Pose2> truth = RoomLoop();
  RoomInput input;
  input.odometry = MakeNoisyOdometry(truth, noise, seed);
  for (size_t i = 0; i < truth.size(); ++i) input.scans.push_back(testing::Raycast(room, truth[i]));
  return input;
}

TEST(GMappingTest, RenderMapRedrawsTheBestParticlesMap) {
  // every scan processed, free space traced: the best particle's map is exactly the scans
  // registered along its trajectory
  const RoomInput input = MakeRoomInput(OdometryNoise::kDefault, 6);
  GMappingOptions options = EveryScan();
  options.seed = 6;
  GMapping slam(options);
  for (size_t i = 0; i < input.scans.size(); ++i) {
    slam.ProcessScan(input.scans[i], {.time_s = 0.0, .X_OR = input.odometry[i]});
  }
  const MapSnapshot filtered = slam.Snapshot();
  const MapSnapshot rendered = RenderMap(input.scans, slam.BestTrajectory(), options).Snapshot();
  EXPECT_EQ(rendered.width, filtered.width);
  EXPECT_EQ(rendered.height, filtered.height);
  EXPECT_EQ(rendered.origin_m, filtered.origin_m);
  EXPECT_EQ(rendered.occupancy, filtered.occupancy);
  EXPECT_THAT([&] { RenderMap(input.scans, {Pose2{}}, options); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("one pose per scan")));
}

TEST(GMappingTest, EndpointOnlyParticleMapsHoldOnlyHitsAndStillMapTheRoom) {
  GMappingOptions options = EveryScan();
  options.particle_maps_trace_free_space = false;
  const RoomRun run = RunRoom(options, OdometryNoise::kDefault, 11);
  // less accurate than with free space traced (< 0.05 m under strong noise), still well below
  // odometry alone
  EXPECT_LT(run.ate_m, 0.08);
  EXPECT_LT(run.ate_m, 0.8 * run.odom_ate_m);
  // no free cells: every known cell was hit by every beam that reached it
  int known = 0;
  for (float p : run.snapshot.occupancy) {
    if (p < 0.0f) continue;
    ++known;
    EXPECT_EQ(p, 1.0f);
  }
  // drawn along the trajectory, the same run has the room's free interior: the particles'
  // maps held only the walls, a small part of the ~32,000 cells of the room
  const RoomInput input = MakeRoomInput(OdometryNoise::kDefault, 11);
  const MapSnapshot full = RenderMap(input.scans, run.snapshot.trajectory, options).Snapshot();
  int full_known = 0, full_free = 0;
  for (float p : full.occupancy) {
    full_known += p >= 0.0f;
    full_free += p == 0.0f;
  }
  EXPECT_GT(known, 900);  // 47 m of walls at 0.05 m
  EXPECT_LT(known, full_known / 5);
  EXPECT_GT(full_free, 25000);
  const int col = int((5.0 - full.origin_m.x()) / full.resolution_m);
  const int row = int((3.5 - full.origin_m.y()) / full.resolution_m);
  EXPECT_EQ(full.occupancy[size_t(row) * full.width + col], 0.0f);  // the room's middle
}

TEST(GMappingTest, OneSeedReproducesARun) {
  const RoomRun a = RunRoom(EveryScan(), OdometryNoise::kDefault, 5);
  const RoomRun b = RunRoom(EveryScan(), OdometryNoise::kDefault, 5);
  EXPECT_EQ(a.ate_m, b.ate_m);
  EXPECT_EQ(a.snapshot.occupancy, b.snapshot.occupancy);
}

TEST(GMappingTest, UpdateThresholdsDecideWhichScansAreProcessed) {
  GMappingOptions options;  // linear_update 1 m, angular 0.5 rad
  GMapping slam(options);
  const std::vector<testing::Segment> room = testing::MakeRoom();
  int processed = 0;
  for (int i = 0; i <= 20; ++i) {
    const Pose2 pose{1.5 + 0.3 * i / 2.0, 1.2, 0.0};  // 0.15 m per scan, 3 m in all
    processed += slam.ProcessScan(testing::Raycast(room, pose), {.time_s = 0.0, .X_OR = pose});
  }
  // the first scan, then one every 7 steps (1.05 m >= 1 m)
  EXPECT_EQ(processed, 3);
  EXPECT_EQ(slam.processed_scans(), 3);
  EXPECT_EQ(slam.scans(), 21);
  EXPECT_EQ(slam.BestTrajectory().size(), 21u);
}

TEST(GMappingTest, ParticlesShareMostOfTheirMaps) {
  GMappingOptions options = EveryScan();
  options.particles = 30;
  GMapping slam(options);
  const std::vector<testing::Segment> room = testing::MakeRoom();
  const std::vector<Pose2> truth = RoomLoop();
  const std::vector<Pose2> odometry = MakeNoisyOdometry(truth, OdometryNoise::kDefault, 4);
  slam.ProcessScan(testing::Raycast(room, truth[0]), {.time_s = 0.0, .X_OR = odometry[0]});
  // the first scan is drawn once and shared by all particles
  const size_t first_map = size_t(slam.BestMap().PatchCount()) * OccupancyGrid::kPatchBytes;
  EXPECT_EQ(slam.MapMemoryBytes(), first_map);
  // a resampled copy shares everything with its parent until either writes
  for (size_t i = 1; i < 60; ++i) {
    slam.ProcessScan(testing::Raycast(room, truth[i]), {.time_s = 0.0, .X_OR = odometry[i]});
  }
  ASSERT_GT(slam.resamplings(), 0);
  const size_t one_map = size_t(slam.BestMap().PatchCount()) * OccupancyGrid::kPatchBytes;
  EXPECT_LE(slam.MapMemoryBytes(), 30 * one_map);
  EXPECT_GE(slam.MapMemoryBytes(), one_map);
  // (in a room this small every scan touches every patch; the Intel test checks the sharing
  // on a building-sized map)
}

TEST(GMappingTest, SnapshotsArePublishedForOtherThreads) {
  GMappingOptions options = EveryScan();
  options.snapshot_every = 5;
  GMapping slam(options);
  EXPECT_EQ(slam.LatestSnapshot(), nullptr);
  const std::vector<testing::Segment> room = testing::MakeRoom();
  const std::vector<Pose2> truth = RoomLoop();
  std::shared_ptr<const MapSnapshot> seen;
  for (size_t i = 0; i < 12; ++i) {
    slam.ProcessScan(testing::Raycast(room, truth[i]), {.time_s = 0.0, .X_OR = truth[i]});
    std::thread reader([&] { seen = slam.LatestSnapshot(); });
    reader.join();
  }
  ASSERT_NE(seen, nullptr);
  EXPECT_EQ(seen->processed_scans, 10);
  EXPECT_EQ(seen->trajectory.size(), 10u);
  EXPECT_GT(seen->width, 0);
}

TEST(GMappingTest, RejectsBadOptionsByName) {
  GMappingOptions options;
  options.particles = 0;
  EXPECT_THAT([&] { GMapping slam(options); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("GMappingOptions.particles")));
  options = {};
  options.resample_threshold = 1.5;
  EXPECT_THAT([&] { GMapping slam(options); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("resample_threshold")));
  options = {};
  options.matcher.sigma = 0.0;
  EXPECT_THAT([&] { GMapping slam(options); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("matcher.sigma")));
}

TEST(GMappingTest, DefaultsAreTheRosOnesAndThePresetDiffers) {
  const GMappingOptions o;
  EXPECT_EQ(o.particles, 30);
  EXPECT_EQ(o.delta_m, 0.05);
  EXPECT_EQ(o.matcher.sigma, 0.05);
  EXPECT_EQ(o.matcher.kernel_size, 1);
  EXPECT_EQ(o.matcher.lstep_m, 0.05);
  EXPECT_EQ(o.matcher.astep_rad, 0.05);
  EXPECT_EQ(o.matcher.iterations, 5);
  EXPECT_EQ(o.matcher.lsigma, 0.075);
  EXPECT_EQ(o.ogain, 3.0);
  EXPECT_EQ(o.matcher.lskip, 0);
  EXPECT_EQ(o.minimum_score, 0.0);
  EXPECT_EQ(o.motion.srr, 0.1);
  EXPECT_EQ(o.motion.srt, 0.2);
  EXPECT_EQ(o.motion.str, 0.1);
  EXPECT_EQ(o.motion.stt, 0.2);
  EXPECT_EQ(o.linear_update_m, 1.0);
  EXPECT_EQ(o.angular_update_rad, 0.5);
  EXPECT_LT(o.temporal_update_s, 0.0);
  EXPECT_EQ(o.resample_threshold, 0.5);
  EXPECT_EQ(o.max_urange_m, o.max_range_m);
  const GMappingOptions t = GMappingOptions::Turtlebot();
  EXPECT_LT(t.max_urange_m, 10.0);
  EXPECT_LT(t.motion.srr, o.motion.srr);
  EXPECT_NO_THROW(GMapping slam(t));
}

}  // namespace
}  // namespace asl::mapping
