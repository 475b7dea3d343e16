<!-- The 2-DOF direct-drive arm of [AI] (Reyes and Kelly, 1997) for MuJoCo: link data that give
     Table 1's theta_d1, theta_d3, theta_d4, theta_d5 exactly and theta_d2 = 0.083716 (the closest body
     model of the rounded Table 1). Vertical x-z plane, hinges about -y, so that with z up
     x = l1 sin q1 + l2 sin(q1 + q2) and z = -l1 cos q1 - l2 cos(q1 + q2), angles from the downward
     vertical as in [AI]. Friction of [AI] Section 5: viscous as joint damping; the Coulomb levels
     (7.17 / 8.049 and 1.734 N m) are left to the library's plant, MuJoCo's frictionloss being a
     different (symmetric, soft-constraint) model. -->
<mujoco model="ictl_two_link_arm">
  <option timestep="0.0001" integrator="RK4" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="link1">
      <joint name="q1" type="hinge" axis="0 -1 0" damping="2.288"/>
      <inertial pos="0 0 -0.0909965" mass="23.902" diaginertia="1.265383 1.265383 1.265383"/>
      <body name="link2" pos="0 0 -0.45">
        <joint name="q2" type="hinge" axis="0 -1 0" damping="0.175"/>
        <inertial pos="0 0 -0.0479471" mass="3.880" diaginertia="0.0930802 0.0930802 0.0930802"/>
        <site name="end_effector" pos="0 0 -0.45"/>
      </body>
    </body>
  </worldbody>
</mujoco>
