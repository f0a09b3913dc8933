#include "sim/lidar.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/camera.h"
#include "sim/render_scene.h"
#include "sim/robot_model.h"
#include "sim/world_io.h"

#include "bullet_reference.h"

namespace asl::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A lidar 0.3 m above the robot's origin, level, looking along the robot's x.
Eigen::Isometry3d LidarMount(double x = 0.0) {
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  X_BL.translation() = Eigen::Vector3d(x, 0.0, 0.3);
  return X_BL;
}

WorldSpec EmptyWorld() {
  WorldSpec world;
  world.name = "test";
  world.bounds = {{-6.0, -6.0}, {6.0, 6.0}};
  return world;
}

// The room [-a, a] x [-b, b] (inner faces) with walls of thickness t.
WorldSpec Room(double a, double b, double t = 0.1) {
  WorldSpec world = EmptyWorld();
  const double x = a + 0.5 * t;
  const double y = b + 0.5 * t;
  world.walls = {{.start_m = {-x, -y}, .end_m = {x, -y}, .thickness_m = t, .height_m = 1.0},
                 {.start_m = {x, -y}, .end_m = {x, y}, .thickness_m = t, .height_m = 1.0},
                 {.start_m = {x, y}, .end_m = {-x, y}, .thickness_m = t, .height_m = 1.0},
                 {.start_m = {-x, y}, .end_m = {-x, -y}, .thickness_m = t, .height_m = 1.0}};
  return world;
}

// Range from p along angle to the inside of the rectangle [-a, a] x [-b, b].
double RoomRange(const Eigen::Vector2d& p, double angle, double a, double b) {
  const double dx = std::cos(angle);
  const double dy = std::sin(angle);
  double t = kInf;
  if (dx > 1e-12) t = std::min(t, (a - p.x()) / dx);
  if (dx < -1e-12) t = std::min(t, (-a - p.x()) / dx);
  if (dy > 1e-12) t = std::min(t, (b - p.y()) / dy);
  if (dy < -1e-12) t = std::min(t, (-b - p.y()) / dy);
  return t;
}

TEST(Lidar, ScanOfAKnownRoomMatchesTheAnalyticRanges) {
  const double a = 3.0;
  const double b = 2.0;
  const WorldSpec world = Room(a, b);
  Lidar lidar(world, LidarMount(0.1), LidarOptions{.noise_stddev_m = 0.0});
  const Pose2 X_WR{0.7, -0.4, 0.5};
  const LaserScan scan = lidar.Scan(X_WR, {});
  ASSERT_EQ(scan.ranges_m.size(), 360u);
  EXPECT_NEAR(scan.angle_increment_rad, 2.0 * M_PI / 360.0, 1e-7);
  EXPECT_NEAR(scan.angle_min_rad, -M_PI, 1e-7);
  const Eigen::Vector2d origin(X_WR.x + 0.1 * std::cos(X_WR.theta),
                               X_WR.y + 0.1 * std::sin(X_WR.theta));
  for (int i = 0; i < 360; ++i) {
    const double expected = RoomRange(origin, X_WR.theta + scan.Angle(i), a, b);
    ASSERT_TRUE(scan.IsValid(i)) << i;
    EXPECT_NEAR(scan.ranges_m[i], expected, 1e-5) << "beam " << i;
  }

  // with the default noise the residuals have sigma 0.01 m
  Lidar noisy(world, LidarMount(0.1), LidarOptions{});
  double sum = 0.0;
  double sum2 = 0.0;
  int n = 0;
  for (int repeat = 0; repeat < 20; ++repeat) {
    const LaserScan s = noisy.Scan(X_WR, {});
    for (int i = 0; i < 360; ++i) {
      const double r = s.ranges_m[i] - RoomRange(origin, X_WR.theta + s.Angle(i), a, b);
      sum += r;
      sum2 += r * r;
      ++n;
    }
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.01, 0.0005);
}

