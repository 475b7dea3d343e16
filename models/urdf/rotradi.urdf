<?xml version="1.0"?>
<!-- ROTRADI of [SS] as reconstructed (Rotradi::Parameters; the same as models/mjcf/rotradi.xml):
     joint 1 about z; joint 2 at the lateral offset d = 0.25 m along x, about x; joint 3 at the
     elbow, about x; links hang along -z at q = 0. The column's mass is not in the model; 1 kg on
     its axis stands for it. Viscous friction F as damping. The tool frame is the fixed link "tool"
     at the end of the forearm. -->
<robot name="rotradi">
  <link name="base"/>
  <link name="column">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="1.0"/>
    </inertial>
  </link>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 -0.261633" rpy="0 0 0"/>
      <mass value="15.0"/>
      <inertia ixx="0.30" ixy="0" ixz="0" iyy="0.30" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 -0.055535" rpy="0 0 0"/>
      <mass value="3.88"/>
      <inertia ixx="0.093" ixy="0" ixz="0" iyy="0.093" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="tool"/>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="column"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="1.0"/>
  </joint>
  <joint name="joint2" type="continuous">
    <parent link="column"/>
    <child link="upper_arm"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="2.288"/>
  </joint>
  <joint name="joint3" type="continuous">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 -0.45" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0.175"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0 0 -0.45" rpy="0 0 0"/>
  </joint>
</robot>
