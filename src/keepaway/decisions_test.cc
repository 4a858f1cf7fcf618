#include "keepaway/decisions.h"

#include <gtest/gtest.h>

namespace ka::keepaway {
namespace {

class Log final : public EpisodeObserver {
 public:
  std::vector<DecisionRecord> decisions;
  std::vector<EpisodeEndRecord> ends;
  void OnDecision(const DecisionRecord& d) override { decisions.push_back(d); }
  void OnEpisodeEnd(const EpisodeEndRecord& e) override { ends.push_back(e); }
};

// Random decision times for random keepers: each keeper's rewards sum to the
// episode length minus the time before its first decision.
TEST(Decisions, RewardsSumToTheEpisodeLengthAfterTheFirstDecision) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::vector<std::unique_ptr<KeeperPolicy>> owned;
    std::vector<KeeperPolicy*> ps;
    for (int k = 0; k < 4; ++k) owned.push_back(std::make_unique<RandomPolicy>(4)), ps.push_back(owned.back().get());
    Log log;
    KeeperDecisions d(ps, Rng(seed), &log);
    Rng r(seed + 100);
    const double start = r.Uniform(0, 5);
    d.StartEpisode(start);
    double t = start;
    const std::vector<double> s(static_cast<std::size_t>(NumStateVars(4, 2)), 0.0);
    const int n = static_cast<int>(r.UniformInt(30));
    for (int i = 0; i < n; ++i) {
      t += r.Uniform(0, 1.5);
      d.Decide(static_cast<int>(r.UniformInt(3)), t, s);  // keeper 3 never decides
    }
    const double end = t + r.Uniform(0, 2);
    d.EndEpisode(end, EndReason::kOut);
    ASSERT_EQ(log.decisions.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(log.ends.size(), 1u);
    for (int k = 0; k < 4; ++k) {
      // the observer's rewards of keeper k plus its terminal reward
      double sum = log.ends[0].terminal_reward_s[k];
      for (const auto& rec : log.decisions)
        if (rec.keeper == k) sum += rec.reward_s;
      if (d.decisions(k) == 0) {
        EXPECT_EQ(sum, 0.0);
        EXPECT_FALSE(log.ends[0].decided[k]);
        continue;
      }
      EXPECT_NEAR(sum, (end - start) - (d.first_decision_s(k) - start), 1e-9);
      EXPECT_NEAR(d.reward_sum(k), sum, 1e-9);
    }
  }
}

TEST(Decisions, FirstDecisionEarnsNothingAndLaterOnesTheTimeSinceTheKeepersPrevious) {
  AlwaysHoldPolicy a, b;
  KeeperPolicy* ps[] = {&a, &b};
  Log log;
  KeeperDecisions d(ps, Rng(1), &log);
  d.StartEpisode(10);
  const std::vector<double> s(static_cast<std::size_t>(NumStateVars(2, 1)), 0.0);
  d.Decide(0, 10.5, s);
  d.Decide(1, 11.0, s);
  d.Decide(0, 12.0, s);
  ASSERT_EQ(log.decisions.size(), 3u);
  EXPECT_TRUE(log.decisions[0].first);
  EXPECT_EQ(log.decisions[0].reward_s, 0.0);
  EXPECT_TRUE(log.decisions[1].first);
  EXPECT_FALSE(log.decisions[2].first);
  EXPECT_DOUBLE_EQ(log.decisions[2].reward_s, 1.5);  // since keeper 0's own previous decision
  EXPECT_EQ(log.decisions[2].state.size(), s.size());
}

TEST(Decisions, StartEpisodeForgetsThePrevious) {
  AlwaysHoldPolicy a, b;
  KeeperPolicy* ps[] = {&a, &b};
  KeeperDecisions d(ps, Rng(1), nullptr);
  const std::vector<double> s(static_cast<std::size_t>(NumStateVars(2, 1)), 0.0);
  d.StartEpisode(0);
  d.Decide(0, 1, s);
  d.EndEpisode(2, EndReason::kTaken);
  EXPECT_TRUE(d.ended());
  d.StartEpisode(5);
  EXPECT_FALSE(d.ended());
  EXPECT_EQ(d.decisions(0), 0);
  EXPECT_EQ(d.reward_sum(0), 0.0);
}

}  // namespace
}  // namespace ka::keepaway
