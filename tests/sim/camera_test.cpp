#include "sim/camera.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "sim/rasterizer.h"
#include "sim/render_scene.h"
#include "sim/robot_model.h"

#include "bullet_reference.h"

namespace asl::sim {
namespace {

// The optical frame (z forward, x right, y down) of a camera at `p` looking along world yaw
// `yaw` with pitch `pitch_rad` downwards.
Eigen::Isometry3d CameraPose(const Eigen::Vector3d& p, double yaw, double pitch_rad = 0.0) {
  const Eigen::Vector3d forward(std::cos(pitch_rad) * std::cos(yaw),
                                std::cos(pitch_rad) * std::sin(yaw), -std::sin(pitch_rad));
  return ViewerCamera::LookAt(p, p + forward);
}

// The camera_rgb_optical_frame of a robot: 0.3 m up, looking along the robot's x.
Eigen::Isometry3d OpticalMount() { return CameraPose({0.0, 0.0, 0.3}, 0.0); }

// A wall across +x at distance `distance_m` (its near face), wide and tall.
Wall WallAhead(double distance_m, double thickness_m = 0.2) {
  const double x = distance_m + 0.5 * thickness_m;
  return Wall{.start_m = {x, -5.0}, .end_m = {x, 5.0}, .thickness_m = thickness_m, .height_m = 2.5};
}

WorldSpec EmptyWorld() {
  WorldSpec world;
  world.name = "test";
  world.bounds = {{-6.0, -6.0}, {6.0, 6.0}};
  return world;
}

// A room with a rotated box, a cylinder and walls: the scene compared with Bullet's rays.
WorldSpec ClutteredRoom() {
  WorldSpec world = EmptyWorld();
  world.walls = {{.start_m = {-4, -4}, .end_m = {4, -4}, .thickness_m = 0.15, .height_m = 2.0},
                 {.start_m = {4, -4}, .end_m = {4, 4}, .thickness_m = 0.15, .height_m = 2.0},
                 {.start_m = {4, 4}, .end_m = {-4, 4}, .thickness_m = 0.15, .height_m = 2.0},
                 {.start_m = {-4, 4}, .end_m = {-4, -4}, .thickness_m = 0.15, .height_m = 2.0}};
  Obstacle cabinet{.kind = ObstacleKind::kCabinet,
                   .shape = {.type = ShapeType::kBox, .box_size_m = {0.8, 0.45, 1.2}},
                   .pose = {1.5, 0.6, 0.4},
                   .color = DefaultColor(ObstacleKind::kCabinet)};
  Obstacle bin{.kind = ObstacleKind::kBin,
               .shape = {.type = ShapeType::kCylinder, .radius_m = 0.25, .height_m = 0.6},
               .pose = {2.0, -0.8, 0.0},
               .color = DefaultColor(ObstacleKind::kBin)};
  Obstacle box{.kind = ObstacleKind::kBox,
               .shape = {.type = ShapeType::kBox, .box_size_m = {0.6, 0.6, 0.6}},
               .pose = {-1.5, -2.0, 0.7},
               .color = DefaultColor(ObstacleKind::kBox)};
  Obstacle column{.kind = ObstacleKind::kColumn,
                  .shape = {.type = ShapeType::kCylinder, .radius_m = 0.2, .height_m = 2.0},
                  .pose = {-2.0, 1.5, 0.0},
                  .color = DefaultColor(ObstacleKind::kColumn)};
  world.obstacles = {cabinet, bin, box, column};
  return world;
}

int CountPixels(const RgbdImage& image, auto predicate) {
  int count = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) count += predicate(image.Rgb(u, v)) ? 1 : 0;
  }
  return count;
}

bool IsYellow(const uint8_t* rgb) {
  return rgb[0] > 60 && rgb[1] > 45 && rgb[2] < 0.35 * rgb[1] && rgb[0] >= rgb[1];
}

