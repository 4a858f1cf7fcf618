// The geometric parts of the skills; the skills acting in the simulator are
// tested in exp/keepaway_skills_test.cc.
#include "keepaway/skills.h"

#include <gtest/gtest.h>

namespace ka::keepaway {
namespace {

TEST(GetOpen, ChoosesAnOpenLaneInsideTheRegionAwayFromTheTaker) {
  const KeeperSkillParams p;
  const Vec2 takers[] = {{-1.0, 0.0}};
  const Vec2 others[] = {{2.0, 2.0}};
  GetOpenInput in{{-2.2, 0.0}, {{1.0, -1.0}, 0}, takers, others, 3, 3, std::nullopt};
  const Vec2 c = GetOpenTarget(in, p);
  // inside the region less the border, within pass range, the taker off the lane
  EXPECT_LE(std::abs(c.x), 3 - p.getopen_border_m + 1e-9);
  EXPECT_LE(std::abs(c.y), 3 - p.getopen_border_m + 1e-9);
  const double d = Distance(in.ball, c);
  EXPECT_GE(d, p.getopen_min_pass_m);
  EXPECT_LE(d, p.getopen_max_pass_m);
  EXPECT_GT(AngleAt(c, in.ball, takers[0]), p.getopen_lane_rad);
  EXPECT_GT(Distance(c, takers[0]), 1.0);
}

TEST(GetOpen, KeepsTheCurrentTargetUnlessClearlyBetter) {
  const KeeperSkillParams p;
  const Vec2 takers[] = {{0.0, 0.0}};
  GetOpenInput in{{-2.0, -2.0}, {{1.0, 1.0}, 0}, takers, {}, 3, 3, std::nullopt};
  const Vec2 best = GetOpenTarget(in, p);
  // a slightly worse current target is kept; an invalid one (on the taker's lane) is dropped
  in.current = best + Vec2{0.05, 0};
  EXPECT_EQ(GetOpenTarget(in, p), *in.current);
  in.current = Vec2{1.0, 1.0};
  EXPECT_EQ(GetOpenTarget(in, p), best);
}

TEST(GetOpen, NoQualifyingPointMeansTheCentre) {
  KeeperSkillParams p;
  p.getopen_min_pass_m = 20;
  p.getopen_max_pass_m = 30;
  GetOpenInput in{{0, 0}, {{1, 1}, 0}, {}, {}, 3, 3, std::nullopt};
  EXPECT_EQ(GetOpenTarget(in, p), (Vec2{0, 0}));
}

TEST(Skills, TimeToReachGrowsWithDistanceAndTurn) {
  const KeeperSkillParams p;
  const Pose2 me{{0, 0}, 0};
  EXPECT_NEAR(TimeToReach(me, {1.2, 0}, p), 1.2 / p.walk_speed_mps, 1e-12);
  EXPECT_GT(TimeToReach(me, {-1.2, 0}, p), TimeToReach(me, {1.2, 0}, p) + 2.0);
  EXPECT_LT(TimeToReach(me, {1, 0}, p), TimeToReach(me, {2, 0}, p));
}

TEST(Skills, PredictionFollowsTheRollingDecay) {
  const KeeperSkillParams p;
  Beliefs b{{{0, 0}, 0}, {1, 0}, {2, 0}};
  // a rolling ball stops after v / k
  EXPECT_NEAR(PredictBall(b, p, 100).x, 1 + 2 / p.rolling_decay_per_s, 1e-9);
  EXPECT_NEAR(PredictBall(b, p, 0).x, 1, 1e-12);
  // a ball at rest is met where it lies; a rolling one farther along
  EXPECT_EQ(InterceptPoint({{{0, 0}, 0}, {1, 0}, {0, 0}}, p), (Vec2{1, 0}));
  EXPECT_GT(InterceptPoint(b, p).x, 1.5);
}

}  // namespace
}  // namespace ka::keepaway
