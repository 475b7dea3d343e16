// The design of a saturating stiffness controller of [SS]: the torque bound of (19) with (22) or
// (24) in both readings, and the static accuracy the design reaches against the plant's static
// (Coulomb) friction.
//
// Static accuracy. At rest (qd = 0) both forms command u = -J^T s_P(K_P xbar) + g, and the plant
// holds still where friction can balance what is left: with r = f_e + s_P(K_P xbar), the residual
// of the equilibrium (26), the joint torque -J^T r must lie within the Coulomb levels,
// |(J^T r)_i| <= F_i. For J of full rank m this is a bounded polytope in r; its extent along each
// task axis, phi_j = max |r_j| over it, is where friction can hold the arm away from (26). A linear
// function is largest at a vertex, so phi_j is the largest |r_j| over the feasible vertices
// (intersections of m of the faces (J^T r)_i = +-F_i); for n = m this is sum_i |(J^-T)_ji| F_i.
// In free space r = s_P(K_P xbar), so |xbar_j| <= sigma_Pj^-1(phi_j) / k_Pj when phi_j < M_Pj, and
// friction holds the arm at any error along axis j when phi_j >= M_Pj (the saturated
// proportional action can never overcome it). The band is a box around the exact polytope (each
// axis at its extreme), evaluated at one configuration.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "ictl/core/linalg.hpp"
#include "ictl/core/types.hpp"
#include "ictl/core/validate.hpp"

namespace ictl {

enum class StiffnessForm {
  sp_sd,  ///< (20): s_d = s_D(K_D xd)
  spd     ///< (23): s_d = s_P(K_P xbar + K_D xd) - s_P(K_P xbar)
};

/// The relative slack kappa of the design check: (19) reads u_M with the limits (1 - kappa) T_i, so
/// a design that passes leaves every joint a margin of at least kappa T_i over the exact bound
/// B_Ji |u_x| + B_gi + B_n, far above the rounding of the law's sums (a few ulps of T_i) and far
/// below any margin a design is made with. The command is then below T_i by construction; the
/// final clip to T_i is never what keeps it there.
template <typename Scalar>
constexpr Scalar design_slack() {
  return Scalar(1e-9);
}

/// The torque envelope's defaults, one set for ictl_tune, ictl.tune and stiffness_envelope:
/// - split rho = 0.3: the share of the damping bound M_D in M_P + M_D. The Panda scenarios use it,
///   and it is the share of [SS]'s ROTRADI along its loaded axis (M_D3 / (M_P3 + M_D3) = 32/95.5);
///   the bounded damping then brakes a bounded approach with 43 % of the proportional bound.
/// - margin epsilon = 0.01: the design reaches 99 % of u_M of (19), leaving every loaded joint at
///   least 1 % of u_M B_Ji below T_i.
template <typename Scalar>
constexpr Scalar default_envelope_split() {
  return Scalar(0.3);
}
template <typename Scalar>
constexpr Scalar default_envelope_margin() {
  return Scalar(0.01);
}

/// Which reading of the bound u_M a controller must meet.
enum class DesignRule {
  sufficient,  ///< u_M = min_i (T_i - B_gi)/B_Ji, (19): |u_i| < T_i guaranteed
  remark2      ///< u_M = max_i (T_i - B_gi)/B_Ji, as [SS] Test 3b reads Remark 2: not guaranteed
};

/// The design check of (19) with (22) or (24), in both readings.
template <typename Scalar, int N>
struct SaturationDesign {
  Vector<Scalar, N> headroom;  ///< ((1 - kappa) T_i - B_gi - B_n)/B_Ji (infinite where B_Ji = 0)
  Scalar u_M = 0;              ///< (19): the smallest headroom
  Scalar u_M_remark2 = 0;      ///< the largest finite headroom
  Scalar demand = 0;           ///< sqrt(sum (M_Pj + M_Dj)^2), (22), or sqrt(sum M_Pj^2), (24)
  Scalar null_bound = 0;       ///< B_n: the bound of a redundant arm's null-space torque (0: none)
  StiffnessForm form = StiffnessForm::sp_sd;

