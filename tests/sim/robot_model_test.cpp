#include "sim/robot_model.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "common/error.h"
#include "sim/mesh.h"

namespace asl::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const RobotModel& Turtlebot() {
  static const RobotModel model = LoadRobotModel(DefaultTurtlebotUrdf());
  return model;
}

// A scratch folder for bad URDFs, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir()
      : path_(std::filesystem::temp_directory_path() /
              ("asl_robot_model_test_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::filesystem::path Write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name) << text;
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

// A two-wheeled robot in a few lines; `extra` goes inside <robot>.
std::string MiniUrdf(const std::string& left_joint_name, const std::string& extra = "") {
  const std::string wheel_link = R"(
    <inertial><mass value="0.1"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision>)";
  return R"(<?xml version="1.0"?>
<robot name="mini">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.4 0.2 0.1"/></geometry></collision>
  </link>
  <link name="left">)" +
         wheel_link + R"(</link>
  <link name="right">)" +
         wheel_link + R"(</link>
  <link name="camera_rgb_optical_frame"/>
  <link name="laser_link"/>
  <joint name=")" +
         left_joint_name + R"(" type="continuous">
    <parent link="base"/><child link="left"/>
    <origin xyz="0 0.15 0.05" rpy="-1.5707963 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="wheel_right_joint" type="continuous">
    <parent link="base"/><child link="right"/>
    <origin xyz="0 -0.15 0.05" rpy="-1.5707963 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="cam" type="fixed"><parent link="base"/><child link="camera_rgb_optical_frame"/></joint>
  <joint name="laser" type="fixed"><parent link="base"/><child link="laser_link"/></joint>
)" + extra +
         "</robot>\n";
}

TEST(RobotModelTest, ShippedTurtlebotHasItsPublishedDimensions) {
  const RobotModel& robot = Turtlebot();
  EXPECT_EQ(robot.name, "turtlebot2");
  EXPECT_EQ(robot.root_link, "base_footprint");
  EXPECT_NEAR(robot.wheel_radius_m, 0.035, 1e-12);
  EXPECT_NEAR(robot.wheel_separation_m, 0.230, 1e-12);
  // base 2.4 + wheels 0.2 + casters 0.02 + plates 0.9 + poles 0.12 + Kinect 0.564 + lidar 0.17
  EXPECT_NEAR(robot.TotalMass(), 4.374, 1e-9);
  EXPECT_NEAR(robot.links[robot.FindLink("base_link")].mass_kg, 2.4, 1e-12);

  EXPECT_TRUE(robot.LinkPoseInRoot("base_link")
                  .isApprox(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.0102)), 1e-12));
  const Eigen::Vector3d wheel = robot.LinkPoseInRoot("wheel_left_link").translation();
  EXPECT_TRUE(wheel.isApprox(Eigen::Vector3d(0, 0.115, 0.0352), 1e-9));
  // The wheel's centre is one radius above the ground (within 0.2 mm).
  EXPECT_NEAR(wheel.z(), robot.wheel_radius_m, 2e-4);
  for (const auto& [link, z] :
       {std::pair{"plate_bottom_link", 0.1306}, std::pair{"plate_middle_link", 0.1874},
        std::pair{"plate_top_link", 0.3966}}) {
    EXPECT_NEAR(robot.LinkPoseInRoot(link).translation().z(), 0.0102 + z, 1e-12) << link;
  }
  EXPECT_TRUE(robot.LinkPoseInRoot("caster_front_link")
                  .translation()
                  .isApprox(Eigen::Vector3d(0.115, 0, 0.0172), 1e-9));
  EXPECT_TRUE(robot.LinkPoseInRoot("caster_back_link")
                  .translation()
                  .isApprox(Eigen::Vector3d(-0.135, 0, 0.0192), 1e-9));
  // The lidar scans above the top plate.
  EXPECT_GT(robot.LinkPoseInRoot("laser_link").translation().z(), 0.0102 + 0.3966);
  // The Kinect's box (its corners at x = -0.1545, y = +-0.138) is the widest collision part.
  EXPECT_NEAR(robot.footprint_radius_m, std::hypot(0.1545, 0.138), 1e-3);
}

TEST(RobotModelTest, KinectOpticalFrameLooksForwardWithYDown) {
  const RobotModel& robot = Turtlebot();
  const Eigen::Isometry3d X_RC = robot.LinkPoseInRoot("camera_rgb_optical_frame");
  EXPECT_TRUE(X_RC.translation().isApprox(Eigen::Vector3d(-0.087, -0.0125, 0.287 + 0.0102), 1e-9));
  const Eigen::Matrix3d& R = X_RC.linear();
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-9));   // z: forward
  EXPECT_TRUE(R.col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-9));  // x: right
  EXPECT_TRUE(R.col(1).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));  // y: down
  EXPECT_GE(robot.FindLink("camera_depth_optical_frame"), 0);
  EXPECT_GE(robot.FindLink("camera_link"), 0);
}

