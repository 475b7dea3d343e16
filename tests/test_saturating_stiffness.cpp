// The saturating stiffness law of [SS]: the bound |u_i| < T_i of Property 7 over random states
// whenever (22) or (24) holds with u_M of (19); the design check's numbers; every rejection.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <functional>
#include <random>
#include <string>

#include "ictl/controllers/saturating_stiffness.hpp"
#include "ictl/models/inverse_kinematics.hpp"
#include "ictl/models/rotradi.hpp"
#include "ictl/models/scara.hpp"
#include "ictl/scenarios/stiffness.hpp"
#include "support/rejection.hpp"

namespace {

using Vec3 = Eigen::Vector3d;
using Sat = ictl::LinearTanhSaturation<double>;
using SatD = ictl::HardSaturation<double>;

std::array<Sat, 3> sp(const Vec3& M, double ratio = 0.9) {
  return {Sat(ratio * M(0), M(0)), Sat(ratio * M(1), M(1)), Sat(ratio * M(2), M(2))};
}
std::array<SatD, 3> sd(const Vec3& M) { return {SatD(M(0)), SatD(M(1)), SatD(M(2))}; }

template <class Robot>
using Law = ictl::SaturatingStiffnessController<Robot, Sat, SatD>;

template <class Robot>
typename Law<Robot>::Gains gains(ictl::StiffnessForm form, const Vec3& T,
                                 ictl::DesignRule rule = ictl::DesignRule::sufficient) {
  typename Law<Robot>::Gains g;
  g.form = form;
  g.K_P = Vec3(1550, 1550, 1250);
  g.K_D = Vec3(100, 100, 370);
  g.T = T;
  g.rule = rule;
  return g;
}

// Random designs that meet the sufficient condition, random states far beyond any workspace and
// speed, random set points and contact forces in the box of Property 2: |u_i| < T_i always.
template <class Robot>
void check_bound(const Robot& robot, const Vec3& T, ictl::StiffnessForm form, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  const Vec3 headroom = (T - robot.gravity_bound()).cwiseQuotient(robot.jacobian_bound());
  const double u_M = headroom.minCoeff();
  double worst = 0;
  constexpr int kDesigns = 50, kStates = 2000;  // 10^5 states per robot and form
  for (int d = 0; d < kDesigns; ++d) {
    // Bounds with sqrt(sum (M_P + M_D)^2) (or sqrt(sum M_P^2)) up to 0.999 u_M.
    Vec3 MP(unit(gen) + 0.05, unit(gen) + 0.05, unit(gen) + 0.05),
        MD(unit(gen), unit(gen), unit(gen));
    MD = MD.cwiseMax(0.01);
    const double demand = form == ictl::StiffnessForm::sp_sd ? (MP + MD).norm() : MP.norm();
    const double scale = (0.5 + 0.499 * unit(gen)) * u_M / demand;
    MP *= scale;
    MD *= scale;
    auto g = gains<Robot>(form, T);
    g.K_P = Vec3(1, 1, 1) * std::pow(10.0, 1 + 4 * unit(gen));
    g.K_D = Vec3(1, 1, 1) * std::pow(10.0, 4 * unit(gen));
    const Law<Robot> law(robot, g, sp(MP, 0.1 + 0.89 * unit(gen)), sd(MD));
    ASSERT_TRUE(law.design().sufficient());
    for (int k = 0; k < kStates; ++k) {
      typename Law<Robot>::MeasurementType m;
      m.q = Vec3(sym(gen), sym(gen), sym(gen)) * 10;
      m.qd = Vec3(sym(gen), sym(gen), sym(gen)) * std::pow(10.0, 3 * unit(gen));
      m.x = robot.position(robot.workspace(m.q));
      m.fe = Vec3(sym(gen), sym(gen), sym(gen)) * 1000;  // the law does not use f_e: no effect
      typename Law<Robot>::Reference ref;
      ref.x = m.x + Vec3(sym(gen), sym(gen), sym(gen)) * std::pow(10.0, -3 + 4 * unit(gen));
      const Vec3 u = law.evaluate(m, ref, {}).u;
      for (int i = 0; i < 3; ++i) {
        ASSERT_LT(std::abs(u(i)), T(i)) << "design " << d << " state " << k << " joint " << i + 1;
        worst = std::max(worst, std::abs(u(i)) / T(i));
      }
    }
  }
  std::printf("largest |u_i| / T_i over 10^5 random states: %.4f\n", worst);
}

TEST(SaturatingStiffness, CommandStaysBelowTheLimitsWhenTheSufficientConditionHolds) {
  check_bound(ictl::Rotradi<>(), Vec3(50, 150, 15), ictl::StiffnessForm::sp_sd, 1);
  check_bound(ictl::Rotradi<>(), Vec3(50, 150, 15), ictl::StiffnessForm::spd, 2);
  check_bound(ictl::Scara<>(), Vec3(150, 15, 130), ictl::StiffnessForm::sp_sd, 3);
  check_bound(ictl::Scara<>(), Vec3(150, 15, 130), ictl::StiffnessForm::spd, 4);
}

TEST(SaturatingStiffness, TheTwoFormsAreTheirEquations) {
  const ictl::Rotradi<> r;
  const Vec3 MP(25, 20, 63.5), MD(3, 3, 32);
  const auto T = Vec3(50, 150, 15);
  const Law<ictl::Rotradi<>> spsd(
      r, gains<ictl::Rotradi<>>(ictl::StiffnessForm::sp_sd, T, ictl::DesignRule::remark2), sp(MP),
      sd(MD));
  const Law<ictl::Rotradi<>> spd(
      r, gains<ictl::Rotradi<>>(ictl::StiffnessForm::spd, T, ictl::DesignRule::remark2), sp(MP),
      sd(MD));
  const auto sP = sp(MP);
  const auto sD = sd(MD);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int clipped = 0;
  for (int k = 0; k < 1000; ++k) {
    Law<ictl::Rotradi<>>::MeasurementType m;
    m.q = 3 * Vec3(u(gen), u(gen), u(gen));
    m.qd = 2 * Vec3(u(gen), u(gen), u(gen));
    const auto t = r.workspace(m.q);
    m.x = r.position(t);
    Law<ictl::Rotradi<>>::Reference ref;
    ref.x = m.x + 0.05 * Vec3(u(gen), u(gen), u(gen));
    const Vec3 xbar = m.x - ref.x, xd = r.jacobian(t) * m.qd;
    Vec3 ux20, ux23;
    for (int j = 0; j < 3; ++j) {
      const double kp = spsd.gains().K_P(j), kd = spsd.gains().K_D(j);
      ux20(j) = -sD[j](kd * xd(j)) - sP[j](kp * xbar(j));  // (20)
      ux23(j) =
          -(sP[j](kp * xbar(j) + kd * xd(j)) - sP[j](kp * xbar(j))) - sP[j](kp * xbar(j));  // (23)
    }
    const Vec3 g = r.gravity(t);
    // (7), then |u_i| <= T_i: the paper's gains meet (22) only in the Remark 2 reading, so on some
    // of these random states the law as written asks for more than T_i and the controller clips.
    const Vec3 u20 = r.jacobian(t).transpose() * ux20 + g,
               u23 = r.jacobian(t).transpose() * ux23 + g;
    clipped +=
        (u20.cwiseAbs().array() > T.array()).any() + (u23.cwiseAbs().array() > T.array()).any();
    EXPECT_LT((spsd.evaluate(m, ref, {}).u - u20.cwiseMax(-T).cwiseMin(T)).norm(), 1e-12);
    EXPECT_LT((spd.evaluate(m, ref, {}).u - u23.cwiseMax(-T).cwiseMin(T)).norm(), 1e-12);
  }
  std::printf(
      "paper gains (Remark 2 reading): %d of 2000 random evaluations exceed a limit before "
      "clipping\n",
      clipped);
  EXPECT_GT(clipped, 0);  // Remark 2 is not a guarantee: the clip is what keeps |u_i| <= T_i
}

TEST(SaturatingStiffness, DesignCheckGivesThePapersNumbers) {
  // ROTRADI, Tests 1-2: (T_i - B_gi)/B_Ji = (53.53, 102.51, 28.64), demand 102.1.
  const auto s2 = ictl::scenarios::stiffness_t2_rotradi();
  const ictl::Rotradi<> r;
  const auto d = ictl::saturation_design<double, 3, 3>(s2.T, r.gravity_bound(), r.jacobian_bound(),
                                                       s2.M_P, s2.M_D, ictl::StiffnessForm::sp_sd);
  EXPECT_NEAR(d.headroom(0), 53.53, 5e-3);
  EXPECT_NEAR(d.headroom(1), 102.51, 5e-3);
  EXPECT_NEAR(d.headroom(2), 28.64, 5e-3);
  EXPECT_NEAR(d.demand, 102.1, 0.05);
  EXPECT_FALSE(d.sufficient());
  EXPECT_TRUE(d.remark2());
  // Test 3b: T2 = 125 N m gives 74.73; the new bounds give 74.49.
  const auto s3 = ictl::scenarios::stiffness_t3b_rotradi();
  const auto d3 = ictl::saturation_design<double, 3, 3>(s3.T, r.gravity_bound(), r.jacobian_bound(),
                                                        s3.M_P, s3.M_D, ictl::StiffnessForm::sp_sd);
  EXPECT_NEAR(d3.headroom(1), 74.73, 5e-3);
  EXPECT_NEAR(d3.demand, 74.49, 5e-3);
  EXPECT_TRUE(d3.remark2());
  EXPECT_FALSE(d3.sufficient());
  // SCARA: 166.7, 33.3, 118.6 against the same 102.1.
  const ictl::Scara<> sc;
  const auto s4 = ictl::scenarios::stiffness_t1_scara();
  const auto d4 = ictl::saturation_design<double, 3, 3>(
      s4.T, sc.gravity_bound(), sc.jacobian_bound(), s4.M_P, s4.M_D, ictl::StiffnessForm::sp_sd);
  EXPECT_NEAR(d4.headroom(0), 166.67, 5e-3);
  EXPECT_NEAR(d4.headroom(1), 33.33, 5e-3);
  EXPECT_NEAR(d4.headroom(2), 118.62, 5e-3);
  EXPECT_NE(d.report().find("102.51"), std::string::npos) << d.report();
  EXPECT_NE(d3.report().find("74.732"), std::string::npos) << d3.report();
}

using ictl_support::rejection;

TEST(SaturatingStiffness, PaperGainsNeedTheExplicitRemark2OptIn) {
  const ictl::Rotradi<> r;
  const Vec3 MP(25, 20, 63.5), MD(3, 3, 32);
  const std::string msg = rejection([&] {
    Law<ictl::Rotradi<>>(r, gains<ictl::Rotradi<>>(ictl::StiffnessForm::sp_sd, Vec3(50, 150, 15)),
                         sp(MP), sd(MD));
  });
  EXPECT_NE(msg.find("do not guarantee |u_i| < T_i"), std::string::npos) << msg;
  EXPECT_NE(msg.find("u_M = min = 28.636 (19): fails"), std::string::npos) << msg;
  EXPECT_NE(msg.find("102.51 (Remark 2): holds"), std::string::npos) << msg;
  EXPECT_NE(msg.find("DesignRule::remark2"), std::string::npos) << msg;
  EXPECT_EQ(rejection([&] {
              Law<ictl::Rotradi<>>(
                  r,
                  gains<ictl::Rotradi<>>(ictl::StiffnessForm::sp_sd, Vec3(50, 150, 15),
                                         ictl::DesignRule::remark2),
                  sp(MP), sd(MD));
            }),
            "accepted");
  // Beyond even the Remark 2 reading: rejected in both modes.
  const std::string msg2 = rejection([&] {
    Law<ictl::Rotradi<>>(r,
                         gains<ictl::Rotradi<>>(ictl::StiffnessForm::sp_sd, Vec3(50, 150, 15),
                                                ictl::DesignRule::remark2),
                         sp(Vec3(60, 60, 63.5)), sd(MD));
  });
  EXPECT_NE(msg2.find("fail even the Remark 2 reading"), std::string::npos) << msg2;
}

TEST(SaturatingStiffness, InvalidGainsAndLimitsAreRejected) {
  const ictl::Rotradi<> r;
  const Vec3 MP(5, 5, 5), MD(1, 1, 1);
  auto make = [&](auto edit) {
    return rejection([&] {
      auto g = gains<ictl::Rotradi<>>(ictl::StiffnessForm::sp_sd, Vec3(50, 150, 15));
      edit(g);
      Law<ictl::Rotradi<>>(r, g, sp(MP), sd(MD));
    });
  };
  EXPECT_NE(make([](auto& g) {
              g.K_P(1) = 0;
            }).find("K_P must be a positive definite diagonal matrix, but K_P(2,2) = 0"),
            std::string::npos);
  EXPECT_NE(make([](auto& g) { g.K_D(2) = -3; }).find("K_D must be a positive definite"),
            std::string::npos);
  EXPECT_NE(make([](auto& g) { g.K_D(0) = NAN; }).find("must be finite"), std::string::npos);
  EXPECT_NE(make([](auto& g) { g.T(0) = 0; }).find("T must be a positive definite"),
            std::string::npos);
  EXPECT_NE(make([](auto& g) {
              g.T(1) = 50;
            }).find("T_2 = 50 must exceed the gravity bound B_g2 = 57.74"),
            std::string::npos);
  EXPECT_EQ(make([](auto&) {}), "accepted");
}

}  // namespace