TEST(KinectCamera, WallTwoMetresAheadReadsTwoMetresInTheCentre) {
  WorldSpec world = EmptyWorld();
  world.walls = {WallAhead(2.0)};
  RenderScene scene(world);
  for (const auto& [w, h] : {std::pair{80, 60}, std::pair{320, 240}, std::pair{640, 480}}) {
    KinectCamera camera(OpticalMount(), KinectOptions{.width = w, .height = h});
    const RgbdImage& image = camera.Capture(scene, Eigen::Isometry3d::Identity());
    ASSERT_EQ(image.width, w);
    ASSERT_EQ(image.depth_m.size(), static_cast<size_t>(w * h));
    EXPECT_NEAR(image.Depth(w / 2, h / 2), 2.0, 0.01) << w << "x" << h;
    EXPECT_NEAR(image.Depth(w / 2 - 1, h / 2 - 1), 2.0, 0.01) << w << "x" << h;
    // a fronto-parallel wall has the same z-depth in every pixel that sees it
    EXPECT_NEAR(image.Depth(2, h / 2), 2.0, 0.01);
  }
}

TEST(KinectCamera, IntrinsicsFollowTheFieldOfView) {
  KinectCamera camera(OpticalMount(), KinectOptions{.width = 640, .height = 480});
  const CameraIntrinsics& k = camera.intrinsics();
  EXPECT_NEAR(2.0 * std::atan(0.5 * k.width / k.fx) * 180.0 / M_PI, 57.0, 1e-9);
  EXPECT_NEAR(2.0 * std::atan(0.5 * k.height / k.fy) * 180.0 / M_PI, 43.0, 1e-9);
}

