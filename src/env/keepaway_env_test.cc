#include "env/keepaway_env.h"
#include "env/test_setup_for_test.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ka::env {
namespace {

KeepawaySetup TestSetup() { return testing::DefaultTestSetup(); }

KeepawayGame TestGame(std::uint64_t seed, const std::string& tracker = "ekf") {
  auto g = KeepawayGame::Create(TestSetup(), seed, tracker);
  KA_CHECK(g.ok());
  return g.value();
}

// A fixed, state-dependent choice: passes sometimes, so both actions run.
int Choose(const KeeperDecision& d, int num_actions) {
  const double v = std::abs(d.state[1] * 7.3 + d.time_s * 3.1);
  return static_cast<int>(v) % num_actions;
}

// Plays `e` to its end with Choose; the decisions it saw.
std::vector<KeeperDecision> PlayOut(KeepawayEpisode& e) {
  std::vector<KeeperDecision> seen;
  while (!e.done()) {
    seen.push_back(e.decision());
    EXPECT_TRUE(e.Act(Choose(e.decision(), e.game().num_actions())).ok());
  }
  return seen;
}

void ExpectSameDecisions(const std::vector<KeeperDecision>& a, const std::vector<KeeperDecision>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].keeper, b[i].keeper) << i;
    EXPECT_EQ(a[i].time_s, b[i].time_s) << i;
    EXPECT_EQ(a[i].state, b[i].state) << i;
    EXPECT_EQ(a[i].reward_s, b[i].reward_s) << i;
  }
}

void ExpectSameOutcome(const KeepawayEpisode& a, const KeepawayEpisode& b) {
  EXPECT_EQ(a.outcome().duration_s, b.outcome().duration_s);
  EXPECT_EQ(a.outcome().cycles, b.outcome().cycles);
  EXPECT_EQ(a.outcome().kicks, b.outcome().kicks);
  EXPECT_EQ(a.outcome().keeper_ball_error_m, b.outcome().keeper_ball_error_m);
  EXPECT_EQ(a.reason(), b.reason());
  EXPECT_EQ(a.terminal_reward_s(), b.terminal_reward_s());
  EXPECT_EQ(a.truth().ball.pos.x, b.truth().ball.pos.x);
  EXPECT_EQ(a.truth().ball.pos.y, b.truth().ball.pos.y);
}

TEST(KeepawayEnv, OneSeedGivesTheSameEpisodeBitForBit) {
  const KeepawayGame g = TestGame(3);
  auto a = KeepawayEpisode::Create(g, 1), b = KeepawayEpisode::Create(g, 1);
  ASSERT_TRUE(a.ok() && b.ok());
  const auto da = PlayOut(a.value()), db = PlayOut(b.value());
  ASSERT_FALSE(da.empty());
  ExpectSameDecisions(da, db);
  ExpectSameOutcome(a.value(), b.value());
  // another episode index is another episode
  auto c = KeepawayEpisode::Create(g, 2);
  ASSERT_TRUE(c.ok());
  PlayOut(c.value());
  EXPECT_NE(c->outcome().cycles * 1000 + c->outcome().kicks, a->outcome().cycles * 1000 + a->outcome().kicks);
}

TEST(KeepawayEnv, ACopyMidwayGoesOnAsTheOriginal) {
  const KeepawayGame g = TestGame(5);
  for (int ep = 0; ep < 3; ++ep) {
    auto made = KeepawayEpisode::Create(g, ep);
    ASSERT_TRUE(made.ok());
    KeepawayEpisode& e = made.value();
    // a few decisions in, then copy
    for (int i = 0; i < 3 && !e.done(); ++i) ASSERT_TRUE(e.Act(Choose(e.decision(), g.num_actions())).ok());
    KeepawayEpisode copy = e;
    KeepawayEpisode assigned = KeepawayEpisode::Create(g, ep + 10).value();
    assigned = e;
    const auto d1 = PlayOut(e), d2 = PlayOut(copy), d3 = PlayOut(assigned);
    ExpectSameDecisions(d1, d2);
    ExpectSameDecisions(d1, d3);
    ExpectSameOutcome(e, copy);
    ExpectSameOutcome(e, assigned);
  }
}

