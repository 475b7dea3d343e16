// A serial chain of N revolute or prismatic joints as a model of the library: the one model concept
// (docs/design.md) that the closed forms satisfy too, so both controllers and the simulator take
// it.
//
// Frames. Joint k's frame is placed in body k-1's frame (the base for k = 0) by a fixed rotation
// R_f,k and translation p_k, then turned about (or moved along) its axis a_k by q_k; body k has
// joint k's frame. The tool point t is fixed in the last body's frame; the task coordinates are
// x = S x_world for a selection S (M x 3, orthonormal rows).
//
// Kinematics (world frame, from the workspace of one q): origins o_k, axes z_k, rotations R0_k;
// J_k = S z_k x (t - o_k) (revolute) or S z_k (prismatic); (dJ/dq qd) qd from the velocity-product
// accelerations of the frames.
//
// Dynamics (body frames): recursive Newton-Euler (Featherstone 2008, ch. 5) for M qdd + C qd + g,
// C qd (qdd = 0, no gravity) and g (qd = qdd = 0); the composite-rigid-body algorithm (ch. 6) for
// M. Every body enters by its 10 inertial parameters about its own origin, pi_k = (m, m c, I_o)
// with I_o = (Ixx, Ixy, Ixz, Iyy, Iyz, Izz) the inertia about the body origin, so the same
// recursions run at any parameter vector theta_d (10 N entries, body by body) and the dynamic
// regressor (Atkeson, An and Hollerbach 1986) has Y_d theta_d = M qdd + C qd + g exactly: tau_i =
// sum_{k >= i} (X_{k<-i} s_i)^T A_k(w_k, dw_k, a_k) pi_k, with A_k the 6 x 10 map from a body's
// parameters to its wrench.
//
// Kinematic parameters (Property 1 of [AI] for any chain). The tool position is
// x = S [sum_k R0_{k-1} p_k + R0_{N-1} t] (+ prismatic strokes), linear in the fixed translations.
// The user declares R of their components uncertain, theta_k,r = d_r . p_{j(r)} along a unit
// direction d_r in the frame the translation is given in; the rest is known. Then
//   J(q, theta_k) qd = Y_k(q, qd) theta_k + v_0(q, qd),  Y_k(:, r) = S (w_{j-1} x R0_{j-1} d_r),
// with w_{j-1} the angular velocity of the frame the translation is fixed in, and v_0 the known
// part (zero when everything is uncertain, as in the papers' closed forms). Likewise
// Y_e(q, f_e) theta_k + e_0 = J^T(q, theta_k) f_e with Y_e(i, r) = f_e . S (z_i x R0_{j-1} d_r) for
// the revolute joints i upstream of the translation. The dynamics are evaluated at the nominal
// geometry: exact when only the tool offset is uncertain, an approximation when link translations
// are (docs/theory.md).
//
// Certified bounds ([SS] Properties 1-2). For joint i, a vector fixed in a frame that turns only
// about axes parallel to z_i keeps its component perpendicular to z_i; any other vector is bounded
// by its length. Summing along the chain: B_Ji = |t - o_i|_perp bound (1 for a prismatic joint),
// B_gi = g_i sum_{b >= i} m_b |c_b - o_i|_perp bound, with g_i = |g x z_i| when z_i is constant in
// the world (every upstream revolute axis parallel to it) and |g| otherwise (|g . z_i| and |g| for
// a prismatic joint, times the mass it carries). Prismatic strokes enter through their limits.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

#include "ictl/core/linalg.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"
#include "ictl/models/chain/description.hpp"
#include "ictl/models/friction.hpp"

namespace ictl {

/// A component of one of the chain's fixed translations declared uncertain, a kinematic parameter
/// of the adaptive law: the translation into the frame of joint `frame` (its name) or of the tool
/// ("tool"), along the unit `direction` in the frame that translation is given in (the moving body
/// before it, after fixed joints are merged).
struct UncertainTranslation {
  std::string frame;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

/// The 10 inertial parameters of a body about its own origin: (m, m c, Ixx, Ixy, Ixz, Iyy, Iyz,
/// Izz) with I the inertia about the origin, from mass, COM and inertia about the COM.
inline Eigen::Matrix<double, 10, 1> inertial_parameters(const ChainBody& b) {
  const Eigen::Vector3d& c = b.com;
  const Eigen::Matrix3d Io =
      b.inertia + b.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  Eigen::Matrix<double, 10, 1> pi;
  pi << b.mass, b.mass * c, Io(0, 0), Io(0, 1), Io(0, 2), Io(1, 1), Io(1, 2), Io(2, 2);
  return pi;
}

template <typename Scalar_, int N, int M = 3, int R = 0>
class ChainModel {
 public:
  using Scalar = Scalar_;
  static constexpr int kDof = N;
  static constexpr int kTaskDim = M;
  static constexpr int kKinParams = R;
  static constexpr int kDynParams = 10 * N;
  static_assert(N >= 1 && M >= 1 && M <= 3 && R >= 0, "N >= 1 joints, 1 <= M <= 3 coordinates");

