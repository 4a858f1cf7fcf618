#include "env/pass_follow.h"

#include <gtest/gtest.h>

#include <vector>

namespace ka::env {
namespace {

const std::vector<Vec2> kFollowKeepers = {{-2, -2}, {2, -2}, {2, 2}};

// The rules in their order: the first robot near the ball has it (keepers
// before takers, never the passer), else the ball out, else stopped.
TEST(PassFollow, TheNearestRulesInTheirOrder) {
  PassFollower f(keepaway::MakeRegion(keepaway::KeepawayParams{}));
  const std::vector<Vec2> takers = {{1.9, -2.1}};
  f.Kick(0, 2, 0.5, 3.0, {-1.8, -2});
  EXPECT_TRUE(f.following());
  // near the passer only: nothing
  f.Update({-1.8, -2}, 3.0, kFollowKeepers, takers);
  EXPECT_TRUE(f.following());
  // keeper 2 and the taker both within 0.3 m: the keeper has it (not the intended one)
  f.Update({2.0, -2.2}, 0.01, kFollowKeepers, takers);
  ASSERT_EQ(f.passes().size(), 1u);
  EXPECT_EQ(f.passes()[0].outcome, "received");
  EXPECT_FALSE(f.passes()[0].to_intended);
  EXPECT_NEAR(f.passes()[0].distance_m, Distance(Vec2{-1.8, -2}, Vec2{2.0, -2.2}), 1e-12);
  // no kick followed: updates change nothing
  f.Update({0, 0}, 0, kFollowKeepers, takers);
  EXPECT_EQ(f.passes().size(), 1u);
  // out before stopped, a slow ball inside is stopped
  f.Kick(1, 0, 0.2, 1.0, {1.8, -2});
  f.Update({0, -3.1}, 0.01, kFollowKeepers, takers);
  f.Kick(1, 0, 0.2, 1.0, {1.8, -2});
  f.Update({0.5, -2.5}, 0.04, kFollowKeepers, takers);
  ASSERT_EQ(f.passes().size(), 3u);
  EXPECT_EQ(f.passes()[1].outcome, "out");
  EXPECT_EQ(f.passes()[2].outcome, "stopped");
}

// A kick while another is followed ends that one; so does the episode's end;
// the speed is the highest reported.
TEST(PassFollow, ANewKickOrTheEndEndsTheOneFollowed) {
  PassFollower f(keepaway::MakeRegion(keepaway::KeepawayParams{}));
  const std::vector<Vec2> takers = {{-2, 2}};
  f.Kick(0, 1, 0.5, 1.0, {-1.8, -2});
  f.RaiseSpeed(2.5);
  f.RaiseSpeed(2.0);
  f.Update({-1.0, -2}, 2.0, kFollowKeepers, takers);
  f.Kick(2, 1, 0.7, 1.5, {-0.5, -2});
  f.Finish({0.5, -2});
  ASSERT_EQ(f.passes().size(), 2u);
  EXPECT_EQ(f.passes()[0].outcome, "ended");
  EXPECT_DOUBLE_EQ(f.passes()[0].speed_mps, 2.5);
  EXPECT_NEAR(f.passes()[0].distance_m, 1.3, 1e-12);
  EXPECT_EQ(f.passes()[1].outcome, "ended");
  EXPECT_EQ(f.passes()[1].passer, 2);
  EXPECT_NEAR(f.passes()[1].distance_m, 1.0, 1e-12);
  EXPECT_FALSE(f.following());
  f.Clear();
  EXPECT_TRUE(f.passes().empty());
}

}  // namespace
}  // namespace ka::env
