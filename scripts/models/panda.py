#!/usr/bin/python3
"""Writes models/urdf/panda.urdf and models/mjcf/panda.xml for the Franka Emika Panda from published
numbers (no model file is copied from anywhere), and panda_tool.urdf / panda_tool.xml: the same arm
holding a tool with a payload (the plant of the panda_* scenarios, whose controllers know neither):

- kinematics (modified DH, flange) and joint limits: Franka's documentation, control_parameters.rst
  and control-parameters-joint-panda.csv of the frankaemika/docs repository (Apache-2.0); the URDF
  joint origins are franka_ros franka_description's (robots/common/franka_arm.xacro, Apache-2.0),
  the same numbers as the DH table;
- inertial parameters of links 1-7: C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca,
  "Dynamic Identification of the Franka Emika Panda Robot With Retrieval of Feasible Parameters
  Using Penalty-Based Optimization", IEEE RA-L 4(4):4147-4154, 2019, Supplementary Material,
  Tables VIII-IX (the feasible set p^); c1z, which has no effect on the dynamics, is franka_ros's
  -0.04762; link 0 (fixed) is franka_ros's.

The MJCF writes each inertia as principal axes (quat + diaginertia, computed here with numpy's
eigendecomposition) because MuJoCo's own conversion of a full tensor is off by ~5e-9. Gaz et al.'s
friction model is not in either file: it is a plant option of the library (docs/theory.md).

Run from the repository root: /usr/bin/python3 scripts/models/panda.py
"""
import math
import pathlib

import numpy as np

# Joint origins, parent -> child (xyz, rpy), every axis z (franka_description).
JOINTS = [
    ("panda_joint1", (0, 0, 0.333), (0, 0, 0)),
    ("panda_joint2", (0, 0, 0), (-math.pi / 2, 0, 0)),
    ("panda_joint3", (0, -0.316, 0), (math.pi / 2, 0, 0)),
    ("panda_joint4", (0.0825, 0, 0), (math.pi / 2, 0, 0)),
    ("panda_joint5", (-0.0825, 0.384, 0), (-math.pi / 2, 0, 0)),
    ("panda_joint6", (0, 0, 0), (math.pi / 2, 0, 0)),
    ("panda_joint7", (0.088, 0, 0), (math.pi / 2, 0, 0)),
]
FLANGE = (0, 0, 0.107)  # panda_joint8 (fixed), link7 -> link8

# Limits (Franka's documentation, Panda table): position, velocity, torque.
Q_MIN = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
Q_MAX = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
QD_MAX = [2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100]
TAU_MAX = [87, 87, 87, 87, 12, 12, 12]

# Gaz et al. 2019, Tables VIII-IX: m, c (x, y, z), Ixx Iyy Izz Ixy Ixz Iyz about the COM, link axes.
LINKS = [
    (4.970684, (3.875e-3, 2.081e-3, -0.04762),
     (7.0337e-1, 7.0661e-1, 9.1170e-3, -1.3900e-4, 6.7720e-3, 1.9169e-2)),
    (0.646926, (-3.141e-3, -2.872e-2, 3.495e-3),
     (7.9620e-3, 2.8110e-2, 2.5995e-2, -3.9250e-3, 1.0254e-2, 7.0400e-4)),
    (3.228604, (2.7518e-2, 3.9252e-2, -6.6502e-2),
     (3.7242e-2, 3.6155e-2, 1.0830e-2, -4.7610e-3, -1.1396e-2, -1.2805e-2)),
    (3.587895, (-5.317e-2, 1.04419e-1, 2.7454e-2),
     (2.5853e-2, 1.9552e-2, 2.8323e-2, 7.7960e-3, -1.3320e-3, 8.6410e-3)),
    (1.225946, (-1.1953e-2, 4.1065e-2, -3.8437e-2),
     (3.5549e-2, 2.9474e-2, 8.6270e-3, -2.1170e-3, -4.0370e-3, 2.2900e-4)),
    (1.666555, (6.0149e-2, -1.4117e-2, -1.0517e-2),
     (1.9640e-3, 4.3540e-3, 5.4330e-3, 1.0900e-4, -1.1580e-3, 3.4100e-4)),
    (0.735522, (1.0517e-2, -4.252e-3, 6.1597e-2),
     (1.2516e-2, 1.0027e-2, 4.8150e-3, -4.2800e-4, -1.1960e-3, -7.4100e-4)),
]
LINK0 = (0.629769, (-0.041018, -0.00014, 0.049974),
         (0.00315, 0.00388, 0.004285, 8.2904e-7, 0.00015, 8.2299e-6))

