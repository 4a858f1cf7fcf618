#include "geometry/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ka {
namespace {

TEST(Geometry, NormalizeAngleWrapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(NormalizeAngle(3 * kPi), kPi);
  EXPECT_DOUBLE_EQ(NormalizeAngle(-kPi), kPi);
  EXPECT_NEAR(NormalizeAngle(2 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-2 * kPi - 0.25), -0.25, 1e-12);
}

TEST(Geometry, ComposeInverseIsIdentity) {
  const Pose2 a{{1.5, -2.0}, 0.7};
  const Pose2 id = Compose(a, Inverse(a));
  EXPECT_NEAR(id.p.x, 0, 1e-12);
  EXPECT_NEAR(id.p.y, 0, 1e-12);
  EXPECT_NEAR(id.theta, 0, 1e-12);
}

TEST(Geometry, BetweenRecoversRelativeMotion) {
  const Pose2 a{{1, 2}, 0.3}, b{{1.2, 2.5}, -0.4};
  const Pose2 d = Between(a, b);
  const Pose2 b2 = Compose(a, d);
  EXPECT_NEAR(b2.p.x, b.p.x, 1e-12);
  EXPECT_NEAR(b2.p.y, b.p.y, 1e-12);
  EXPECT_NEAR(b2.theta, b.theta, 1e-12);
}

TEST(Geometry, LocalGlobalRoundTrip) {
  const Pose2 pose{{3, -1}, 2.0};
  const Vec2 g{0.5, 4};
  const Vec2 back = ToGlobal(pose, ToLocal(pose, g));
  EXPECT_NEAR(back.x, g.x, 1e-12);
  EXPECT_NEAR(back.y, g.y, 1e-12);
}

TEST(Geometry, SphericalRoundTripAndConventions) {
  const Vec3 p{1, 1, 0};
  const Spherical s = ToSpherical(p);
  EXPECT_NEAR(s.horizontal, kPi / 4, 1e-12);  // to the left is positive
  EXPECT_NEAR(s.vertical, 0, 1e-12);
  const Vec3 q = FromSpherical(ToSpherical({2, -3, 0.5}));
  EXPECT_NEAR(q.x, 2, 1e-12);
  EXPECT_NEAR(q.y, -3, 1e-12);
  EXPECT_NEAR(q.z, 0.5, 1e-12);
}

TEST(Geometry, AngleAtIsUnsigned) {
  EXPECT_NEAR(AngleAt({1, 0}, {0, 0}, {0, 1}), kPi / 2, 1e-12);
  EXPECT_NEAR(AngleAt({0, 1}, {0, 0}, {1, 0}), kPi / 2, 1e-12);
  EXPECT_NEAR(AngleAt({1, 0}, {0, 0}, {-1, 0}), kPi, 1e-12);
}

TEST(Geometry, FastAtan2IsWithinItsBoundEverywhere) {
  double worst = 0;
  for (int i = 0; i < 3600; ++i) {
    for (double r : {1e-3, 0.7, 5.0}) {
      const double a = -kPi + 2 * kPi * (i + 0.5) / 3600;
      const double y = r * std::sin(a), x = r * std::cos(a);
      worst = std::max(worst, std::abs(NormalizeAngle(FastAtan2(y, x) - std::atan2(y, x))));
    }
  }
  EXPECT_LT(worst, 1.2e-5);
  EXPECT_GT(worst, 1e-7);  // it is an approximation, not std::atan2
  EXPECT_EQ(FastAtan2(0, 1), 0.0);
  EXPECT_NEAR(FastAtan2(1, 0), kPi / 2, 1.2e-5);
  EXPECT_NEAR(FastAtan2(0, -1), kPi, 1.2e-5);
}


// ulp-scaled distance between a and the reference b
double UlpsOff(double a, double b) {
  const double scale = std::max(std::abs(b), 1e-300);
  return std::abs(a - b) / (scale * std::numeric_limits<double>::epsilon());
}

TEST(Geometry, SinCosMatchesTheLibraryToAFewUlps) {
  double worst_abs = 0;
  for (int i = -200000; i <= 200000; ++i) {
    const double a = i * 1.37e-4 + (i % 7) * 1e-9;  // +-27 rad, not on a grid of pi
    double s, c;
    SinCos(a, &s, &c);
    worst_abs = std::max({worst_abs, std::abs(s - std::sin(a)), std::abs(c - std::cos(a))});
  }
  EXPECT_LT(worst_abs, 4e-16);
  // tiny angles keep their relative accuracy
  for (double a : {1e-300, -3e-200, 1e-12, -2.5e-8, 0.1, -0.7853, 0.7854}) {
    EXPECT_LT(UlpsOff(Sin(a), std::sin(a)), 2.0) << a;
    EXPECT_LT(UlpsOff(Cos(a), std::cos(a)), 2.0) << a;
  }
  // quadrant boundaries and large arguments
  for (double a : {kPi / 2, kPi, -kPi, 1.5 * kPi, 1000.0, -12345.678, 999999.5}) {
    EXPECT_NEAR(Sin(a), std::sin(a), 1e-15 * std::max(1.0, std::abs(a) / 1000)) << a;
    EXPECT_NEAR(Cos(a), std::cos(a), 1e-15 * std::max(1.0, std::abs(a) / 1000)) << a;
  }
  EXPECT_EQ(Sin(3e7), std::sin(3e7));  // beyond 1e6: the library's
  EXPECT_TRUE(std::isnan(Sin(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(Cos(std::nan(""))));
}

TEST(Geometry, Atan2MatchesTheLibraryToAFewUlps) {
  double worst = 0;
  for (int i = 0; i < 100000; ++i) {
    const double t = i * (2 * kPi / 100000) - kPi + 1e-7;
    for (double r : {1e-9, 0.37, 1.0, 250.0}) {
      const double y = r * std::sin(t), x = r * std::cos(t);
      worst = std::max(worst, UlpsOff(Atan2(y, x), std::atan2(y, x)));
    }
  }
  EXPECT_LT(worst, 4.0);
  // signed zeros, axes and non-finite input follow std::atan2
  for (double y : {0.0, -0.0, 1.0, -1.0})
    for (double x : {0.0, -0.0, 2.0, -2.0}) {
      const double a = Atan2(y, x), b = std::atan2(y, x);
      EXPECT_NEAR(a, b, 1e-15) << y << " " << x;
      EXPECT_EQ(std::signbit(a), std::signbit(b)) << y << " " << x;
    }
  EXPECT_TRUE(std::isnan(Atan2(std::nan(""), 1.0)));
  EXPECT_NEAR(Atan2(1.0, std::numeric_limits<double>::infinity()), 0.0, 0);
  EXPECT_NEAR(Atan2(1e-310, 1.0), 1e-310, 1e-320);
  EXPECT_NEAR(Atan2(1.0, 1e-310), kPi / 2, 1e-16);
}

}  // namespace
}  // namespace ka
