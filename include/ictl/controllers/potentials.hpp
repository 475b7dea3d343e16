// Artificial potentials U_P of [AI] (21)-(24), selectable in the adaptive impedance law (19).
// A user's own potential needs the same three members: name(), value(xi), gradient(xi).
#pragma once

#include <cmath>

#include "ictl/core/math.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

/// PD potential (34): U_P = 1/2 xi^T K_P xi, grad U_P = K_P xi.
template <typename Scalar, int M>
class PdPotential {
 public:
  using TaskVector = Vector<Scalar, M>;

  /// \param kp diagonal of K_P (> 0)
  explicit PdPotential(const TaskVector& kp) : kp_(kp) {
    detail::require_positive_diagonal("ictl::PdPotential", "K_P", kp);
  }

  static constexpr const char* name() { return "pd"; }
  const TaskVector& kp() const { return kp_; }

  Scalar value(const TaskVector& xi) const { return Scalar(0.5) * xi.dot(kp_.cwiseProduct(xi)); }
  TaskVector gradient(const TaskVector& xi) const { return kp_.cwiseProduct(xi); }

 private:
  TaskVector kp_;
};

/// Tanh(P)D potential of [AI] Remark 1: U_P = f_P^T K_P f_P with f_Pi = sqrt(ln cosh xi_i), so
/// U_P = sum_i k_Pi ln cosh(xi_i) and grad U_P = K_P tanh(xi).
template <typename Scalar, int M>
class TanhPotential {
 public:
  using TaskVector = Vector<Scalar, M>;

  /// \param kp diagonal of K_P (> 0)
  explicit TanhPotential(const TaskVector& kp) : kp_(kp) {
    detail::require_positive_diagonal("ictl::TanhPotential", "K_P", kp);
  }

  static constexpr const char* name() { return "tanh"; }
  const TaskVector& kp() const { return kp_; }

  Scalar value(const TaskVector& xi) const {
    Scalar u(0);
    for (int i = 0; i < M; ++i) {
      u += kp_(i) * detail::log_cosh(xi(i));
    }
    return u;
  }
  TaskVector gradient(const TaskVector& xi) const {
    return kp_.cwiseProduct(xi.array().tanh().matrix());
  }

 private:
  TaskVector kp_;
};

}  // namespace ictl
