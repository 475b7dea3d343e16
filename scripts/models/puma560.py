#!/usr/bin/python3
"""Writes models/urdf/puma560.urdf and models/mjcf/puma560.xml, the Unimation PUMA 560 from published
numbers (no model file is copied from anywhere): a 6-joint arm with a spherical wrist, the library's
worked example of a user's own arm (docs/bring_your_own_robot.md). Both files describe the same
arm (tests/test_chain_mjcf.cpp checks it); the MJCF carries the armature, which URDF cannot.

- kinematics (standard DH: d, a, alpha), link masses, centres of mass and inertias about them:
  P. Corke and B. Armstrong-Helouvry, "A search for consensus among model parameters reported for
  the PUMA 560 robot", Proc. IEEE ICRA 1994, pp. 1608-1613 (the consensus values, built on
  B. Armstrong, O. Khatib and J. Burdick, "The explicit dynamic model and inertial parameters of
  the PUMA 560 arm", Proc. IEEE ICRA 1986, pp. 510-518), as tabulated with the 8/95 corrections in
  the Robotics Toolbox's mdl_puma560 (d3 = 0.15005 m);
- joint limits: C.-C. Wang and C.-H. Chen, IEEE Trans. Robotics and Automation 7(4), 1991, as the
  same table gives them;
- viscous friction B G^2 and the rotor inertia G^2 J_m (the armature) at the joint, from the motor
  inertias J_m, gear ratios G and motor-side viscous coefficients B of the same table. URDF has no
  field for the armature: it is listed here (ARMATURE) and set by the worked example through
  ictl::with_armature; the MJCF has it as each joint's armature. Coulomb friction (0.01-0.4 N m at the motors, up to 27 N m at joint 1) is
  left out of the file: a plant option of the library (JointFriction), not of the example.

Values the sources leave open, and the choice:
- link 1 has no reported mass (it does not enter the dynamics: its centre of mass is on the axis of
  joint 1, which is fixed to the base): 1 kg on the axis; only its inertia about that axis
  (0.35 kg m^2) matters, and its two other moments are set to 0.175 so that the tensor is physical
  (the triangle inequality); neither changes M(q) or g(q);
- link 3's published moments (0.066, 0.086, 0.0125) kg m^2 violate the triangle inequality
  (0.0125 + 0.066 < 0.086): no rigid body has them, and the loader rejects them. I_zz3 is raised to
  0.020, the smallest physical value (it is the moment about the forearm's long axis, which the
  wrist's roll joint 4 turns about: it adds to M_44's link part, far below the armature there);
- the tool: a 0.10 m tool along z6 from the wrist centre (tool0), so that the wrist moves the tool
  point (with the point at the wrist centre the wrist joints would not enter a position task);
- torque limits T_i (the sources give none): round values of the project's, (90, 190, 90, 20, 20,
  20) N m, well above the certified gravity bounds of the arm with this tool (B_g = (0, 46.3, 9.0,
  0.03, 0.03, 0) N m), the wrist's a fifth of the shoulder's.

Run from the repository root: /usr/bin/python3 scripts/models/puma560.py
"""
import math
import pathlib

# Standard DH rows (d, a, alpha) of joints 1..6 (Corke and Armstrong-Helouvry 1994, 8/95).
DH = [
    (0.0, 0.0, math.pi / 2),
    (0.0, 0.4318, 0.0),
    (0.15005, 0.0203, -math.pi / 2),
    (0.4318, 0.0, math.pi / 2),
    (0.0, 0.0, -math.pi / 2),
    (0.0, 0.0, 0.0),
]
# Mass [kg], centre of mass in DH frame i [m], inertia about it (Ixx, Iyy, Izz) in frame i axes.
MASS = [1.0, 17.4, 4.8, 0.82, 0.34, 0.09]  # link 1: see the docstring
COM = [(0, 0, 0), (-0.3638, 0.006, 0.2275), (-0.0203, -0.0141, 0.070), (0, 0.019, 0), (0, 0, 0),
       (0, 0, 0.032)]
INERTIA = [(0.175, 0.35, 0.175), (0.13, 0.524, 0.539), (0.066, 0.086, 0.020),
           (1.8e-3, 1.3e-3, 1.8e-3), (0.3e-3, 0.4e-3, 0.3e-3), (0.15e-3, 0.15e-3, 0.04e-3)]
# Motors: inertia J_m [kg m^2], gear ratio G, viscous coefficient B [N m s/rad], motor side.
J_M = [200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6]
GEAR = [-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686]
B_M = [1.48e-3, 0.817e-3, 1.38e-3, 71.2e-6, 82.6e-6, 36.7e-6]
ARMATURE = [g * g * j for g, j in zip(GEAR, J_M)]     # at the joint [kg m^2]
VISCOUS = [g * g * b for g, b in zip(GEAR, B_M)]      # at the joint [N m s/rad]
LIMITS_DEG = [(-160, 160), (-225, 45), (-45, 225), (-110, 170), (-100, 100), (-266, 266)]
TORQUE = [90, 190, 90, 20, 20, 20]  # [N m]: see the docstring
TOOL = 0.10  # [m] along z6


def f(x):
    return f"{x:.10g}"


def xyz_rpy(xyz, rpy):
    return (f'<origin xyz="{" ".join(f(v) for v in xyz)}" '
            f'rpy="{" ".join(f(v) for v in rpy)}"/>')


