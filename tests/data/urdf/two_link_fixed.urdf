<?xml version="1.0"?>
<!-- Two movable joints with a fixed joint between them, inertial rpy on l1, a massless base and
     tool (no <inertial>), a prismatic axis of length 2. tests/test_spatial_urdf.py computes the
     merged body of j1 (l1 + l1b) by hand. -->
<robot name="two_link_fixed">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.25" effort="10" velocity="2"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="mid" type="fixed">
    <parent link="l1"/>
    <child link="l1b"/>
    <origin xyz="0.4 0 0" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="l1b">
    <inertial>
      <origin xyz="0 0.1 0"/>
      <mass value="1"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <joint name="j2" type="prismatic">
    <parent link="l1b"/>
    <child link="l2"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 2"/>
    <limit lower="0" upper="0.3" effort="50" velocity="0.5"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="l2"/>
    <child link="tool"/>
    <origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="tool"/>
</robot>