TEST(Lidar, WallTwoMetresAheadReadsTwoMetresInTheFrontBeam) {
  WorldSpec world = EmptyWorld();
  world.walls = {{.start_m = {2.1, -5.0}, .end_m = {2.1, 5.0}, .thickness_m = 0.2}};
  Lidar lidar(world, LidarMount(), LidarOptions{.noise_stddev_m = 0.0});
  const LaserScan scan = lidar.Scan({0, 0, 0}, {});
  const int front = 180;  // angle_min = -pi, 1 degree apart: beam 180 looks along +x
  EXPECT_NEAR(scan.Angle(front), 0.0, 1e-6);
  EXPECT_NEAR(scan.ranges_m[front], 2.0, 0.01);
  // behind the robot there is nothing within 12 m
  EXPECT_EQ(scan.ranges_m[0], std::numeric_limits<float>::infinity());
  EXPECT_FALSE(scan.IsValid(0));

  // with the default noise the front beam still averages to 2.00 m
  Lidar noisy(world, LidarMount(), LidarOptions{});
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) sum += noisy.Scan({0, 0, 0}, {}).ranges_m[front];
  EXPECT_NEAR(sum / 100.0, 2.0, 0.005);
}

TEST(Lidar, RangesOutsideTheLimitsAreFlagged) {
  WorldSpec world = EmptyWorld();
  world.walls = {{.start_m = {0.15, -1.0}, .end_m = {0.15, 1.0}, .thickness_m = 0.1}};
  Lidar lidar(world, LidarMount(), LidarOptions{.noise_stddev_m = 0.0});
  const LaserScan scan = lidar.Scan({0, 0, 0}, {});
  EXPECT_EQ(scan.ranges_m[180], -std::numeric_limits<float>::infinity());  // 0.10 m < 0.15 m
  EXPECT_FALSE(scan.IsValid(180));
  Lidar short_range(Room(3.0, 3.0), LidarMount(),
                    LidarOptions{.max_range_m = 2.0, .noise_stddev_m = 0.0});
  const LaserScan s = short_range.Scan({0, 0, 0}, {});
  for (float r : s.ranges_m) EXPECT_EQ(r, std::numeric_limits<float>::infinity());
}

TEST(Lidar, OnlyWhatCrossesItsHeightIsSeen) {
  WorldSpec world = EmptyWorld();
  world.obstacles = {Obstacle{.shape = {.type = ShapeType::kBox, .box_size_m = {0.5, 0.5, 0.2}},
                              .pose = {1.0, 0.0, 0.0}},  // lower than the lidar
                     Obstacle{.shape = {.type = ShapeType::kBox, .box_size_m = {0.5, 0.5, 1.0}},
                              .pose = {3.0, 0.0, 0.0}}};
  Lidar lidar(world, LidarMount(), LidarOptions{.noise_stddev_m = 0.0});
  const std::vector<Pose2> poses = {world.obstacles[0].pose, world.obstacles[1].pose};
  EXPECT_NEAR(lidar.Scan({0, 0, 0}, poses).ranges_m[180], 2.75, 1e-5);
}

// Distance from p to the outline of an obstacle's or wall's cross-section (0 on it).
double DistanceToOutline(const Eigen::Vector2d& p, const Eigen::Vector2d& center, double yaw,
                         const Shape& shape) {
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-yaw) * (p - center);
  if (shape.type == ShapeType::kCylinder) return std::abs(local.norm() - shape.radius_m);
  const Eigen::Vector2d half = 0.5 * shape.box_size_m.head<2>();
  const Eigen::Vector2d q = local.cwiseAbs() - half;
  const double outside = q.cwiseMax(0.0).norm();
  return outside > 0.0 ? outside : -std::max(q.x(), q.y());
}

