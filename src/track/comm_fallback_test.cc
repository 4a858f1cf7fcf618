#include "track/comm_fallback.h"

#include <gtest/gtest.h>

#include "track/factory.h"

namespace ka::track {
namespace {

TEST(CommFallback, HeardBallOnlyAfterThreeSecondsUnseen) {
  CommFallback f(CommParams{});
  const CommBall heard{true, {1, 2}, {0, 0}, 0};
  EXPECT_FALSE(f.UseHeard(0.0, heard, 0.02));
  EXPECT_FALSE(f.UseHeard(2.99, heard, 0.02));
  EXPECT_FALSE(f.UseHeard(3.0, heard, 0.02));  // "more than 3000 ms"
  EXPECT_TRUE(f.UseHeard(3.02, heard, 0.02));
  EXPECT_TRUE(f.UseHeard(1e9, heard, 0.02));  // never seen
}

TEST(CommFallback, StaleOrEmptyReportsAreNoPercept) {
  CommFallback f(CommParams{});
  EXPECT_FALSE(f.UseHeard(5, CommBall{false, {}, {}, 0}, 0.02));
  EXPECT_FALSE(f.UseHeard(5, CommBall{true, {1, 2}, {}, 0}, 1.5));
  EXPECT_FALSE(f.UseHeard(5, CommBall{true, {1, 2}, {}, 0}, -0.1));
  EXPECT_FALSE(f.UseHeard(std::nan(""), CommBall{true, {1, 2}, {}, 0}, 0.02));
  CommParams p;
  p.fallback_timeout_s = 0.5;
  EXPECT_TRUE(CommFallback(p).UseHeard(0.6, CommBall{true, {1, 2}, {}, 0}, 0.02));
}

TEST(HeardToMeasurement, GlobalBallIntoTheTorsoFrameRolledForward) {
  // the listener at (1, 1) facing +y; a ball heard at (1, 3) rolling +x at 1 m/s
  const Pose2 self{{1, 1}, kPi / 2};
  const CommBall heard{true, {1, 3}, {1, 0}, 0};
  const double k = 1.0616, t = 0.04;
  const BallMeasurement z = HeardToMeasurement(heard, t, self, k, 0.1);
  const double rolled = (1 - std::exp(-k * t)) / k;
  // global (1 + rolled, 3) is 2 m ahead and `rolled` to the right
  EXPECT_NEAR(z.pos_m.x, 2, 1e-12);
  EXPECT_NEAR(z.pos_m.y, -rolled, 1e-12);
  EXPECT_NEAR(z.vel_mps.x, 0, 1e-12);
  EXPECT_NEAR(z.vel_mps.y, -std::exp(-k * t), 1e-12);
  EXPECT_TRUE(z.from_teammate);
  EXPECT_TRUE(z.has_velocity);
  EXPECT_NEAR(z.range_m, Norm(z.pos_m), 1e-12);
  EXPECT_EQ(z.sigma_cross_m, 0.1);
}

TEST(HeardToMeasurement, ThroughTheCodecIntoEveryTracker) {
  // a teammate's global ball goes through the say/hear codec and becomes a
  // percept every tracker accepts
  const CommBall sent{true, {4.5, -2.25}, {0.3, 0.1}, 777};
  const Result<CommBall> got = DecodeBall(*EncodeBall(sent));
  ASSERT_TRUE(got.ok());
  const Pose2 self{{3, -2}, 0.3};
  const BallMeasurement z = HeardToMeasurement(*got, 0.02, self, 1.0616, 0.1);
  for (const std::string& n : TrackerNames()) {
    auto t = std::move(MakeTracker(n, TrackParams{})).value();
    t->Update(z);
    ASSERT_TRUE(t->Estimate().valid) << n;
    const Vec2 global = ToGlobal(self, t->Estimate().pos_m);
    EXPECT_NEAR(global.x, 4.5 + 0.3 * 0.02, 1e-3) << n;
    EXPECT_NEAR(global.y, -2.25 + 0.1 * 0.02, 1e-3) << n;
  }
}

}  // namespace
}  // namespace ka::track