  using Vec3 = Vector<Scalar, 3>;
  using Mat3 = Matrix<Scalar, 3, 3>;
  using JointVector = Vector<Scalar, N>;
  using JointMatrix = Matrix<Scalar, N, N>;
  using TaskVector = Vector<Scalar, M>;
  using Jacobian = Matrix<Scalar, M, N>;
  using KinParams = Vector<Scalar, R>;
  using DynParams = Vector<Scalar, 10 * N>;
  using KinRegressor = Matrix<Scalar, M, R>;
  using DynRegressor = Matrix<Scalar, N, 10 * N>;
  using ContactRegressor = Matrix<Scalar, N, R>;
  using TaskMap = Matrix<Scalar, M, 3>;
  using Friction = JointFriction<Scalar, N>;

  /// Everything of one configuration that the functions share, computed once by workspace(q).
  struct Workspace {
    std::array<Mat3, N> Rl;  ///< joint k's frame in body k-1's frame
    std::array<Vec3, N> p;   ///< its origin there (prismatic: with the stroke)
    std::array<Mat3, N> R0;  ///< joint k's frame in the base frame
    std::array<Vec3, N> o;   ///< its origin in the base frame (nominal geometry)
    std::array<Vec3, N> z;   ///< its axis in the base frame
    Vec3 tool;               ///< the tool point in the base frame (nominal geometry)
  };

  /// Sampled extremes of |g_i| and ||J_i^T||, beside the certified bounds (for information).
  struct SampledBounds {
    JointVector gravity = JointVector::Zero();
    JointVector jacobian = JointVector::Zero();
  };

  /// A chain with a 3-D position task (S = identity) and no uncertain translation.
  explicit ChainModel(const ChainDescription& description)
      : ChainModel(description, TaskMap::Identity(), {}) {
    static_assert(M == 3, "give the task map for a task of fewer than 3 coordinates");
  }

  /// \param description joints and bodies (fixed joints are merged, every value is checked)
  /// \param task        S: the task coordinates x = S x_world (orthonormal rows)
  /// \param uncertain   the R translation components theta_k of the adaptive law
  /// \throws std::invalid_argument naming the joint or body and the reason, or a joint count other
  ///         than N
  ChainModel(const ChainDescription& description, const TaskMap& task,
             const std::array<UncertainTranslation, R>& uncertain)
      : S_(task) {
    const ChainDescription d = normalize(description);
    const std::string where = detail::chain_where(d);
    name_ = d.name;
    if (static_cast<int>(d.joints.size()) != N) {
      detail::fail(where, ": ", d.joints.size(), " moving joints, but the model has N = ", N);
    }
    if (!S_.allFinite() ||
        (S_ * S_.transpose() - Matrix<Scalar, M, M>::Identity()).cwiseAbs().maxCoeff() > 1e-12) {
      detail::fail(where, ": the task map S must have orthonormal rows");
    }
    JointVector viscous, coulomb;
    for (int k = 0; k < N; ++k) {
      const ChainJoint& j = d.joints[k];
      joint_names_[k] = j.name;
      body_names_[k] = d.bodies[k].name;
      prismatic_[k] = j.kind == JointKind::prismatic;
      axis_[k] = j.axis.cast<Scalar>();
      Rf_[k] = j.rotation.cast<Scalar>();
      pf_[k] = j.translation.cast<Scalar>();
      const Mat3 K = skew(axis_[k]);
      B1_[k] = Rf_[k] * K;
      B2_[k] = Rf_[k] * K * K;
      coordinate_axis_[k] = -1;  // the axis along x, y or z: a cheaper rotation and world axis
      for (int c = 0; c < 3; ++c) {
        if (axis_[k] == Vec3::Unit(c)) {
          coordinate_axis_[k] = c;
        }
      }
      lower_(k) = Scalar(j.lower);
      upper_(k) = Scalar(j.upper);
      viscous(k) = Scalar(j.viscous);
      coulomb(k) = Scalar(j.coulomb);
      armature_(k) = Scalar(j.armature);
      theta_d_.template segment<10>(10 * k) = inertial_parameters(d.bodies[k]).cast<Scalar>();
    }
    friction_ = Friction(viscous, coulomb, coulomb);
    tool_ = d.tool.cast<Scalar>();
    tool_R_ = d.tool_rotation.cast<Scalar>();
    gravity_ = d.gravity.cast<Scalar>();
    for (int r = 0; r < R; ++r) {
      const UncertainTranslation& u = uncertain[r];
      int j = -1;
      if (u.frame == "tool") {
        j = N;
      }
      for (int k = 0; k < N; ++k) {
        if (joint_names_[k] == u.frame) {
          j = k;
        }
      }
      if (j < 0) {
        detail::fail(where, ": uncertain translation ", r + 1, ": no moving joint named '", u.frame,
                     "' (or 'tool')");
      }
      if (!u.direction.allFinite() || !(u.direction.norm() > 1e-12)) {
        detail::fail(where, ": uncertain translation ", r + 1, " ('", u.frame,
                     "'): the direction is zero");
      }
      frame_of_[r] = j;
      direction_[r] = u.direction.normalized().cast<Scalar>();
      const Vec3& p = j == N ? tool_ : pf_[j];
      theta_k_(r) = direction_[r].dot(p);
      for (int s = 0; s < r; ++s) {
        if (frame_of_[s] == j && std::abs(direction_[s].dot(direction_[r])) > 1e-12) {
          detail::fail(where, ": uncertain translations ", s + 1, " and ", r + 1, " ('", u.frame,
                       "') must have orthogonal directions");
        }
      }
    }
    // Which axes stay fixed in the base frame: every upstream revolute axis parallel (at q = 0).
    const Workspace w0 = workspace(JointVector::Zero());
    for (int i = 0; i < N; ++i) {
      constant_axis_[i] = true;
      for (int k = 0; k < i; ++k) {
        if (!prismatic_[k] && w0.z[k].cross(w0.z[i]).norm() > 1e-12) {
          constant_axis_[i] = false;
        }
      }
    }
    compute_bounds(w0);
    validate(theta_k_, theta_d_, where.c_str(), "the bodies' parameters", "the bodies' parameters");
  }

