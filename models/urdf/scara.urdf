<?xml version="1.0"?>
<!-- The SCARA of [SS] Section 5.1 from the bodies of docs/bring_your_own_robot.md (the same as
     models/mjcf/scara.xml, whose quill needs 1e-9 kg m^2 where this one is a point mass): two
     links turning about z, a quill of 1.16 kg sliding down (axis -z) at the tip of link 2, so
     z = z0 - q3 with z0 = 0.1492 m. The paper's friction (theta_5..theta_10). -->
<robot name="scara">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="1.6586"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.094 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.06" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.091228"/>
    </inertial>
  </link>
  <link name="quill">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.16"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="1.158" friction="6.571"/>
  </joint>
  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.45 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.325" friction="1.008"/>
  </joint>
  <joint name="joint3" type="prismatic">
    <parent link="link2"/>
    <child link="quill"/>
    <origin xyz="0.45 0 0.1492" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.6" effort="130" velocity="1"/>
    <dynamics damping="0.2" friction="0.7"/>
  </joint>
</robot>
