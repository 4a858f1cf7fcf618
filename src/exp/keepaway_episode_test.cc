#include "exp/keepaway_episode.h"

#include <gtest/gtest.h>

#include <memory>

namespace ka::exp {
namespace {

struct Policies {
  std::vector<std::unique_ptr<keepaway::KeeperPolicy>> owned;
  std::vector<keepaway::KeeperPolicy*> ptrs;
  Policies(const std::string& name, int keepers, int takers) {
    for (int k = 0; k < keepers; ++k) {
      owned.push_back(std::move(keepaway::MakeBaselinePolicy(name, keepers, takers)).value());
      ptrs.push_back(owned.back().get());
    }
  }
};

class Log final : public keepaway::EpisodeObserver {
 public:
  std::vector<keepaway::DecisionRecord> decisions;
  std::vector<keepaway::EpisodeEndRecord> ends;
  void OnDecision(const keepaway::DecisionRecord& d) override { decisions.push_back(d); }
  void OnEpisodeEnd(const keepaway::EpisodeEndRecord& e) override { ends.push_back(e); }
};

TEST(KeepawayEpisode, EndsAndRewardsSumToTheLengthAfterEachKeepersFirstDecision) {
  const Config c;
  for (const char* behavior : {"random", "hand-coded"}) {
    for (int ep = 0; ep < 4; ++ep) {
      Policies p(behavior, 3, 1);
      Log log;
      auto r = RunKeepawayEpisode(c, {ep, 5, "ekf", "ekf"}, p.ptrs, &log);
      ASSERT_TRUE(r.ok()) << r.status().message();
      // it ended, out or taken, within the cut
      EXPECT_TRUE(r->reason == keepaway::EndReason::kOut || r->reason == keepaway::EndReason::kTaken);
      EXPECT_GT(r->duration_s, 0.0);
      EXPECT_LT(r->duration_s, c.keepaway.max_episode_s);
      EXPECT_NEAR(r->duration_s, r->cycles * c.sim.timing.cycle_s, 1e-9);
      ASSERT_EQ(log.ends.size(), 1u);
      EXPECT_EQ(static_cast<long long>(log.decisions.size()), r->decisions);
      ASSERT_GT(r->decisions, 0);
      // each keeper's rewards: the episode's length minus the time before its first decision
      for (int k = 0; k < 3; ++k) {
        double sum = log.ends[0].terminal_reward_s[k], first = -1;
        for (const auto& d : log.decisions) {
          if (d.keeper != k) continue;
          if (first < 0) first = d.time_s;
          sum += d.reward_s;
          EXPECT_EQ(static_cast<int>(d.state.size()), keepaway::NumStateVars(3, 1));
          EXPECT_GE(d.action, 0);
          EXPECT_LT(d.action, 3);
        }
        if (first < 0) EXPECT_EQ(sum, 0.0);
        else EXPECT_NEAR(sum, r->duration_s - (first - r->start_s), 1e-9) << behavior << " episode " << ep;
      }
    }
  }
}

TEST(KeepawayEpisode, SameSeedSameEpisodeAndTheStartDoesNotDependOnTheCell) {
  const Config c;
  Policies a("random", 3, 1), b("random", 3, 1);
  auto r1 = RunKeepawayEpisode(c, {2, 9, "naive", "ekf"}, a.ptrs);
  auto r2 = RunKeepawayEpisode(c, {2, 9, "naive", "ekf"}, b.ptrs);
  ASSERT_TRUE(r1.ok() && r2.ok());
  EXPECT_EQ(r1->duration_s, r2->duration_s);
  EXPECT_EQ(r1->decisions, r2->decisions);
  EXPECT_EQ(r1->kicks, r2->kicks);
  // common random numbers: the start is a function of (seed, episode) only
  const auto s1 = KeepawayStart(c, 9, 2), s2 = KeepawayStart(c, 9, 2), s3 = KeepawayStart(c, 9, 3);
  EXPECT_EQ(s1.ball, s2.ball);
  EXPECT_NE(s1.ball, s3.ball);
}

TEST(KeepawayEpisode, ThreeVersusTwoAndFourVersusThreeRun) {
  Config c;
  for (auto [k, t] : {std::pair{3, 2}, std::pair{4, 3}}) {
    c.keepaway.keepers = k;
    c.keepaway.takers = t;
    ASSERT_TRUE(c.Validate().ok());
    Policies p("hand-coded", k, t);
    Log log;
    auto r = RunKeepawayEpisode(c, {0, 1, "ekf", "ekf"}, p.ptrs, &log);
    ASSERT_TRUE(r.ok());
    EXPECT_GT(r->duration_s, 0.0);
    for (const auto& d : log.decisions) EXPECT_EQ(static_cast<int>(d.state.size()), keepaway::NumStateVars(k, t));
  }
}

TEST(KeepawayEpisode, ASteppedAlwaysHoldEpisodeIsTheRunnersEpisode) {
  const Config c;
  auto game = env::KeepawayGame::Create(MakeKeepawaySetup(c), 4, "ekf", "ekf");
  ASSERT_TRUE(game.ok()) << game.status().message();
  for (int ep = 0; ep < 3; ++ep) {
    Policies p("always-hold", 3, 1);
    Log log;
    auto run = RunKeepawayEpisode(c, {ep, 4, "ekf", "ekf"}, p.ptrs, &log);
    ASSERT_TRUE(run.ok());
    auto stepped = env::KeepawayEpisode::Create(*game, ep);
    ASSERT_TRUE(stepped.ok());
    std::size_t i = 0;
    while (!stepped->done()) {
      const env::KeeperDecision& d = stepped->decision();
      ASSERT_LT(i, log.decisions.size());
      EXPECT_EQ(d.keeper, log.decisions[i].keeper);
      EXPECT_EQ(d.time_s, log.decisions[i].time_s);
      EXPECT_EQ(d.state, log.decisions[i].state);
      EXPECT_EQ(d.reward_s, log.decisions[i].reward_s);
      ASSERT_TRUE(stepped->Act(0).ok());
      ++i;
    }
    EXPECT_EQ(i, log.decisions.size());
    const KeepawayEpisodeOutcome& o = stepped->outcome();
    EXPECT_EQ(o.duration_s, run->duration_s);
    EXPECT_EQ(o.cycles, run->cycles);
    EXPECT_EQ(o.kicks, run->kicks);
    EXPECT_EQ(o.keeper_ball_error_m, run->keeper_ball_error_m);
    EXPECT_EQ(o.heard_ball_cycles, run->heard_ball_cycles);
    EXPECT_EQ(stepped->terminal_reward_s(), log.ends[0].terminal_reward_s);
  }
}

TEST(KeepawayEpisode, BadSetupsAreRefused) {
  Config c;
  c.keepaway.region_length_m = c.keepaway.region_width_m = 0.5;
  EXPECT_FALSE(c.Validate().ok());
  c = Config{};
  c.keepaway.region_length_m = 40;
  EXPECT_FALSE(c.Validate().ok()) << "larger than the field";
  c = Config{};
  Policies p("random", 2, 1);  // two policies for three keepers
  EXPECT_FALSE(RunKeepawayEpisode(c, {0, 1, "ekf", "ekf"}, p.ptrs).ok());
  Policies q("random", 3, 1);
  EXPECT_FALSE(RunKeepawayEpisode(c, {0, 1, "no-such-tracker", "ekf"}, q.ptrs).ok());
}

}  // namespace
}  // namespace ka::exp
