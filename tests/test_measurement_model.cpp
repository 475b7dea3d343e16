// The measurement model between plant and controller: zero settings give the exact run bit for bit,
// a seed reproduces its run, each corruption is what it says (noise statistics, the encoder's
// rounding, the bias, the delay), settings are validated, and the [SS] torque bound holds under
// any sensor error, because it holds for every reading.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ictl/scenarios/impedance.hpp"
#include "ictl/scenarios/stiffness.hpp"
#include "ictl/sim/measurement_model.hpp"
#include "ictl/sim/sampled.hpp"
#include "support/rejection.hpp"

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// Every logged tick of a sampled run of scenario s read through `sensor`: the command and the
// readings the controller saw, flattened.
template <class Scenario, class MakeSensor>
std::vector<Eigen::VectorXd> trace(const Scenario& s, double period, double duration,
                                   MakeSensor&& make_sensor) {
  std::vector<Eigen::VectorXd> out;
  ictl::scenarios::with_loop(s, [&](const auto& loop, const auto& X0) {
    using Loop = std::decay_t<decltype(loop)>;
    ictl::SampledSettings set;
    set.period = period;
    set.substeps = 4;
    set.duration = duration;
    const auto sensor =
        make_sensor(std::integral_constant<int, Loop::N>(), std::integral_constant<int, Loop::M>());
    ictl::simulate_sampled(loop, X0, set, sensor, [&](const auto& k) {
      Eigen::VectorXd v(2 * Loop::N + Loop::N + 2 * Loop::M);
      v << k.output.u, k.measured.q, k.measured.qd, k.measured.x, k.measured.fe;
      out.push_back(v);
    });
  });
  return out;
}

auto exact = [](auto n, auto m) { return ictl::ExactMeasurement<double, n(), m()>(); };

TEST(MeasurementModel, ZeroSettingsGiveTheExactRunBitForBit) {
  auto zero = [](auto n, auto m) {
    return ictl::SensorModel<double, n(), m()>(ictl::SensorSettings<double, n(), m()>());
  };
  const auto a = ictl::scenarios::impedance_t1_lissajous();
  EXPECT_EQ(trace(a, 1e-4, 0.5, exact), trace(a, 1e-4, 0.5, zero));
  const auto r = ictl::scenarios::stiffness_t1_rotradi();
  EXPECT_EQ(trace(r, 1e-3, 1.0, exact), trace(r, 1e-3, 1.0, zero));
  // ... and a noise of zero on one channel, with another channel on, leaves that channel exact.
  auto fe_only = [](auto n, auto m) {
    ictl::SensorSettings<double, n(), m()> s;
    s.fe_noise.setConstant(1.0);
    return ictl::SensorModel<double, n(), m()>(s);
  };
  const auto noisy = trace(r, 1e-3, 1.0, fe_only);
  const auto clean = trace(r, 1e-3, 1.0, exact);
  EXPECT_EQ(noisy.front().segment(3, 3), clean.front().segment(3, 3));  // q at t = 0
}

TEST(MeasurementModel, TheSeedReproducesItsRun) {
  auto with_seed = [](std::uint64_t seed) {
    return [seed](auto n, auto m) {
      ictl::SensorSettings<double, n(), m()> s;
      s.q_noise.setConstant(1e-4);
      s.qd_noise.setConstant(1e-2);
      s.x_noise.setConstant(1e-5);
      s.fe_noise.setConstant(0.5);
      s.delay = 2;
      s.seed = seed;
      return ictl::SensorModel<double, n(), m()>(s);
    };
  };
  const auto r = ictl::scenarios::stiffness_t1_rotradi();
  const auto a = trace(r, 1e-3, 1.0, with_seed(7));
  EXPECT_EQ(a, trace(r, 1e-3, 1.0, with_seed(7)));
  EXPECT_NE(a, trace(r, 1e-3, 1.0, with_seed(8)));
}

