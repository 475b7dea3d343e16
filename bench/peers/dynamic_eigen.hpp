// Benchmark peer: the same computations written with dynamic-size Eigen (VectorXd / MatrixXd), the
// way a user of a generic, size-agnostic library would write them. Same formulas, same order, so
// the timing difference is what fixed sizes buy. Checked against the library before being timed.
#pragma once

#include <cmath>

#include <Eigen/Dense>

#include "ictl/controllers/adaptive_impedance.hpp"
#include "ictl/controllers/saturating_stiffness.hpp"

namespace ictl_bench::dynamic {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// --- 2-DOF arm of [AI] -------------------------------------------------------------------------

inline MatrixXd arm_jacobian(const VectorXd& q, const VectorXd& k) {
  MatrixXd J(2, 2);
  J << k(0) * std::cos(q(0)) + k(1) * std::cos(q(0) + q(1)), k(1) * std::cos(q(0) + q(1)),
      k(0) * std::sin(q(0)) + k(1) * std::sin(q(0) + q(1)), k(1) * std::sin(q(0) + q(1));
  return J;
}
inline VectorXd arm_jdot_qdot(const VectorXd& q, const VectorXd& qd, const VectorXd& k) {
  VectorXd v(2);
  const double w1 = qd(0) * qd(0), w12 = (qd(0) + qd(1)) * (qd(0) + qd(1));
  v << -k(0) * std::sin(q(0)) * w1 - k(1) * std::sin(q(0) + q(1)) * w12,
      k(0) * std::cos(q(0)) * w1 + k(1) * std::cos(q(0) + q(1)) * w12;
  return v;
}
inline MatrixXd arm_inertia(const VectorXd& q, const VectorXd& d) {
  MatrixXd M(2, 2);
  const double c2 = std::cos(q(1));
  M << d(0) + 2 * d(1) * c2, d(2) + d(1) * c2, d(2) + d(1) * c2, d(2);
  return M;
}
inline VectorXd arm_coriolis(const VectorXd& q, const VectorXd& qd, const VectorXd& d) {
  VectorXd v(2);
  const double h = d(1) * std::sin(q(1));
  v << -h * (2 * qd(0) + qd(1)) * qd(1), h * qd(0) * qd(0);
  return v;
}
inline VectorXd arm_gravity(const VectorXd& q, const VectorXd& d) {
  VectorXd v(2);
  v << d(3) * std::sin(q(0)) + d(4) * std::sin(q(0) + q(1)), d(4) * std::sin(q(0) + q(1));
  return v;
}
inline MatrixXd arm_Yk(const VectorXd& q, const VectorXd& qd) {
  MatrixXd Y(2, 2);
  Y << qd(0) * std::cos(q(0)), (qd(0) + qd(1)) * std::cos(q(0) + q(1)), qd(0) * std::sin(q(0)),
      (qd(0) + qd(1)) * std::sin(q(0) + q(1));
  return Y;
}
inline MatrixXd arm_Yd(const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) {
  MatrixXd Y(2, 5);
  const double s2 = std::sin(q(1)), c2 = std::cos(q(1));
  Y << qdd(0), (2 * qdd(0) + qdd(1)) * c2 - (2 * qd(0) + qd(1)) * qd(1) * s2, qdd(1),
      std::sin(q(0)), std::sin(q(0) + q(1)), 0, qdd(0) * c2 + qd(0) * qd(0) * s2, qdd(0) + qdd(1),
      0, std::sin(q(0) + q(1));
  return Y;
}
inline MatrixXd arm_Ye(const VectorXd& q, const VectorXd& fe) {
  MatrixXd Y(2, 2);
  const double e12 = fe(0) * std::cos(q(0) + q(1)) + fe(1) * std::sin(q(0) + q(1));
  Y << fe(0) * std::cos(q(0)) + fe(1) * std::sin(q(0)), e12, 0, e12;
  return Y;
}

/// The adaptive impedance law of [AI] (PD potential), the state as one VectorXd of the same layout
/// as ictl::AdaptiveImpedanceState. Returns u; writes the state derivative.
struct AdaptiveImpedance {
  VectorXd M_d, B_d, K_d, K_D, K_P, Gamma_d, Gamma_k, Lambda_k, theta_d0;
  double lambda, lambda_a;

