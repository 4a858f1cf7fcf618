#include "keepaway/policy.h"

#include <gtest/gtest.h>

#include <set>

#include "keepaway/decisions.h"

namespace ka::keepaway {
namespace {

std::vector<double> StateOf(const DecisionView& v) { return ComputeState(v).vars; }

TEST(Policy, RandomCoversEveryActionAndRepeatsWithItsStream) {
  RandomPolicy p(3);
  const std::vector<double> s(15, 1.0);
  Rng a(3), b(3);
  std::set<int> seen;
  for (int i = 0; i < 300; ++i) {
    const int x = i == 0 ? p.StartEpisode(s, a) : p.Step(0.2, s, a);
    const int y = i == 0 ? p.StartEpisode(s, b) : p.Step(0.2, s, b);
    ASSERT_EQ(x, y);
    ASSERT_GE(x, 0);
    ASSERT_LT(x, 3);
    seen.insert(x);
  }
  EXPECT_EQ(seen.size(), 3u);
}

TEST(Policy, AlwaysHoldHolds) {
  AlwaysHoldPolicy p;
  Rng r(1);
  const std::vector<double> s(15, 0.5);
  EXPECT_EQ(p.StartEpisode(s, r), 0);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(p.Step(0.2, s, r), 0);
}

TEST(Policy, HandCodedPassesAlongTheLaneFarthestFromTheTaker) {
  HandCodedPolicy p(3, 1);
  Rng r(1);
  DecisionView v;
  v.self = {{0, 0}, 0};
  v.ball = {0.2, 0};
  v.teammates = {{3, 0}, {0, 4}};
  v.centre = {0, 0};
  // the taker near K2's lane: pass to K3, the second nearest (action 2)
  v.takers = {{2, 0.3}};
  EXPECT_EQ(p.StartEpisode(StateOf(v), r), 2);
  // the taker near K3's lane: pass to K2 (action 1)
  v.takers = {{0.3, 2}};
  EXPECT_EQ(p.Step(1.0, StateOf(v), r), 1);
}

TEST(Policy, FactoryKnowsTheBaselines) {
  for (const auto& n : BaselineNames()) {
    auto p = MakeBaselinePolicy(n, 3, 1);
    ASSERT_TRUE(p.ok()) << n;
    EXPECT_EQ((*p)->name(), n);
  }
  auto bad = MakeBaselinePolicy("always-pass", 3, 1);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("hand-coded"), std::string::npos);
}

// a learner that records what the SMDP interface hands it
class FakeLearner final : public rl::SmdpLearner {
 public:
  std::vector<double> rewards;
  int starts = 0, ends = 0;
  double end_reward = -1;
  void SetLearning(bool) override {}
  bool learning() const override { return true; }
  void SetEpsilon(double) override {}
  double epsilon() const override { return 0; }
  int num_actions() const override { return 3; }
  int num_vars() const override { return 15; }
  bool in_episode() const override { return in_; }
  void ActionValues(std::span<const double>, std::span<double> q) const override {
    for (double& x : q) x = 0;
  }
  std::string_view kind() const override { return "fake"; }
  std::int64_t episodes() const override { return ends; }
  std::int64_t decisions() const override { return static_cast<std::int64_t>(rewards.size()) + starts; }

 protected:
  int DoStart(std::span<const double>, Rng&) override {
    in_ = true;
    ++starts;
    return 1;
  }
  int DoStep(double reward, double, std::span<const double>, Rng&) override {
    rewards.push_back(reward);
    return 0;
  }
  void DoEnd(double reward) override {
    end_reward = reward;
    ++ends;
    in_ = false;
  }

 private:
  bool in_ = false;
};

TEST(Policy, ALearnerPlugsInThroughTheSmdpBookkeeping) {
  FakeLearner l0, l1, l2;
  LearnerPolicy p0(l0), p1(l1), p2(l2);
  KeeperPolicy* ps[] = {&p0, &p1, &p2};
  KeeperDecisions d(ps, Rng(5), nullptr);
  d.StartEpisode(0);
  const std::vector<double> s(15, 0.0);
  // keeper 0 decides at 0.4, 0.6, 3.0; keeper 1 at 1.5; keeper 2 never; the end at 4.2
  EXPECT_EQ(d.Decide(0, 0.4, s), 1);
  EXPECT_EQ(d.Decide(0, 0.6, s), 0);
  EXPECT_EQ(d.Decide(1, 1.5, s), 1);
  EXPECT_EQ(d.Decide(0, 3.0, s), 0);
  d.EndEpisode(4.2, EndReason::kTaken);
  ASSERT_EQ(l0.rewards.size(), 2u);
  EXPECT_NEAR(l0.rewards[0], 0.2, 1e-12);
  EXPECT_NEAR(l0.rewards[1], 2.4, 1e-12);
  EXPECT_NEAR(l0.end_reward, 1.2, 1e-12);
  EXPECT_NEAR(l1.end_reward, 2.7, 1e-12);
  EXPECT_EQ(l2.starts, 0);
  EXPECT_EQ(l2.ends, 0) << "only keepers that decided get a terminal update";
  EXPECT_EQ(p0.name(), "fake");
}

}  // namespace
}  // namespace ka::keepaway
