// Contact models and reference paths.
#include <gtest/gtest.h>

#include <cmath>

#include "ictl/environment/ring.hpp"
#include "ictl/trajectories/planar.hpp"
#include "ictl/trajectories/waypoints.hpp"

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
void expect_derivatives_consistent(const Path& p) {
  const double h = 1e-5;
  for (double t = 0; t < 10; t += 0.37) {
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

}  // namespace