TEST(Lidar, IsExactAndMatchesBulletRaysOnRotatedBoxesAndCylinders) {
  WorldSpec world = Room(4.0, 4.0, 0.15);
  for (int i = 0; i < 8; ++i) {
    const double angle = 0.8 * i;
    Obstacle o;
    o.pose = {2.2 * std::cos(angle), 2.2 * std::sin(angle), 0.37 * i};
    if (i % 2 == 0) {
      o.shape = {.type = ShapeType::kBox, .box_size_m = {0.3 + 0.1 * i, 0.4, 1.0}};
    } else {
      o.shape = {.type = ShapeType::kCylinder, .radius_m = 0.1 + 0.05 * i, .height_m = 1.0};
    }
    world.obstacles.push_back(o);
  }
  testing::BulletReference bullet(world, /*with_floor=*/false);
  Lidar lidar(world, LidarMount(), LidarOptions{.num_beams = 720, .noise_stddev_m = 0.0});
  int compared = 0;
  int agree = 0;
  for (const Pose2& X_WR : {Pose2{0, 0, 0}, Pose2{-1.0, 0.5, 2.0}, Pose2{1.5, -2.8, -0.7}}) {
    std::vector<Pose2> poses;
    for (const Obstacle& o : world.obstacles) poses.push_back(o.pose);
    const LaserScan scan = lidar.Scan(X_WR, poses);
    for (int i = 0; i < 720; ++i) {
      const double angle = X_WR.theta + scan.Angle(i);
      const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
      // exact: every hit lies on the outline of a wall or an obstacle
      ASSERT_TRUE(scan.IsValid(i)) << "beam " << i << " (the room is closed)";
      const Eigen::Vector2d hit = Eigen::Vector2d(X_WR.x, X_WR.y) + scan.ranges_m[i] * direction;
      double nearest = kInf;
      for (const Obstacle& o : world.obstacles) {
        nearest =
            std::min(nearest, DistanceToOutline(hit, {o.pose.x, o.pose.y}, o.pose.theta, o.shape));
      }
      for (const Wall& w : world.walls) {
        const Eigen::Vector2d d = w.end_m - w.start_m;
        const Shape rect{.type = ShapeType::kBox,
                         .box_size_m = {d.norm() + w.thickness_m, w.thickness_m, 1.0}};
        nearest = std::min(nearest, DistanceToOutline(hit, 0.5 * (w.start_m + w.end_m),
                                                      std::atan2(d.y(), d.x()), rect));
      }
      EXPECT_LT(nearest, 1e-5) << "beam " << i;
      // and Bullet agrees, but for a few grazing rays where its GJK cast errs by millimetres
      const Eigen::Vector3d from(X_WR.x, X_WR.y, 0.3);
      const double expected =
          bullet.Ray(from, from + 12.0 * Eigen::Vector3d(direction.x(), direction.y(), 0));
      ++compared;
      agree += std::abs(scan.ranges_m[i] - expected) <= 2e-3 ? 1 : 0;
    }
  }
  ::testing::Test::RecordProperty("bullet_within_2mm_fraction",
                                  std::to_string(double(agree) / compared));
  EXPECT_EQ(compared, 3 * 720);
  EXPECT_GE(static_cast<double>(agree) / compared, 0.99) << agree << " of " << compared;
}

TEST(Lidar, MovingObstaclesAreSeenWhereTheirPosesSay) {
  WorldSpec world = EmptyWorld();
  world.obstacles = {
      Obstacle{.shape = {.type = ShapeType::kCylinder, .radius_m = 0.2, .height_m = 1.0},
               .motion = Motion{.waypoints_m = {{2.0, -2.0}, {2.0, 2.0}}, .speed_mps = 1.0}}};
  Lidar lidar(world, LidarMount(), LidarOptions{.noise_stddev_m = 0.0});
  const Pose2 at_centre = ObstaclePoseAt(world.obstacles[0], 2.0);  // quarter period: (2, 0)
  ASSERT_NEAR(at_centre.y, 0.0, 1e-9);
  EXPECT_NEAR(lidar.Scan({0, 0, 0}, std::vector<Pose2>{at_centre}).ranges_m[180], 1.8, 1e-5);
  const Pose2 at_start = ObstaclePoseAt(world.obstacles[0], 0.0);
  EXPECT_FALSE(lidar.Scan({0, 0, 0}, std::vector<Pose2>{at_start}).IsValid(180));
}