  const std::string& name() const { return name_; }
  const std::string& joint_name(int k) const { return joint_names_[k]; }
  const std::string& body_name(int k) const { return body_names_[k]; }
  bool prismatic(int k) const { return prismatic_[k]; }
  /// Which joints are prismatic (what the pose law's budget T' leaves unreduced).
  const std::array<bool, N>& prismatic_joints() const { return prismatic_; }
  const JointVector& lower_limits() const { return lower_; }
  const JointVector& upper_limits() const { return upper_; }
  const Friction& friction() const { return friction_; }
  /// The rotor inertias reflected to the joints (ChainJoint::armature), part of M(q) at every
  /// theta_d: a known part, not a parameter the adaptive law estimates (Y_d leaves it out).
  const JointVector& armature() const { return armature_; }
  /// The same chain with another plant friction (e.g. JointFriction::with_sigmoid for the Panda).
  ChainModel with_friction(const Friction& friction) const {
    ChainModel c = *this;
    c.friction_ = friction;
    return c;
  }
  const TaskMap& task_map() const { return S_; }
  const Vec3& gravity_vector() const { return gravity_; }
  /// theta_k at the description's geometry and theta_d of its bodies (10 per body, see the header).
  const KinParams& kinematic_parameters() const { return theta_k_; }
  const DynParams& dynamic_parameters() const { return theta_d_; }

  // --- The workspace of one configuration -------------------------------------------------------

  Workspace workspace(const JointVector& q) const noexcept {
    Workspace w;
    for (int k = 0; k < N; ++k) {
      if (prismatic_[k]) {
        w.Rl[k] = Rf_[k];
        w.p[k] = pf_[k] + Rf_[k] * axis_[k] * q(k);
      } else {
        const Scalar s = std::sin(q(k)), c = std::cos(q(k));
        const int a = coordinate_axis_[k];
        if (a >= 0) {  // Rf Rot(e_a, q): two columns turn in their plane, the third stays
          const int i = (a + 1) % 3, j = (a + 2) % 3;
          w.Rl[k].col(a) = Rf_[k].col(a);
          w.Rl[k].col(i) = c * Rf_[k].col(i) + s * Rf_[k].col(j);
          w.Rl[k].col(j) = c * Rf_[k].col(j) - s * Rf_[k].col(i);
        } else {
          w.Rl[k] = Rf_[k] + s * B1_[k] + (Scalar(1) - c) * B2_[k];  // Rf Rot(a, q), Rodrigues
        }
        w.p[k] = pf_[k];
      }
      if (k == 0) {
        w.R0[0] = w.Rl[0];
        w.o[0] = w.p[0];
      } else {
        w.R0[k] = w.R0[k - 1] * w.Rl[k];
        w.o[k] = w.o[k - 1] + w.R0[k - 1] * w.p[k];
      }
      w.z[k] = coordinate_axis_[k] >= 0 ? Vec3(w.R0[k].col(coordinate_axis_[k]))
                                        : Vec3(w.R0[k] * axis_[k]);
    }
    w.tool = w.o[N - 1] + w.R0[N - 1] * tool_;
    return w;
  }

  // --- Kinematics at the nominal geometry (the plant) ------------------------------------------

  TaskVector position(const Workspace& w) const noexcept { return S_ * w.tool; }

  Jacobian jacobian(const Workspace& w) const noexcept { return jacobian_at(w, w.o, w.tool); }

  TaskVector jacobian_dot_qdot(const Workspace& w, const JointVector& qd) const noexcept {
    return jacobian_dot_qdot_at(w, qd, w.o, w.tool);
  }

  // --- The tool frame's orientation (the pose tasks; docs/equations.md, "Orientation error") ---

  /// R(q): the tool frame in the base frame (the last joint's frame turned by
  /// ChainDescription::tool_rotation).
  Mat3 orientation(const Workspace& w) const noexcept { return w.R0[N - 1] * tool_R_; }

