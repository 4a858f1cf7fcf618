#include "geometry/geometry.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ka