namespace {

// phi_j = max |r_j| over {r : |(J^T r)_i| <= F_i}: for n = m it is sum_i |(J^-T)_ji| F_i; for
// n > m no sampled feasible r exceeds it and some come close (it is attained at a vertex).
TEST(StaticAccuracy, FrictionResidualBoundIsTheExtentOfThePolytope) {
  std::mt19937 gen(5);
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < 50; ++k) {
    Eigen::Matrix3d J;
    for (int i = 0; i < 9; ++i) {
      J(i) = n01(gen);
    }
    const Vec3 F(unit(gen), unit(gen), unit(gen));
    const Vec3 phi = ictl::friction_residual_bound<double, 3, 3>(J, F);
    const Vec3 closed = J.transpose().inverse().cwiseAbs() * F;
    EXPECT_LT((phi - closed).norm(), 1e-9 * closed.norm()) << k;
  }
  for (int k = 0; k < 20; ++k) {
    Eigen::Matrix<double, 3, 7> J;
    for (int i = 0; i < 21; ++i) {
      J(i) = n01(gen);
    }
    Eigen::Matrix<double, 7, 1> F;
    for (int i = 0; i < 7; ++i) {
      F(i) = unit(gen) + 0.1;
    }
    const Vec3 phi = ictl::friction_residual_bound<double, 7, 3>(J, F);
    Vec3 seen = Vec3::Zero();
    for (int s = 0; s < 20000; ++s) {  // rejection sampling in the box of phi
      const Vec3 r =
          phi.cwiseProduct(Vec3(2 * unit(gen) - 1, 2 * unit(gen) - 1, 2 * unit(gen) - 1));
      if (((J.transpose() * r).cwiseAbs().array() <= F.array()).all()) {
        seen = seen.cwiseMax(r.cwiseAbs());
      }
    }
    // Beyond phi nothing is feasible: scaled past it, the extreme vertex leaves the polytope.
    EXPECT_TRUE((seen.array() <= phi.array()).all()) << k;
    EXPECT_TRUE((seen.array() >= 0.5 * phi.array()).all())
        << k << ": " << seen.transpose() << " vs " << phi.transpose();
  }
  // A singular J leaves the polytope unbounded.
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  S(2, 2) = 0;
  EXPECT_TRUE(std::isinf(ictl::friction_residual_bound<double, 3, 3>(S, Vec3(1, 1, 1))(2)));
}

