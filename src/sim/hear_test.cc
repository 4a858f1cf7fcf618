#include "sim/hear.h"

#include <gtest/gtest.h>

#include <string>

namespace ka::sim {
namespace {

TEST(Hear, DefaultsAreSimSparksAndValid) {
  const HearParams p;
  EXPECT_TRUE(Validate(p).ok());
  EXPECT_EQ(p.range_m, 50);
  EXPECT_EQ(p.max_chars, 20);
  HearParams bad;
  bad.hear_decay = 0;
  EXPECT_NE(Validate(bad).message().find("hear.hear_decay"), std::string::npos);
}

TEST(Hear, DescribeRegistersEveryFieldUnderHear) {
  HearParams p;
  ParamRegistry r;
  Describe(p, r);
  EXPECT_EQ(r.entries().size(), 5u);
  for (const auto& e : r.entries()) EXPECT_EQ(e.key.rfind("hear.", 0), 0u) << e.key;
  ASSERT_TRUE(r.Set("hear.range_m", "30").ok());
  EXPECT_EQ(p.range_m, 30);
}

TEST(Hear, OneTeammateMessageEveryTwoCycles) {
  HearCapacity cap;
  int accepted = 0;
  for (int cycle = 0; cycle < 100; ++cycle) {
    // three teammates speak every cycle; the first processed may win
    const bool first = cap.TryAccept(true);
    const bool second = cap.TryAccept(true);
    const bool third = cap.TryAccept(true);
    EXPECT_FALSE(second);
    EXPECT_FALSE(third);
    EXPECT_EQ(first, cycle % 2 == 0) << cycle;
    accepted += first;
    cap.Tick();
  }
  EXPECT_EQ(accepted, 50);
}

TEST(Hear, TeammatesAndOpponentsHaveSeparateCapacities) {
  HearCapacity cap;
  EXPECT_TRUE(cap.TryAccept(true));
  EXPECT_TRUE(cap.TryAccept(false));  // an opponent is still heard in the same cycle
  EXPECT_FALSE(cap.TryAccept(true));
  EXPECT_FALSE(cap.TryAccept(false));
  cap.Tick();
  EXPECT_FALSE(cap.TryAccept(false));  // one cycle refunds only half
  cap.Tick();
  EXPECT_TRUE(cap.TryAccept(false));
  EXPECT_TRUE(cap.TryAccept(true));
}

TEST(Hear, RefusedMessagesCostNothingAndRefundsStopAtTheCeiling) {
  HearCapacity cap;
  for (int i = 0; i < 10; ++i) cap.Tick();
  EXPECT_EQ(cap.mate_capacity(), 2);  // does not bank more than one message
  EXPECT_TRUE(cap.TryAccept(true));
  EXPECT_FALSE(cap.TryAccept(true));
  EXPECT_EQ(cap.mate_capacity(), 0);
  cap.Tick();
  EXPECT_FALSE(cap.TryAccept(true));
  EXPECT_EQ(cap.mate_capacity(), 1);
}

TEST(Hear, OtherCapacitiesFollowTheParameters) {
  HearParams p;
  p.hear_max = 6;
  p.hear_decay = 2;  // three messages banked, one refunded every 2 cycles
  HearCapacity cap(p);
  EXPECT_TRUE(cap.TryAccept(true));
  EXPECT_TRUE(cap.TryAccept(true));
  EXPECT_TRUE(cap.TryAccept(true));
  EXPECT_FALSE(cap.TryAccept(true));
}

TEST(Hear, SpeakerAlwaysHearsItselfOthersNeedRangeAndCapacity) {
  const HearParams p;
  HearCapacity self_cap, near_cap, far_cap;
  const Vec2 speaker{0, 0};
  for (int cycle = 0; cycle < 4; ++cycle) {
    // own message: every cycle, without paying
    EXPECT_TRUE(Hears(p, self_cap, true, true, speaker, speaker, 8));
    EXPECT_EQ(self_cap.mate_capacity(), 2);
    // a teammate 49 m away: every second cycle
    EXPECT_EQ(Hears(p, near_cap, false, true, speaker, {49, 0}, 8), cycle % 2 == 0);
    // 51 m away: never, and the capacity is not spent
    EXPECT_FALSE(Hears(p, far_cap, false, true, speaker, {0, 51}, 8));
    EXPECT_EQ(far_cap.mate_capacity(), 2);
    self_cap.Tick();
    near_cap.Tick();
    far_cap.Tick();
  }
  // too long: dropped for everyone
  HearCapacity c;
  EXPECT_FALSE(Hears(p, c, true, true, speaker, speaker, 21));
  EXPECT_FALSE(Hears(p, c, false, true, speaker, {1, 0}, 21));
  EXPECT_TRUE(Hears(p, c, false, true, speaker, {1, 0}, 20));
  EXPECT_TRUE(InHearRange(p, {0, 0}, {30, 40}));  // exactly 50 m
}

TEST(Hear, DirectionIsInTheListenerTeamsFieldFrame) {
  // speaker straight +y of the listener: 90 deg for the left team, -90 for the right
  EXPECT_NEAR(HearDirectionRad({1, 3}, {1, 1}, false), kPi / 2, 1e-12);
  EXPECT_NEAR(HearDirectionRad({1, 3}, {1, 1}, true), -kPi / 2, 1e-12);
  EXPECT_NEAR(HearDirectionRad({0, 0}, {1, 0}, false), kPi, 1e-12);
  EXPECT_NEAR(HearDirectionRad({0, 0}, {1, 0}, true), 0, 1e-12);
}

}  // namespace
}  // namespace ka::sim
