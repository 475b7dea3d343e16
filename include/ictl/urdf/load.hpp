// A serial chain from a URDF file, through urdfdom (Debian's liburdfdom-dev; CMake target
// ictl::urdf). The chain runs from the base link to the tip link: each joint on the way becomes a
// ChainJoint (revolute, continuous, prismatic or fixed), each child link its body, with the links
// hanging off the way through fixed joints merged into the body they are welded to (ictl::normalize
// merges the fixed joints on the way). The tool point is given in the tip link's frame. Every
// rejection throws std::invalid_argument naming the link or joint and the reason.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>

#include "ictl/core/validate.hpp"
#include "ictl/models/chain/description.hpp"

namespace ictl::urdf {

namespace detail {

inline Eigen::Matrix3d rotation(const ::urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}
inline Eigen::Vector3d vector(const ::urdf::Vector3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

// The link's own inertial data in its frame (mass 0 without an <inertial>).
inline ChainBody body_of(const ::urdf::Link& link) {
  ChainBody b;
  b.name = link.name;
  if (link.inertial) {
    const ::urdf::Inertial& in = *link.inertial;
    const Eigen::Matrix3d R = rotation(in.origin.rotation);
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    b.mass = in.mass;
    b.com = vector(in.origin.position);
    b.inertia = R * I * R.transpose();
  }
  return b;
}

// Adds to `into` every link welded (through fixed joints only) below `link` except `skip` (the
// next link on the chain); a moving joint there cannot be represented.
inline void weld_subtree(const std::string& where, const ::urdf::Link& link,
                         const std::string& skip, const Eigen::Matrix3d& R,
                         const Eigen::Vector3d& p, ChainBody& into) {
  for (const auto& j : link.child_joints) {
    if (j->child_link_name == skip) {
      continue;
    }
    if (j->type != ::urdf::Joint::FIXED) {
      ictl::detail::fail(where, ": joint '", j->name, "' branches off the chain at link '",
                         link.name,
                         "' and moves: a serial chain cannot represent it (choose another base or "
                         "tip, or make the branch fixed)");
    }
    const ::urdf::Pose& T = j->parent_to_joint_origin_transform;
    const Eigen::Matrix3d Rc = R * rotation(T.rotation);
    const Eigen::Vector3d pc = R * vector(T.position) + p;
    for (const auto& child : link.child_links) {
      if (child->name == j->child_link_name) {
        ChainBody b = body_of(*child);
        ictl::detail::validate_body(where, b);
        into = ictl::detail::merge_bodies(into, b, Rc, pc);
        weld_subtree(where, *child, "", Rc, pc, into);
      }
    }
  }
}

inline ChainDescription from_model(const ::urdf::ModelInterface& model, const std::string& source,
                                   const std::string& base, const std::string& tip,
                                   const Eigen::Vector3d& tool) {
  const std::string where = "ictl::urdf::load_chain(" + source + ")";
  if (!model.getLink(base)) {
    ictl::detail::fail(where, ": no link named '", base, "'");
  }
  auto link = model.getLink(tip);
  if (!link) {
    ictl::detail::fail(where, ": no link named '", tip, "'");
  }
  // The joints from the tip up to the base.
  std::vector<::urdf::JointConstSharedPtr> joints;
  while (link->name != base) {
    if (!link->parent_joint) {
      ictl::detail::fail(where, ": link '", base, "' is not on the way from the root to '", tip,
                         "'");
    }
    joints.push_back(link->parent_joint);
    link = model.getLink(link->parent_joint->parent_link_name);
  }
  ChainDescription d;
  d.name = model.getName();
  for (auto it = joints.rbegin(); it != joints.rend(); ++it) {
    const ::urdf::Joint& j = **it;
    ChainJoint c;
    c.name = j.name;
    switch (j.type) {
      case ::urdf::Joint::REVOLUTE:
      case ::urdf::Joint::CONTINUOUS:
        c.kind = JointKind::revolute;
        break;
      case ::urdf::Joint::PRISMATIC:
        c.kind = JointKind::prismatic;
        break;
      case ::urdf::Joint::FIXED:
        c.kind = JointKind::fixed;
        break;
      default:
        ictl::detail::fail(where, ": joint '", j.name,
                           "' is floating, planar or unknown: a chain has revolute, continuous, "
                           "prismatic and fixed joints");
    }
    c.rotation = rotation(j.parent_to_joint_origin_transform.rotation);
    c.translation = vector(j.parent_to_joint_origin_transform.position);
    c.axis = vector(j.axis);
    if (j.limits && (j.type == ::urdf::Joint::REVOLUTE || j.type == ::urdf::Joint::PRISMATIC)) {
      c.lower = j.limits->lower;
      c.upper = j.limits->upper;
    }
    if (j.dynamics) {
      c.viscous = j.dynamics->damping;
      c.coulomb = j.dynamics->friction;
    }
    const auto child = model.getLink(j.child_link_name);
    ChainBody b = body_of(*child);
    ictl::detail::validate_body(where, b);
    const std::string next = (it + 1) != joints.rend() ? (*(it + 1))->child_link_name : "";
    weld_subtree(where, *child, next, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), b);
    d.joints.push_back(c);
    d.bodies.push_back(b);
  }
  d.tool = tool;
  return d;
}

}  // namespace detail

/// The chain of a URDF file from link `base` to link `tip`, with the tool point `tool` in the
/// tip link's frame. Gravity is (0, 0, -9.81) in the base frame (URDF does not give it).
/// \throws std::invalid_argument when the file does not parse, a link is missing, a joint on the
///         way is floating or planar, a moving joint branches off the chain, or (in
///         ictl::ChainModel) a body is unphysical
inline ChainDescription load_chain(const std::string& path, const std::string& base,
                                   const std::string& tip,
                                   const Eigen::Vector3d& tool = Eigen::Vector3d::Zero()) {
  const ::urdf::ModelInterfaceSharedPtr model = ::urdf::parseURDFFile(path);
  if (!model) {
    ictl::detail::fail("ictl::urdf::load_chain: cannot parse ", path, " as URDF");
  }
  return detail::from_model(*model, path, base, tip, tool);
}

/// The same from URDF text.
inline ChainDescription load_chain_from_string(
    const std::string& xml, const std::string& base, const std::string& tip,
    const Eigen::Vector3d& tool = Eigen::Vector3d::Zero()) {
  const ::urdf::ModelInterfaceSharedPtr model = ::urdf::parseURDF(xml);
  if (!model) {
    ictl::detail::fail("ictl::urdf::load_chain_from_string: the text does not parse as URDF");
  }
  return detail::from_model(*model, "text", base, tip, tool);
}

}  // namespace ictl::urdf