// [SS]'s SCARA against its Coulomb friction: the dead band predicted at x_d's configuration and at
// where the arm came to rest contains where Test 2 stops, and is not grossly larger (factor 2).
TEST(StaticAccuracy, PredictsWhereFrictionStopsTheScara) {
  struct End {
    Vec3 q, xbar, residual;
    double qd = 0;
  };
  auto run = [](const ictl::scenarios::StiffnessScenario& s) {
    End e;
    ictl::scenarios::run(s, [&](const auto& loop, const auto& sig) {
      e.q = sig.measurement.q;
      e.qd = sig.measurement.qd.norm();
      e.xbar = sig.output.xbar;
      e.residual = sig.measurement.fe + loop.controller().proportional_action(sig.output.xbar);
    });
    return e;
  };
  auto law = [](const ictl::scenarios::StiffnessScenario& s) {
    typename Law<ictl::Scara<>>::Gains g = gains<ictl::Scara<>>(s.form, s.T, s.rule);
    g.K_P = s.K_P;
    g.K_D = s.K_D;
    return Law<ictl::Scara<>>(ictl::Scara<>(), g, sp(s.M_P), sd(s.M_D));
  };

  // The paper's gains: joint 1's 6.571 N m holds the arm 22.6 mm short in x (y and z in contact
  // or near 0). Measured: band 22.5 mm at x_d, 22.7 mm at rest; |xbar_x| = 22.6 mm.
  const auto paper = ictl::scenarios::stiffness_t2_scara();
  const End e = run(paper);
  ASSERT_LT(e.qd, 1e-4);
  const auto l = law(paper);
  const auto q_d = ictl::inverse_kinematics(ictl::Scara<>(), paper.desired, e.q);
  ASSERT_TRUE(q_d.has_value());
  const auto at_target = l.static_accuracy(*q_d);
  const auto at_rest = l.static_accuracy(e.q);
  std::printf(
      "paper gains: |xbar| = (%.4g, %.4g) m; band at x_d (%.4g, %.4g), at rest (%.4g, %.4g)\n",
      std::abs(e.xbar(0)), std::abs(e.xbar(1)), at_target.position(0), at_target.position(1),
      at_rest.position(0), at_rest.position(1));
  for (int j = 0; j < 3; ++j) {  // the identity at rest: the residual lies inside the band
    EXPECT_LE(std::abs(e.residual(j)), at_rest.force(j) + 1e-6) << j;  // + viscous at |qd| < 1e-4
  }
  EXPECT_LE(std::abs(e.xbar(0)), at_rest.position(0));  // x is free: the position band applies
  EXPECT_GT(std::abs(e.xbar(0)), 0.5 * at_target.position(0));
  EXPECT_FALSE(at_target.within_tolerance());  // 1 mm: the report warns
  EXPECT_NE(at_target.report().find("WARNING"), std::string::npos);

  // Bounds lowered until (22) holds (x 0.3): the saturated action sigma_P1 <= 7.5 N cannot move
  // joint 1 at all (phi_1 = 17 N), so the band along x is unbounded and the arm stays put in x
  // while x_d travels 6 cm; y stops inside its band.
  auto lowered = paper;
  lowered.M_P *= 0.3;
  lowered.M_D *= 0.3;
  lowered.rule = ictl::DesignRule::sufficient;
  const End f = run(lowered);
  ASSERT_LT(f.qd, 1e-4);
  const auto ll = law(lowered);
  ASSERT_TRUE(ll.design().sufficient());
  const auto band = ll.static_accuracy(f.q);
  std::printf(
      "lowered: |xbar| = (%.4g, %.4g) m, residual (%.3g, %.3g, %.3g) N; phi = (%.3g, %.3g, "
      "%.3g) N\n",
      std::abs(f.xbar(0)), std::abs(f.xbar(1)), f.residual(0), f.residual(1), f.residual(2),
      band.force(0), band.force(1), band.force(2));
  EXPECT_TRUE(std::isinf(band.position(0)));
  EXPECT_GT(band.force(0), lowered.M_P(0));
  EXPECT_NEAR(std::abs(f.xbar(0)), 0.06, 1e-3);  // all of the path's x travel undone
  for (int j = 0; j < 3; ++j) {
    EXPECT_LE(std::abs(f.residual(j)), band.force(j) + 1e-6) << j;
  }
  EXPECT_GT(std::abs(f.residual(1)), 0.5 * band.force(1));
  EXPECT_NE(band.report().find("cannot overcome the friction"), std::string::npos);

  // ROTRADI has no Coulomb friction: no dead band.
  const auto r = ictl::scenarios::stiffness_t2_rotradi();
  typename Law<ictl::Rotradi<>>::Gains rg = gains<ictl::Rotradi<>>(r.form, r.T, r.rule);
  rg.K_P = r.K_P;
  const Law<ictl::Rotradi<>> rl(ictl::Rotradi<>(), rg, sp(r.M_P), sd(r.M_D));
  EXPECT_EQ(rl.static_accuracy(r.q0).position, Vec3::Zero());
  EXPECT_TRUE(rl.static_accuracy(r.q0).within_tolerance());
}

}  // namespace

