<?xml version="1.0"?>
<!-- The seed paper's planar 2-link arm (runtime/systems/three_arm.toml: its three arms are this
     one, placed at their bases) as a spatial URDF: continuous joints about z (unlimited, as the
     planar joints), links along x, 1 m each; masses 10 and 8 kg at mid-link; izz the planar
     centroidal inertias 1.5 and 0.8 kg m^2. ixx and iyy play no part in the plane: chosen
     positive and obeying the triangle inequalities (a thin bar along x). The tip frame, massless,
     is at the end of link 2. With the base unrotated, joint1 is the planar theta_i1 (absolute,
     from the world x axis) and joint2 theta_i2 (relative to link 1).
     tests/test_spatial_planar_embedding.py compares the spatial derivation of three of these with
     the planar model. -->
<robot name="planar_2link_arm">
  <link name="base"/>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="100" velocity="10"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="1.5" iyz="0" izz="1.5"/>
    </inertial>
  </link>
  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="100" velocity="10"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.8" iyz="0" izz="0.8"/>
    </inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