TEST(MeasurementModel, EachCorruptionIsWhatItSays) {
  using Sensor = ictl::SensorModel<double, 2, 2>;
  ictl::Measurement<double, 2, 2> truth;
  truth.q = Vec2(0.3, -1.2);
  truth.qd = Vec2(0.5, 0.1);
  truth.x = Vec2(0.4, -0.5);
  truth.fe = Vec2(3.0, -1.0);
  Sensor::Settings s;
  s.q_noise = Vec2(1e-3, 2e-3);
  s.qd_noise = Vec2(0.1, 0.0);
  s.fe_noise = Vec2(0.5, 0.5);
  s.fe_bias = Vec2(1.5, -0.25);
  const Sensor sensor(s);
  auto st = sensor.initial_state();
  constexpr int kSamples = 200000;
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero(), sq = sum;
  for (int k = 0; k < kSamples; ++k) {
    const auto m = sensor.measure(truth, st);
    Eigen::Matrix<double, 6, 1> e;
    e << m.q - truth.q, m.qd - truth.qd, m.fe - truth.fe;
    sum += e;
    sq += e.cwiseProduct(e);
    ASSERT_EQ(m.qd(1), truth.qd(1));  // no noise set on it: exact
    ASSERT_EQ(m.x, truth.x);
  }
  const Eigen::Matrix<double, 6, 1> mean = sum / kSamples;
  const Eigen::Matrix<double, 6, 1> sd = (sq / kSamples - mean.cwiseProduct(mean)).cwiseSqrt();
  const Eigen::Matrix<double, 6, 1> want_sd =
      (Eigen::Matrix<double, 6, 1>() << 1e-3, 2e-3, 0.1, 0, 0.5, 0.5).finished();
  const Eigen::Matrix<double, 6, 1> want_mean =
      (Eigen::Matrix<double, 6, 1>() << 0, 0, 0, 0, 1.5, -0.25).finished();
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(mean(i), want_mean(i), 4 * want_sd(i) / std::sqrt(kSamples) + 1e-15) << i;
    EXPECT_NEAR(sd(i), want_sd(i), 0.01 * want_sd(i) + 1e-15) << i;
  }

  // The encoder: q on the grid of its resolution, within half a count of the truth.
  Sensor::Settings e;
  e.q_resolution = Vec2(2 * M_PI / 65536, 1e-3);
  const Sensor encoder(e);
  auto es = encoder.initial_state();
  for (int k = 0; k < 1000; ++k) {
    truth.q = Vec2(std::sin(0.01 * k), 0.37 * std::cos(0.013 * k));
    const auto m = encoder.measure(truth, es);
    for (int i = 0; i < 2; ++i) {
      const double counts = m.q(i) / e.q_resolution(i);
      EXPECT_NEAR(counts, std::round(counts), 1e-6);
      EXPECT_LE(std::abs(m.q(i) - truth.q(i)), 0.5 * e.q_resolution(i) * (1 + 1e-12));
    }
  }

  // The delay: tick k reads tick k - d; before that, the first reading.
  Sensor::Settings d;
  d.delay = 3;
  const Sensor late(d);
  auto ds = late.initial_state();
  for (int k = 0; k < 100; ++k) {
    truth.q = Vec2(k, -k);
    const auto m = late.measure(truth, ds);
    EXPECT_EQ(m.q(0), std::max(0, k - 3)) << k;
  }
}

TEST(MeasurementModel, SettingsAreValidated) {
  using Sensor = ictl::SensorModel<double, 2, 2, 8>;
  auto build = [](auto edit) {
    Sensor::Settings s;
    edit(s);
    Sensor{s};
  };
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  EXPECT_TRUE(has(ictl_support::rejection([&] { build([](auto& s) { s.q_noise(1) = -1; }); }),
                  "q_noise[2] = -1 must be >= 0"));
  EXPECT_TRUE(has(ictl_support::rejection([&] {
                    build([](auto& s) { s.fe_bias(0) = std::numeric_limits<double>::infinity(); });
                  }),
                  "fe_bias[1] = inf must be finite"));
  EXPECT_TRUE(has(ictl_support::rejection([&] { build([](auto& s) { s.delay = 9; }); }),
                  "delay = 9 must lie in [0, 8]"));
  EXPECT_EQ(ictl_support::rejection([&] { build([](auto& s) { s.delay = 8; }); }), "accepted");
}

TEST(MeasurementModel, TheStiffnessTorqueBoundHoldsUnderAnySensorError) {
  // Property 8 bounds |u_i| for every q (|g_i(q)| <= B_gi, ||J_i^T(q)|| <= B_Ji) and every value of
  // the saturations' arguments; a sensor error only changes the arguments, so a design that meets
  // (22) keeps |u_i| < T_i whatever is read. [SS] Test 2 on ROTRADI with M_P, M_D scaled to meet
  // (22) and gross sensor errors (noise on every reading, a force bias, 2 periods of delay):
  // the command J^T(q_m) u_x + g(q_m), before the law's clip, stays below T_i at every tick.
  auto s = ictl::scenarios::stiffness_t2_rotradi();
  s.M_P *= 0.27;
  s.M_D *= 0.27;
  s.rule = ictl::DesignRule::sufficient;
  ictl::SensorSettings<double, 3, 3> ss;
  ss.q_noise.setConstant(0.02);
  ss.qd_noise.setConstant(0.5);
  ss.x_noise.setConstant(5e-3);
  ss.fe_noise.setConstant(5.0);
  ss.fe_bias.setConstant(3.0);
  ss.delay = 2;
  const ictl::SensorModel<double, 3, 3> sensor(ss);
  double worst = 0;  // max_i |u_i| / T_i before the clip
  int ticks = 0;
  ictl::scenarios::with_loop(s, [&](const auto& loop, const auto& X0) {
    ASSERT_TRUE(loop.controller().design().sufficient());
    const ictl::Rotradi<> arm;
    ictl::SampledSettings set;
    set.period = 1e-3;
    set.substeps = 10;
    set.duration = s.duration;
    ictl::simulate_sampled(loop, X0, set, sensor, [&](const auto& k) {
      const auto t = arm.workspace(k.measured.q);
      const Vec3 unclipped = arm.jacobian(t).transpose() * k.output.u_x + arm.gravity(t);
      worst = std::max(worst, unclipped.cwiseAbs().cwiseQuotient(s.T).maxCoeff());
      EXPECT_LT((unclipped - k.output.u).norm(), 1e-9) << "the clip engaged at t = " << k.t;
      ++ticks;
    });
  });
  std::printf("[SS] Test 2, (22) met, gross sensor errors: max |u_i| / T_i = %.4f over %d ticks\n",
              worst, ticks);
  EXPECT_LT(worst, 1.0);
  EXPECT_GT(ticks, 10000);
}

}  // namespace