  bool sufficient() const { return demand < u_M; }
  bool remark2() const { return demand < u_M_remark2; }

  std::string report() const {
    std::ostringstream os;
    os.precision(5);
    os << (form == StiffnessForm::sp_sd ? "(22) sqrt(sum (M_Pj + M_Dj)^2) = "
                                        : "(24) sqrt(sum M_Pj^2) = ")
       << demand << (null_bound > 0 ? "; (T_i - B_gi - B_n)/B_Ji = (" : "; (T_i - B_gi)/B_Ji = (");
    for (int i = 0; i < N; ++i) {
      os << (i ? ", " : "") << headroom(i);
    }
    os << ")";
    if (null_bound > 0) {
      os << " with the null-space bound B_n = " << null_bound;
    }
    os << "; against u_M = min = " << u_M << " (19): " << (sufficient() ? "holds" : "fails")
       << "; against the largest, " << u_M_remark2
       << " (Remark 2): " << (remark2() ? "holds" : "fails");
    return os.str();
  }
};

/// Computes the design check from the limits T, the bounds B_g (Property 1) and B_J (Property 2),
/// the saturation bounds M_P, M_D (M_D unused for SPD) and, for a redundant arm, the bound B_n of
/// its null-space torque: |u_i| <= B_Ji |u_x| + B_gi + B_n, with the limits reduced by the slack
/// kappa (design_slack). A joint with B_Ji = 0 carries no task torque (infinite headroom; it needs
/// T_i > B_gi + B_n only) and is left out of the Remark 2 reading.
template <typename Scalar, int N, int M>
SaturationDesign<Scalar, N> saturation_design(const Vector<Scalar, N>& T,
                                              const Vector<Scalar, N>& B_g,
                                              const Vector<Scalar, N>& B_J,
                                              const Vector<Scalar, M>& M_P,
                                              const Vector<Scalar, M>& M_D, StiffnessForm form,
                                              Scalar null_bound = Scalar(0)) {
  SaturationDesign<Scalar, N> d;
  d.form = form;
  d.null_bound = null_bound;
  d.u_M_remark2 = -std::numeric_limits<Scalar>::infinity();
  for (int i = 0; i < N; ++i) {
    d.headroom(i) = B_J(i) > 0
                        ? ((1 - design_slack<Scalar>()) * T(i) - B_g(i) - null_bound) / B_J(i)
                        : std::numeric_limits<Scalar>::infinity();
    if (B_J(i) > 0) {
      d.u_M_remark2 = std::max(d.u_M_remark2, d.headroom(i));
    }
  }
  d.u_M = d.headroom.minCoeff();
  d.demand = form == StiffnessForm::sp_sd ? (M_P + M_D).norm() : M_P.norm();
  return d;
}

/// Static accuracy of a stiffness design at one configuration against Coulomb friction (see the
/// header comment).
template <typename Scalar, int M>
struct StaticAccuracy {
  using TaskVector = Vector<Scalar, M>;
  /// phi_j: the largest |(f_e + s_P(K_P xbar))_j| that friction can hold [N]; inf at a singular J
  TaskVector force = TaskVector::Zero();
  /// the free-space dead band: the largest |xbar_j| friction can hold [m]; inf when phi_j >= M_Pj
  TaskVector position = TaskVector::Zero();
  /// the user's tolerance on |xbar_j| (Gains::accuracy_tolerance)
  TaskVector tolerance = TaskVector::Constant(std::numeric_limits<Scalar>::infinity());

  /// Every axis's dead band within the tolerance.
  bool within_tolerance() const { return (position.array() <= tolerance.array()).all(); }