# The tool of panda_tool.*: a rod along the flange's z axis (0.3 kg, 0.1 m, 1 cm radius) carrying a
# 1 kg payload (a 3 cm sphere) 7 cm from the flange; the tool point is the rod's tip. Chosen values.
TOOL_LENGTH = 0.1
TOOL_ROD = (0.3, (0, 0, 0.05), (0.3 * (3 * 0.01**2 + 0.1**2) / 12,
                                0.3 * (3 * 0.01**2 + 0.1**2) / 12, 0.3 * 0.01**2 / 2, 0, 0, 0))
PAYLOAD_AT = 0.07
PAYLOAD = (1.0, (0, 0, 0), (0.4 * 0.03**2, 0.4 * 0.03**2, 0.4 * 0.03**2, 0, 0, 0))

TOOL_NOTE = (f"holding a tool: a {TOOL_LENGTH} m rod of {TOOL_ROD[0]} kg on the flange, a "
             f"{PAYLOAD[0]} kg payload {PAYLOAD_AT} m out, the tool point (panda_tool_tip) at its tip")

SOURCES = """Kinematics and limits: Franka's documentation (frankaemika/docs, control_parameters.rst,
     control-parameters-joint-panda.csv, Apache-2.0); joint origins as franka_ros franka_description
     (franka_arm.xacro, Apache-2.0). Inertials of links 1-7: Gaz, Cognetti, Oliva, Robuffo Giordano,
     De Luca, IEEE RA-L 4(4):4147-4154, 2019, Supplementary Material Tables VIII-IX (c1z = -0.04762,
     franka_ros); link 0: franka_ros. Written by scripts/models/panda.py from these numbers."""


def g(v):
    return repr(float(v))


def vec(v):
    return " ".join(g(x) for x in v)


