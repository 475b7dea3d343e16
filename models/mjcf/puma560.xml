<!-- Unimation PUMA 560: written by scripts/models/puma560.py from published numbers
     (sources and choices in its docstring); the same arm as models/urdf/puma560.urdf,
     with the rotor inertias as armature. -->
<mujoco model="puma560">
  <compiler angle="radian"/>
  <option timestep="0.0001" integrator="RK4" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="base_link">
      <body name="link1" pos="0 0 0" quat="1 0 0 0">
        <joint name="joint1" type="hinge" axis="0 0 1" limited="true" range="-2.792526803 2.792526803" damping="5.801821768" armature="0.7840299686"/>
        <inertial pos="0 0 0" quat="0.7071067812 0.7071067812 0 0" mass="1" diaginertia="0.175 0.35 0.175"/>
        <body name="link2" pos="0 0 0" quat="0.7071067812 0.7071067812 0 0">
          <joint name="joint2" type="hinge" axis="0 0 1" limited="true" range="-3.926990817 0.7853981634" damping="9.496868642" armature="2.324814845"/>
          <inertial pos="0.068 0.006 0.2275" quat="1 0 0 0" mass="17.4" diaginertia="0.13 0.524 0.539"/>
          <body name="link3" pos="0.4318 0 0" quat="1 0 0 0">
            <joint name="joint3" type="hinge" axis="0 0 1" limited="true" range="-0.7853981634 3.926990817" damping="3.98042599" armature="0.5768733319"/>
            <inertial pos="0 0.07 0.16415" quat="0.7071067812 -0.7071067812 0 0" mass="4.8" diaginertia="0.066 0.086 0.02"/>
            <body name="link4" pos="0.0203 0 0.15005" quat="0.7071067812 -0.7071067812 0 0">
              <joint name="joint4" type="hinge" axis="0 0 1" limited="true" range="-1.919862177 2.967059728" damping="0.4116452297" armature="0.1907906261"/>
              <inertial pos="0 1.163414459e-18 0.4508" quat="0.7071067812 0.7071067812 0 0" mass="0.82" diaginertia="0.0018 0.0013 0.0018"/>
              <body name="link5" pos="0 0 0.4318" quat="0.7071067812 0.7071067812 0 0">
                <joint name="joint5" type="hinge" axis="0 0 1" limited="true" range="-1.745329252 1.745329252" damping="0.4272830209" armature="0.1707062917"/>
                <inertial pos="0 0 0" quat="0.7071067812 -0.7071067812 0 0" mass="0.34" diaginertia="0.0003 0.0004 0.0003"/>
                <body name="link6" pos="0 0 0" quat="0.7071067812 -0.7071067812 0 0">
                  <joint name="joint6" type="hinge" axis="0 0 1" limited="true" range="-4.64257581 4.64257581" damping="0.2158232533" armature="0.1940645057"/>
                  <inertial pos="0 0 0.032" quat="1 0 0 0" mass="0.09" diaginertia="0.00015 0.00015 4e-05"/>
                  <site name="tool0" pos="0 0 0.1" quat="1 0 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
