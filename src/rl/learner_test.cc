#include "rl/learner.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "rl/sarsa.h"
#include "rl/test_smdps.h"

namespace ka::rl {
namespace {

// Records the calls it gets.
class SpyLearner : public SmdpLearner {
 public:
  struct Call {
    char what;  // 's' start, 'p' step, 'e' end
    double reward;
  };
  std::vector<Call> calls;

  void SetLearning(bool) override {}
  bool learning() const override { return true; }
  void SetEpsilon(double) override {}
  double epsilon() const override { return 0; }
  int num_actions() const override { return 2; }
  int num_vars() const override { return 1; }
  bool in_episode() const override { return in_; }
  void ActionValues(std::span<const double>, std::span<double> q) const override {
    for (double& v : q) v = 0;
  }
  std::string_view kind() const override { return "spy"; }
  std::int64_t episodes() const override { return 0; }
  std::int64_t decisions() const override { return 0; }

 protected:
  int DoStart(std::span<const double>, Rng&) override {
    in_ = true;
    calls.push_back({'s', 0});
    return 0;
  }
  int DoStep(double reward, double duration_s, std::span<const double>, Rng&) override {
    EXPECT_EQ(reward, duration_s);
    calls.push_back({'p', reward});
    return 1;
  }
  void DoEnd(double reward) override {
    in_ = false;
    calls.push_back({'e', reward});
  }

 private:
  bool in_ = false;
};

TEST(SmdpClock, RewardIsTheTimeSinceTheSameLearnersPreviousDecision) {
  SpyLearner k1, k2;
  SmdpClock c1(k1), c2(k2);
  Rng rng(1);
  const double s[1] = {0};
  // keeper 1 decides at 0.0 and 0.2, keeper 2 at 1.5, keeper 1 again at 3.0
  c1.Decide(0.0, s, rng);
  c1.Decide(0.2, s, rng);
  c2.Decide(1.5, s, rng);
  c1.Decide(3.0, s, rng);
  c1.EndEpisode(4.25);
  c2.EndEpisode(4.25);
  ASSERT_EQ(k1.calls.size(), 4u);
  EXPECT_EQ(k1.calls[0].what, 's');
  EXPECT_EQ(k1.calls[1].what, 'p');
  EXPECT_DOUBLE_EQ(k1.calls[1].reward, 0.2);
  EXPECT_DOUBLE_EQ(k1.calls[2].reward, 2.8);
  EXPECT_EQ(k1.calls[3].what, 'e');
  EXPECT_DOUBLE_EQ(k1.calls[3].reward, 1.25);
  ASSERT_EQ(k2.calls.size(), 2u);
  EXPECT_DOUBLE_EQ(k2.calls[1].reward, 2.75);
  // a keeper that never decided gets no terminal update
  SpyLearner k3;
  SmdpClock c3(k3);
  c3.EndEpisode(5.0);
  EXPECT_TRUE(k3.calls.empty());
}

TEST(SmdpClock, OnlyTheDecidingKeeperLearns) {
  // three keepers with their own weights; only keeper 0 has decisions
  std::vector<std::unique_ptr<TileCodedLearner>> keepers;
  for (int k = 0; k < 3; ++k) keepers.push_back(MakeLearner("sarsa", SarsaParams{}, testing::KeepawaySizedVars(), 3).value());
  std::vector<SmdpClock> clocks;
  for (auto& k : keepers) clocks.emplace_back(*k);
  Rng rng(2);
  std::vector<double> s(15);
  for (int e = 0; e < 5; ++e) {
    for (int d = 0; d < 4; ++d) {
      testing::RandomState(rng, s);
      clocks[0].Decide(0.2 * d, s, rng);
    }
    for (auto& c : clocks) c.EndEpisode(2.0);
  }
  auto changed = [](const TileCodedLearner& l) {
    for (double w : l.weights())
      if (w != 0.0) return true;
    return false;
  };
  EXPECT_TRUE(changed(*keepers[0]));
  EXPECT_FALSE(changed(*keepers[1]));
  EXPECT_FALSE(changed(*keepers[2]));
  EXPECT_EQ(keepers[0]->episodes(), 5);
  EXPECT_EQ(keepers[1]->episodes(), 0);
}

}  // namespace
}  // namespace ka::rl