TEST(KinectCamera, OutOfRangeDepthIsInvalid) {
  WorldSpec world = EmptyWorld();
  world.walls = {WallAhead(4.5)};
  RenderScene far_scene(world);
  KinectCamera camera(OpticalMount(), KinectOptions{});
  const RgbdImage& far = camera.Capture(far_scene, Eigen::Isometry3d::Identity());
  EXPECT_EQ(far.Depth(40, 20), 0.0f);  // the wall at 4.5 m is beyond 4 m
  // the floor in the lower rows is within range
  EXPECT_GT(far.Depth(40, 59), 0.4f);

  world.walls = {WallAhead(0.3)};
  RenderScene near_scene(world);
  KinectCamera nan_camera(OpticalMount(), KinectOptions{.invalid_depth_m = NAN});
  const RgbdImage& near = nan_camera.Capture(near_scene, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(std::isnan(near.Depth(40, 30)));  // 0.3 m is nearer than 0.4 m
}

TEST(KinectCamera, DepthMatchesBulletRaysOnAScene) {
  const WorldSpec world = ClutteredRoom();
  RenderScene scene(world);
  testing::BulletReference bullet(world);
  KinectCamera camera(Eigen::Isometry3d::Identity(),
                      KinectOptions{.width = 160, .height = 120, .max_depth_m = 12.0});
  const CameraIntrinsics& k = camera.intrinsics();
  // poses that see walls, corners, boxes edge-on, the cylinders and the floor
  const std::vector<Eigen::Isometry3d> poses = {
      CameraPose({-0.5, 0.0, 0.3}, 0.2), CameraPose({0.0, -2.5, 0.5}, 1.2, 0.3),
      CameraPose({3.0, 3.0, 1.0}, -2.4, 0.4), CameraPose({-3.0, -1.0, 0.3}, -0.3),
      CameraPose({1.0, -2.0, 0.4}, 0.9, 0.1)};
  int compared = 0;
  int within = 0;
  for (const Eigen::Isometry3d& X_WC : poses) {
    const RgbdImage& image = camera.Capture(scene, X_WC);
    for (int v = 0; v < k.height; v += 2) {
      for (int u = 0; u < k.width; u += 2) {
        const Eigen::Vector3d ray_C((u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0);
        const Eigen::Vector3d from = X_WC.translation();
        const Eigen::Vector3d to = X_WC * (20.0 * ray_C);
        const double distance = bullet.Ray(from, to);
        const double expected_z = distance / ray_C.norm();  // z of the hit, optical frame
        const float got = image.Depth(u, v);
        const bool expected_valid = expected_z >= 0.4 && expected_z <= 12.0;
        ++compared;
        if (!expected_valid) {
          within += got == 0.0f ? 1 : 0;
        } else {
          within += std::abs(got - expected_z) <= 0.02 ? 1 : 0;
        }
      }
    }
  }
  ::testing::Test::RecordProperty("within_2cm_fraction", std::to_string(double(within) / compared));
  EXPECT_GT(compared, 20000);
  EXPECT_GE(static_cast<double>(within) / compared, 0.995) << within << " of " << compared;
}

TEST(KinectCamera, YellowCabinetAppearsWhereExpected) {
  WorldSpec world = EmptyWorld();
  // a cabinet 0.8 m wide, 1.2 m tall, its front face 1.5 m ahead of the camera
  world.obstacles = {Obstacle{.kind = ObstacleKind::kCabinet,
                              .shape = {.type = ShapeType::kBox, .box_size_m = {0.45, 0.8, 1.2}},
                              .pose = {1.5 + 0.225, 0.0, 0.0},
                              .color = DefaultColor(ObstacleKind::kCabinet)}};
  RenderScene scene(world);
  KinectCamera camera(OpticalMount(), KinectOptions{.width = 320, .height = 240});
  const RgbdImage& image = camera.Capture(scene, Eigen::Isometry3d::Identity());
  const CameraIntrinsics& k = camera.intrinsics();
  // the front face spans y in [-0.4, 0.4] and z in [0, 1.2] at 1.5 m: columns cx -/+ fx*0.4/1.5,
  // rows from the top of the image down to cy + fy * 0.3 / 1.5 (the camera is 0.3 m up)
  const double half_width_px = k.fx * 0.4 / 1.5;
  const double bottom_px = k.cy + k.fy * 0.3 / 1.5;
  int inside = 0;
  int inside_yellow = 0;
  int outside_yellow = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double du = std::abs(u + 0.5 - k.cx);
      const bool well_inside = du < half_width_px - 2 && v + 0.5 < bottom_px - 2;
      const bool well_outside = du > half_width_px + 2 || v + 0.5 > bottom_px + 2;
      const bool yellow = IsYellow(image.Rgb(u, v));
      if (well_inside) {
        ++inside;
        inside_yellow += yellow;
      }
      if (well_outside) outside_yellow += yellow;
    }
  }
  EXPECT_GT(inside, 10000);
  EXPECT_EQ(inside_yellow, inside);
  EXPECT_EQ(outside_yellow, 0);
  EXPECT_NEAR(image.Depth(static_cast<int>(k.cx), static_cast<int>(k.cy)), 1.5, 0.01);
}

TEST(KinectCamera, ImageChangesWhenAMovingObstacleMoves) {
  WorldSpec world = EmptyWorld();
  world.walls = {WallAhead(3.0)};
  world.obstacles = {
      Obstacle{.kind = ObstacleKind::kColumn,
               .shape = {.type = ShapeType::kCylinder, .radius_m = 0.2, .height_m = 2.0},
               .color = DefaultColor(ObstacleKind::kColumn),
               .motion = Motion{.mode = PathMode::kBackAndForth,
                                .waypoints_m = {{1.5, -1.5}, {1.5, 1.5}},
                                .speed_mps = 0.5}}};
  RenderScene scene(world);
  KinectCamera camera(OpticalMount(), KinectOptions{});
  const double period = MotionPeriod(*world.obstacles[0].motion);
  // at t = period / 4 the column is in the middle of its path, straight ahead
  scene.SetObstacleTime(0.25 * period);
  const RgbdImage ahead = camera.Capture(scene, Eigen::Isometry3d::Identity());
  EXPECT_NEAR(ahead.Depth(40, 30), 1.5 - 0.2, 0.01);
  // at t = 0 it is at (1.5, -1.5): out of view (57 degrees span +-0.81 m at 1.5 m)
  scene.SetObstacleTime(0.0);
  const RgbdImage aside = camera.Capture(scene, Eigen::Isometry3d::Identity());
  EXPECT_NEAR(aside.Depth(40, 30), 3.0, 0.01);
  int changed = 0;
  for (size_t i = 0; i < ahead.depth_m.size(); ++i) changed += ahead.depth_m[i] != aside.depth_m[i];
  EXPECT_GT(changed, 200);
  EXPECT_NE(ahead.rgb, aside.rgb);
  // the same time gives the same image
  scene.SetObstacleTime(0.25 * period);
  EXPECT_EQ(camera.Capture(scene, Eigen::Isometry3d::Identity()).rgb, ahead.rgb);
}

