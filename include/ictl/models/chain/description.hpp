// A serial chain as plain data: joints from base to tip, the body each joint moves, a tool point
// and gravity. Built from code, or by the URDF and MJCF loaders (ictl/urdf/load.hpp,
// ictl/mujoco/load.hpp); ictl::ChainModel takes it. Fixed joints are allowed and merged into the
// moving body before them (normalize): masses added, centres of mass combined, inertias rotated
// into the parent frame and shifted by the parallel-axis theorem, the fixed placement composed into
// the next joint's. Used at construction only: it allocates, and every check throws
// std::invalid_argument naming the joint or body and the reason.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>  // the 3 x 3 determinant

#include "ictl/core/linalg.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

enum class JointKind {
  revolute,   ///< rotation about the axis by q [rad]
  prismatic,  ///< translation along the axis by q [m]
  fixed       ///< no motion: merged into the body before it
};

/// One joint: the placement of its frame in the parent body's frame at q = 0, then its motion about
/// or along `axis`, given in the joint's own frame. The body the joint moves has the joint's frame.
struct ChainJoint {
  std::string name;
  JointKind kind = JointKind::revolute;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< joint frame axes in the parent frame
  Eigen::Vector3d translation =
      Eigen::Vector3d::Zero();                      ///< joint frame origin in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< in the joint frame; normalised on use
  double lower = -std::numeric_limits<double>::infinity();  ///< position limits
  double upper = std::numeric_limits<double>::infinity();
  double viscous = 0;  ///< plant friction: viscous coefficient [N m s/rad or N s/m]
  double coulomb = 0;  ///< plant friction: Coulomb level, both directions [N m or N]
  /// The rotor's inertia reflected through the gear, k_r^2 I_rotor [kg m^2, or kg for a prismatic
  /// joint]: added to M_ii (MJCF's armature; URDF has no field for it: with_armature). It is what
  /// makes a real geared wrist far heavier than its link alone.
  double armature = 0;
};

/// The rigid body a joint moves, in the joint's frame: the 10 standard inertial parameters as
/// mass, centre of mass and the inertia tensor about the centre of mass.
struct ChainBody {
  std::string name;
  double mass = 0;                                    ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM [kg m^2]
};

struct ChainDescription {
  std::string name;
  std::vector<ChainJoint> joints;  ///< from the base to the tip; fixed joints are merged
  std::vector<ChainBody> bodies;   ///< bodies[k] is moved by joints[k]
  Eigen::Vector3d tool = Eigen::Vector3d::Zero();  ///< tool point in the frame of the last joint
  /// The tool frame's orientation in the frame of the last joint (the pose task's R(q) = R0_N R_t;
  /// a URDF tip's frame after fixed joints, identity by default).
  Eigen::Matrix3d tool_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  ///< in the base frame [m/s^2]
};

