#include "keepaway/task.h"

#include <gtest/gtest.h>

#include <set>

namespace ka::keepaway {
namespace {

// which corner (0..3, counter-clockwise from -x -y) a point is nearest
int CornerOf(Vec2 p) { return p.y < 0 ? (p.x < 0 ? 0 : 1) : (p.x < 0 ? 3 : 2); }

TEST(Start, KeepersAtThreeCornersTakerAtTheFourthBallNearKeeperOne) {
  const KeepawayParams p;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng rng(seed);
    const EpisodeStart s = DrawStart(p, rng);
    ASSERT_EQ(s.keepers.size(), 3u);
    ASSERT_EQ(s.takers.size(), 1u);
    std::set<int> corners;
    const Region reg = MakeRegion(p);
    for (const Pose2& k : s.keepers) {
      corners.insert(CornerOf(k.p));
      // within inset .. inset + jitter of its corner, inside the region
      EXPECT_GE(reg.half_length_m - std::abs(k.p.x), p.start_inset_m - 1e-12);
      EXPECT_LE(reg.half_length_m - std::abs(k.p.x), p.start_inset_m + p.start_jitter_m + 1e-12);
      // facing the centre
      EXPECT_NEAR(NormalizeAngle(k.theta - Heading(-k.p)), 0.0, 1e-12);
    }
    EXPECT_EQ(corners.size(), 3u);
    EXPECT_EQ(corners.count(CornerOf(s.takers[0].p)), 0u) << "the taker takes the remaining corner";
    EXPECT_LE(Distance(s.ball, s.keepers[0].p), p.ball_offset_m + 2 * p.ball_jitter_m);
    EXPECT_LT(Norm(s.ball), Norm(s.keepers[0].p)) << "the ball lies towards the centre";
  }
}

TEST(Start, SameSeedSameStartAndGeneralTeamSizes) {
  KeepawayParams p;
  p.keepers = 4;
  p.takers = 3;
  Rng a(7), b(7), c(8);
  const EpisodeStart sa = DrawStart(p, a), sb = DrawStart(p, b), sc = DrawStart(p, c);
  ASSERT_EQ(sa.keepers.size(), 4u);
  ASSERT_EQ(sa.takers.size(), 3u);
  EXPECT_EQ(sa.ball, sb.ball);
  EXPECT_NE(sa.ball, sc.ball);
  // the fourth keeper near the centre, every taker in the same corner
  EXPECT_LT(Norm(sa.keepers[3].p), 0.2 * 3 * std::sqrt(2.0) + 1e-9);
  for (const Pose2& t : sa.takers) EXPECT_EQ(CornerOf(t.p), CornerOf(sa.takers[0].p));
}

TEST(Params, BadTeamsAndRegionsAreRejected) {
  KeepawayParams p;
  EXPECT_TRUE(p.Validate().ok());
  EXPECT_TRUE(ValidateRegion(p, 0.1).ok());
  p.keepers = kMaxKeepers + 1;
  EXPECT_FALSE(p.Validate().ok());
  p.keepers = 1;
  EXPECT_FALSE(p.Validate().ok());
  p.keepers = 3;
  p.takers = 0;
  EXPECT_FALSE(p.Validate().ok());
  p.takers = 1;
  p.region_length_m = 0.3;
  const Status s = ValidateRegion(p, 0.1);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("too small"), std::string::npos);
}

// a referee input with one keeper and one taker
struct Scene {
  std::vector<Vec2> keepers{{-2, -2}}, takers{{2, 2}};
  RefereeInput At(double t, Vec2 ball) const { return {t, ball, keepers, takers}; }
};

TEST(Referee, BallOutOfTheRegionEndsTheEpisode) {
  const KeepawayParams p;
  Referee ref(p);
  ref.Reset(0);
  Scene s;
  EXPECT_EQ(ref.Update(s.At(0.02, {2.9, 0})), EndReason::kNone);
  EXPECT_EQ(ref.Update(s.At(0.04, {3.01, 0})), EndReason::kOut);
  EXPECT_DOUBLE_EQ(ref.duration_s(), 0.04);
}