  std::string report() const {
    std::ostringstream os;
    os.precision(4);
    os << "static accuracy against Coulomb friction: dead band |x - x_d| <= (";
    for (int j = 0; j < M; ++j) {
      os << (j ? ", " : "") << position(j);
    }
    os << ") m in free space, residual |f_e + s_P(K_P xbar)| <= (";
    for (int j = 0; j < M; ++j) {
      os << (j ? ", " : "") << force(j);
    }
    os << ") N";
    if (!within_tolerance()) {
      os << "; WARNING: beyond the tolerance (";
      for (int j = 0; j < M; ++j) {
        os << (j ? ", " : "") << tolerance(j);
      }
      os << ") m on axis";
      for (int j = 0; j < M; ++j) {
        if (!(position(j) <= tolerance(j))) {
          os << " " << j + 1;
        }
      }
      os << (position.allFinite() ? ""
                                  : " (inf: the saturated proportional action cannot overcome "
                                    "the friction; raise M_P there)");
    }
    return os.str();
  }
};

/// phi_j = max |r_j| subject to |(J^T r)_i| <= F_i, by enumerating the vertices of that polytope;
/// infinite when J has rank < m (the polytope is unbounded).
template <typename Scalar, int N, int M>
Vector<Scalar, M> friction_residual_bound(const Matrix<Scalar, M, N>& J,
                                          const Vector<Scalar, N>& F) {
  static_assert(N >= M, "a task of more coordinates than joints");
  using TaskVector = Vector<Scalar, M>;
  // Rank m: the smallest eigenvalue of J J^T (sigma_min^2) not negligible against the largest.
  const Vector<Scalar, M> ev =
      linalg::symmetric_eigenvalues(Matrix<Scalar, M, M>(J * J.transpose()));
  if (!(ev(0) > Scalar(1e-24) * ev(M - 1))) {
    return TaskVector::Constant(std::numeric_limits<Scalar>::infinity());
  }
  const Matrix<Scalar, N, M> A = J.transpose();  // row i: the face normal of joint i
  TaskVector phi = TaskVector::Zero();
  std::array<int, M> rows{};
  for (int j = 0; j < M; ++j) {
    rows[j] = j;
  }
  while (true) {
    Matrix<Scalar, M, M> As;
    for (int j = 0; j < M; ++j) {
      As.row(j) = A.row(rows[j]);
    }
    const linalg::PartialPivLu<Scalar, M> lu(As);
    if (lu.invertible()) {
      for (int signs = 0; signs < (1 << M); ++signs) {
        TaskVector b;
        for (int j = 0; j < M; ++j) {
          b(j) = ((signs >> j) & 1 ? Scalar(-1) : Scalar(1)) * F(rows[j]);
        }
        const TaskVector r = lu.solve(b);
        const Vector<Scalar, N> t = A * r;
        if ((t.cwiseAbs().array() <= F.array() * (1 + Scalar(1e-9)) + Scalar(1e-12)).all()) {
          phi = phi.cwiseMax(r.cwiseAbs());
        }
      }
    }
    // Next combination of M rows out of N, in lexicographic order.
    int k = M - 1;
    while (k >= 0 && rows[k] == N - M + k) {
      --k;
    }
    if (k < 0) {
      break;
    }
    ++rows[k];
    for (int j = k + 1; j < M; ++j) {
      rows[j] = rows[j - 1] + 1;
    }
  }
  return phi;
}

}  // namespace ictl