// A robot whose body is a big box around the camera and a plate right in front of the lens.
RobotModel BoxyRobot() {
  RobotModel robot;
  robot.name = "boxy";
  robot.root_link = "base_footprint";
  RobotLink base{.name = "base_footprint"};
  LinkGeometry body{
      .type = LinkGeometry::Type::kBox, .box_size_m = {0.4, 0.4, 0.2}, .color = {1.0f, 0.0f, 1.0f}};
  body.X_LG.translation() = Eigen::Vector3d(0.0, 0.0, 0.1);
  LinkGeometry plate{.type = LinkGeometry::Type::kCylinder,
                     .radius_m = 0.15,
                     .length_m = 0.01,
                     .color = {1.0f, 0.0f, 1.0f}};
  plate.X_LG.translation() = Eigen::Vector3d(0.2, 0.0, 0.3);
  base.visuals = {body, plate};
  RobotLink camera{.name = "camera_rgb_optical_frame"};
  RobotJoint joint{.name = "camera_joint",
                   .parent_link = "base_footprint",
                   .child_link = "camera_rgb_optical_frame"};
  joint.X_PC = OpticalMount();
  joint.X_PC.translation() = Eigen::Vector3d(0.05, 0.0, 0.32);
  robot.links = {base, camera};
  robot.joints = {joint};
  return robot;
}

TEST(KinectCamera, RobotNeverSeesItsOwnBody) {
  WorldSpec world = EmptyWorld();
  world.walls = {WallAhead(2.0)};
  const RobotModel robot = BoxyRobot();
  RenderScene with_robot(world, robot);
  RenderScene without_robot(world);
  ASSERT_TRUE(with_robot.has_robot());
  ASSERT_GT(with_robot.TriangleCount(RenderObjectKind::kRobot), 0u);
  KinectCamera camera(robot, KinectOptions{.width = 160, .height = 120});
  EXPECT_NEAR(camera.X_BC().translation().z(), 0.32, 1e-12);
  const auto is_magenta = [](const uint8_t* rgb) {
    return rgb[0] > 80 && rgb[1] < 10 && rgb[2] > 80;
  };
  for (const Pose2& pose : {Pose2{0, 0, 0}, Pose2{0.5, 1.0, 0.4}, Pose2{-1.0, -0.5, -0.6}}) {
    const Eigen::Isometry3d X_WB = ToIsometry(pose);
    with_robot.SetRobotPose(X_WB);
    const RgbdImage seen = camera.Capture(with_robot, X_WB);
    EXPECT_EQ(CountPixels(seen, is_magenta), 0);
    EXPECT_EQ(seen.rgb, camera.Capture(without_robot, X_WB).rgb);
  }
  // the viewer does draw it
  ViewerCamera viewer(ViewerOptions{.width = 160, .height = 120});
  with_robot.SetRobotPose(Eigen::Isometry3d::Identity());
  const RgbdImage& view =
      viewer.Render(with_robot, ViewerCamera::LookAt({-1.5, -1.0, 1.2}, {0, 0, 0.1}));
  EXPECT_GT(CountPixels(view, is_magenta), 100);
}

