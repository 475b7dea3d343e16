// Joint friction of the plant: viscous plus Coulomb levels that may differ with the direction of
// motion. The controllers never see it. How it acts at rest (stick-slip) is resolved together with
// the rigid-body dynamics in ictl/sim/forward_dynamics.hpp.
#pragma once

#include <cmath>

#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

template <typename Scalar, int N>
class JointFriction {
 public:
  using JointVector = Vector<Scalar, N>;

  /// Frictionless joints.
  JointFriction()
      : viscous_(JointVector::Zero()),
        coulomb_pos_(JointVector::Zero()),
        coulomb_neg_(JointVector::Zero()) {}

  /// \param viscous      F_v, torque per unit joint velocity (>= 0)
  /// \param coulomb_pos  Coulomb level while qd_i > 0 (>= 0)
  /// \param coulomb_neg  Coulomb level while qd_i < 0 (>= 0)
  /// \param stick_velocity |qd_i| below which a joint with Coulomb friction may stick (Karnopp
  /// band) \param relaxation_time time constant with which a stuck joint's residual velocity decays
  JointFriction(const JointVector& viscous, const JointVector& coulomb_pos,
                const JointVector& coulomb_neg, Scalar stick_velocity = Scalar(1e-3),
                Scalar relaxation_time = Scalar(2e-3))
      : viscous_(viscous),
        coulomb_pos_(coulomb_pos),
        coulomb_neg_(coulomb_neg),
        stick_velocity_(stick_velocity),
        relaxation_time_(relaxation_time) {
    constexpr const char* where = "ictl::JointFriction";
    detail::require_all_non_negative(where, "viscous", viscous);
    detail::require_all_non_negative(where, "coulomb_pos", coulomb_pos);
    detail::require_all_non_negative(where, "coulomb_neg", coulomb_neg);
    detail::require_all_finite(where, "viscous", viscous);
    detail::require_all_finite(where, "coulomb_pos", coulomb_pos);
    detail::require_all_finite(where, "coulomb_neg", coulomb_neg);
    detail::require_positive(where, "stick_velocity", stick_velocity);
    detail::require_positive(where, "relaxation_time", relaxation_time);
  }

  const JointVector& viscous() const { return viscous_; }
  const JointVector& coulomb_positive() const { return coulomb_pos_; }
  const JointVector& coulomb_negative() const { return coulomb_neg_; }
  Scalar stick_velocity() const { return stick_velocity_; }
  Scalar relaxation_time() const { return relaxation_time_; }

  bool has_coulomb(int i) const { return coulomb_pos_(i) > 0 || coulomb_neg_(i) > 0; }
  bool has_coulomb() const {
    return (coulomb_pos_.array() > 0).any() || (coulomb_neg_.array() > 0).any();
  }

  /// Coulomb torque of joint i when it moves (or is driven) in the direction of `direction`.
  Scalar coulomb(int i, Scalar direction) const {
    if (direction > 0) {
      return coulomb_pos_(i);
    }
    if (direction < 0) {
      return -coulomb_neg_(i);
    }
    return Scalar(0);
  }

  /// The same friction plus a smooth, velocity-dependent part (Gaz et al. 2019, identified on the
  /// Franka Panda): tau_f,i(qd) = phi1_i / (1 + exp(-phi2_i (qd_i + phi3_i))) - phi1_i / (1 +
  /// exp(-phi2_i phi3_i)), zero at rest, asymmetric where phi3_i != 0. It adds to M qdd + C qd + g
  /// like the rest of the plant's friction.
  /// \throws std::invalid_argument unless phi1, phi2 >= 0 and every entry is finite
  JointFriction with_sigmoid(const JointVector& phi1, const JointVector& phi2,
                             const JointVector& phi3) const {
    constexpr const char* where = "ictl::JointFriction::with_sigmoid";
    detail::require_all_non_negative(where, "phi1", phi1);
    detail::require_all_non_negative(where, "phi2", phi2);
    detail::require_all_finite(where, "phi1", phi1);
    detail::require_all_finite(where, "phi2", phi2);
    detail::require_all_finite(where, "phi3", phi3);
    JointFriction f = *this;
    f.phi1_ = phi1;
    f.phi2_ = phi2;
    f.phi3_ = phi3;
    f.has_sigmoid_ = (phi1.array() > 0).any();
    return f;
  }
  bool has_sigmoid() const { return has_sigmoid_; }
  const JointVector& sigmoid_phi1() const { return phi1_; }
  const JointVector& sigmoid_phi2() const { return phi2_; }
  const JointVector& sigmoid_phi3() const { return phi3_; }

  /// The smooth part alone (zero without one).
  JointVector smooth_torque(const JointVector& qd) const noexcept {
    JointVector f = JointVector::Zero();
    if (has_sigmoid_) {
      for (int i = 0; i < N; ++i) {
        f(i) = phi1_(i) / (Scalar(1) + std::exp(-phi2_(i) * (qd(i) + phi3_(i)))) -
               phi1_(i) / (Scalar(1) + std::exp(-phi2_(i) * phi3_(i)));
      }
    }
    return f;
  }

  /// Viscous plus Coulomb torque at velocity qd, sign(qd) taken literally (no sticking).
  JointVector sliding_torque(const JointVector& qd) const {
    JointVector f = viscous_.cwiseProduct(qd) + smooth_torque(qd);
    for (int i = 0; i < N; ++i) {
      f(i) += coulomb(i, qd(i));
    }
    return f;
  }

 private:
  JointVector viscous_;
  JointVector coulomb_pos_;
  JointVector coulomb_neg_;
  Scalar stick_velocity_ = Scalar(1e-3);
  Scalar relaxation_time_ = Scalar(2e-3);
  JointVector phi1_ = JointVector::Zero();
  JointVector phi2_ = JointVector::Zero();
  JointVector phi3_ = JointVector::Zero();
  bool has_sigmoid_ = false;
};

}  // namespace ictl