TEST(Lidar, SeesMeshObstaclesThroughTheirSlices) {
  const auto dir = std::filesystem::temp_directory_path() / "asl_lidar_test";
  std::filesystem::create_directories(dir);
  // a unit cube from z = 0 to 1, centred on its origin in x and y
  std::ofstream(dir / "cube.obj") << "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
                                     "v -0.5 -0.5 1\nv 0.5 -0.5 1\nv 0.5 0.5 1\nv -0.5 0.5 1\n"
                                     "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\n"
                                     "f 4 1 5 8\n";
  WorldSpec world = EmptyWorld();
  world.source_dir = dir;
  world.obstacles = {Obstacle{
      .shape = {.type = ShapeType::kMesh, .mesh_path = "cube.obj", .mesh_scale = {0.6, 0.6, 1.0}},
      .pose = {2.0, 0.0, M_PI / 4}}};
  Lidar lidar(world, LidarMount(), LidarOptions{.noise_stddev_m = 0.0});
  // a 0.6 m square turned 45 degrees: its corner points at the lidar, 0.3 sqrt(2) from its centre
  EXPECT_NEAR(lidar.Scan({0, 0, 0}, std::vector<Pose2>{world.obstacles[0].pose}).ranges_m[180],
              2.0 - 0.3 * std::sqrt(2.0), 1e-5);
}