  template <class Gains>
  AdaptiveImpedance(const Gains& g, const Eigen::Vector2d& kp,
                    const Eigen::Matrix<double, 5, 1>& thd0)
      : M_d(g.M_d),
        B_d(g.B_d),
        K_d(g.K_d),
        K_D(g.K_D),
        K_P(kp),
        Gamma_d(g.Gamma_d),
        Gamma_k(g.Gamma_k),
        Lambda_k(g.Lambda_k),
        theta_d0(thd0),
        lambda(g.lambda),
        lambda_a(g.lambda_a) {}

  VectorXd evaluate(const VectorXd& q, const VectorXd& qd, const VectorXd& x, const VectorXd& fe,
                    const VectorXd& xd, const VectorXd& xd_dot, const VectorXd& xd_ddot,
                    const VectorXd& s, VectorXd& sdot) const {
    // The library's checks of the readings and the reference (its fault path is not taken here).
    auto plausible = [](const VectorXd& v, double b) { return (v.array().abs() <= b).all(); };
    if (!plausible(q, 1e3) || !plausible(qd, 1e3) || !plausible(x, 1e3) || !plausible(fe, 1e6) ||
        !plausible(xd, 1e3) || !plausible(xd_dot, 1e3) || !plausible(xd_ddot, 1e6) ||
        !s.allFinite()) {
      sdot = VectorXd::Zero(s.size());
      return VectorXd::Zero(q.size());
    }
    const VectorXd thd = s.segment(0, 5), thk = s.segment(5, 2);
    const VectorXd x_fe = s.segment(7, 2), v_fe = s.segment(9, 2), w = s.segment(11, 2);
    const MatrixXd Wk = Eigen::Map<const MatrixXd>(s.data() + 13, 2, 2);
    const VectorXd w0 = s.segment(17, 2);  // the filtered known velocity: none on this arm
    const VectorXd v_a = s.segment(19, 2);
    const VectorXd a_fe =
        M_d.cwiseInverse().cwiseProduct(fe - B_d.cwiseProduct(v_fe) - K_d.cwiseProduct(x_fe));
    const MatrixXd Jh = arm_jacobian(q, thk);
    if (std::abs(Jh.determinant()) < 0.01 * Jh.squaredNorm()) {  // the library's damping threshold
      sdot = VectorXd::Zero(s.size());
      return VectorXd::Zero(q.size());  // never reached on the benchmark's states
    }
    const MatrixXd M0 = arm_inertia(q, theta_d0);
    const MatrixXd M0inv = M0.inverse();
    const VectorXd xi = xd - x - x_fe;
    const VectorXd zeta = xd_dot - Jh * qd - v_fe;
    const VectorXd a =
        xd_ddot - a_fe +
        M_d.cwiseInverse().cwiseProduct(K_P.cwiseProduct(xi) + K_D.cwiseProduct(zeta));
    const VectorXd alpha = (qd - v_a) / lambda_a;
    const MatrixXd JM0inv = Jh * M0inv;
    const MatrixXd Phi_d = JM0inv * arm_Yd(q, qd, alpha);
    const MatrixXd Phi_e = JM0inv * arm_Ye(q, fe);
    const VectorXd weighted = M_d.cwiseProduct(xi + zeta);
    const VectorXd z = lambda * (x - w);
    const VectorXd thd_dot = Gamma_d.cwiseProduct(Phi_d.transpose() * weighted);
    const VectorXd thk_dot = Gamma_k.cwiseProduct(
        Phi_e.transpose() * weighted - Wk.transpose() * Lambda_k.cwiseProduct(Wk * thk + w0 - z));
    const MatrixXd Yk = arm_Yk(q, qd);
    const VectorXd Jhdot_qd = arm_jdot_qdot(q, qd, thk) + Yk * thk_dot;
    const MatrixXd Mh = arm_inertia(q, thd);
    const VectorXd u = M0 * Jh.partialPivLu().solve(a - Jhdot_qd) + arm_coriolis(q, qd, thd) +
                       arm_gravity(q, thd) + Jh.transpose() * fe + (Mh - M0) * alpha;
    sdot.resize(21);
    sdot << thd_dot, thk_dot, v_fe, a_fe, z,
        Eigen::Map<const VectorXd>(MatrixXd(lambda * (Yk - Wk)).data(), 4), -lambda * w0, alpha;
    return u.allFinite() ? u : VectorXd::Zero(q.size());
  }
};

// --- Saturating stiffness law of [SS], for any 3-DOF model given as functions ------------------

/// u = clip_T(J^T (-s_d - s_P(K_P xbar)) + g) with (34) for s_P and (35) for s_D, dynamic sizes,
/// with the library's checks of the readings (gravity held on a bad qdot or x, zero on a bad q).
struct SaturatingStiffness {
  VectorXd K_P, K_D, L_P, M_P, M_D, T;
  bool spd;

