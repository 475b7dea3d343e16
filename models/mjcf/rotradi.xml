<!-- ROTRADI of [SS] as reconstructed (the paper's source model is not available; the
     reconstruction reproduces every number [SS] states, see docs/reproduction.md). Joint 1 about z
     at the origin; joint 2 at d = 0.25 m along x, about x; links hang along -z at q2 = q3 = 0. Body
     axes (joint axis, c x a, along the link) are (x, -y, -z) here, so the link inertias go in as
     diagonals. The column carries I_zz = 1.0 kg m^2 (and a unit mass on the z axis, which changes
     nothing: its COM stays on the axis it turns about). Viscous friction F as joint damping. -->
<mujoco model="ictl_rotradi">
  <option timestep="0.0001" integrator="RK4" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="column">
      <joint name="q1" type="hinge" axis="0 0 1" damping="1.0"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.5 0.5 1.0"/>
      <body name="upper_arm" pos="0.25 0 0">
        <joint name="q2" type="hinge" axis="1 0 0" damping="2.288"/>
        <inertial pos="0 0 -0.261633" mass="15.0" diaginertia="0.30 0.30 0.03"/>
        <body name="forearm" pos="0 0 -0.45">
          <joint name="q3" type="hinge" axis="1 0 0" damping="0.175"/>
          <inertial pos="0 0 -0.055535" mass="3.88" diaginertia="0.093 0.093 0.01"/>
          <site name="end_effector" pos="0 0 -0.45"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