  /// J_omega with omega = J_omega qd, the tool frame's angular velocity in the base frame: z_k for
  /// a revolute joint, 0 for a prismatic one. Every column is a unit vector or zero, so
  /// |J_omega,ji| <= 1 and ||J_omega,i^T|| <= 1 at every q: the certified bound of the angular
  /// rows.
  Matrix<Scalar, 3, N> angular_jacobian(const Workspace& w) const noexcept {
    Matrix<Scalar, 3, N> J;
    for (int k = 0; k < N; ++k) {
      J.col(k) = prismatic_[k] ? Vec3(Vec3::Zero()) : w.z[k];
    }
    return J;
  }

  /// (dJ_omega/dt) qd = sum_k omega_{k-1} x z_k qd_k over the revolute joints (omega_{k-1} the
  /// angular velocity of the frame joint k turns in): the tool frame's angular acceleration at
  /// qdd = 0.
  Vec3 angular_jacobian_dot_qdot(const Workspace& w, const JointVector& qd) const noexcept {
    Vec3 omega = Vec3::Zero(), alpha = Vec3::Zero();
    for (int k = 0; k < N; ++k) {
      if (!prismatic_[k]) {
        const Vec3 zq = w.z[k] * qd(k);
        alpha += omega.cross(zq);
        omega += zq;
      }
    }
    return alpha;
  }

  // --- Kinematics at theta_k (the adaptive law's estimate) -------------------------------------

  TaskVector position(const Workspace& w, const KinParams& th) const noexcept {
    Origins g = origins(w, th);
    return S_ * g.tool;
  }
  Jacobian jacobian(const Workspace& w, const KinParams& th) const noexcept {
    const Origins g = origins(w, th);
    return jacobian_at(w, g.o, g.tool);
  }
  TaskVector jacobian_dot_qdot(const Workspace& w, const JointVector& qd,
                               const KinParams& th) const noexcept {
    const Origins g = origins(w, th);
    return jacobian_dot_qdot_at(w, qd, g.o, g.tool);
  }

  /// Y_k with Y_k theta_k + known_velocity = J(q, theta_k) qd.
  KinRegressor kinematic_regressor(const Workspace& w, const JointVector& qd) const noexcept {
    KinRegressor Y;
    if constexpr (R > 0) {
      std::array<Vec3, N + 1> omega;  // omega[j]: angular velocity of frame j - 1
      omega[0].setZero();
      for (int k = 0; k < N; ++k) {
        omega[k + 1] = prismatic_[k] ? omega[k] : Vec3(omega[k] + w.z[k] * qd(k));
      }
      for (int r = 0; r < R; ++r) {
        const int j = frame_of_[r];
        Y.col(r) = S_ * omega[j].cross(frame_rotation(w, j) * direction_[r]);
      }
    }
    return Y;
  }
  /// The part of J qd no uncertain translation enters: J(q, theta_k) qd - Y_k theta_k.
  TaskVector known_velocity(const Workspace& w, const JointVector& qd) const noexcept {
    return jacobian(w) * qd - detail::product(kinematic_regressor(w, qd), theta_k_);
  }
  /// The part of J^T f_e no uncertain translation enters: J^T(q, theta_k) f_e - Y_e theta_k.
  JointVector known_contact_torque(const Workspace& w, const TaskVector& fe) const noexcept {
    return jacobian(w).transpose() * fe - detail::product(contact_regressor(w, fe), theta_k_);
  }
  /// Y_e with Y_e theta_k + known_contact_torque = J^T(q, theta_k) f_e.
  ContactRegressor contact_regressor(const Workspace& w, const TaskVector& fe) const noexcept {
    ContactRegressor Y = ContactRegressor::Zero();
    if constexpr (R > 0) {
      const Vec3 f = S_.transpose() * fe;
      for (int r = 0; r < R; ++r) {
        const int j = frame_of_[r];
        const Vec3 v = frame_rotation(w, j) * direction_[r];
        for (int i = 0; i < j; ++i) {
          if (!prismatic_[i]) {
            Y(i, r) = f.dot(w.z[i].cross(v));
          }
        }
      }
    }
    return Y;
  }

  // --- Dynamics at the description's parameters (the plant) ------------------------------------

  JointMatrix inertia(const Workspace& w) const noexcept { return inertia(w, theta_d_); }
  JointVector coriolis(const Workspace& w, const JointVector& qd) const noexcept {
    return coriolis(w, qd, theta_d_);
  }
  JointVector gravity(const Workspace& w) const noexcept { return gravity(w, theta_d_); }
  /// M qdd + C qd + g (recursive Newton-Euler).
  JointVector inverse_dynamics(const Workspace& w, const JointVector& qd,
                               const JointVector& qdd) const noexcept {
    return inverse_dynamics(w, qd, qdd, theta_d_);
  }
  /// U with g = dU/dq: -sum_k m_k g . c_k in the base frame.
  Scalar potential_energy(const Workspace& w) const noexcept {
    Scalar u(0);
    for (int k = 0; k < N; ++k) {
      const auto pi = theta_d_.template segment<10>(10 * k);
      u -= gravity_.dot(pi(0) * w.o[k] + w.R0[k] * pi.template segment<3>(1));
    }
    return u;
  }