namespace {

// The torque-envelope tool: given [SS]'s T, B_g, B_J it finds (19)'s u_M of the paper (28.636 for
// ROTRADI, 33.333 for the SCARA, Section 5.1) and the largest bounds that meet (22)/(24) with the
// margin asked; the margin per joint is what (16) leaves; a bound beyond the envelope fails.
TEST(StiffnessEnvelope, ReproducesThePapersDesignNumbersAndIsTheLargest) {
  const ictl::Rotradi<> r;
  const ictl::Scara<> s;
  for (auto form : {ictl::StiffnessForm::sp_sd, ictl::StiffnessForm::spd}) {
    const auto er = ictl::stiffness_envelope<double, 3, 3>(Vec3(50, 150, 15), r.gravity_bound(),
                                                           r.jacobian_bound(), form, Vec3(1, 1, 2),
                                                           Vec3::Constant(0.1), 0.01);
    const auto es = ictl::stiffness_envelope<double, 3, 3>(Vec3(150, 15, 130), s.gravity_bound(),
                                                           s.jacobian_bound(), form, Vec3(1, 1, 2),
                                                           Vec3::Constant(0.1), 0.01);
    std::printf("envelope, ROTRADI: %s\n", er.report().c_str());
    EXPECT_NEAR(er.design.u_M, 28.636, 5e-4);
    EXPECT_NEAR(es.design.u_M, 33.333, 5e-4);
    for (const auto* e : {&er, &es}) {
      EXPECT_TRUE(e->design.sufficient());
      EXPECT_NEAR(e->design.demand, 0.99 * e->design.u_M, 1e-12);
      EXPECT_NEAR(e->M_P(2) / e->M_P(0), 2.0, 1e-12);  // the weights
      EXPECT_GT(e->margin.minCoeff(), 0.0);
    }
    // 2% more on every bound breaks (22)/(24).
    const auto bigger = ictl::saturation_design<double, 3, 3>(Vec3(50, 150, 15), r.gravity_bound(),
                                                              r.jacobian_bound(), 1.02 * er.M_P,
                                                              1.02 * er.M_D, form);
    EXPECT_FALSE(bigger.sufficient());
  }
  // A null-space bound takes its share of the headroom: u_M = min ((1 - kappa) T_i - B_gi -
  // B_n)/B_Ji.
  const auto en = ictl::stiffness_envelope<double, 3, 3>(
      Vec3(50, 150, 15), r.gravity_bound(), r.jacobian_bound(), ictl::StiffnessForm::sp_sd,
      Vec3(1, 1, 1), Vec3::Constant(0.1), 0.01, 2.0);
  EXPECT_NEAR(en.design.u_M,
              ((1 - ictl::design_slack<double>()) * 15 - r.gravity_bound()(2) - 2.0) /
                  r.jacobian_bound()(2),
              1e-12);
  EXPECT_NE(ictl_support::rejection([&] {
              ictl::stiffness_envelope<double, 3, 3>(Vec3(50, 150, 2), r.gravity_bound(),
                                                     r.jacobian_bound(), ictl::StiffnessForm::spd,
                                                     Vec3(1, 1, 1), Vec3::Zero());
            }).find("T_3 = 2 leaves no headroom"),
            std::string::npos);
}

}  // namespace
