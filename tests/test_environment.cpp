// Contact models and reference paths.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ictl/environment/plane.hpp"
#include "ictl/environment/ring.hpp"
#include "ictl/trajectories/planar.hpp"
#include "ictl/trajectories/spatial.hpp"
#include "ictl/trajectories/waypoints.hpp"
#include "support/rejection.hpp"

namespace {

using Vec2 = Eigen::Vector2d;

TEST(RingSurface, PushesOnlyWhenPressedIntoTheWall) {
  const ictl::RingSurface<double> ring(Vec2(0.5, -0.4), 0.24, 5000);
  EXPECT_EQ(ring.force(Vec2(0.5, -0.4 - 0.2), Vec2::Zero()), Vec2::Zero());   // inside: free
  EXPECT_EQ(ring.force(Vec2(0.5, -0.4 - 0.24), Vec2::Zero()), Vec2::Zero());  // on the surface
  for (double phi = -M_PI; phi < M_PI; phi += 0.1) {  // all four quadrants: atan2, not atan
    const Vec2 dir(std::cos(phi), std::sin(phi));
    const Vec2 f = ring.force(Vec2(0.5, -0.4) + 0.242 * dir, Vec2::Zero());
    EXPECT_NEAR(f.norm(), 5000 * 0.002, 1e-9);
    EXPECT_NEAR(f.dot(dir), f.norm(), 1e-9) << "force not radial outwards at phi = " << phi;
  }
  EXPECT_NEAR(ring.potential(Vec2(0.5 + 0.25, -0.4)), 0.5 * 5000 * 0.01 * 0.01, 1e-12);
  EXPECT_THROW(ictl::RingSurface<double>(Vec2(0, 0), 0.0, 5000), std::invalid_argument);
  EXPECT_THROW(ictl::RingSurface<double>(Vec2(0, 0), 0.2, -1), std::invalid_argument);
}

template <class Path>
void expect_derivatives_consistent(const Path& p, double t_first = 0) {
  const double h = 1e-5;
  for (double t = t_first; t < 10; t += 0.37) {
    const auto r = p.at(t), a = p.at(t + h), b = p.at(t - h);
    EXPECT_LT((r.xd - (a.x - b.x) / (2 * h)).norm(), 1e-8);
    EXPECT_LT((r.xdd - (a.xd - b.xd) / (2 * h)).norm(), 1e-7);
  }
}

TEST(Paths, LissajousIs39AndCircleIs41) {
  const ictl::LissajousPath<double> l(Vec2(0.35, -0.4), 0.25, 3, 2);
  EXPECT_LT((l.at(0).x - Vec2(0.35, -0.4)).norm(), 1e-15);
  expect_derivatives_consistent(l);
  const ictl::CirclePath<double> c(Vec2(0.5, -0.4), 0.25, M_PI / 4);
  EXPECT_LT((c.at(0).x - Vec2(0.75, -0.4)).norm(), 1e-15);  // (41) as printed
  EXPECT_LT((c.at(2).x - Vec2(0.5, -0.65)).norm(), 1e-15);  // a quarter turn later, clockwise
  expect_derivatives_consistent(c);
  const ictl::CirclePath<double> shifted(Vec2(0.5, -0.4), 0.25, M_PI / 4, M_PI / 2);
  EXPECT_LT((shifted.at(0).x - Vec2(0.5, -0.65)).norm(), 1e-15);
}

TEST(Paths, AHeldPathIsTheSetPointAtEveryTime) {
  using Vec3 = Eigen::Vector3d;
  const Vec3 x(0.4, -0.1, 0.3);
  const auto held = ictl::PiecewiseLinearPath<double, 3>::hold(x);
  const ictl::SetPoint<double, 3> set(x);
  for (double t : {-1.0, 0.0, 0.5, 1e3}) {
    const auto a = held.at(t), b = set.at(t);
    EXPECT_EQ(a.x, b.x) << t;  // exactly: the scenarios' set points run through it
    EXPECT_EQ(a.xd, b.xd) << t;
    EXPECT_EQ(a.xdd, b.xdd) << t;
  }
  EXPECT_EQ(held.duration(), 0.0);
  using Path = ictl::PiecewiseLinearPath<double, 3>;
  EXPECT_THROW(Path::hold(Vec3(0, NAN, 0)), std::invalid_argument);
}

TEST(Paths, AMinimumJerkMoveGoesFromRestToRestAlongTheLine) {
  using Vec3 = Eigen::Vector3d;
  const Vec3 a(0.4, -0.1, 0.3), b(0.5, 0.1, 0.2);
  const ictl::MinimumJerkMove<double, 3> m(a, b, 2.0, 1.0);
  for (double t : {-1.0, 0.0, 1.0}) {  // before the start: the first point at rest
    EXPECT_EQ(m.at(t).x, a);
    EXPECT_EQ(m.at(t).xd, Vec3::Zero());
  }
  EXPECT_LT((m.at(2.0).x - 0.5 * (a + b)).norm(), 1e-15);           // half way at half time
  EXPECT_LT((m.at(2.0).xd - 1.875 / 2.0 * (b - a)).norm(), 1e-15);  // peak speed 15/8 of the mean
  EXPECT_EQ(m.at(3.0).x, b);
  EXPECT_EQ(m.at(5.0).xd, Vec3::Zero());
  for (double t = 1.05; t < 3; t += 0.1) {  // on the segment between a and b
    const Vec3 d = m.at(t).x - a;
    EXPECT_LT((d - d.dot(b - a) / (b - a).squaredNorm() * (b - a)).norm(), 1e-15) << t;
  }
  expect_derivatives_consistent(m, 0.05);
  EXPECT_EQ(m.duration(), 3.0);
  EXPECT_THROW((ictl::MinimumJerkMove<double, 3>(a, b, 0.0)), std::invalid_argument);
  EXPECT_THROW((ictl::MinimumJerkMove<double, 3>(a, Vec3(0, NAN, 0), 1.0)), std::invalid_argument);
}

TEST(Paths, ACircleInSpaceTurnsAboutItsNormalFromRest) {
  using Vec3 = Eigen::Vector3d;
  const Vec3 c(0.5, 0.0, 0.4), n(0, 1, 1), start = c + 0.1 * Vec3(1, 0, 0);
  const double omega = 2 * M_PI / 5, ramp = 2.0;
  const ictl::Circle3Path<double> p(c, n, start, omega, ramp);
  EXPECT_NEAR(p.radius(), 0.1, 1e-15);
  EXPECT_LT((p.at(0).x - start).norm(), 1e-15);
  EXPECT_EQ(p.at(0).xd, Vec3::Zero());  // from rest
  for (double t = 0; t < 10; t += 0.13) {
    const auto r = p.at(t);
    EXPECT_NEAR((r.x - c).norm(), 0.1, 1e-12) << t;  // on the circle
    EXPECT_NEAR((r.x - c).dot(n), 0.0, 1e-12) << t;  // in its plane
    if (t > ramp) {
      EXPECT_NEAR(r.xd.norm(), 0.1 * omega, 1e-12) << t;  // full speed after the ramp
      EXPECT_GT((r.x - c).cross(r.xd).dot(n), 0) << t;    // right-handed about the normal
    }
  }
  expect_derivatives_consistent(p, 0.05);
  expect_derivatives_consistent(ictl::Circle3Path<double>(c, n, start, -omega), 0.05);
  EXPECT_THROW(ictl::Circle3Path<double>(c, n, c + Vec3(0, 0.1, 0), omega), std::invalid_argument);
  EXPECT_THROW(ictl::Circle3Path<double>(c, Vec3::Zero(), start, omega), std::invalid_argument);
  EXPECT_THROW(ictl::Circle3Path<double>(c, n, c, omega), std::invalid_argument);
  EXPECT_THROW(ictl::Circle3Path<double>(c, n, start, omega, -1), std::invalid_argument);
  EXPECT_THROW(ictl::Circle3Path<double>(c, n, start, NAN), std::invalid_argument);
  EXPECT_THROW(ictl::Circle3Path<double>(c, n, start, omega, INFINITY), std::invalid_argument);
  EXPECT_THROW((ictl::MinimumJerkMove<double, 3>(c, start, -1.0)), std::invalid_argument);
}

TEST(Paths, ALineIsTheOneSegmentPath) {
  using Vec3 = Eigen::Vector3d;
  const Vec3 a(0.4, -0.1, 0.3), b(0.4, 0.1, 0.3);
  const auto l = ictl::PiecewiseLinearPath<double, 3>::line(a, b, 2.0);
  EXPECT_LT((l.at(1.0).x - 0.5 * (a + b)).norm(), 1e-15);
  EXPECT_LT((l.at(0.5).xd - 0.5 * (b - a)).norm(), 1e-15);
  EXPECT_EQ(l.at(3.0).x, b);
  EXPECT_EQ(l.duration(), 2.0);
}

}  // namespace

