// The papers' three robots as chains, from their body data: the twins of the closed forms
// TwoLinkArm, Scara and Rotradi (tests/test_chain.cpp checks that they agree to round-off), and the
// same data as models/urdf/*.urdf and models/mjcf/*.xml. Inertia components about axes a planar
// robot never turns about are not given by the papers; they are chosen physical (each body a
// tensor within the triangle inequality, the values of the MJCF files) and do not enter the papers'
// dynamics. The SCARA's quill is a point mass here (MuJoCo needs 1e-9 kg m^2 in its file).
#pragma once

#include <Eigen/Core>

#include "ictl/models/chain/chain.hpp"
#include "ictl/models/chain/description.hpp"
#include "ictl/models/rotradi.hpp"
#include "ictl/models/two_link_arm.hpp"

namespace ictl::chains {

namespace detail {

inline ChainJoint revolute(const char* name, const Eigen::Vector3d& at, const Eigen::Vector3d& axis,
                           double viscous = 0, double coulomb = 0) {
  ChainJoint j;
  j.name = name;
  j.translation = at;
  j.axis = axis;
  j.viscous = viscous;
  j.coulomb = coulomb;
  return j;
}

inline ChainBody body(const char* name, double mass, const Eigen::Vector3d& com,
                      const Eigen::Vector3d& principal) {
  ChainBody b;
  b.name = name;
  b.mass = mass;
  b.com = com;
  b.inertia = principal.asDiagonal();
  return b;
}

}  // namespace detail

/// The 2-DOF arm of [AI] (TwoLinkArm::Bodies) in the x-z plane of the base, angles from the
/// downward vertical: the joints turn about -y, links hang along -z at q = 0. Task map: (x, z).
/// Friction: that of [AI] Section 5 except the direction-dependent Coulomb level of joint 1, for
/// which the larger of the two (8.049 N m) is used.
inline ChainDescription two_link_arm() {
  const TwoLinkArm<double>::Bodies b;
  ChainDescription d;
  d.name = "two_link_arm";
  const Eigen::Vector3d axis(0, -1, 0);
  d.joints = {detail::revolute("joint1", Eigen::Vector3d::Zero(), axis, 2.288, 8.049),
              detail::revolute("joint2", Eigen::Vector3d(0, 0, -b.l1), axis, 0.175, 1.734)};
  d.bodies = {
      detail::body("link1", b.m1, Eigen::Vector3d(0, 0, -b.lc1), Eigen::Vector3d(b.I1, b.I1, b.I1)),
      detail::body("link2", b.m2, Eigen::Vector3d(0, 0, -b.lc2),
                   Eigen::Vector3d(b.I2, b.I2, b.I2))};
  d.tool = Eigen::Vector3d(0, 0, -b.l2);
  d.gravity = Eigen::Vector3d(0, 0, -b.g);
  return d;
}

/// The task map of the 2-DOF arm: (x1, x2) = (x, z) of the base frame.
inline Matrix<double, 2, 3> planar_xz() {
  Matrix<double, 2, 3> S;
  S << 1, 0, 0, 0, 0, 1;
  return S;
}

/// The SCARA of [SS] from the bodies of docs/bring_your_own_robot.md: two links turning about z,
/// a quill of 1.16 kg (a point mass on its axis) sliding down (axis -z) at the tip of link 2;
/// z = z0 - q3 with z0 = 0.1492 m; the paper's friction.
inline ChainDescription scara() {
  ChainDescription d;
  d.name = "scara";
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  ChainJoint quill;
  quill.name = "joint3";
  quill.kind = JointKind::prismatic;
  quill.translation = Eigen::Vector3d(0.45, 0, 0.1492);
  quill.axis = -z;
  quill.lower = 0.0;
  quill.upper = 0.6;
  quill.viscous = 0.2;
  quill.coulomb = 0.7;
  d.joints = {detail::revolute("joint1", Eigen::Vector3d::Zero(), z, 1.158, 6.571),
              detail::revolute("joint2", Eigen::Vector3d(0.45, 0, 0), z, 0.325, 1.008), quill};
  d.bodies = {
      detail::body("link1", 5.0, Eigen::Vector3d(0.2, 0, 0), Eigen::Vector3d(1.0, 1.0, 1.6586)),
      detail::body("link2", 2.0, Eigen::Vector3d(0.094, 0, 0),
                   Eigen::Vector3d(0.06, 0.06, 0.091228)),
      detail::body("quill", 1.16, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero())};
  d.gravity = Eigen::Vector3d(0, 0, -9.81);
  return d;
}

/// ROTRADI as reconstructed (Rotradi::Parameters): joint 1 about z; joint 2 at the lateral offset d
/// along x of the column, about x; joint 3 at the elbow, about x; the links hang along -z at q = 0.
/// The column's mass is not in the model (it does not enter the dynamics); 1 kg on its axis stands
/// for it.
inline ChainDescription rotradi() {
  const Rotradi<double>::Parameters p;
  ChainDescription d;
  d.name = "rotradi";
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  d.joints = {
      detail::revolute("joint1", Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), p.viscous(0)),
      detail::revolute("joint2", Eigen::Vector3d(p.d, 0, 0), x, p.viscous(1)),
      detail::revolute("joint3", Eigen::Vector3d(0, 0, -p.l2), x, p.viscous(2))};
  d.bodies = {
      detail::body("column", 1.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 0.5, p.I1zz)),
      detail::body("upper_arm", p.m2, Eigen::Vector3d(0, 0, -p.lc2),
                   Eigen::Vector3d(p.I2a, p.I2b, p.I2c)),
      detail::body("forearm", p.m3, Eigen::Vector3d(0, 0, -p.lc3),
                   Eigen::Vector3d(p.I3a, p.I3b, p.I3c))};
  d.tool = Eigen::Vector3d(0, 0, -p.l3);
  d.gravity = Eigen::Vector3d(0, 0, -p.gravity);
  return d;
}

}  // namespace ictl::chains
