<?xml version="1.0"?>
<!--
  Turtlebot2 (Kobuki base, three plates on poles, Kinect v1, a 2D lidar on the top plate),
  written for Active SLAM Studio from the robot's published dimensions. The visual meshes in
  meshes/ are our own, made by scripts/make_turtlebot_meshes.py. Read by sim::LoadRobotModel
  (urdfdom); sim::Simulator builds Bullet bodies from the links, inertias and collisions.

  Frames (REP-103, x forward, y left, z up):
    base_footprint   on the ground under the wheel axle (the root)
    base_link        0.0102 m above base_footprint; the Kobuki body spans 0.015-0.124 m above
                     the ground (0.0048-0.1138 m in base_link)
    wheel_*_link     wheel centres at (0, +-0.115, 0.025) from base_link, axis +y
    caster_*_link    front (0.115, 0, 0.007) and back (-0.135, 0, 0.009), frictionless spheres
    plate_*_link     plates of radius 0.170 at 0.1306 / 0.1874 / 0.3966 m above base_link
    camera_rgb_frame Kinect RGB camera at (-0.087, -0.0125, 0.287) from base_link, with
                     camera_rgb_optical_frame (z forward, x right, y down), camera_depth_frame
                     and camera_depth_optical_frame as in the usual Turtlebot description
    laser_link       the lidar's scan centre, 0.033 m above the top plate, x forward

  Masses: the Kobuki base 2.4 kg, wheels 0.1 kg, casters 0.01 kg, plates 0.3 kg, poles 0.01 kg
  each, Kinect 0.564 kg, lidar 0.17 kg; inertias are those of the solid primitives. The base's
  centre of mass is 0.046 m ahead of the axle so that the whole robot's lies 1 cm ahead of it
  and a rigid model rests on both wheels and the front caster (the real Kobuki's sprung wheels
  keep all of them on the ground); the back caster floats 2 mm above the floor until the robot
  pitches back.