  // --- Dynamics at theta_d (10 per body) --------------------------------------------------------

  JointVector inverse_dynamics(const Workspace& w, const JointVector& qd, const JointVector& qdd,
                               const DynParams& th) const noexcept {
    return rnea(w, qd, qdd, th, true) + armature_.cwiseProduct(qdd);
  }
  /// C(q, qd) qd: Newton-Euler with qdd = 0 and no gravity.
  JointVector coriolis(const Workspace& w, const JointVector& qd,
                       const DynParams& th) const noexcept {
    return rnea(w, qd, JointVector::Zero(), th, false);
  }
  /// g(q): the gravity pass alone (no velocities, no accelerations).
  JointVector gravity(const Workspace& w, const DynParams& th) const noexcept {
    std::array<Vec3, N> a, f, n;
    Vec3 a_prev = -gravity_;
    for (int k = 0; k < N; ++k) {
      a[k] = w.Rl[k].transpose() * a_prev;
      a_prev = a[k];
      const auto pi = th.template segment<10>(10 * k);
      f[k] = pi(0) * a[k];
      n[k] = Vec3(pi(1), pi(2), pi(3)).cross(a[k]);
    }
    return backward(w, f, n);
  }

  /// M(q) by the composite-rigid-body algorithm.
  JointMatrix inertia(const Workspace& w, const DynParams& th) const noexcept {
    std::array<Scalar, N> m;
    std::array<Vec3, N> h;
    std::array<Mat3, N> I;
    for (int k = 0; k < N; ++k) {
      const auto pi = th.template segment<10>(10 * k);
      m[k] = pi(0);
      h[k] = pi.template segment<3>(1);
      I[k] = inertia_matrix(pi);
    }
    for (int k = N - 1; k > 0; --k) {  // composite of the subtree k into body k - 1
      const Mat3& Rk = w.Rl[k];
      const Vec3& p = w.p[k];
      const Vec3 hr = Rk * h[k];
      m[k - 1] += m[k];
      h[k - 1] += hr + m[k] * p;
      // R I R^T - m [p]x^2 - [p]x [Rh]x - [Rh]x [p]x, the last three written out (symmetric):
      // m (|p|^2 E - p p^T) + 2 (p . Rh) E - p (Rh)^T - (Rh) p^T.
      Mat3 shift = -(m[k] * p + hr) * p.transpose() - p * hr.transpose();
      shift.diagonal().array() += m[k] * p.squaredNorm() + Scalar(2) * p.dot(hr);
      I[k - 1] += Rk * I[k] * Rk.transpose() + shift;
    }
    JointMatrix Mq;
    for (int j = 0; j < N; ++j) {
      const Vec3& a = axis_[j];
      Vec3 f = prismatic_[j] ? Vec3(m[j] * a) : Vec3(a.cross(h[j]));
      Vec3 n = prismatic_[j] ? Vec3(h[j].cross(a)) : Vec3(I[j] * a);
      Mq(j, j) = prismatic_[j] ? a.dot(f) : a.dot(n);
      for (int i = j; i > 0; --i) {  // the wrench carried to each ancestor frame
        f = w.Rl[i] * f;
        n = w.Rl[i] * n + w.p[i].cross(f);
        const int k = i - 1;
        Mq(k, j) = Mq(j, k) = prismatic_[k] ? axis_[k].dot(f) : axis_[k].dot(n);
      }
    }
    Mq.diagonal() += armature_;
    return Mq;
  }

  /// Y_d with Y_d theta_d + A qdd = M qdd + C qd + g (A = diag(armature), known), columns
  /// 10k..10k+9 for body k (see the header).
  DynRegressor dynamic_regressor(const Workspace& w, const JointVector& qd,
                                 const JointVector& qdd) const noexcept {
    const Kinematics kin = forward(w, qd, qdd, true);
    DynRegressor Y = DynRegressor::Zero();
    for (int k = 0; k < N; ++k) {
      // A_k: rows 0-2 the force, 3-5 the moment about the body origin, per parameter.
      const Vec3& om = kin.w[k];
      const Vec3& al = kin.dw[k];
      const Vec3& ac = kin.a[k];
      Matrix<Scalar, 6, 10> A = Matrix<Scalar, 6, 10>::Zero();
      A.template block<3, 1>(0, 0) = ac;
      A.template block<3, 3>(0, 1) = skew(al) + skew(om) * skew(om);
      A.template block<3, 3>(3, 1) = -skew(ac);
      A.template block<3, 6>(3, 4) = inertia_map(al) + skew(om) * inertia_map(om);
      // Joint i's motion axis carried into frame k: s = (angular; linear at the origin).
      for (int i = 0; i <= k; ++i) {
        Vec3 sw = prismatic_[i] ? Vec3::Zero() : axis_[i];
        Vec3 sv = prismatic_[i] ? axis_[i] : Vec3::Zero();
        for (int l = i + 1; l <= k; ++l) {
          sv = w.Rl[l].transpose() * (sv + sw.cross(w.p[l]));
          sw = w.Rl[l].transpose() * sw;
        }
        Y.template block<1, 10>(i, 10 * k) =
            sv.transpose() * A.template topRows<3>() + sw.transpose() * A.template bottomRows<3>();
      }
    }
    return Y;
  }

