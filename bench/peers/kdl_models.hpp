// Benchmark and test peer: the 2-DOF arm of [AI] and the reconstructed ROTRADI as Orocos KDL chains
// (Debian liborocos-kdl-dev), for M, C qd and g by KDL's ChainDynParam and ChainIdSolver_RNE.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "ictl/models/rotradi.hpp"
#include "peers/arm_bodies.hpp"

namespace ictl_bench::kdl {

using ArmBodies = ictl_bench::ArmBodies;

/// The arm in its vertical plane (x to the side, y up), joints about z, angles from the downward
/// vertical: the closed form's x1 = x, x2 = y. KDL expresses a segment's inertia in its tip frame,
/// so each COM is given from the tip: (0, l - lc, 0).
inline KDL::Chain arm_chain(const ArmBodies& b = ArmBodies()) {
  KDL::Chain c;
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0, -b.l1, 0)),
                            KDL::RigidBodyInertia(b.m1, KDL::Vector(0, b.l1 - b.lc1, 0),
                                                  KDL::RotationalInertia(0, 0, b.I1))));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0, -b.l2, 0)),
                            KDL::RigidBodyInertia(b.m2, KDL::Vector(0, b.l2 - b.lc2, 0),
                                                  KDL::RotationalInertia(0, 0, b.I2))));
  return c;
}
inline KDL::Vector arm_gravity(const ArmBodies& b = ArmBodies()) { return KDL::Vector(0, -b.g, 0); }

/// ROTRADI: joint 1 about z, then d along x to joint 2; joints 2, 3 about the local x axis; links
/// hang along -z at q2 = q3 = 0. Body axes (a, b, c) = (x, -y, -z) of each link frame, so the
/// diagonal inertias go in unchanged; COMs are given from each segment's tip frame.
inline KDL::Chain rotradi_chain(
    const ictl::Rotradi<>::Parameters& p = ictl::Rotradi<>::Parameters()) {
  KDL::Chain c;
  c.addSegment(KDL::Segment(
      KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(p.d, 0, 0)),
      KDL::RigidBodyInertia(0.0, KDL::Vector(-p.d, 0, 0), KDL::RotationalInertia(0, 0, p.I1zz))));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotX), KDL::Frame(KDL::Vector(0, 0, -p.l2)),
                            KDL::RigidBodyInertia(p.m2, KDL::Vector(0, 0, p.l2 - p.lc2),
                                                  KDL::RotationalInertia(p.I2a, p.I2b, p.I2c))));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotX), KDL::Frame(KDL::Vector(0, 0, -p.l3)),
                            KDL::RigidBodyInertia(p.m3, KDL::Vector(0, 0, p.l3 - p.lc3),
                                                  KDL::RotationalInertia(p.I3a, p.I3b, p.I3c))));
  return c;
}
inline KDL::Vector rotradi_gravity(
    const ictl::Rotradi<>::Parameters& p = ictl::Rotradi<>::Parameters()) {
  return KDL::Vector(0, 0, -p.gravity);
}

/// M, C qd and g of a chain by ChainDynParam, with preallocated KDL arrays.
class Dynamics {
 public:
  Dynamics(const KDL::Chain& chain, const KDL::Vector& gravity)
      : chain_(chain),
        dyn_(chain_, gravity),
        n_(chain.getNrOfJoints()),
        q_(n_),
        qd_(n_),
        out_(n_),
        H_(n_) {}

  template <class V, class Mat>
  void inertia(const V& q, Mat& M) {
    load(q_, q);
    dyn_.JntToMass(q_, H_);
    for (unsigned i = 0; i < n_; ++i) {
      for (unsigned j = 0; j < n_; ++j) M(i, j) = H_(i, j);
    }
  }
  template <class V, class Out>
  void coriolis(const V& q, const V& qd, Out& c) {
    load(q_, q);
    load(qd_, qd);
    dyn_.JntToCoriolis(q_, qd_, out_);
    store(c);
  }
  template <class V, class Out>
  void gravity(const V& q, Out& g) {
    load(q_, q);
    dyn_.JntToGravity(q_, out_);
    store(g);
  }

 private:
  template <class V>
  static void load(KDL::JntArray& a, const V& v) {
    for (unsigned i = 0; i < a.rows(); ++i) a(i) = v(i);
  }
  template <class Out>
  void store(Out& o) const {
    for (unsigned i = 0; i < n_; ++i) o(i) = out_(i);
  }

  KDL::Chain chain_;
  KDL::ChainDynParam dyn_;
  unsigned n_;
  KDL::JntArray q_, qd_, out_;
  KDL::JntSpaceInertiaMatrix H_;
};

/// Inverse dynamics M qdd + C qd + g by recursive Newton-Euler, preallocated.
class InverseDynamics {
 public:
  InverseDynamics(const KDL::Chain& chain, const KDL::Vector& gravity)
      : chain_(chain),
        rne_(chain_, gravity),
        n_(chain.getNrOfJoints()),
        q_(n_),
        qd_(n_),
        qdd_(n_),
        tau_(n_),
        wrenches_(chain.getNrOfSegments(), KDL::Wrench::Zero()) {}

  template <class V, class Out>
  void torque(const V& q, const V& qd, const V& qdd, Out& tau) {
    for (unsigned i = 0; i < n_; ++i) {
      q_(i) = q(i);
      qd_(i) = qd(i);
      qdd_(i) = qdd(i);
    }
    rne_.CartToJnt(q_, qd_, qdd_, wrenches_, tau_);
    for (unsigned i = 0; i < n_; ++i) tau(i) = tau_(i);
  }

 private:
  KDL::Chain chain_;
  KDL::ChainIdSolver_RNE rne_;
  unsigned n_;
  KDL::JntArray q_, qd_, qdd_, tau_;
  KDL::Wrenches wrenches_;
};

}  // namespace ictl_bench::kdl
