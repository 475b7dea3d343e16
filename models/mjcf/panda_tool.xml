<!-- The Franka Emika Panda holding a tool: a 0.1 m rod of 0.3 kg on the flange, a 1.0 kg payload 0.07 m out, the tool point (panda_tool_tip) at its tip, for ictl.
     Kinematics and limits: Franka's documentation (frankaemika/docs, control_parameters.rst,
     control-parameters-joint-panda.csv, Apache-2.0); joint origins as franka_ros franka_description
     (franka_arm.xacro, Apache-2.0). Inertials of links 1-7: Gaz, Cognetti, Oliva, Robuffo Giordano,
     De Luca, IEEE RA-L 4(4):4147-4154, 2019, Supplementary Material Tables VIII-IX (c1z = -0.04762,
     franka_ros); link 0: franka_ros. Written by scripts/models/panda.py from these numbers.
     Inertias as principal axes (quat + diaginertia): MuJoCo's conversion of a full tensor
     is off by ~5e-9. No joint damping or armature: friction is a plant option of ictl. -->
<mujoco model="panda">
  <compiler angle="radian"/>
  <option timestep="0.0001" integrator="RK4" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="panda_link0">
      <inertial pos="-0.041018 -0.00014 0.049974" quat="0.9978667617244626 -0.009703265111177481 0.06455349025905063 0.000787011493901298" mass="0.629769" diaginertia="0.0031305107846664603 0.003879839091902542 0.004304650123430997"/>
      <body name="panda_link1" pos="0.0 0.0 0.333" quat="1.0 0.0 0.0 0.0">
        <joint name="panda_joint1" type="hinge" axis="0 0 1" limited="true" range="-2.8973 2.8973"/>
        <inertial pos="0.003875 0.002081 -0.04762" quat="0.4922465746333922 0.5124129327531679 0.5012176923422678 -0.49386953843305764" mass="4.970684" diaginertia="0.008524556277543014 0.7034354292338563 0.7071370144886007"/>
        <body name="panda_link2" pos="0.0 0.0 0.0" quat="0.7071067811865476 -0.7071067811865476 0.0 0.0">
          <joint name="panda_joint2" type="hinge" axis="0 0 1" limited="true" range="-1.7628 1.7628"/>
          <inertial pos="-0.003141 -0.02872 0.003495" quat="0.20580509425502821 -0.9534579047211899 -0.032029992774809585 0.21802836206834014" mass="0.646926" diaginertia="0.002734250497989516 0.02830010693683386 0.031032642565176634"/>
          <body name="panda_link3" pos="0.0 -0.316 0.0" quat="0.7071067811865476 0.7071067811865476 0.0 0.0">
            <joint name="panda_joint3" type="hinge" axis="0 0 1" limited="true" range="-2.8973 2.8973"/>
            <inertial pos="0.027518 0.039252 -0.066502" quat="0.49378178099675357 -0.6468768286300056 -0.503374860444993 -0.2904198188988558" mass="3.228604" diaginertia="0.0012463544407238334 0.04147925727066559 0.041501388288610566"/>
            <body name="panda_link4" pos="0.0825 0.0 0.0" quat="0.7071067811865476 0.7071067811865476 0.0 0.0">
              <joint name="panda_joint4" type="hinge" axis="0 0 1" limited="true" range="-3.0718 -0.0698"/>
              <inertial pos="-0.05317 0.104419 0.027454" quat="0.7533086443232548 -0.39200371233842196 -0.004027581007482363 -0.5280558251662261" mass="3.587895" diaginertia="0.010620083333833179 0.028148276242039763 0.03495964042412704"/>
              <body name="panda_link5" pos="-0.0825 0.384 0.0" quat="0.7071067811865476 -0.7071067811865476 0.0 0.0">
                <joint name="panda_joint5" type="hinge" axis="0 0 1" limited="true" range="-2.8973 2.8973"/>
                <inertial pos="-0.011953 0.041065 -0.038437" quat="0.09110497342440375 -0.6472817253524109 0.10835180238847306 0.7489900792142138" mass="1.225946" diaginertia="0.008034370472607986 0.028853091260661556 0.036762538266730434"/>
                <body name="panda_link6" pos="0.0 0.0 0.0" quat="0.7071067811865476 0.7071067811865476 0.0 0.0">
                  <joint name="panda_joint6" type="hinge" axis="0 0 1" limited="true" range="-0.0175 3.7525"/>
                  <inertial pos="0.060149 -0.014117 -0.010517" quat="0.9838676776503132 -0.09178110174688713 -0.14478662523995406 -0.051161072982611695" mass="1.666555" diaginertia="0.0015978650692349981 0.004310373704197246 0.005842761226567755"/>
                  <body name="panda_link7" pos="0.088 0.0 0.0" quat="0.7071067811865476 0.7071067811865476 0.0 0.0">
                    <joint name="panda_joint7" type="hinge" axis="0 0 1" limited="true" range="-2.8973 2.8973"/>
                    <inertial pos="0.010517 -0.004252 0.061597" quat="0.015908110650690817 0.6502405492065817 -0.09186079019795546 -0.7539865750842357" mass="0.735522" diaginertia="0.00451802998091931 0.010105477144356218 0.012734492874724472"/>
                    <site name="flange" pos="0.0 0.0 0.107"/>
                    <body name="panda_tool" pos="0.0 0.0 0.107">
                      <inertial pos="0.0 0.0 0.05" quat="0.7071067811865476 0.0 -0.7071067811865476 0.0" mass="0.3" diaginertia="1.5e-05 0.0002575 0.0002575"/>
                      <body name="panda_payload" pos="0.0 0.0 0.07">
                        <inertial pos="0.0 0.0 0.0" quat="1.0 0.0 0.0 0.0" mass="1.0" diaginertia="0.00036 0.00036 0.00036"/>
                        <site name="tool_tip" pos="0.0 0.0 0.03"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
