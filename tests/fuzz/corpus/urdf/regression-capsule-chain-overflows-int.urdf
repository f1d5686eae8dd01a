<?xml version="1.0"?>
<!-- Found by fuzz_urdf: the capsule's sphere count length / spacing overflowed int (undefined behaviour; UBSan float-cast-overflow). Now an InputError. -->
<robot name="one_arm">
  <link name="base"/>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <collision><geometry><cylinder radius="1e-300" length="1e300"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