  // --- The design check's bounds ([SS] Properties 1-2) ----------------------------------------

  /// B_gi with |g_i(q)| <= B_gi for every q within the prismatic limits (see the header).
  const JointVector& gravity_bound() const { return B_g_; }
  /// B_Ji with ||J_i^T(q)|| <= B_Ji for every q within the prismatic limits.
  const JointVector& jacobian_bound() const { return B_J_; }
  /// Where both bounds hold: |q_i| <= bounds_range()_i, the larger of the |limits| of a prismatic
  /// joint whose stroke enters them (it moves the tool or a body away from an upstream axis);
  /// infinite for any other joint (every angle of a revolute one is covered).
  const JointVector& bounds_range() const { return range_; }

  /// The largest |g_i| and ||J_i^T|| over `samples` configurations drawn uniformly within the
  /// limits ([-pi, pi] for an unlimited revolute joint, [-1, 1] m for an unlimited prismatic one).
  SampledBounds sampled_bounds(int samples = 100000, std::uint64_t seed = 1) const {
    SampledBounds b;
    std::uint64_t s = seed;
    auto uniform = [&s]() {
      std::uint64_t z = (s += 0x9E3779B97F4A7C15ULL);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    JointVector lo, hi;
    for (int k = 0; k < N; ++k) {
      const Scalar wide = prismatic_[k] ? Scalar(1) : Scalar(M_PI);
      lo(k) = std::isfinite(lower_(k)) ? lower_(k) : -wide;
      hi(k) = std::isfinite(upper_(k)) ? upper_(k) : wide;
    }
    for (int n = 0; n < samples; ++n) {
      JointVector q;
      for (int k = 0; k < N; ++k) {
        q(k) = lo(k) + (hi(k) - lo(k)) * Scalar(uniform());
      }
      const Workspace w = workspace(q);
      b.gravity = b.gravity.cwiseMax(gravity(w).cwiseAbs());
      b.jacobian = b.jacobian.cwiseMax(jacobian(w).colwise().norm().transpose());
    }
    return b;
  }

  /// Throws std::invalid_argument unless theta_k is finite and theta_d describes physical bodies
  /// that give a positive definite M: every body's pseudo-inertia [1/2 tr(I_o) E - I_o, h; h^T, m]
  /// positive semi-definite (Wensing, Kim and Slotine 2017: physical consistency), and M(q,
  /// theta_d) positive definite at q = 0 and at 64 seeded configurations within the limits (a
  /// chain of point masses on a joint's axis can be consistent and still leave M singular).
  void validate(const KinParams& theta_k, const DynParams& theta_d, const char* where,
                const char* kin_name = "theta_k", const char* dyn_name = "theta_d") const {
    detail::require_all_finite(where, kin_name, theta_k);
    detail::require_all_finite(where, dyn_name, theta_d);
    for (int k = 0; k < N; ++k) {
      const auto pi = theta_d.template segment<10>(10 * k);
      const Mat3 Io = inertia_matrix(pi);
      Matrix<Scalar, 4, 4> J;
      J.template topLeftCorner<3, 3>() = Scalar(0.5) * Io.trace() * Mat3::Identity() - Io;
      J.template topRightCorner<3, 1>() = pi.template segment<3>(1);
      J.template bottomLeftCorner<1, 3>() = pi.template segment<3>(1).transpose();
      J(3, 3) = pi(0);
      const Scalar smallest = linalg::symmetric_eigenvalues(J)(0);
      if (!(pi(0) > 0) || smallest < -Scalar(1e-12) * std::max(Scalar(1), J.norm())) {
        detail::fail(where, ": ", dyn_name, " entries ", 10 * k + 1, "-", 10 * k + 10, " (body '",
                     body_names_[k], "') are not physically consistent: mass ", pi(0),
                     ", smallest eigenvalue of the pseudo-inertia ", smallest);
      }
    }
    std::uint64_t s = 12345;
    for (int n = 0; n <= 64; ++n) {
      JointVector q = JointVector::Zero();
      for (int k = 0; n > 0 && k < N; ++k) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        const Scalar u = Scalar(static_cast<double>(s >> 11) * 0x1.0p-53);
        const Scalar lo = std::isfinite(lower_(k)) ? lower_(k) : Scalar(-M_PI);
        const Scalar hi = std::isfinite(upper_(k)) ? upper_(k) : Scalar(M_PI);
        q(k) = lo + (hi - lo) * u;
      }
      if (!linalg::positive_definite(inertia(workspace(q), theta_d))) {
        detail::fail(where, ": ", dyn_name,
                     " gives an inertia matrix M(q) that is not positive "
                     "definite at q = (",
                     q.transpose(), ")");
      }
    }
  }