namespace ictl {

/// The largest saturation bounds a stiffness design can have with |u_i| < T_i guaranteed: the
/// torque-envelope tool (beyond the paper). Given T_i, the bounds B_gi, B_Ji (the chain's certified
/// ones, or a user's) and B_n of a null-space term, the bounds along the task axes are M_P + M_D
/// = alpha w (SP-SD, split into M_D = rho (M_P + M_D)) or M_P = alpha w (SPD) for the user's
/// weights w, with alpha such that (22)/(24) holds with u_M of (19) and a relative margin epsilon:
/// demand = (1 - epsilon) u_M. The guaranteed margin of joint i is then T_i - B_gi - B_n - B_Ji
/// demand >= epsilon u_M B_Ji.
template <typename Scalar, int N, int M>
struct StiffnessEnvelope {
  Vector<Scalar, M> M_P = Vector<Scalar, M>::Zero();     ///< bounds of sigma_Pj
  Vector<Scalar, M> M_D = Vector<Scalar, M>::Zero();     ///< bounds of sigma_Dj (SP-SD)
  SaturationDesign<Scalar, N> design;                    ///< the check of these bounds
  Vector<Scalar, N> margin = Vector<Scalar, N>::Zero();  ///< T_i - B_gi - B_n - B_Ji demand
  Vector<Scalar, M> split = Vector<Scalar, M>::Zero();   ///< rho per axis, as given
  Scalar epsilon = Scalar(0);                            ///< the relative margin, as given
  Scalar null_bound = Scalar(0);                         ///< B_n, as given