TEST(Lidar, RejectsBadOptionsAndTiltedMounts) {
  const WorldSpec world = Room(2.0, 2.0);
  EXPECT_THAT([&] { Lidar(world, LidarMount(), LidarOptions{.num_beams = 0}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("num_beams")));
  EXPECT_THAT([&] { Lidar(world, LidarMount(), LidarOptions{.min_range_m = 5, .max_range_m = 1}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("min_range_m")));
  Eigen::Isometry3d tilted = LidarMount();
  tilted.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_THAT([&] { Lidar(world, tilted, LidarOptions{}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("level")));
}

TEST(FakeLaser, BandOfDepthRowsBecomesAScan) {
  WorldSpec world = EmptyWorld();
  world.walls = {{.start_m = {2.1, -5.0}, .end_m = {2.1, 5.0}, .thickness_m = 0.2, .height_m = 2}};
  RenderScene scene(world);
  Eigen::Isometry3d X_BC = ViewerCamera::LookAt({0, 0, 0.3}, {1, 0, 0.3});
  KinectCamera camera(X_BC, KinectOptions{.width = 160, .height = 120});
  const RgbdImage& image = camera.Capture(scene, Eigen::Isometry3d::Identity());
  const LaserScan scan = DepthImageToLaserScan(image, camera.intrinsics());
  ASSERT_EQ(scan.ranges_m.size(), 160u);
  EXPECT_NEAR(scan.angle_min_rad, -scan.Angle(159), 1e-6);  // symmetric about the optical axis
  EXPECT_NEAR(scan.Angle(159), 28.5 * M_PI / 180.0 - std::atan(0.5 / camera.intrinsics().fx), 1e-3);
  int valid = 0;
  for (int i = 0; i < 160; ++i) {
    if (!scan.IsValid(i)) continue;
    ++valid;
    // a wall 2 m ahead: range 2 / cos(angle)
    EXPECT_NEAR(scan.ranges_m[i], 2.0 / std::cos(scan.Angle(i)), 0.01) << i;
  }
  EXPECT_GT(valid, 120);  // a few beams fall between columns, as with depthimage_to_laserscan

  // a wall 0.35 m ahead, seen by a camera that measures from 0.1 m: nearer than 0.45, dropped
  world.walls = {
      {.start_m = {0.45, -5.0}, .end_m = {0.45, 5.0}, .thickness_m = 0.2, .height_m = 2}};
  RenderScene near_scene(world);
  KinectCamera close_camera(X_BC, KinectOptions{.width = 160, .height = 120, .min_depth_m = 0.1});
  const RgbdImage& close = close_camera.Capture(near_scene, Eigen::Isometry3d::Identity());
  EXPECT_NEAR(close.Depth(80, 60), 0.35, 0.01);
  const LaserScan near = DepthImageToLaserScan(close, close_camera.intrinsics());
  for (int i = 0; i < 160; ++i) EXPECT_FALSE(near.IsValid(i));
}

}  // namespace
}  // namespace asl::sim

namespace asl::sim {
namespace {

TEST(Lidar, TurtlebotLidarSitsOnTheTopPlate) {
  const RobotModel robot = LoadRobotModel(DefaultTurtlebotUrdf());
  const WorldSpec world = Room(3.0, 2.0);
  Lidar lidar(world, robot, LidarOptions{.noise_stddev_m = 0.0});
  // base_link 0.0102 + top plate 0.3966 + 0.033
  EXPECT_NEAR(lidar.height_m(), 0.4398, 1e-9);
  const LaserScan scan = lidar.Scan({1.0, 0.5, M_PI / 2}, {});
  EXPECT_NEAR(scan.ranges_m[180], 1.5, 1e-5);  // facing +y from y = 0.5 in a room to y = 2
}

}  // namespace
}  // namespace asl::sim

namespace asl::sim {
namespace {

// The fake laser (rasterized depth) and the analytic lidar agree on the shipped complex world.
TEST(FakeLaser, AgreesWithTheAnalyticLidarAtTheCameraHeight) {
  const WorldSpec world =
      LoadWorld(std::filesystem::path(ASL_SOURCE_DIR) / "assets/worlds/complex.json");
  RenderScene scene(world);
  std::vector<Pose2> obstacles;
  for (const Obstacle& o : world.obstacles) obstacles.push_back(ObstaclePoseAt(o, 0.0));
  scene.SetObstaclePoses(obstacles);
  const double height = 0.3;
  const Eigen::Isometry3d X_BC = ViewerCamera::LookAt({0, 0, height}, {1, 0, height});
  KinectCamera camera(X_BC, KinectOptions{.width = 640, .height = 480});
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  X_BL.translation().z() = height;
  Lidar lidar(world, X_BL, LidarOptions{.noise_stddev_m = 0.0});
  lidar.SetObstaclePoses(obstacles);
  int compared = 0;
  int agree = 0;
  std::vector<Pose2> poses = {{0.3, -2.0, 1.75}, {-1.0, 1.0, -0.5}, {2.0, 0.0, 3.0}};
  for (int k = 0; k < 12; ++k) poses.push_back({-3.0 + 0.5 * k, 0.4 * (k % 5) - 1.0, 0.9 * k});
  for (const Pose2& X_WR : poses) {
    const LaserScan fake =
        DepthImageToLaserScan(camera.Capture(scene, ToIsometry(X_WR)), camera.intrinsics());
    for (int i = 0; i < static_cast<int>(fake.ranges_m.size()); ++i) {
      if (!fake.IsValid(i)) continue;
      const double expected = lidar.CastRay({X_WR.x, X_WR.y}, X_WR.theta + fake.Angle(i), 4.0);
      ++compared;
      agree += std::abs(fake.ranges_m[i] - expected) <= 0.02 ? 1 : 0;
    }
  }
  EXPECT_GT(compared, 500);
  ::testing::Test::RecordProperty("within_2cm_fraction", std::to_string(double(agree) / compared));
  EXPECT_GE(static_cast<double>(agree) / compared, 0.98) << agree << " of " << compared;
}

}  // namespace
}  // namespace asl::sim