 private:
  struct Origins {
    std::array<Vec3, N> o;
    Vec3 tool;
  };
  struct Kinematics {
    std::array<Vec3, N> w, dw,
        a;  // body frames: angular velocity, acceleration, origin acceleration
  };

  static Mat3 skew(const Vec3& v) {
    Mat3 K;
    K << 0, -v(2), v(1), v(2), 0, -v(0), -v(1), v(0), 0;
    return K;
  }
  // I_o from (Ixx, Ixy, Ixz, Iyy, Iyz, Izz) = pi(4..9).
  template <class Pi>
  static Mat3 inertia_matrix(const Pi& pi) {
    Mat3 I;
    I << pi(4), pi(5), pi(6), pi(5), pi(7), pi(8), pi(6), pi(8), pi(9);
    return I;
  }
  // L(v) with I_o v = L(v) (Ixx, Ixy, Ixz, Iyy, Iyz, Izz).
  static Matrix<Scalar, 3, 6> inertia_map(const Vec3& v) {
    Matrix<Scalar, 3, 6> L;
    L << v(0), v(1), v(2), 0, 0, 0, 0, v(0), 0, v(1), v(2), 0, 0, 0, v(0), 0, v(1), v(2);
    return L;
  }

  // The rotation of the frame translation j is given in (body j - 1; the base for j = 0).
  static Mat3 frame_rotation(const Workspace& w, int j) {
    return j == 0 ? Mat3(Mat3::Identity()) : w.R0[j - 1];
  }

  // Origins and tool point with the uncertain translations at theta_k.
  Origins origins(const Workspace& w, const KinParams& th) const noexcept {
    std::array<Vec3, N + 1> dp;  // the change of each translation, in its own frame
    for (int j = 0; j <= N; ++j) {
      dp[j].setZero();
    }
    for (int r = 0; r < R; ++r) {
      dp[frame_of_[r]] += (th(r) - theta_k_(r)) * direction_[r];
    }
    Origins g;
    for (int k = 0; k < N; ++k) {
      const Vec3 pk = w.p[k] + dp[k];
      g.o[k] = k == 0 ? pk : Vec3(g.o[k - 1] + w.R0[k - 1] * pk);
    }
    g.tool = g.o[N - 1] + w.R0[N - 1] * (tool_ + dp[N]);
    return g;
  }

  Jacobian jacobian_at(const Workspace& w, const std::array<Vec3, N>& o,
                       const Vec3& tool) const noexcept {
    Matrix<Scalar, 3, N> Jw;
    for (int k = 0; k < N; ++k) {
      Jw.col(k) = prismatic_[k] ? w.z[k] : Vec3(w.z[k].cross(tool - o[k]));
    }
    return S_ * Jw;
  }

  TaskVector jacobian_dot_qdot_at(const Workspace& w, const JointVector& qd,
                                  const std::array<Vec3, N>& o, const Vec3& tool) const noexcept {
    Vec3 omega = Vec3::Zero(), alpha = Vec3::Zero(), acc = Vec3::Zero(), prev = Vec3::Zero();
    for (int k = 0; k < N; ++k) {
      const Vec3 d = o[k] - prev;
      acc += alpha.cross(d) + omega.cross(omega.cross(d));
      const Vec3 zq = w.z[k] * qd(k);
      if (prismatic_[k]) {
        acc += Scalar(2) * omega.cross(zq);
      } else {
        alpha += omega.cross(zq);
        omega += zq;
      }
      prev = o[k];
    }
    const Vec3 d = tool - prev;
    acc += alpha.cross(d) + omega.cross(omega.cross(d));
    return S_ * acc;
  }

  // Forward pass of Newton-Euler in body frames; gravity as an upward acceleration of the base.
  Kinematics forward(const Workspace& w, const JointVector& qd, const JointVector& qdd,
                     bool with_gravity) const noexcept {
    Kinematics kin;
    Vec3 w_prev = Vec3::Zero(), dw_prev = Vec3::Zero();
    Vec3 a_prev = with_gravity ? Vec3(-gravity_) : Vec3::Zero();
    for (int k = 0; k < N; ++k) {
      const Mat3 Rt = w.Rl[k].transpose();
      const Vec3& p = w.p[k];
      const Vec3 a_origin = Rt * (a_prev + dw_prev.cross(p) + w_prev.cross(w_prev.cross(p)));
      const Vec3 wk = Rt * w_prev;
      const Vec3 sd = axis_[k] * qd(k);
      const Vec3 sdd = axis_[k] * qdd(k);
      if (prismatic_[k]) {
        kin.w[k] = wk;
        kin.dw[k] = Rt * dw_prev;
        kin.a[k] = a_origin + Scalar(2) * wk.cross(sd) + sdd;
      } else {
        kin.w[k] = wk + sd;
        kin.dw[k] = Rt * dw_prev + sdd + wk.cross(sd);
        kin.a[k] = a_origin;
      }
      w_prev = kin.w[k];
      dw_prev = kin.dw[k];
      a_prev = kin.a[k];
    }
    return kin;
  }