def write_urdf(path):
    lines = ['<?xml version="1.0"?>',
             '<!-- Unimation PUMA 560: written by scripts/models/puma560.py from published numbers',
             '     (sources and choices in its docstring). Rotor inertias (armature, kg m^2 at the joint):',
             '     ' + ", ".join(f"joint{i + 1} {a:.4f}" for i, a in enumerate(ARMATURE)) + ' -->',
             '<robot name="puma560">',
             '  <link name="base_link"/>']
    # Joint i turns link i about z of the frame of DH row i-1; the fixed part of row i-1,
    # Trans(a, 0, d) Rot_x(alpha), is joint i's origin (identity for joint 1).
    for i in range(6):
        d, a, alpha = DH[i]
        m = MASS[i]
        # The inertia is given in DH frame i = link frame * Trans(a, 0, d) Rot_x(alpha).
        c = COM[i]
        ca, sa = math.cos(alpha), math.sin(alpha)
        com = (a + c[0], ca * c[1] - sa * c[2], d + sa * c[1] + ca * c[2])
        ixx, iyy, izz = INERTIA[i]
        lines += [f'  <link name="link{i + 1}">', '    <inertial>',
                  '      ' + xyz_rpy(com, (alpha, 0, 0)), f'      <mass value="{f(m)}"/>',
                  f'      <inertia ixx="{f(ixx)}" ixy="0" ixz="0" iyy="{f(iyy)}" iyz="0" izz="{f(izz)}"/>',
                  '    </inertial>', '  </link>']
        if i == 0:
            origin = xyz_rpy((0, 0, 0), (0, 0, 0))
        else:
            dp, ap, alp = DH[i - 1]
            origin = xyz_rpy((ap, 0, dp), (alp, 0, 0))
        lo, hi = LIMITS_DEG[i]
        lines += [f'  <joint name="joint{i + 1}" type="revolute">',
                  f'    <parent link="{"base_link" if i == 0 else f"link{i}"}"/>',
                  f'    <child link="link{i + 1}"/>', '    ' + origin, '    <axis xyz="0 0 1"/>',
                  f'    <limit lower="{f(math.radians(lo))}" upper="{f(math.radians(hi))}" '
                  f'effort="{f(TORQUE[i])}" velocity="3"/>',
                  f'    <dynamics damping="{f(VISCOUS[i])}" friction="0"/>', '  </joint>']
    d6, a6, al6 = DH[5]
    lines += ['  <link name="tool0"/>', '  <joint name="tool_joint" type="fixed">',
              '    <parent link="link6"/>', '    <child link="tool0"/>',
              '    ' + xyz_rpy((a6, 0, d6 + TOOL), (al6, 0, 0)), '  </joint>', '</robot>', '']
    path.write_text("\n".join(lines))


def write_mjcf(path):
    """The same arm as MJCF: body i at joint i's origin in body i-1, its inertia in principal axes
    (DH frame i: Rot_x(alpha_i) of the link frame), the tool point a site of link 6."""
    def quat_x(angle):
        return f"{f(math.cos(angle / 2))} {f(math.sin(angle / 2))} 0 0"

    lines = ['<!-- Unimation PUMA 560: written by scripts/models/puma560.py from published numbers',
             '     (sources and choices in its docstring); the same arm as models/urdf/puma560.urdf,',
             '     with the rotor inertias as armature. -->',
             '<mujoco model="puma560">', '  <compiler angle="radian"/>',
             '  <option timestep="0.0001" integrator="RK4" gravity="0 0 -9.81"/>', '  <worldbody>',
             '    <body name="base_link">']
    indent = "      "
    for i in range(6):
        d, a, alpha = DH[i]
        c = COM[i]
        ca, sa = math.cos(alpha), math.sin(alpha)
        com = (a + c[0], ca * c[1] - sa * c[2], d + sa * c[1] + ca * c[2])
        if i == 0:
            pos, quat = (0, 0, 0), quat_x(0)
        else:
            dp, ap, alp = DH[i - 1]
            pos, quat = (ap, 0, dp), quat_x(alp)
        lo, hi = LIMITS_DEG[i]
        ixx, iyy, izz = INERTIA[i]
        lines += [f'{indent}<body name="link{i + 1}" pos="{" ".join(f(v) for v in pos)}" quat="{quat}">',
                  f'{indent}  <joint name="joint{i + 1}" type="hinge" axis="0 0 1" limited="true" '
                  f'range="{f(math.radians(lo))} {f(math.radians(hi))}" damping="{f(VISCOUS[i])}" '
                  f'armature="{f(ARMATURE[i])}"/>',
                  f'{indent}  <inertial pos="{" ".join(f(v) for v in com)}" quat="{quat_x(alpha)}" '
                  f'mass="{f(MASS[i])}" diaginertia="{f(ixx)} {f(iyy)} {f(izz)}"/>']
        indent += "  "
    d6, a6, al6 = DH[5]
    lines += [f'{indent}<site name="tool0" pos="{f(a6)} 0 {f(d6 + TOOL)}" quat="{quat_x(al6)}"/>']
    for i in range(6):
        indent = indent[:-2]
        lines.append(f"{indent}</body>")
    lines += ['    </body>', '  </worldbody>', '</mujoco>', '']
    path.write_text("\n".join(lines))


if __name__ == "__main__":
    root = pathlib.Path(__file__).resolve().parents[2]
    write_urdf(root / "models" / "urdf" / "puma560.urdf")
    write_mjcf(root / "models" / "mjcf" / "puma560.xml")
    print("armature", [round(a, 4) for a in ARMATURE], "viscous", [round(v, 3) for v in VISCOUS])
