#include "keepaway/agents.h"

#include <gtest/gtest.h>

#include <cmath>

#include "track/ball_codec.h"
#include "track/factory.h"

namespace ka::keepaway {
namespace {

agent::WorldModel MakeWorldModel() {
  std::vector<std::unique_ptr<track::BallTracker>> v;
  for (const auto& n : track::TrackerNames()) v.push_back(std::move(track::MakeTracker(n, {})).value());
  agent::WorldModel::Config c;
  c.field = agent::MakeFieldKnowledge(21, 14, 2.1, 0.8);
  return agent::WorldModel(c, std::move(v), 2);
}

// A taker that saw the ball once at (1, 0) and then nothing for 4 s, hearing
// a teammate say the ball is at (4, 2) every second cycle (or hearing
// nothing): its command in the last cycle.
sim::Command TakerAfterFourSecondsUnseen(bool hears) {
  agent::WorldModel wm = MakeWorldModel();
  wm.Reset({{0, 0}, 0}, 0);
  sim::Percepts p;
  p.has_vision = true;
  const sim::CameraPose cam = sim::ComputeCameraPose({}, {}, 0, 0);
  const Spherical s = sim::WalkToCamera(cam, {1.0, 0, 0.042});
  p.vision.ball = sim::Polar{s.distance, s.horizontal, s.vertical};
  wm.Update(p);
  KeepawayParams kp;
  agent::SkillParams sp;
  TakerAgent taker(kp, sp, 0);
  sim::Command cmd = taker.Act(wm, p);
  track::CommBall b;
  b.valid = true;
  b.pos_m = {4, 2};
  for (int c = 1; c <= 200; ++c) {
    sim::Percepts q;
    q.cycle = c;
    q.time_s = 0.02 * c;
    b.cycle = c;
    if (hears && c % 2 == 0) q.heard.push_back({q.time_s, false, true, 0, *track::EncodeBall(b)});
    wm.Update(q);
    cmd = taker.Act(wm, q);
  }
  EXPECT_EQ(wm.ball_from_hearing(), hears);
  return cmd;
}

// The paper's fallback reaches behaviour: after 3 s unseen, a heard ball is
// walked to and looked at, as a seen one; without it the taker searches.
TEST(Agents, AHeardBallIsActedOnAsASeenOne) {
  const sim::Command searching = TakerAfterFourSecondsUnseen(false);
  EXPECT_NEAR(searching.walk.omega_rps, 0.8, 1e-12);  // the search turn
  EXPECT_EQ(searching.walk.vx_mps, 0.0);
  const sim::Command heard = TakerAfterFourSecondsUnseen(true);
  EXPECT_GT(heard.walk.vx_mps, 0.0);   // walking to the heard ball
  EXPECT_GT(heard.walk.omega_rps, 0);  // turning towards it, to the left
  EXPECT_GT(heard.neck_yaw_speed_rps, 0);  // and the head turns left to look at it
}

}  // namespace
}  // namespace ka::keepaway