  /// The bounds, the check and the margins, then what the choices mean (the defaults included):
  /// one text for every tool that prints an envelope.
  std::string report() const {
    std::ostringstream os;
    os.precision(5);
    os << "M_P = (";
    for (int j = 0; j < M; ++j) {
      os << (j ? ", " : "") << M_P(j);
    }
    os << ")";
    if (design.form == StiffnessForm::sp_sd) {
      os << ", M_D = (";
      for (int j = 0; j < M; ++j) {
        os << (j ? ", " : "") << M_D(j);
      }
      os << ")";
    }
    os << "; " << design.report() << "; guaranteed margin T_i - |u_i| >= (";
    for (int i = 0; i < N; ++i) {
      os << (i ? ", " : "") << margin(i);
    }
    os << ")\n  epsilon = " << epsilon << ": the design reaches " << 100 * (1 - epsilon)
       << " % of u_M";
    if (design.form == StiffnessForm::sp_sd) {
      os << "\n  split rho = (";
      for (int j = 0; j < M; ++j) {
        os << (j ? ", " : "") << split(j);
      }
      os << "): the share of M_D in M_P + M_D (the library's default is "
         << default_envelope_split<Scalar>() << ")";
    }
    if (N > M && !(null_bound > 0)) {
      os << "\n  null-space bound B_n = 0: this arm has " << N - M
         << " redundant degree(s) of freedom and the law then leaves its self-motion undamped; "
            "budget a bound (--null-bound, null_bound=) and give the law a null-space damping";
    } else if (N > M) {
      os << "\n  null-space bound B_n = " << null_bound
         << " N m per joint is budgeted for the damping of the self-motion";
    }
    return os.str();
  }
};

/// \param T, B_g, B_J limits and bounds (B_Ji = 0 for a joint the task never loads)
/// \param form    SP-SD (22) or SPD (24)
/// \param weights w > 0 per task axis (their ratio matters, not their size)
/// \param split   rho in [0, 1): the share of M_D in M_P + M_D per axis (SP-SD only)
/// \param epsilon relative margin in [kappa, 1): below the slack kappa (design_slack) a margin
///                is rounding, and 1 - epsilon may equal 1
/// \param null_bound B_n of a null-space term (0 for none)
/// \throws std::invalid_argument for weights <= 0, a split or margin out of range, or limits that
///         leave no headroom (T_i <= B_gi + B_n)
template <typename Scalar, int N, int M>
StiffnessEnvelope<Scalar, N, M> stiffness_envelope(
    const Vector<Scalar, N>& T, const Vector<Scalar, N>& B_g, const Vector<Scalar, N>& B_J,
    StiffnessForm form, const Vector<Scalar, M>& weights, const Vector<Scalar, M>& split,
    Scalar epsilon = default_envelope_margin<Scalar>(), Scalar null_bound = Scalar(0)) {
  constexpr const char* where = "ictl::stiffness_envelope";
  detail::require_positive_diagonal(where, "weights", weights);
  detail::require_all_non_negative(where, "split", split);
  if (!((split.array() < Scalar(1)).all())) {
    detail::fail(where, ": every split must be < 1 (M_P > 0)");
  }
  if (!(epsilon >= design_slack<Scalar>() && epsilon < Scalar(1))) {
    detail::fail(where, ": epsilon = ", epsilon, " must lie in [", design_slack<Scalar>(),
                 ", 1): a smaller margin is below the rounding the design check allows for");
  }
  detail::require_non_negative(where, "null_bound", null_bound);
  for (int i = 0; i < N; ++i) {
    if (!(T(i) > B_g(i) + null_bound)) {
      detail::fail(where, ": T_", i + 1, " = ", T(i), " leaves no headroom over B_g", i + 1, " = ",
                   B_g(i), null_bound > 0 ? " and the null-space bound" : "");
    }
  }
  StiffnessEnvelope<Scalar, N, M> e;
  e.split = form == StiffnessForm::sp_sd ? split : Vector<Scalar, M>::Zero();
  e.epsilon = epsilon;
  e.null_bound = null_bound;
  const SaturationDesign<Scalar, N> probe = saturation_design<Scalar, N, M>(
      T, B_g, B_J, weights, Vector<Scalar, M>::Zero(), form, null_bound);
  const Scalar alpha = (Scalar(1) - epsilon) * probe.u_M / weights.norm();
  if (form == StiffnessForm::sp_sd) {
    e.M_P = alpha * (Vector<Scalar, M>::Ones() - split).cwiseProduct(weights);
    e.M_D = alpha * split.cwiseProduct(weights);
  } else {
    e.M_P = alpha * weights;
  }
  e.design = saturation_design<Scalar, N, M>(T, B_g, B_J, e.M_P, e.M_D, form, null_bound);
  for (int i = 0; i < N; ++i) {
    e.margin(i) = T(i) - B_g(i) - null_bound - B_J(i) * e.design.demand;
  }
  return e;
}

namespace detail {
/// A model with a pose (ictl::ChainModel): prismatic_joints() says which joints T' leaves whole.
template <class T, class = void>
struct has_prismatic_joints : std::false_type {};
template <class T>
struct has_prismatic_joints<T, std::void_t<decltype(std::declval<const T&>().prismatic_joints())>>
    : std::true_type {};
}  // namespace detail

/// The pose law's budget (beyond the paper): T'_i = T_i - b on every revolute joint and T_i on a
/// prismatic one, with b = M_R + M_W the largest norm of the rotational moment (each revolute
/// entry of J_w^T m is z_i . m, at most |m|; a prismatic joint's is 0). The position part is
/// designed against T'. One place for it: the pose law and pose_stiffness_envelope use it.
/// \throws std::invalid_argument naming the joint when T_i <= b on a revolute joint
template <typename Scalar, int N>
Vector<Scalar, N> pose_position_limits(const Vector<Scalar, N>& T, Scalar b,
                                       const std::array<bool, N>& prismatic, const char* where) {
  Vector<Scalar, N> T1 = T;
  for (int i = 0; i < N; ++i) {
    if (prismatic[static_cast<std::size_t>(i)] || std::isnan(T(i))) {
      continue;  // an unset T_i: the position law names it
    }
    if (!(T(i) > b)) {
      detail::fail(where, ": T_", i + 1, " = ", T(i),
                   " must exceed the rotational bound M_R + M_W = ", b);
    }
    T1(i) -= b;
  }
  return T1;
}

/// The torque envelope of the pose law: the rotational bound b = M_R + M_W the user gives (with
/// M_W = rho_R b), and the position part's envelope against T' = T - b (pose_position_limits).
/// b is the user's weighting of the two parts: every N m given to the rotation is taken from each
/// revolute joint's headroom and the position bounds shrink with it; largest_rotation_bound is the
/// b that would leave the position part nothing.
template <typename Scalar, int N, int M>
struct PoseStiffnessEnvelope {
  StiffnessEnvelope<Scalar, N, M> position;   ///< M_P, M_D against T'; margin: T_i - max |u_i|
  Scalar M_R = Scalar(0);                     ///< the rotational stiffness's bound [N m]
  Scalar M_W = Scalar(0);                     ///< the rotational damping's bound [N m]
  Scalar largest_rotation_bound = Scalar(0);  ///< min_revolute T_i - B_gi - B_n
  Vector<Scalar, N> T_position = Vector<Scalar, N>::Zero();  ///< T'