TEST(Referee, ATakersTouchEndsAtOnce) {
  const KeepawayParams p;
  Referee ref(p);
  ref.Reset(1.0);
  Scene s;
  EXPECT_EQ(ref.Update(s.At(1.02, {2 + p.touch_distance_m + 0.01, 2})), EndReason::kNone);
  EXPECT_EQ(ref.Update(s.At(1.04, {2 + p.touch_distance_m - 0.01, 2})), EndReason::kTaken);
  EXPECT_NEAR(ref.duration_s(), 0.04, 1e-12);
}

TEST(Referee, ControlAccumulatesAndAKeeperAloneResetsIt) {
  const KeepawayParams p;  // 0.28 m, 0.4 s
  Referee ref(p);
  ref.Reset(0);
  Scene s;
  const Vec2 near_taker{2.25, 2};  // 0.25 m from the taker, beyond a touch
  double t = 0;
  // 0.38 s of control: still on
  for (int i = 0; i < 19; ++i) ASSERT_EQ(ref.Update(s.At(t += 0.02, near_taker)), EndReason::kNone);
  // a keeper alone at the ball resets the count
  s.keepers[0] = {2.6, 2};
  ASSERT_EQ(ref.Update(s.At(t += 0.02, {2.75, 2})), EndReason::kNone);
  EXPECT_EQ(ref.control_s(), 0.0);
  s.keepers[0] = {-2, -2};
  for (int i = 0; i < 19; ++i) ASSERT_EQ(ref.Update(s.At(t += 0.02, near_taker)), EndReason::kNone);
  // the 20th cycle of control (0.4 s) ends it
  EXPECT_EQ(ref.Update(s.At(t += 0.02, near_taker)), EndReason::kTaken);
}

// The control distance is the taker's foot reach: a taker pressed against a
// keeper that stands between it and the ball (bodies touching, the ball
// against the keeper) is 0.2 + 0.142 = 0.342 m from the ball and must not
// win it through the keeper's body.
TEST(Referee, ATakerBehindAShieldingKeeperDoesNotControl) {
  const KeepawayParams p;
  constexpr double kBody = 0.10, kBall = 0.042;  // m, robot.body_radius_m and ball.radius_m
  Referee ref(p);
  ref.Reset(0);
  Scene s;  // the taker at (2, 2)
  s.keepers[0] = {2 + 2 * kBody, 2};
  const Vec2 shielded{s.keepers[0].x + kBody + kBall, 2};
  double t = 0;
  for (int i = 0; i < 200; ++i) ASSERT_EQ(ref.Update(s.At(t += 0.02, shielded)), EndReason::kNone) << t;
  // with the keeper gone, the same distance is still beyond the reach
  s.keepers[0] = {-2, -2};
  for (int i = 0; i < 200; ++i) ASSERT_EQ(ref.Update(s.At(t += 0.02, shielded)), EndReason::kNone) << t;
  // one foot length nearer, it is in reach and the count runs
  for (int i = 0; i < 25; ++i) ref.Update(s.At(t += 0.02, {2.2, 2}));
  EXPECT_TRUE(ref.ended());
}

TEST(Referee, TheEndIsAbsorbing) {
  const KeepawayParams p;
  Referee ref(p);
  ref.Reset(0);
  Scene s;
  ASSERT_EQ(ref.Update(s.At(0.5, {5, 0})), EndReason::kOut);
  // the ball back inside, time going on: still the same end at the same time
  EXPECT_EQ(ref.Update(s.At(0.52, {0, 0})), EndReason::kOut);
  EXPECT_EQ(ref.Update(s.At(9.0, {2.05, 2})), EndReason::kOut);
  EXPECT_DOUBLE_EQ(ref.end_s(), 0.5);
  EXPECT_TRUE(ref.ended());
}

TEST(Referee, TimeLimitTruncates) {
  KeepawayParams p;
  p.max_episode_s = 1.0;
  Referee ref(p);
  ref.Reset(0);
  Scene s;
  EXPECT_EQ(ref.Update(s.At(0.98, {0, 0})), EndReason::kNone);
  EXPECT_EQ(ref.Update(s.At(1.0, {0, 0})), EndReason::kTimeLimit);
  EXPECT_EQ(EndReasonName(EndReason::kTimeLimit), "time");
}

}  // namespace
}  // namespace ka::keepaway
