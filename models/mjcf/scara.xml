<!-- The SCARA of [SS] Section 5.1 for MuJoCo. The paper gives M, C and g (theta_1..theta_4), not
     bodies; these bodies reproduce them exactly (docs/mujoco.md has the derivation):
       quill m3 = theta_4 = 1.16 kg at the tip of link 2 (no rotational inertia about z);
       link 2: m2 lc2 = theta_2 / l1 - m3 l2, I2 + m2 lc2^2 = theta_3 - m3 l2^2, with m2 = 2 kg;
       link 1: I1 + m1 lc1^2 = theta_1 - theta_3 - (m2 + m3) l1^2, with m1 = 5 kg, lc1 = 0.2 m.
     Joints 1, 2 turn about z; the prismatic joint 3 slides along -z, so z = z0 - q3 with
     z0 = 0.1492 m. Viscous friction theta_5, theta_7, theta_9 as joint damping; the Coulomb levels
     are left to the library's plant. -->
<mujoco model="ictl_scara">
  <option timestep="0.0001" integrator="RK4" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="link1">
      <joint name="q1" type="hinge" axis="0 0 1" damping="1.158"/>
      <inertial pos="0.2 0 0" mass="5" diaginertia="1.0 1.0 1.6586"/>
      <body name="link2" pos="0.45 0 0">
        <joint name="q2" type="hinge" axis="0 0 1" damping="0.325"/>
        <inertial pos="0.094 0 0" mass="2" diaginertia="0.06 0.06 0.091228"/>
        <body name="quill" pos="0.45 0 0.1492">
          <joint name="q3" type="slide" axis="0 0 -1" damping="0.2"/>
          <inertial pos="0 0 0" mass="1.16" diaginertia="1e-9 1e-9 1e-9"/>
          <site name="end_effector" pos="0 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
