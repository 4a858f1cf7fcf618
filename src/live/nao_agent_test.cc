#include "live/nao_agent.h"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "keepaway/policy.h"
#include "track/factory.h"

namespace ka::live {
namespace {

std::unique_ptr<NaoAgent> MakeAgent(Behavior b, int keepaway_index = 0) {
  NaoAgentSetup s;
  s.behavior = b;
  s.keepaway_index = keepaway_index;
  s.start_pose = {{-3, 0}, 0};
  s.tracker_names = track::TrackerNames();
  std::vector<std::unique_ptr<track::BallTracker>> trackers;
  for (const auto& n : s.tracker_names) {
    auto t = track::MakeTracker(n, track::TrackParams{});
    EXPECT_TRUE(t.ok());
    trackers.push_back(std::move(t).value());
  }
  auto a = NaoAgent::Make(s, std::move(trackers));
  EXPECT_TRUE(a.ok()) << a.status().message();
  return std::move(a).value();
}

bool MakeAgentOk(Behavior b, int keepaway_index) {
  NaoAgentSetup s;
  s.behavior = b;
  s.keepaway_index = keepaway_index;
  s.tracker_names = {"ekf"};
  std::vector<std::unique_ptr<track::BallTracker>> t;
  t.push_back(std::move(track::MakeTracker("ekf", track::TrackParams{})).value());
  return NaoAgent::Make(s, std::move(t)).ok();
}

// One cycle's message: standing upright, the neck level, the ball `ball_m`
// straight ahead on the ground every third cycle (the camera's frame rate).
std::string Message(int cycle, double ball_m, const char* acc = "0.00 0.00 9.81") {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "(time (now %.2f))(GS (sl 0) (sr 0) (t %.2f) (pm PlayOn))(GYR (n torso) (rt 0.00 0.00 0.00))"
                "(ACC (n torso) (a %s))(HJ (n hj1) (ax 0.00))(HJ (n hj2) (ax 0.00))",
                1.0 + 0.02 * cycle, 0.02 * cycle, acc);
  std::string m = buf;
  if (cycle % 3 == 0 && ball_m > 0) {
    // the camera ~0.51 m above the ground: the ball's centre below the horizon
    std::snprintf(buf, sizeof buf, "(See (B (pol %.2f 0.00 %.2f)))", ball_m, -std::atan2(0.47, ball_m) * 57.2958);
    m += buf;
  }
  return m;
}

TEST(NaoAgent, StandingMovesOnlyTheNeckAndFollowsTheBall) {
  auto a = MakeAgent(Behavior::kStand);
  for (int c = 0; c < 30; ++c) ASSERT_TRUE(a->OnMessage(Message(c, 2.0)).ok());
  EXPECT_NE(a->Reply().find("(he1 "), std::string::npos);
  EXPECT_NE(a->Reply().find("(he2 "), std::string::npos);
  EXPECT_EQ(a->Reply().find("(lle3 "), std::string::npos) << a->Reply();
  ASSERT_TRUE(a->world().ball_known());
  EXPECT_NEAR(a->world().ball_local().x, 2.0, 0.3);
  EXPECT_EQ(a->counts().ball_percepts, 10);
  EXPECT_TRUE(a->cycles().back().scoring);
  EXPECT_FALSE(a->cycles().back().self.has_value());  // a standing robot is scored with its true pose
}

TEST(NaoAgent, SoccerWalksToASeenBallDrivingEveryHinge) {
  auto a = MakeAgent(Behavior::kSoccer);
  for (int c = 0; c < 60; ++c) ASSERT_TRUE(a->OnMessage(Message(c, 2.0)).ok());
  EXPECT_GT(a->command().walk.vx_mps, 0.05);  // the behaviour walks to the ball ahead
  for (const char* e : {"(lle1 ", "(rle6 ", "(lae1 ", "(rae2 ", "(he1 ", "(he2 "})
    EXPECT_NE(a->Reply().find(e), std::string::npos) << e;
  EXPECT_EQ(a->motion().state(), motion::MotionEngine::State::kWalk);
  // the walk's odometry reaches the world model: the belief moved forward
  EXPECT_GT(a->world().self().p.x, -3.0);
  ASSERT_TRUE(a->cycles().back().self.has_value());
}

TEST(NaoAgent, AFallStopsTheWalkAndIsReported) {
  auto a = MakeAgent(Behavior::kSoccer);
  for (int c = 0; c < 20; ++c) ASSERT_TRUE(a->OnMessage(Message(c, 2.0)).ok());
  // lying on the back: gravity along the torso's forward axis (SimSpark's +y)
  for (int c = 20; c < 60; ++c) ASSERT_TRUE(a->OnMessage(Message(c, 0, "0.00 9.81 0.00")).ok());
  EXPECT_TRUE(a->percepts().fallen);
  EXPECT_TRUE(a->percepts().motion_busy);
  EXPECT_EQ(a->counts().falls, 1);
  EXPECT_EQ(a->motion().falls(), 1);
  EXPECT_DOUBLE_EQ(a->command().walk.vx_mps, 0.0);
}

TEST(NaoAgent, AMalformedMessageChangesNothing) {
  auto a = MakeAgent(Behavior::kStand);
  for (int c = 0; c < 6; ++c) ASSERT_TRUE(a->OnMessage(Message(c, 2.0)).ok());
  const std::string reply = a->Reply();
  const std::size_t cycles = a->cycles().size();
  EXPECT_FALSE(a->OnMessage("(time (now 1.2").ok());
  EXPECT_EQ(a->counts().parse_errors, 1);
  EXPECT_EQ(a->Reply(), reply);
  EXPECT_EQ(a->cycles().size(), cycles);
}

TEST(NaoAgent, ANewRunStartsTheBeliefAfresh) {
  auto a = MakeAgent(Behavior::kSoccer);
  for (int c = 0; c < 30; ++c) ASSERT_TRUE(a->OnMessage(Message(c, 2.0)).ok());
  ASSERT_TRUE(a->world().ball_known());
  a->StartRun({{-5, 1}, 0.5});
  ASSERT_TRUE(a->OnMessage(Message(31, 0)).ok());
  EXPECT_FALSE(a->world().ball_known());
  EXPECT_NEAR(a->world().self().p.x, -5.0, 0.05);
  EXPECT_FALSE(a->cycles().back().scoring);
}

// The keepaway players are the embedded ones: a taker walks to the ball it
// sees; a keeper next to the ball, seeing its teammates and the taker,
// decides through the decisions it was given, and without them does nothing.
TEST(NaoAgent, TheTakerWalksToTheBall) {
  auto a = MakeAgent(Behavior::kTaker);
  for (int c = 0; c < 60; ++c) ASSERT_TRUE(a->OnMessage(Message(c, 2.0)).ok());
  EXPECT_GT(a->command().walk.vx_mps, 0.05);
  EXPECT_NE(a->Reply().find("(lle1 "), std::string::npos);
}

TEST(NaoAgent, TheKeeperDecidesThroughItsDecisions) {
  // everyone in view every frame: two teammates and the taker (SimSpark's P objects)
  auto message = [](int c) {
    std::string m = Message(c, 0);
    if (c % 3 == 0)
      m += "(See (B (pol 0.55 0.00 -58.00))(P (team KeepAway3D) (id 2) (head (pol 3.00 40.00 -5.00)))(P (team KeepAway3D) (id 3) (head (pol 3.00 -40.00 -5.00)))"
           "(P (team Takers) (id 1) (head (pol 4.00 5.00 -5.00))))";
    return m;
  };
  auto idle = MakeAgent(Behavior::kKeeper);
  for (int c = 0; c < 60; ++c) ASSERT_TRUE(idle->OnMessage(message(c)).ok());
  EXPECT_EQ(idle->command().walk.vx_mps, 0.0);
  EXPECT_EQ(idle->command().walk.omega_rps, 0.0);
  ASSERT_TRUE(idle->keeper());

  auto a = MakeAgent(Behavior::kKeeper);
  keepaway::AlwaysHoldPolicy hold[3];
  keepaway::KeeperPolicy* policies[3] = {&hold[0], &hold[1], &hold[2]};
  keepaway::KeeperDecisions d(policies, Rng(1), nullptr);
  a->set_decisions(&d);
  for (int c = 0; c < 60; ++c) ASSERT_TRUE(a->OnMessage(message(c)).ok());
  EXPECT_GT(d.decisions(0), 0);
  EXPECT_EQ(d.decisions(1), 0);
  EXPECT_EQ(a->keeper()->role(), keepaway::KeeperRole::kHold);
  EXPECT_FALSE(MakeAgentOk(Behavior::kKeeper, 3));  // keepers 0..2
}

TEST(NaoAgent, UnknownBehaviourIsAnError) {
  EXPECT_FALSE(ParseBehavior("dance").ok());
  EXPECT_EQ(*ParseBehavior("soccer"), Behavior::kSoccer);
  EXPECT_EQ(*ParseBehavior("keeper"), Behavior::kKeeper);
  EXPECT_STREQ(BehaviorName(Behavior::kTaker), "taker");
  NaoAgentSetup s;
  s.robot_type = 7;
  s.tracker_names = {"ekf"};
  std::vector<std::unique_ptr<track::BallTracker>> t;
  t.push_back(std::move(track::MakeTracker("ekf", track::TrackParams{})).value());
  EXPECT_FALSE(NaoAgent::Make(s, std::move(t)).ok());
}

}  // namespace
}  // namespace ka::live