  std::string report() const {
    std::ostringstream os;
    os.precision(5);
    os << "rotation: M_R = " << M_R << ", M_W = " << M_W << " N m (M_R + M_W = " << M_R + M_W
       << " of at most " << largest_rotation_bound << ", budgeted on every revolute joint); "
       << "position, against T - (M_R + M_W): " << position.report();
    return os.str();
  }
};

/// \param T, B_g, B_J     limits and bounds, as stiffness_envelope takes them
/// \param prismatic       which joints are prismatic (ChainModel::prismatic_joints())
/// \param form            SP-SD (22) or SPD (24)
/// \param weights, split  the position part's weights and split, as stiffness_envelope's
/// \param rotation_bound  b = M_R + M_W >= 0 [N m]
/// \param rotation_split  rho_R in [0, 1): the share of M_W in b
/// \param epsilon         the relative margin, as stiffness_envelope's
/// \param null_bound      B_n of a null-space term (0 for none)
/// \throws std::invalid_argument for what stiffness_envelope rejects, a b that is negative, not
///         finite or leaves a revolute joint no headroom (b >= T_i - B_gi - B_n), or rho_R out of
///         [0, 1); the margins are against T.
template <typename Scalar, int N, int M>
PoseStiffnessEnvelope<Scalar, N, M> pose_stiffness_envelope(
    const Vector<Scalar, N>& T, const Vector<Scalar, N>& B_g, const Vector<Scalar, N>& B_J,
    const std::array<bool, N>& prismatic, StiffnessForm form, const Vector<Scalar, M>& weights,
    const Vector<Scalar, M>& split, Scalar rotation_bound, Scalar rotation_split,
    Scalar epsilon = default_envelope_margin<Scalar>(), Scalar null_bound = Scalar(0)) {
  constexpr const char* where = "ictl::pose_stiffness_envelope";
  detail::require_non_negative(where, "rotation_bound", rotation_bound);
  detail::require_finite(where, "rotation_bound", rotation_bound);
  if (!(rotation_split >= Scalar(0) && rotation_split < Scalar(1))) {
    detail::fail(where, ": rotation_split = ", rotation_split, " must lie in [0, 1) (M_R > 0)");
  }
  PoseStiffnessEnvelope<Scalar, N, M> e;
  e.largest_rotation_bound = std::numeric_limits<Scalar>::infinity();
  for (int i = 0; i < N; ++i) {
    if (!prismatic[static_cast<std::size_t>(i)]) {
      e.largest_rotation_bound = std::min(e.largest_rotation_bound, T(i) - B_g(i) - null_bound);
    }
  }
  for (int i = 0; i < N; ++i) {
    if (!prismatic[static_cast<std::size_t>(i)] && !(T(i) > B_g(i) + null_bound + rotation_bound)) {
      detail::fail(where, ": the rotational bound M_R + M_W = ", rotation_bound, " leaves joint ",
                   i + 1, " no headroom (T_", i + 1, " = ", T(i), ", B_g", i + 1, " = ", B_g(i),
                   null_bound > 0 ? ", and the null-space bound" : "", "); at most ",
                   e.largest_rotation_bound, " N m");
    }
  }
  e.T_position = pose_position_limits<Scalar, N>(T, rotation_bound, prismatic, where);
  e.position = stiffness_envelope<Scalar, N, M>(e.T_position, B_g, B_J, form, weights, split,
                                                epsilon, null_bound);
  e.M_W = rotation_split * rotation_bound;
  e.M_R = rotation_bound - e.M_W;
  return e;
}

}  // namespace ictl
