#include "track/common.h"

#include <gtest/gtest.h>

#include "core/rng.h"

namespace ka::track {
namespace {

TEST(FrameStep, MatchesGeometryToLocal) {
  // the next torso frame is the pose (d, dtheta) in the previous one
  Rng rng(1);
  for (int i = 0; i < 100; ++i) {
    const Motion m{rng.Uniform(-0.1, 0.1), rng.Uniform(-0.1, 0.1), rng.Uniform(-1, 1)};
    const Vec2 p{rng.Uniform(-5, 5), rng.Uniform(-5, 5)};
    const Vec2 want = ToLocal(Pose2{{m.dx_m, m.dy_m}, m.dtheta_rad}, p);
    const Vec2 got = FrameStep(m).Point(p);
    EXPECT_NEAR(got.x, want.x, 1e-12);
    EXPECT_NEAR(got.y, want.y, 1e-12);
  }
}

TEST(FrameStep, TurningLeftMovesTheBallRight) {
  // a ball straight ahead appears to the right after a left (positive) turn
  const Vec2 p = FrameStep(Motion{0, 0, 0.1}).Point({2, 0});
  EXPECT_GT(p.x, 1.9);
  EXPECT_LT(p.y, -0.19);
}

TEST(FrameStep, CovarianceIsRotatedConsistently) {
  // rotating a covariance matches the sample covariance of rotated points
  const Motion m{0, 0, 0.7};
  const FrameStep f(m);
  const Cov2 k{0.04, 0.01, 0.01};
  const Cov2 r = f.Covariance(k);
  // variance along a direction u: u^T K u; in the new frame the direction is R u
  const Vec2 u = Normalized({1, 2});
  const Vec2 ru = f.Direction(u);
  const double before = u.x * u.x * k.xx + 2 * u.x * u.y * k.xy + u.y * u.y * k.yy;
  const double after = ru.x * ru.x * r.xx + 2 * ru.x * ru.y * r.xy + ru.y * ru.y * r.yy;
  EXPECT_NEAR(before, after, 1e-15);
  EXPECT_NEAR(r.xx + r.yy, k.xx + k.yy, 1e-15);
}

TEST(PolarCovariance, RangeAlongBearingCrossAcross) {
  const Cov2 ahead = PolarCovariance(0, 0.01, 0.03);
  EXPECT_NEAR(ahead.xx, 1e-4, 1e-15);
  EXPECT_NEAR(ahead.yy, 9e-4, 1e-15);
  EXPECT_NEAR(ahead.xy, 0, 1e-15);
  const Cov2 left = PolarCovariance(kPi / 2, 0.01, 0.03);
  EXPECT_NEAR(left.xx, 9e-4, 1e-15);
  EXPECT_NEAR(left.yy, 1e-4, 1e-15);
  const Cov2 diag = PolarCovariance(kPi / 4, 0.01, 0.03);
  EXPECT_NEAR(diag.xy, 0.5 * (1e-4 - 9e-4), 1e-15);
}

TEST(PolarCovariance, AtAPositionMatchesTheBearingForm) {
  for (const Vec2 p : {Vec2{3, 0}, Vec2{-1, 2}, Vec2{0.5, -4}, Vec2{-2, -2}}) {
    const Cov2 a = PolarCovarianceAt(p, 0.004, 0.011), b = PolarCovariance(Heading(p), 0.004, 0.011);
    EXPECT_NEAR(a.xx, b.xx, 1e-17);
    EXPECT_NEAR(a.xy, b.xy, 1e-17);
    EXPECT_NEAR(a.yy, b.yy, 1e-17);
  }
  const Cov2 o = PolarCovarianceAt({0, 0}, 0.01, 0.02);
  EXPECT_NEAR(o.xx, 1e-4, 1e-18);
  EXPECT_NEAR(o.yy, 4e-4, 1e-18);
}

TEST(MakeBallMeasurement, PolarFormIsConsistent) {
  const BallMeasurement z = MakeBallMeasurement({3, -4}, 0.01, 0.02);
  EXPECT_DOUBLE_EQ(z.range_m, 5);
  EXPECT_DOUBLE_EQ(z.bearing_rad, std::atan2(-4, 3));
  EXPECT_FALSE(z.from_teammate);
}

TEST(Diverged, CatchesNanAndBounds) {
  DivergenceParams d;
  EXPECT_FALSE(Diverged({{1, 2}, {0.5, 0}, 0.01, 0.01, 0.1, 0.1}, d));
  EXPECT_TRUE(Diverged({{std::nan(""), 2}, {}, 0, 0, 0, 0}, d));
  EXPECT_TRUE(Diverged({{1, 2}, {}, std::nan(""), 0, 0, 0}, d));
  EXPECT_TRUE(Diverged({{1e3, 2}, {}, 0, 0, 0, 0}, d));
  EXPECT_TRUE(Diverged({{1, 2}, {0, 60}, 0, 0, 0, 0}, d));
  EXPECT_TRUE(Diverged({{1, 2}, {}, 0, 2e3, 0, 0}, d));
  EXPECT_TRUE(Diverged({{1, 2}, {}, 0, -1e-3, 0, 0}, d));
  EXPECT_TRUE(Diverged({{1, 2}, {}, 0, 0, 0, 1e5}, d));
}

}  // namespace
}  // namespace ka::track
