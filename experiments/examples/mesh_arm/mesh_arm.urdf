<?xml version="1.0"?>
<!-- A small planar arm whose collision geometry is meshes: the upper arm an STL (a relative path),
     the forearm a COLLADA file in millimetres (package://, resolved through the folder mesh_arm
     above this file), the hand an OBJ merged into the forearm by a fixed joint. The tests of
     tests/experiments/app/test_imported_scenes.cpp plan with it. -->
<robot name="mesh_arm">
  <link name="base_link">
    <collision>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.25 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.042" iyz="0" izz="0.042"/>
    </inertial>
    <collision>
      <geometry><mesh filename="meshes/upper_arm.stl"/></geometry>
    </collision>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.014" iyz="0" izz="0.014"/>
    </inertial>
    <collision>
      <geometry><mesh filename="package://mesh_arm/meshes/forearm.dae"/></geometry>
    </collision>
  </link>
  <link name="hand">
    <collision>
      <geometry><mesh filename="package://mesh_arm/meshes/hand.obj" scale="1 1 1"/></geometry>
    </collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.55 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="1"/>
  </joint>
  <joint name="wrist" type="fixed">
    <parent link="forearm"/>
    <child link="hand"/>
    <origin xyz="0.42 0 0"/>
  </joint>
</robot>