TEST(RobotModelTest, VisualMeshesLoadWithFewHundredTrianglesAndMaterialColours) {
  const RobotModel& robot = Turtlebot();
  int meshes = 0;
  for (const RobotLink& link : robot.links) {
    for (const LinkGeometry& visual : link.visuals) {
      ASSERT_EQ(visual.type, LinkGeometry::Type::kMesh) << link.name;
      const TriangleMesh mesh = LoadMesh(visual.mesh_path, visual.mesh_scale);
      EXPECT_GE(mesh.triangles.size(), 40u) << visual.mesh_path;
      EXPECT_LE(mesh.triangles.size(), 1000u) << visual.mesh_path;
      ++meshes;
    }
  }
  EXPECT_EQ(meshes, 22);  // base, 2 wheels, 2 casters, 3 plates, 12 poles, Kinect, lidar
  const RobotLink& wheel = robot.links[robot.FindLink("wheel_left_link")];
  EXPECT_FLOAT_EQ(wheel.visuals.front().color.r, 0.05f);
  // The Kobuki body mesh fits its collision cylinder (r 0.178, 0.015-0.124 m above ground).
  const RobotLink& base = robot.links[robot.FindLink("base_link")];
  const TriangleMesh body = LoadMesh(base.visuals.front().mesh_path);
  for (const Eigen::Vector3f& v : body.vertices) {
    EXPECT_LE(std::hypot(v.x(), v.y()), 0.178f + 1e-5f);
    EXPECT_GE(v.z() + 0.0102f, 0.015f - 1e-5f);
    EXPECT_LE(v.z() + 0.0102f, 0.124f + 0.004f + 1e-5f);  // the control panel stands 4 mm proud
  }
}

TEST(RobotModelTest, InertiaComesFromTheUrdf) {
  const RobotModel& robot = Turtlebot();
  const RobotLink& wheel = robot.links[robot.FindLink("wheel_right_link")];
  EXPECT_NEAR(wheel.mass_kg, 0.1, 1e-12);
  EXPECT_NEAR(wheel.inertia_kgm2(2, 2), 6.125e-05, 1e-12);
  const RobotLink& base = robot.links[robot.FindLink("base_link")];
  EXPECT_TRUE(base.X_LI.translation().isApprox(Eigen::Vector3d(0.046, 0, 0.0593), 1e-12));
}

TEST(RobotModelTest, MissingFileNamesThePath) {
  EXPECT_THAT([] { LoadRobotModel("/nonexistent/robot.urdf"); },
              ThrowsMessage<InputError>(HasSubstr("/nonexistent/robot.urdf")));
}

TEST(RobotModelTest, MalformedUrdfNamesTheFile) {
  const ScratchDir dir;
  const auto path = dir.Write("broken.urdf", "<robot name=\"x\"><link name=\"a\"></robot>");
  EXPECT_THAT([&] { LoadRobotModel(path); },
              ThrowsMessage<InputError>(HasSubstr("broken.urdf: not a valid URDF")));
}

TEST(RobotModelTest, MissingWheelJointNamesTheJointAndTheFix) {
  const ScratchDir dir;
  const auto path = dir.Write("nowheel.urdf", MiniUrdf("some_other_joint"));
  EXPECT_THAT([&] { LoadRobotModel(path); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("nowheel.urdf"),
                                              HasSubstr("no joint named 'wheel_left_joint'"),
                                              HasSubstr("RobotFrameNames"))));
}

TEST(RobotModelTest, MissingMeshNamesTheLinkAndTheFile) {
  const ScratchDir dir;
  const auto path = dir.Write("nomesh.urdf", MiniUrdf("wheel_left_joint", R"(<link name="extra">
    <visual><geometry><mesh filename="package://mini/meshes/gone.obj"/></geometry></visual>
  </link>
  <joint name="extra_joint" type="fixed"><parent link="base"/><child link="extra"/></joint>
)"));
  EXPECT_THAT([&] { LoadRobotModel(path); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("nomesh.urdf"), HasSubstr("link 'extra'"),
                                              HasSubstr("meshes/gone.obj"))));
}

TEST(RobotModelTest, MiniRobotDriveGeometry) {
  const ScratchDir dir;
  const RobotModel robot = LoadRobotModel(dir.Write("mini.urdf", MiniUrdf("wheel_left_joint")));
  EXPECT_NEAR(robot.wheel_radius_m, 0.05, 1e-12);
  EXPECT_NEAR(robot.wheel_separation_m, 0.30, 1e-12);
  // The box's corners (0.2, 0.1) and the wheels' rims (0.15 + 0.01 wide, 0.05 round).
  EXPECT_NEAR(robot.footprint_radius_m, std::hypot(0.2, 0.1), 1e-3);
  EXPECT_EQ(robot.FindLink("nothing"), -1);
  EXPECT_THAT([&] { robot.LinkPoseInRoot("nothing"); },
              ThrowsMessage<InputError>(HasSubstr("no link named 'nothing'")));
}

}  // namespace
}  // namespace asl::sim
