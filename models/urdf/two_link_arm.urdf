<?xml version="1.0"?>
<!-- The 2-DOF direct-drive arm of [AI] (Reyes and Kelly, 1997), the bodies of TwoLinkArm::Bodies
     (the same as models/mjcf/two_link_arm.xml): vertical x-z plane, joints about -y, links hanging
     along -z at q = 0, so that x = l1 sin q1 + l2 sin(q1 + q2), z = -l1 cos q1 - l2 cos(q1 + q2).
     Friction of [AI] Section 5 (viscous as damping, the larger Coulomb level of joint 1). The tool
     (end-effector) frame is the fixed link "tool" at the tip of link 2. -->
<robot name="two_link_arm">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 -0.0909965" rpy="0 0 0"/>
      <mass value="23.902"/>
      <inertia ixx="1.265383" ixy="0" ixz="0" iyy="1.265383" iyz="0" izz="1.265383"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 -0.0479471" rpy="0 0 0"/>
      <mass value="3.880"/>
      <inertia ixx="0.0930802" ixy="0" ixz="0" iyy="0.0930802" iyz="0" izz="0.0930802"/>
    </inertial>
  </link>
  <link name="tool"/>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <dynamics damping="2.288" friction="8.049"/>
  </joint>
  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 -0.45" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <dynamics damping="0.175" friction="1.734"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link2"/>
    <child link="tool"/>
    <origin xyz="0 0 -0.45" rpy="0 0 0"/>
  </joint>
</robot>