TEST(KinectCamera, NoiseIsSeededAndHasTheConfiguredSigma) {
  WorldSpec world = EmptyWorld();
  world.walls = {WallAhead(2.0)};
  RenderScene scene(world);
  const KinectOptions options{.width = 160,
                              .height = 120,
                              .depth_noise_stddev_m = 0.01,
                              .color_noise_stddev = 3.0,
                              .seed = 7};
  KinectCamera a(OpticalMount(), options);
  KinectCamera b(OpticalMount(), options);
  const RgbdImage first = a.Capture(scene, Eigen::Isometry3d::Identity());
  const RgbdImage& same = b.Capture(scene, Eigen::Isometry3d::Identity());
  EXPECT_EQ(first.depth_m, same.depth_m);
  EXPECT_EQ(first.rgb, same.rgb);
  EXPECT_NE(first.depth_m, a.Capture(scene, Eigen::Isometry3d::Identity()).depth_m);
  // rows above the horizon see only the wall: residuals against 2 m
  double sum = 0.0;
  double sum2 = 0.0;
  int n = 0;
  for (int v = 0; v < 50; ++v) {
    for (int u = 0; u < 160; ++u) {
      const double r = first.Depth(u, v) - 2.0;
      sum += r;
      sum2 += r * r;
      ++n;
    }
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.01, 0.001);
}

