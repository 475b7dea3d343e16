// The integrator: fourth-order convergence, generic over the state type, fixed logging grid.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ictl/sim/rk4.hpp"
#include "ictl/sim/simulate.hpp"

namespace {

using Vec2 = Eigen::Vector2d;

// Harmonic oscillator with a time-dependent drive: x'' = -x + cos(2t), exact solution known.
struct Oscillator {
  Vec2 derivative(double t, const Vec2& x) const { return Vec2(x(1), -x(0) + std::cos(2 * t)); }
  static Vec2 exact(double t) {  // x(0) = 1, x'(0) = 0
    const double a = 1.0 + 1.0 / 3.0;
    return Vec2(a * std::cos(t) - std::cos(2 * t) / 3.0,
                -a * std::sin(t) + 2 * std::sin(2 * t) / 3.0);
  }
};

double error_at(double h) {
  ictl::SimulationSettings s;
  s.step = h;
  s.duration = 2.0;
  s.log_period = 2.0;
  const Vec2 x = ictl::simulate(Oscillator{}, Vec2(1, 0), s, [](double, const Vec2&) {});
  return (x - Oscillator::exact(2.0)).norm();
}

TEST(Rk4, ConvergesWithOrderFour) {
  const double e1 = error_at(0.02), e2 = error_at(0.01), e3 = error_at(0.005);
  const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
  std::printf("errors %.3g %.3g %.3g, observed order %.3f %.3f\n", e1, e2, e3, p1, p2);
  EXPECT_NEAR(p1, 4.0, 0.1);
  EXPECT_NEAR(p2, 4.0, 0.1);
}

// A user's own state type: only + and scalar * are needed.
struct Pair {
  double a, b;
  Pair operator+(const Pair& o) const { return {a + o.a, b + o.b}; }
  friend Pair operator*(double k, const Pair& p) { return {k * p.a, k * p.b}; }
};

TEST(Rk4, WorksOnAUserStateType) {
  Pair x{1.0, 0.0};
  const double h = 0.001;
  for (int k = 0; k < 1000; ++k) {
    x = ictl::rk4_step([](double, const Pair& p) { return Pair{p.b, -p.a}; }, k * h, x, h);
  }
  EXPECT_NEAR(x.a, std::cos(1.0), 1e-12);
  EXPECT_NEAR(x.b, -std::sin(1.0), 1e-12);
}

TEST(Simulate, LogsEveryPeriodAtStepBoundariesFromTimeZero) {
  ictl::SimulationSettings s;
  s.step = 2e-4;
  s.duration = 0.05;
  std::vector<double> times;
  ictl::simulate(Oscillator{}, Vec2(1, 0), s, [&](double t, const Vec2&) { times.push_back(t); });
  ASSERT_EQ(times.size(), 51u);
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_NEAR(times[i], 1e-3 * i, 1e-15);
  }
}

TEST(Simulate, LogsEveryStepWhenTheStepIsLongerThanTheLogPeriod) {
  ictl::SimulationSettings s;
  s.step = 2e-3;
  s.duration = 0.01;
  int n = 0;
  ictl::simulate(Oscillator{}, Vec2(1, 0), s, [&](double, const Vec2&) { ++n; });
  EXPECT_EQ(n, 6);
}

TEST(Simulate, RejectsBadSettings) {
  auto bad = [](double step, double duration, double log) {
    ictl::SimulationSettings s;
    s.step = step;
    s.duration = duration;
    s.log_period = log;
    ictl::simulate(Oscillator{}, Vec2(1, 0), s, [](double, const Vec2&) {});
  };
  EXPECT_THROW(bad(0.0, 1.0, 1e-3), std::invalid_argument);
  EXPECT_THROW(bad(-1e-3, 1.0, 1e-3), std::invalid_argument);
  EXPECT_THROW(bad(1e-3, NAN, 1e-3), std::invalid_argument);
  EXPECT_THROW(bad(3e-4, 1.0, 1e-3), std::invalid_argument);  // 1 ms is not a whole number of steps
  EXPECT_THROW(bad(1e-3, 1.0005, 1e-3), std::invalid_argument);
}

struct Blowup {
  Vec2 derivative(double, const Vec2& x) const { return Vec2(x(0) * x(0), 0); }
};

TEST(Simulate, StopsWithTheTimeAndComponentWhenTheStateDiverges) {
  ictl::SimulationSettings s;
  s.step = 1e-2;
  s.duration = 5.0;
  try {
    ictl::simulate(Blowup{}, Vec2(1, 0), s, [](double, const Vec2&) {});  // x = 1/(1 - t)
    FAIL() << "no divergence reported";
  } catch (const ictl::SimulationDiverged& e) {
    EXPECT_EQ(e.index(), 0);
    EXPECT_GT(e.time(), 0.9);
    EXPECT_LT(e.time(), 1.5);
  }
}

}  // namespace