TEST(KeepawayEnv, ACopyTakingAnotherActionDivergesAndTheOriginalIsUntouched) {
  const KeepawayGame g = TestGame(7);
  auto made = KeepawayEpisode::Create(g, 0);
  ASSERT_TRUE(made.ok());
  KeepawayEpisode reference = made.value();
  KeepawayEpisode e = made.value();
  KeepawayEpisode other = e;
  ASSERT_FALSE(e.done());
  // the copy passes where the original holds; the original must not notice
  ASSERT_TRUE(other.Act(1).ok());
  ASSERT_TRUE(e.Act(0).ok());
  ASSERT_TRUE(reference.Act(0).ok());
  const auto d1 = PlayOut(e), d2 = PlayOut(reference);
  ExpectSameDecisions(d1, d2);
  ExpectSameOutcome(e, reference);
  EXPECT_EQ(other.outcome().pass_decisions, 1);
  EXPECT_EQ(e.outcome().pass_decisions, reference.outcome().pass_decisions);
}

TEST(KeepawayEnv, RewardsAreTheTimeBetweenAKeepersDecisions) {
  const KeepawayGame g = TestGame(11);
  auto made = KeepawayEpisode::Create(g, 4);
  ASSERT_TRUE(made.ok());
  KeepawayEpisode& e = made.value();
  std::vector<double> last(3, -1), sum(3, 0), first(3, -1);
  while (!e.done()) {
    const KeeperDecision& d = e.decision();
    ASSERT_EQ(static_cast<int>(d.state.size()), g.num_state_vars());
    EXPECT_EQ(d.first, last[d.keeper] < 0);
    if (d.first) {
      EXPECT_EQ(d.reward_s, 0.0);
      first[d.keeper] = d.time_s;
    } else {
      EXPECT_DOUBLE_EQ(d.reward_s, d.time_s - last[d.keeper]);
    }
    EXPECT_NEAR(d.time_s, e.time_s(), 1e-12);
    last[d.keeper] = d.time_s;
    sum[d.keeper] += d.reward_s;
    ASSERT_TRUE(e.Act(0).ok());
  }
  EXPECT_NE(e.reason(), keepaway::EndReason::kNone);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(e.decided()[k], first[k] >= 0);
    if (first[k] < 0) continue;
    EXPECT_NEAR(sum[k] + e.terminal_reward_s()[k], e.outcome().end_s - first[k], 1e-9);
  }
  EXPECT_EQ(e.outcome().pass_decisions, 0);
}

TEST(KeepawayEnv, BadActionsAndGamesAreRefusedWithAClearStatus) {
  const KeepawayGame g = TestGame(1);
  auto made = KeepawayEpisode::Create(g, 0);
  ASSERT_TRUE(made.ok());
  KeepawayEpisode& e = made.value();
  ASSERT_FALSE(e.done());
  const KeeperDecision before = e.decision();
  const Status s = e.Act(3);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("out of range"), std::string::npos) << s.message();
  EXPECT_FALSE(e.Act(-1).ok());
  // a refused action changes nothing
  EXPECT_EQ(e.decision().time_s, before.time_s);
  EXPECT_EQ(e.outcome().decisions, 0);
  PlayOut(e);
  const Status after = e.Act(0);
  EXPECT_FALSE(after.ok());
  EXPECT_NE(after.message().find("ended"), std::string::npos) << after.message();
  EXPECT_FALSE(KeepawayEpisode::Create(g, -1).ok());
  EXPECT_FALSE(KeepawayGame::Create(TestSetup(), 1, "no-such-tracker").ok());
  KeepawaySetup bad = TestSetup();
  bad.keepaway.keepers = 0;
  EXPECT_FALSE(KeepawayGame::Create(bad, 1).ok());
}

}  // namespace
}  // namespace ka::env