TEST(Rasterizer, NearPlaneClipsTheFloorAndBackFacesAreCulled) {
  WorldSpec world = EmptyWorld();
  world.walls = {WallAhead(2.0)};
  RenderScene scene(world);
  Rasterizer rasterizer(CameraIntrinsics::FromFieldOfView(160, 120, 57.0, 43.0));
  RgbdImage image;
  // looking down at the floor from 0.3 m: every floor pixel's depth follows the plane
  const Eigen::Isometry3d X_WC = CameraPose({0.0, 0.0, 0.3}, 0.0, 0.5);
  rasterizer.Render(scene, X_WC, {}, image);
  EXPECT_GT(rasterizer.stats().triangles_clipped, 0);
  const CameraIntrinsics& k = rasterizer.intrinsics();
  int checked = 0;
  for (int v = 60; v < 120; v += 3) {
    for (int u = 0; u < 160; u += 3) {
      const Eigen::Vector3d ray_W =
          X_WC.linear() * Eigen::Vector3d((u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0);
      const double t = 0.3 / -ray_W.z();  // where the ray meets z = 0; t is also the z-depth
      if ((X_WC.translation() + t * ray_W).x() > 1.9) continue;  // the wall is in front
      EXPECT_NEAR(image.Depth(u, v), t, 1e-3 * t) << u << "," << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);

  // inside a box: its faces all point away, so the camera sees through them
  world.walls.clear();
  world.obstacles = {Obstacle{.shape = {.type = ShapeType::kBox, .box_size_m = {1, 1, 1}},
                              .pose = {0, 0, 0},
                              .color = {1, 0, 0}}};
  RenderScene box_scene(world);
  rasterizer.Render(box_scene, CameraPose({0.0, 0.0, 0.5}, 0.3), {.draw_floor = false}, image);
  for (float depth : image.depth_m) ASSERT_TRUE(std::isinf(depth));
}

TEST(Rasterizer, CullsObjectsOutsideTheFrustum) {
  WorldSpec world = EmptyWorld();
  world.walls = {WallAhead(2.0)};
  world.obstacles = {Obstacle{.shape = {.type = ShapeType::kBox, .box_size_m = {0.5, 0.5, 0.5}},
                              .pose = {-2.0, 0.0, 0.0}}};  // behind the camera
  RenderScene scene(world);
  Rasterizer rasterizer(CameraIntrinsics::FromFieldOfView(80, 60, 57.0, 43.0));
  RgbdImage image;
  rasterizer.Render(scene, OpticalMount(), {.draw_floor = false}, image);
  EXPECT_EQ(rasterizer.stats().objects_culled, 1);
  EXPECT_EQ(rasterizer.stats().objects_drawn, 1);
}

TEST(Rasterizer, SharedEdgesLeaveNoCracks) {
  // a wall seen at many small yaws: every pixel above the floor must be covered
  WorldSpec world = EmptyWorld();
  world.walls = {WallAhead(2.0)};
  RenderScene scene(world);
  Rasterizer rasterizer(CameraIntrinsics::FromFieldOfView(320, 240, 57.0, 43.0));
  RgbdImage image;
  for (int i = 0; i < 20; ++i) {
    rasterizer.Render(scene, CameraPose({0.0, 0.1 * i - 1.0, 0.3}, 0.02 * i - 0.2, 0.01 * i), {},
                      image);
    for (float depth : image.depth_m) ASSERT_TRUE(std::isfinite(depth));
  }
}

TEST(KinectCamera, RejectsBadOptions) {
  EXPECT_THAT([] { KinectCamera(Eigen::Isometry3d::Identity(), KinectOptions{.width = 0}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("width")));
  EXPECT_THAT(
      [] {
        KinectCamera(Eigen::Isometry3d::Identity(),
                     KinectOptions{.min_depth_m = 5.0, .max_depth_m = 4.0});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("min_depth_m")));
  RobotModel robot = BoxyRobot();
  EXPECT_THAT([&] { KinectCamera(robot, {}, RobotFrameNames{.camera_link = "nope"}); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("nope")));
}

}  // namespace
}  // namespace asl::sim

namespace asl::sim {
namespace {

TEST(KinectCamera, TurtlebotCameraSitsAtItsOpticalFrameAndNeverSeesTheRobot) {
  const RobotModel robot = LoadRobotModel(DefaultTurtlebotUrdf());
  KinectCamera camera(robot, KinectOptions{.width = 320, .height = 240});
  // base_link 0.0102 m up, camera_rgb_frame at (-0.087, -0.0125, 0.287) from it
  EXPECT_TRUE(camera.X_BC().translation().isApprox(Eigen::Vector3d(-0.087, -0.0125, 0.2972), 1e-9));
  EXPECT_TRUE(camera.X_BC().linear().col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-9));   // z fwd
  EXPECT_TRUE(camera.X_BC().linear().col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-9));  // x right
  EXPECT_TRUE(camera.X_BC().linear().col(1).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));  // y down

  WorldSpec world = EmptyWorld();
  world.walls = {WallAhead(2.0)};
  RenderScene with_robot(world, robot);
  RenderScene without_robot(world);
  Rasterizer rasterizer(camera.intrinsics());
  for (const Pose2& pose : {Pose2{0, 0, 0}, Pose2{0.3, -0.2, 0.3}}) {
    const Eigen::Isometry3d X_WB = ToIsometry(pose);
    with_robot.SetRobotPose(X_WB);
    const RgbdImage seen = camera.Capture(with_robot, X_WB);
    EXPECT_EQ(seen.rgb, camera.Capture(without_robot, X_WB).rgb);
    // drawn from the same optical frame, the robot's own parts (plate, lidar) would show
    RgbdImage drawn;
    rasterizer.Render(with_robot, X_WB * camera.X_BC(), {.draw_robot = true}, drawn);
    RgbdImage bare;
    rasterizer.Render(with_robot, X_WB * camera.X_BC(), {.draw_robot = false}, bare);
    int differ = 0;
    for (size_t i = 0; i < drawn.depth_m.size(); ++i) differ += drawn.depth_m[i] != bare.depth_m[i];
    EXPECT_GT(differ, 100);
  }
}

}  // namespace
}  // namespace asl::sim