  static double linear_tanh(double s, double L, double M) {
    const double a = std::abs(s);
    return a <= L ? s : std::copysign(L + (M - L) * std::tanh((a - L) / (M - L)), s);
  }
  static bool plausible(const VectorXd& v) { return (v.array().abs() <= 1e3).all(); }

  template <class Jacobian, class Gravity>
  VectorXd evaluate(const VectorXd& q, const VectorXd& qd, const VectorXd& x, const VectorXd& xd,
                    Jacobian&& jacobian, Gravity&& gravity) const {
    if (!plausible(q)) {
      return VectorXd::Zero(q.size());
    }
    if (!plausible(qd) || !plausible(x) || !plausible(xd)) {
      return gravity(q).cwiseMax(-T).cwiseMin(T);
    }
    const MatrixXd J = jacobian(q);
    const VectorXd xdot = J * qd;
    const VectorXd xbar = x - xd;
    VectorXd ux(xbar.size());
    for (Eigen::Index j = 0; j < xbar.size(); ++j) {
      const double kx = K_P(j) * xbar(j), kv = K_D(j) * xdot(j);
      ux(j) = spd ? -linear_tanh(kx + kv, L_P(j), M_P(j))
                  : -std::max(-M_D(j), std::min(M_D(j), kv)) - linear_tanh(kx, L_P(j), M_P(j));
    }
    VectorXd u = (J.transpose() * ux + gravity(q)).cwiseMax(-T).cwiseMin(T);
    return u.allFinite() ? u : VectorXd::Zero(q.size());
  }
};

inline MatrixXd rotradi_jacobian(const VectorXd& q, double d = 0.25, double l2 = 0.45,
                                 double l3 = 0.45) {
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0)), s2 = std::sin(q(1)), c2 = std::cos(q(1));
  const double s23 = std::sin(q(1) + q(2)), c23 = std::cos(q(1) + q(2));
  const double r = l2 * s2 + l3 * s23, rq2 = l2 * c2 + l3 * c23, rq3 = l3 * c23;
  MatrixXd J(3, 3);
  J << -d * s1 - r * c1, -rq2 * s1, -rq3 * s1, d * c1 - r * s1, rq2 * c1, rq3 * c1, 0, r, l3 * s23;
  return J;
}
inline VectorXd rotradi_gravity(const VectorXd& q) {
  const double g = 9.81, m2 = 15.0, lc2 = 0.261633, m3 = 3.88, lc3 = 0.055535, l2 = 0.45;
  VectorXd v(3);
  const double g3 = g * m3 * lc3 * std::sin(q(1) + q(2));
  v << 0, g * (m2 * lc2 + m3 * l2) * std::sin(q(1)) + g3, g3;
  return v;
}
inline MatrixXd scara_jacobian(const VectorXd& q, double l = 0.45) {
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0)), s12 = std::sin(q(0) + q(1)),
               c12 = std::cos(q(0) + q(1));
  MatrixXd J(3, 3);
  J << -l * (s1 + s12), -l * s12, 0, l * (c1 + c12), l * c12, 0, 0, 0, -1;
  return J;
}
inline VectorXd scara_gravity(const VectorXd& /*q*/) {
  VectorXd v(3);
  v << 0, 0, -9.81 * 1.16;
  return v;
}

}  // namespace ictl_bench::dynamic