-->
<robot name="turtlebot2">
  <material name="kobuki_dark"><color rgba="0.16 0.16 0.17 1"/></material>
  <material name="wheel_black"><color rgba="0.05 0.05 0.05 1"/></material>
  <material name="caster_grey"><color rgba="0.55 0.55 0.55 1"/></material>
  <material name="plate_dark"><color rgba="0.22 0.22 0.22 1"/></material>
  <material name="pole_silver"><color rgba="0.78 0.78 0.8 1"/></material>
  <material name="kinect_black"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="lidar_blue"><color rgba="0.15 0.25 0.45 1"/></material>

  <link name="base_footprint"/>

  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.0102" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <inertial>
      <origin xyz="0.046 0 0.0593" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.02139" ixy="0" ixz="0" iyy="0.02139" iyz="0" izz="0.03802"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/base.obj"/></geometry>
      <material name="kobuki_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0593" rpy="0 0 0"/>
      <geometry><cylinder radius="0.178" length="0.109"/></geometry>
    </collision>
  </link>

  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.115 0.025" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="wheel_left_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.43e-05" ixy="0" ixz="0" iyy="3.43e-05" iyz="0" izz="6.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/wheel.obj"/></geometry>
      <material name="wheel_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.021"/></geometry>
    </collision>
  </link>

  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.115 0.025" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="wheel_right_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.43e-05" ixy="0" ixz="0" iyy="3.43e-05" iyz="0" izz="6.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/wheel.obj"/></geometry>
      <material name="wheel_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.021"/></geometry>
    </collision>
  </link>

  <joint name="caster_front_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_front_link"/>
    <origin xyz="0.115 0 0.007" rpy="0 0 0"/>
  </joint>

  <link name="caster_front_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.156e-06" ixy="0" ixz="0" iyy="1.156e-06" iyz="0" izz="1.156e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/caster.obj"/></geometry>
      <material name="caster_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.017"/></geometry>
    </collision>
  </link>

  <joint name="caster_back_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_back_link"/>
    <origin xyz="-0.135 0 0.009" rpy="0 0 0"/>
  </joint>

  <link name="caster_back_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.156e-06" ixy="0" ixz="0" iyy="1.156e-06" iyz="0" izz="1.156e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/caster.obj"/></geometry>
      <material name="caster_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.017"/></geometry>
    </collision>
  </link>

  <!-- Poles: four standoffs per storey at (+-0.06, +-0.13), clear of the Kinect. -->
  <joint name="pole_bottom_joint" type="fixed">
    <parent link="base_link"/>
    <child link="pole_bottom_link"/>
    <origin xyz="0 0 0.1138" rpy="0 0 0"/>
  </joint>
  <link name="pole_bottom_link">
    <inertial>
      <origin xyz="0 0 0.0069" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="6.770e-04" ixy="0" ixz="0" iyy="1.450e-04" iyz="0" izz="8.207e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.06 0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.0138"/></geometry>
      <material name="pole_silver"/>
    </visual>
    <visual>
      <origin xyz="0.06 -0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.0138"/></geometry>
      <material name="pole_silver"/>
    </visual>
    <visual>
      <origin xyz="-0.06 0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.0138"/></geometry>
      <material name="pole_silver"/>
    </visual>
    <visual>
      <origin xyz="-0.06 -0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.0138"/></geometry>
      <material name="pole_silver"/>
    </visual>
  </link>

  <joint name="plate_bottom_joint" type="fixed">
    <parent link="base_link"/>
    <child link="plate_bottom_link"/>
    <origin xyz="0 0 0.1306" rpy="0 0 0"/>
  </joint>

  <link name="plate_bottom_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.002168" ixy="0" ixz="0" iyy="0.002168" iyz="0" izz="0.004335"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/plate.obj"/></geometry>
      <material name="plate_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.170" length="0.006"/></geometry>
    </collision>
  </link>

  <joint name="pole_middle_joint" type="fixed">
    <parent link="base_link"/>
    <child link="pole_middle_link"/>
    <origin xyz="0 0 0.1336" rpy="0 0 0"/>
  </joint>
  <link name="pole_middle_link">
    <inertial>
      <origin xyz="0 0 0.0254" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="6.850e-04" ixy="0" ixz="0" iyy="1.530e-04" iyz="0" izz="8.207e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.06 0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.0508"/></geometry>
      <material name="pole_silver"/>
    </visual>
    <visual>
      <origin xyz="0.06 -0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.0508"/></geometry>
      <material name="pole_silver"/>
    </visual>
    <visual>
      <origin xyz="-0.06 0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.0508"/></geometry>
      <material name="pole_silver"/>
    </visual>
    <visual>
      <origin xyz="-0.06 -0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.0508"/></geometry>
      <material name="pole_silver"/>
    </visual>
  </link>

  <joint name="plate_middle_joint" type="fixed">
    <parent link="base_link"/>
    <child link="plate_middle_link"/>
    <origin xyz="0 0 0.1874" rpy="0 0 0"/>
  </joint>

  <link name="plate_middle_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.002168" ixy="0" ixz="0" iyy="0.002168" iyz="0" izz="0.004335"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/plate.obj"/></geometry>
      <material name="plate_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.170" length="0.006"/></geometry>
    </collision>
  </link>

  <joint name="pole_top_joint" type="fixed">
    <parent link="base_link"/>
    <child link="pole_top_link"/>
    <origin xyz="0 0 0.1904" rpy="0 0 0"/>
  </joint>
  <link name="pole_top_link">
    <inertial>
      <origin xyz="0 0 0.1016" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="8.140e-04" ixy="0" ixz="0" iyy="2.820e-04" iyz="0" izz="8.207e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.06 0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.2032"/></geometry>
      <material name="pole_silver"/>
    </visual>
    <visual>
      <origin xyz="0.06 -0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.2032"/></geometry>
      <material name="pole_silver"/>
    </visual>
    <visual>
      <origin xyz="-0.06 0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.2032"/></geometry>
      <material name="pole_silver"/>
    </visual>
    <visual>
      <origin xyz="-0.06 -0.13 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/pole.obj" scale="1 1 0.2032"/></geometry>
      <material name="pole_silver"/>
    </visual>
  </link>

  <joint name="plate_top_joint" type="fixed">
    <parent link="base_link"/>
    <child link="plate_top_link"/>
    <origin xyz="0 0 0.3966" rpy="0 0 0"/>
  </joint>

  <link name="plate_top_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.002168" ixy="0" ixz="0" iyy="0.002168" iyz="0" izz="0.004335"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/plate.obj"/></geometry>
      <material name="plate_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.170" length="0.006"/></geometry>
    </collision>
  </link>

  <!-- Kinect v1 -->
  <joint name="camera_rgb_joint" type="fixed">
    <parent link="base_link"/>
    <child link="camera_rgb_frame"/>
    <origin xyz="-0.087 -0.0125 0.287" rpy="0 0 0"/>
  </joint>

  <link name="camera_rgb_frame"/>

  <joint name="camera_rgb_optical_joint" type="fixed">
    <parent link="camera_rgb_frame"/>
    <child link="camera_rgb_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>

  <link name="camera_rgb_optical_frame"/>

  <joint name="camera_joint" type="fixed">
    <parent link="camera_rgb_frame"/>
    <child link="camera_link"/>
    <origin xyz="-0.031 0.0125 -0.016" rpy="0 0 0"/>
  </joint>

  <link name="camera_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.564"/>
      <inertia ixx="0.003824" ixy="0" ixz="0" iyy="0.0004941" iyz="0" izz="0.003831"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/kinect.obj"/></geometry>
      <material name="kinect_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.073 0.276 0.072"/></geometry>
    </collision>
  </link>

  <joint name="camera_depth_joint" type="fixed">
    <parent link="camera_rgb_frame"/>
    <child link="camera_depth_frame"/>
    <origin xyz="0 0.025 0" rpy="0 0 0"/>
  </joint>

  <link name="camera_depth_frame"/>

  <joint name="camera_depth_optical_joint" type="fixed">
    <parent link="camera_depth_frame"/>
    <child link="camera_depth_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>

  <link name="camera_depth_optical_frame"/>

  <!-- 2D lidar on the top plate -->
  <joint name="laser_joint" type="fixed">
    <parent link="plate_top_link"/>
    <child link="laser_link"/>
    <origin xyz="0 0 0.033" rpy="0 0 0"/>
  </joint>

  <link name="laser_link">
    <inertial>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <mass value="0.17"/>
      <inertia ixx="7.25e-05" ixy="0" ixz="0" iyy="7.25e-05" iyz="0" izz="1.041e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/lidar.obj"/></geometry>
      <material name="lidar_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.011" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.038"/></geometry>
    </collision>
  </link>
</robot>