namespace asl::sim {
namespace {

TEST(RenderScene, MeshObstacleLooksLikeTheBoxItDescribes) {
  const auto dir = std::filesystem::temp_directory_path() / "asl_camera_test";
  std::filesystem::create_directories(dir);
  // a unit cube from z = 0 to 1, centred on its origin in x and y, faces counter-clockwise
  std::ofstream(dir / "cube.obj") << "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
                                     "v -0.5 -0.5 1\nv 0.5 -0.5 1\nv 0.5 0.5 1\nv -0.5 0.5 1\n"
                                     "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\n"
                                     "f 4 1 5 8\n";
  WorldSpec mesh_world = EmptyWorld();
  mesh_world.source_dir = dir;
  mesh_world.obstacles = {Obstacle{
      .shape = {.type = ShapeType::kMesh, .mesh_path = "cube.obj", .mesh_scale = {0.6, 0.8, 1.2}},
      .pose = {1.8, 0.2, 0.5},
      .color = {0.9f, 0.2f, 0.2f}}};
  WorldSpec box_world = mesh_world;
  box_world.obstacles[0].shape = {.type = ShapeType::kBox, .box_size_m = {0.6, 0.8, 1.2}};
  RenderScene mesh_scene(mesh_world);
  RenderScene box_scene(box_world);
  EXPECT_EQ(mesh_scene.TriangleCount(RenderObjectKind::kObstacle), 12u);
  KinectCamera camera(OpticalMount(), KinectOptions{.width = 160, .height = 120});
  const RgbdImage mesh_image = camera.Capture(mesh_scene, Eigen::Isometry3d::Identity());
  const RgbdImage& box_image = camera.Capture(box_scene, Eigen::Isometry3d::Identity());
  int box_pixels = 0;
  for (size_t i = 0; i < box_image.depth_m.size(); ++i) {
    EXPECT_NEAR(mesh_image.depth_m[i], box_image.depth_m[i], 1e-4) << i;
    box_pixels += box_image.rgb[3 * i] > 2 * box_image.rgb[3 * i + 1];  // red
  }
  EXPECT_GT(box_pixels, 1000);
  EXPECT_EQ(mesh_image.rgb, box_image.rgb);
}

TEST(ViewerCamera, LookAtPointsTheOpticalAxisAtTheTarget) {
  const Eigen::Isometry3d X_WC = ViewerCamera::LookAt({1.0, 2.0, 3.0}, {4.0, 6.0, 3.0});
  EXPECT_TRUE(X_WC.linear().col(2).isApprox(Eigen::Vector3d(0.6, 0.8, 0.0), 1e-12));  // forward
  EXPECT_NEAR(X_WC.linear().col(1).z(), -1.0, 1e-12);  // level: image down is world down
  EXPECT_TRUE(X_WC.linear().col(0).isApprox(Eigen::Vector3d(0.8, -0.6, 0.0), 1e-12));  // right
  EXPECT_NEAR(X_WC.linear().determinant(), 1.0, 1e-12);
  const Eigen::Isometry3d down = ViewerCamera::LookAt({0, 0, 2}, {1, 0, 0});
  EXPECT_LT(down.linear().col(1).z(), 0.0);  // image down points down in the world

  const OrbitView orbit{
      .target_m = {1, 1, 0}, .azimuth_rad = 0.0, .elevation_rad = 0.0, .distance_m = 5.0};
  EXPECT_TRUE(ViewerCamera::OrbitPose(orbit).translation().isApprox(Eigen::Vector3d(6, 1, 0)));
  const Eigen::Isometry3d follow = ViewerCamera::FollowPose({}, Pose2{1.0, 0.0, M_PI / 2});
  EXPECT_NEAR(follow.translation().x(), 1.0, 1e-12);
  EXPECT_LT(follow.translation().y(), 0.0);  // behind a robot heading +y
  EXPECT_GT(follow.linear().col(2).y(), 0.0);
}

}  // namespace
}  // namespace asl::sim