namespace detail {

inline std::string chain_where(const ChainDescription& d) {
  return "ictl::ChainModel" + (d.name.empty() ? std::string() : " '" + d.name + "'");
}

/// A body's data is physical: finite, mass >= 0 (> 0 unless the body is empty), the inertia about
/// the COM symmetric, positive semi-definite and within the triangle inequality of its principal
/// moments.
inline void validate_body(const std::string& where, const ChainBody& b) {
  const std::string who = where + ": body '" + b.name + "'";
  if (!std::isfinite(b.mass) || !b.com.allFinite() || !b.inertia.allFinite()) {
    fail(who, ": mass, centre of mass and inertia must be finite");
  }
  if (!(b.mass >= 0)) {
    fail(who, ": mass = ", b.mass, " must be > 0");
  }
  const double scale = b.inertia.cwiseAbs().maxCoeff();
  if (b.mass == 0 && scale > 0) {
    fail(who, ": mass = 0 with a non-zero inertia (mass must be > 0)");
  }
  if ((b.inertia - b.inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * std::max(1.0, scale)) {
    fail(who, ": the inertia tensor is not symmetric");
  }
  const Eigen::Vector3d l = linalg::symmetric_eigenvalues(b.inertia);
  const double tol = 1e-12 * std::max(1.0, scale);
  if (l(0) < -tol) {
    fail(who, ": the inertia tensor has a negative principal moment ", l(0));
  }
  if (l(2) > l(0) + l(1) + tol) {
    fail(who, ": the inertia violates the triangle inequality: principal moments ", l(0), " + ",
         l(1), " < ", l(2));
  }
}

/// R orthonormal with det R = 1.
inline void validate_rotation(const std::string& who, const Eigen::Matrix3d& R) {
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
      R.determinant() < 0) {
    fail(who, ": the rotation is not a proper orthonormal matrix");
  }
}

/// Body b (in its own frame) expressed in a frame where its frame sits at (R, p), merged with a.
inline ChainBody merge_bodies(const ChainBody& a, const ChainBody& b, const Eigen::Matrix3d& R,
                              const Eigen::Vector3d& p) {
  ChainBody out = a;
  const double m = a.mass + b.mass;
  if (m == 0) {
    return out;
  }
  const Eigen::Vector3d cb = R * b.com + p;
  const Eigen::Vector3d c = (a.mass * a.com + b.mass * cb) / m;
  auto shift = [](double mass, const Eigen::Vector3d& d) {  // parallel-axis term
    return Eigen::Matrix3d(mass *
                           (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  out.mass = m;
  out.com = c;
  out.inertia =
      a.inertia + shift(a.mass, a.com - c) + R * b.inertia * R.transpose() + shift(b.mass, cb - c);
  return out;
}

}  // namespace detail

/// Checks every joint and body and merges the fixed joints: the result has only moving joints, each
/// moving body carrying what is rigidly attached to it, the tool in the last moving body's frame.
/// Fixed joints before the first moving joint compose into its placement (what they carry does not
/// move and is dropped).
/// \throws std::invalid_argument naming the joint or body: a zero axis, a rotation that is not
///         orthonormal, limits lower > upper, negative friction, unphysical inertial data, a moving
///         body without mass, no moving joint
inline ChainDescription normalize(const ChainDescription& d) {
  const std::string where = detail::chain_where(d);
  if (d.joints.size() != d.bodies.size()) {
    detail::fail(where, ": ", d.joints.size(), " joints but ", d.bodies.size(),
                 " bodies (one body per joint)");
  }
  if (!d.tool.allFinite() || !d.gravity.allFinite()) {
    detail::fail(where, ": the tool point and gravity must be finite");
  }
  detail::validate_rotation(where + ": the tool frame (tool_rotation)", d.tool_rotation);
  ChainDescription out;
  out.name = d.name;
  out.gravity = d.gravity;
  // The placement of the current frame relative to the last moving body (or the base).
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < d.joints.size(); ++k) {
    const ChainJoint& j = d.joints[k];
    const std::string who = where + ": joint '" + j.name + "'";
    detail::validate_rotation(who, j.rotation);
    if (!j.translation.allFinite()) {
      detail::fail(who, ": the translation must be finite");
    }
    detail::validate_body(where, d.bodies[k]);
    const Eigen::Matrix3d Rk = R * j.rotation;
    const Eigen::Vector3d pk = R * j.translation + p;
    if (j.kind == JointKind::fixed) {
      if (!out.joints.empty()) {  // carried by the last moving body
        out.bodies.back() = detail::merge_bodies(out.bodies.back(), d.bodies[k], Rk, pk);
      }
      R = Rk;
      p = pk;
      continue;
    }
    if (!j.axis.allFinite() || !(j.axis.norm() > 1e-12)) {
      detail::fail(who, ": the axis is zero");
    }
    if (std::isnan(j.lower) || std::isnan(j.upper) || !(j.lower <= j.upper)) {
      detail::fail(who, ": limits lower = ", j.lower, " > upper = ", j.upper);
    }
    if (!(j.viscous >= 0) || !(j.coulomb >= 0) || !std::isfinite(j.viscous) ||
        !std::isfinite(j.coulomb)) {
      detail::fail(who, ": friction (viscous ", j.viscous, ", Coulomb ", j.coulomb,
                   ") must be finite and >= 0");
    }
    if (!(j.armature >= 0) || !std::isfinite(j.armature)) {
      detail::fail(who, ": armature = ", j.armature, " must be finite and >= 0");
    }
    ChainJoint m = j;
    m.rotation = Rk;
    m.translation = pk;
    m.axis = j.axis.normalized();
    out.joints.push_back(m);
    out.bodies.push_back(d.bodies[k]);
    R.setIdentity();
    p.setZero();
  }
  if (out.joints.empty()) {
    detail::fail(where, ": no moving joint");
  }
  out.tool = R * d.tool + p;
  out.tool_rotation = R * d.tool_rotation;
  for (std::size_t k = 0; k < out.bodies.size(); ++k) {
    if (!(out.bodies[k].mass > 0)) {
      detail::fail(where, ": body '", out.bodies[k].name, "' of joint '", out.joints[k].name,
                   "' has no mass (mass = ", out.bodies[k].mass, " must be > 0)");
    }
  }
  return out;
}

/// The description with the rotor inertias (armature) of the joints named, e.g. from a datasheet
/// for a URDF arm (URDF has no field for them).
/// \throws std::invalid_argument for a name that is not a moving joint of d, or a value that is
///         negative or not finite
inline ChainDescription with_armature(ChainDescription d,
                                      const std::vector<std::pair<std::string, double>>& armature) {
  const std::string where = detail::chain_where(d) + ": with_armature";
  for (const auto& [name, value] : armature) {
    if (!(value >= 0) || !std::isfinite(value)) {
      detail::fail(where, ": armature of joint '", name, "' = ", value, " must be finite and >= 0");
    }
    bool found = false;
    for (ChainJoint& j : d.joints) {
      if (j.name == name && j.kind != JointKind::fixed) {
        j.armature = value;
        found = true;
      }
    }
    if (!found) {
      detail::fail(where, ": no moving joint is named '", name, "'");
    }
  }
  return d;
}

/// The description with `payload` (a tool, a grasped object: a body in its own frame) welded to
/// the last joint's body at rotation R and translation p in that body's frame, e.g. the tool of a
/// URDF loaded to the flange (urdf::BelowTip::ignore), for the plant while a law takes the bare
/// arm. The tool point stays where it was.
/// \throws std::invalid_argument for an unphysical payload or placement, or a chain without joints
inline ChainDescription with_payload(ChainDescription d, const ChainBody& payload,
                                     const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity(),
                                     const Eigen::Vector3d& p = Eigen::Vector3d::Zero()) {
  const std::string where = detail::chain_where(d) + ": with_payload";
  if (d.joints.empty()) {
    detail::fail(where, ": the chain has no joint to carry the payload");
  }
  detail::validate_body(where, payload);
  detail::validate_rotation(where + ": the payload's placement", R);
  if (!p.allFinite()) {
    detail::fail(where, ": the payload's placement must be finite");
  }
  ChainJoint weld;
  weld.name = payload.name.empty() ? "payload" : payload.name;
  weld.kind = JointKind::fixed;
  weld.rotation = R;
  weld.translation = p;
  d.joints.push_back(weld);
  d.bodies.push_back(payload);
  d.tool = R.transpose() * (d.tool - p);              // the same point, in the payload's frame
  d.tool_rotation = R.transpose() * d.tool_rotation;  // and the same tool frame
  return d;
}

}  // namespace ictl