// The plane's tangential friction: along the sliding velocity (the tool drags the surface), of
// mu f_n + c |v_t| once |v_t| >> v_s, nothing at rest or off the surface; the normal force is the
// frictionless one.
TEST(PlaneSurface, TheFrictionActsAlongTheSlidingAndOnlyInContact) {
  using Vec3 = Eigen::Vector3d;
  ictl::ContactFriction<double> fr;
  fr.mu = 0.3;
  fr.viscous = 5;
  fr.slip_speed = 0.01;
  const ictl::PlaneSurface<double, 3> plane(Vec3::Zero(), Vec3::UnitZ(), 1e4, fr);
  const Vec3 x(0.1, 0.2, -0.002);  // 2 mm in: f_n = 20 N
  const Vec3 v(0.3, -0.4, 0.7);    // sliding at 0.5 m/s, the normal part ignored
  const Vec3 f = plane.force(x, v);
  EXPECT_NEAR(f.z(), -20, 1e-12);
  const Vec3 t = f - f.z() * Vec3::UnitZ();
  const Vec3 v_t(0.3, -0.4, 0);
  EXPECT_NEAR(t.normalized().dot(v_t.normalized()), 1, 1e-12);
  EXPECT_NEAR(t.norm(), 0.3 * 20 * std::tanh(50.0) + 5 * 0.5, 1e-9);
  EXPECT_EQ(plane.force(x, Vec3(0, 0, 0.1)), Vec3(0, 0, -20));  // no sliding
  EXPECT_EQ(plane.force(Vec3(0, 0, 0.001), v), Vec3::Zero());   // off the surface
  const Vec3 slow = plane.force(x, Vec3(1e-6, 0, 0));           // linear near rest: mu f_n / v_s
  EXPECT_NEAR(slow.x(), (0.3 * 20 / 0.01 + 5) * 1e-6, 1e-11);   // tanh: -(s / v_s)^2 / 3 relative
  ictl::ContactFriction<double> bad = fr;
  bad.mu = -0.1;
  EXPECT_NE(ictl_support::rejection([&] {
              ictl::PlaneSurface<double, 3>(Vec3::Zero(), Vec3::UnitZ(), 1e4, bad);
            }).find("friction.mu"),
            std::string::npos);
  bad = fr;
  bad.slip_speed = 0;
  EXPECT_NE(ictl_support::rejection([&] {
              ictl::PlaneSurface<double, 3>(Vec3::Zero(), Vec3::UnitZ(), 1e4, bad);
            }).find("friction.slip_speed"),
            std::string::npos);
}