  // Backward pass: body wrenches about their origins carried to the base, projected on the axes.
  JointVector backward(const Workspace& w, std::array<Vec3, N>& f,
                       std::array<Vec3, N>& n) const noexcept {
    JointVector tau;
    for (int k = N - 1; k >= 0; --k) {
      tau(k) = prismatic_[k] ? axis_[k].dot(f[k]) : axis_[k].dot(n[k]);
      if (k > 0) {
        const Vec3 fr = w.Rl[k] * f[k];
        f[k - 1] += fr;
        n[k - 1] += w.Rl[k] * n[k] + w.p[k].cross(fr);
      }
    }
    return tau;
  }

  JointVector rnea(const Workspace& w, const JointVector& qd, const JointVector& qdd,
                   const DynParams& th, bool with_gravity) const noexcept {
    const Kinematics kin = forward(w, qd, qdd, with_gravity);
    std::array<Vec3, N> f, n;
    for (int k = 0; k < N; ++k) {
      const auto pi = th.template segment<10>(10 * k);
      const Vec3 h(pi(1), pi(2), pi(3));
      const Mat3 I = inertia_matrix(pi);
      const Vec3& om = kin.w[k];
      f[k] = pi(0) * kin.a[k] + kin.dw[k].cross(h) + om.cross(om.cross(h));
      n[k] = I * kin.dw[k] + om.cross(I * om) + h.cross(kin.a[k]);
    }
    return backward(w, f, n);
  }

  // The certified bounds of the header comment.
  void compute_bounds(const Workspace& w0) {
    range_.setConstant(std::numeric_limits<Scalar>::infinity());
    for (int i = 0; i < N; ++i) {
      const Vec3 zi = w0.z[i];
      auto perp = [&zi](const Vec3& v) { return (v - zi * zi.dot(v)).norm(); };
      // Walking out from joint i: vectors fixed in frames that only turn about axes parallel to
      // z_i keep their perpendicular part; after the first other revolute joint, full lengths.
      bool parallel = true;
      Scalar reach = 0;   // bound on |o_k - o_i|_perp so far
      Scalar moment = 0;  // sum_b m_b bound on |c_b - o_i|_perp
      for (int k = i; k < N; ++k) {
        if (k > i) {
          const Vec3 pk = w0.R0[k - 1] * pf_[k];  // at q = 0, in the base frame
          reach += parallel ? perp(pk) : pk.norm();
          if (prismatic_[k]) {
            const Scalar stroke = std::max(std::abs(lower_(k)), std::abs(upper_(k)));
            const Vec3 ak = w0.R0[k - 1] * Rf_[k] * axis_[k];
            const Scalar lever = parallel ? perp(ak) : Scalar(1);
            if (lever > 1e-12) {
              reach += lever * stroke;
              range_(k) = stroke;  // the bounds hold for |q_k| <= stroke only
            }
          }
          if (!prismatic_[k] && w0.z[k].cross(zi).norm() > 1e-12) {
            parallel = false;
          }
        }
        const auto pi = theta_d_.template segment<10>(10 * k);
        const Vec3 ck = w0.R0[k] * (pi.template segment<3>(1) / pi(0));
        moment += pi(0) * (reach + (parallel ? perp(ck) : ck.norm()));
      }
      const Vec3 t = w0.R0[N - 1] * tool_;
      const Scalar tool_reach = reach + (parallel ? perp(t) : t.norm());
      Scalar carried = 0;  // mass moved by joint i
      for (int k = i; k < N; ++k) {
        carried += theta_d_(10 * k);
      }
      const Scalar g = gravity_.norm();
      if (prismatic_[i]) {
        B_J_(i) = 1;
        B_g_(i) = carried * (constant_axis_[i] ? std::abs(gravity_.dot(zi)) : g);
      } else {
        B_J_(i) = tool_reach;
        B_g_(i) = moment * (constant_axis_[i] ? gravity_.cross(zi).norm() : g);
      }
    }
  }

  std::string name_;
  std::array<std::string, N> joint_names_;
  std::array<std::string, N> body_names_;
  std::array<bool, N> prismatic_{};
  std::array<bool, N> constant_axis_{};
  std::array<Vec3, N> axis_;
  std::array<Mat3, N> Rf_, B1_, B2_;
  std::array<int, N> coordinate_axis_{};
  std::array<Vec3, N> pf_;
  JointVector lower_, upper_;
  Friction friction_;
  JointVector armature_ = JointVector::Zero();
  Vec3 tool_;
  Mat3 tool_R_;
  Vec3 gravity_;
  TaskMap S_;
  DynParams theta_d_;
  KinParams theta_k_;
  std::array<int, R> frame_of_{};
  std::array<Vec3, R> direction_;
  JointVector B_g_, B_J_, range_;
};

}  // namespace ictl
