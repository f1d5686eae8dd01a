<?xml version="1.0"?>
<!-- Found by fuzz_urdf: joints that form a loop. urdfdom rejects the file but leaks its loop of
     shared_ptrs (tests/fuzz/lsan.supp); our loader must answer with an InputError. -->
<robot name="loop">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="ab" type="revolute">
    <parent link="a"/><child link="b"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="bc" type="revolute">
    <parent link="b"/><child link="c"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="cb" type="revolute">
    <parent link="c"/><child link="b"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
