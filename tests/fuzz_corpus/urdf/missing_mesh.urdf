<?xml version="1.0"?>
<robot name="mini">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.1"/><geometry><mesh filename="meshes/missing.obj"/></geometry></collision>
  </link>
  <link name="left">
    <inertial><mass value="0.1"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision></link>
  <link name="right">
    <inertial><mass value="0.1"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="camera_rgb_optical_frame"/>
  <link name="laser_link"/>
  <joint name="wheel_left_joint" type="continuous">
    <parent link="base"/><child link="left"/>
    <origin xyz="0 0.15 0.05" rpy="-1.5707963 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="wheel_right_joint" type="continuous">
    <parent link="base"/><child link="right"/>
    <origin xyz="0 -0.15 0.05" rpy="-1.5707963 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="cam" type="fixed"><parent link="base"/><child link="camera_rgb_optical_frame"/></joint>
  <joint name="laser" type="fixed"><parent link="base"/><child link="laser_link"/></joint>
</robot>