def tensor(I):
    ixx, iyy, izz, ixy, ixz, iyz = I
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def quat_from_matrix(R):
    """w, x, y, z of a proper rotation matrix."""
    w = math.sqrt(max(0.0, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = math.sqrt(max(0.0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2
    y = math.sqrt(max(0.0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2
    z = math.sqrt(max(0.0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2
    x = math.copysign(x, R[2, 1] - R[1, 2])
    y = math.copysign(y, R[0, 2] - R[2, 0])
    z = math.copysign(z, R[1, 0] - R[0, 1])
    q = np.array([w, x, y, z])
    return q / np.linalg.norm(q)


def rpy_quat(rpy):
    r, p, y = rpy
    Rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    Ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    Rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return quat_from_matrix(Rz @ Ry @ Rx)  # URDF: fixed axes X, Y, Z


def principal(I):
    lam, V = np.linalg.eigh(tensor(I))
    if np.linalg.det(V) < 0:
        V[:, 2] = -V[:, 2]
    return lam, quat_from_matrix(V)


def urdf(tool=False):
    what = TOOL_NOTE if tool else "(arm only, no hand)"
    out = ['<?xml version="1.0"?>',
           f"<!-- The Franka Emika Panda {what}, for ictl.",
           "     " + SOURCES + " -->",
           '<robot name="panda">']

    def link(name, data):
        m, c, I = data
        ixx, iyy, izz, ixy, ixz, iyz = I
        out.append(f'  <link name="{name}">')
        out.append("    <inertial>")
        out.append(f'      <origin xyz="{vec(c)}" rpy="0 0 0"/>')
        out.append(f'      <mass value="{g(m)}"/>')
        out.append(f'      <inertia ixx="{g(ixx)}" ixy="{g(ixy)}" ixz="{g(ixz)}" iyy="{g(iyy)}" '
                   f'iyz="{g(iyz)}" izz="{g(izz)}"/>')
        out.append("    </inertial>")
        out.append("  </link>")

    link("panda_link0", LINK0)
    for k, (name, xyz, rpy) in enumerate(JOINTS):
        link(f"panda_link{k + 1}", LINKS[k])
        out.append(f'  <joint name="{name}" type="revolute">')
        out.append(f'    <parent link="panda_link{k}"/>')
        out.append(f'    <child link="panda_link{k + 1}"/>')
        out.append(f'    <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>')
        out.append('    <axis xyz="0 0 1"/>')
        out.append(f'    <limit lower="{g(Q_MIN[k])}" upper="{g(Q_MAX[k])}" '
                   f'velocity="{g(QD_MAX[k])}" effort="{g(TAU_MAX[k])}"/>')
        out.append("  </joint>")
    out.append('  <link name="panda_link8"/>')
    out.append('  <joint name="panda_joint8" type="fixed">')
    out.append('    <parent link="panda_link7"/>')
    out.append('    <child link="panda_link8"/>')
    out.append(f'    <origin xyz="{vec(FLANGE)}" rpy="0 0 0"/>')
    out.append("  </joint>")
    if tool:
        link("panda_tool", TOOL_ROD)
        link("panda_payload", PAYLOAD)
        out.append('  <link name="panda_tool_tip"/>')
        for name, parent, child, z in [("panda_tool_joint", "panda_link8", "panda_tool", 0),
                                       ("panda_payload_joint", "panda_tool", "panda_payload",
                                        PAYLOAD_AT),
                                       ("panda_tool_tip_joint", "panda_payload", "panda_tool_tip",
                                        TOOL_LENGTH - PAYLOAD_AT)]:
            out.append(f'  <joint name="{name}" type="fixed">')
            out.append(f'    <parent link="{parent}"/>')
            out.append(f'    <child link="{child}"/>')
            out.append(f'    <origin xyz="{vec((0, 0, z))}" rpy="0 0 0"/>')
            out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"


def mjcf(tool=False):
    what = TOOL_NOTE if tool else "(arm only, no hand)"
    out = [f"<!-- The Franka Emika Panda {what}, for ictl.",
           "     " + SOURCES,
           "     Inertias as principal axes (quat + diaginertia): MuJoCo's conversion of a full tensor",
           "     is off by ~5e-9. No joint damping or armature: friction is a plant option of ictl. -->",
           '<mujoco model="panda">',
           '  <compiler angle="radian"/>',
           '  <option timestep="0.0001" integrator="RK4" gravity="0 0 -9.81"/>',
           "  <worldbody>",
           '    <body name="panda_link0">']
    m, c, I = LINK0
    lam, q = principal(I)
    out.append(f'      <inertial pos="{vec(c)}" quat="{vec(q)}" mass="{g(m)}" '
               f'diaginertia="{vec(lam)}"/>')
    indent = "      "
    for k, (name, xyz, rpy) in enumerate(JOINTS):
        m, c, I = LINKS[k]
        lam, qi = principal(I)
        out.append(f'{indent}<body name="panda_link{k + 1}" pos="{vec(xyz)}" '
                   f'quat="{vec(rpy_quat(rpy))}">')
        indent += "  "
        out.append(f'{indent}<joint name="{name}" type="hinge" axis="0 0 1" limited="true" '
                   f'range="{g(Q_MIN[k])} {g(Q_MAX[k])}"/>')
        out.append(f'{indent}<inertial pos="{vec(c)}" quat="{vec(qi)}" mass="{g(m)}" '
                   f'diaginertia="{vec(lam)}"/>')
    out.append(f'{indent}<site name="flange" pos="{vec(FLANGE)}"/>')
    if tool:
        def body(name, pos, data, inner):
            m, c, I = data
            lam, qi = principal(I)
            return ([f'{indent}<body name="{name}" pos="{vec(pos)}">',
                     f'{indent}  <inertial pos="{vec(c)}" quat="{vec(qi)}" mass="{g(m)}" '
                     f'diaginertia="{vec(lam)}"/>'] + ["  " + x for x in inner] +
                    [f"{indent}</body>"])
        tip = [f'{indent}<site name="tool_tip" pos="{vec((0, 0, TOOL_LENGTH - PAYLOAD_AT))}"/>']
        payload = body("panda_payload", (0, 0, PAYLOAD_AT), PAYLOAD, tip)
        out += body("panda_tool", FLANGE, TOOL_ROD, payload)
    for k in range(len(JOINTS)):
        indent = indent[:-2]
        out.append(f"{indent}</body>")
    out.append("    </body>")
    out.append("  </worldbody>")
    out.append("</mujoco>")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    root = pathlib.Path(__file__).resolve().parents[2]
    (root / "models/urdf").mkdir(parents=True, exist_ok=True)
    (root / "models/urdf/panda.urdf").write_text(urdf())
    (root / "models/mjcf/panda.xml").write_text(mjcf())
    (root / "models/urdf/panda_tool.urdf").write_text(urdf(tool=True))
    (root / "models/mjcf/panda_tool.xml").write_text(mjcf(tool=True))
    print("wrote models/urdf/panda.urdf, models/mjcf/panda.xml, models/urdf/panda_tool.urdf, "
          "models/mjcf/panda_tool.xml")
