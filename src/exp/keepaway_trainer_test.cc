#include "exp/keepaway_trainer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <string>
#include <vector>

#include "exp/keepaway_episode.h"
#include "exp/monitor_frame_for_test.h"

namespace ka::exp {
namespace {

using testing::Frame;

// Records what the trainer does to the session.
class RecordingTrainerHost final : public KeepawayTrainerHost {
 public:
  struct End {
    int index;
    keepaway::EndReason reason;
    double duration_s;
    long long restores;
  };
  Status SendMonitor(const std::string& m) override {
    sent.push_back(m);
    return Status::Ok();
  }
  void PauseAgents(bool p) override { paused = p; }
  Status EpisodePlaced(int i, const keepaway::EpisodeStart& start) override {
    placed.push_back(i);
    placed_at.push_back(start);
    return Status::Ok();
  }
  void PlayStarted() override { ++started; }
  void Judged(const simspark::MonitorScene&) override { ++judged; }
  Status EpisodeEnded(int i, const MonitorReferee& r, long long restores) override {
    ended.push_back({i, r.referee().reason(), r.referee().duration_s(), restores});
    return Status::Ok();
  }
  long long Count(const std::string& m) const { return std::count(sent.begin(), sent.end(), m); }

  std::vector<std::string> sent;
  bool paused = true;  // the agents are made paused
  std::vector<int> placed;
  std::vector<keepaway::EpisodeStart> placed_at;
  int started = 0;
  long long judged = 0;
  std::vector<End> ended;
};

// A stand-in server for the trainer: 20 ms cycles; the game clock runs and
// goes back to 0 the cycle after the trainer sent `(time 0)`; the monitor's
// frames show the world `lag` cycles late (its stream lags the agents').
class TrainerRig {
 public:
  static constexpr int kLag = 5;
  explicit TrainerRig(int episodes, KeepawayTrainerParams p = {}) : trainer_(p, kp_, Starts(episodes), &host) {
    for (int i = 0; i < kLag; ++i) lagged_.push_back(game_s);
  }
  static std::vector<keepaway::EpisodeStart> Starts(int episodes) {
    std::vector<keepaway::EpisodeStart> s;
    for (int e = 0; e < episodes; ++e) s.push_back(KeepawayStart(Config{}, 1, e));
    return s;
  }
  // One cycle: the clocks advance, the monitor shows ball and robots as they are, the trainer steps.
  Status Cycle() {
    const std::size_t before = host.sent.size();
    agent_s += 0.02;
    game_s = reset_ ? 0.02 : game_s + 0.02;
    reset_ = false;
    wall_s += wall_step_s;
    lagged_.push_back(game_s);
    const double monitor_t = lagged_.front();
    lagged_.pop_front();
    if (!frozen && monitor_t != scene.time_s()) {
      EXPECT_TRUE(scene.Apply(Frame(monitor_t, ball, keepers, takers)).ok());
    }
    TrainerClocks c;
    c.agent_s = agent_s;
    c.game_s = game_s;
    c.play_mode = play_mode;
    c.busy = busy;
    c.wall_s = wall_s;
    const Status st = trainer_.Step(c, scene);
    for (std::size_t i = before; i < host.sent.size(); ++i) reset_ = reset_ || host.sent[i] == "(time 0)";
    return st;
  }
  // Cycles until `until` holds (checked before each), at most `max` of them; false if it never did.
  template <class F>
  bool RunUntil(F until, int max) {
    for (int i = 0; i < max; ++i) {
      if (until()) return true;
      if (!Cycle().ok()) return false;
    }
    return until();
  }
  // Everyone (and the ball) where episode `e` starts, off by 0.1 m.
  void PutAtStart(int e) {
    const keepaway::EpisodeStart st = KeepawayStart(Config{}, 1, e);
    keepers.clear();
    takers.clear();
    for (const auto& k : st.keepers) keepers.push_back(k.p + Vec2{0.1, 0});
    for (const auto& t : st.takers) takers.push_back(t.p + Vec2{0, 0.1});
    ball = st.ball;
  }
  KeepawayTrainer& trainer() { return trainer_; }

  RecordingTrainerHost host;
  simspark::MonitorScene scene;
  double agent_s = 40, game_s = 12, wall_s = 0, wall_step_s = 0.004;
  std::optional<simspark::ServerPlayMode> play_mode = simspark::ServerPlayMode::kPlayOn;
  bool busy = false, frozen = false;
  // where the previous episode left everyone
  Vec2 ball{5, 5};
  std::vector<Vec2> keepers = {{6, 6}, {7, 6}, {8, 6}}, takers = {{6, -6}};

 private:
  keepaway::KeepawayParams kp_;
  KeepawayTrainer trainer_;
  std::deque<double> lagged_;
  bool reset_ = false;
};

// The whole cycle of two episodes: the robots stand while one is busy, the
// clock goes back to 0, the placement follows only once the monitor shows
// it too, the referee starts once everyone is placed (episode 1) or after
// the settle time (episode 2), the ball out and a taker's touch end them,
// and the trainer is done.
TEST(KeepawayTrainer, ResetsPlacesSettlesPlaysAndEndsEachEpisode) {
  TrainerRig rig(2);
  ASSERT_EQ(rig.trainer().stage(), TrainerStage::kPause);
  // a robot still busy (a get-up) for 1.5 s: nothing sent before
  rig.busy = true;
  for (int i = 0; i < 75; ++i) ASSERT_TRUE(rig.Cycle().ok());
  EXPECT_TRUE(rig.host.sent.empty());
  rig.busy = false;
  ASSERT_TRUE(rig.RunUntil([&] { return !rig.host.sent.empty(); }, 5));
  EXPECT_EQ(rig.host.sent, std::vector<std::string>{"(time 0)"});
  // the game clock is back at 0 at once, the monitor's frames a few cycles later: no placement before they show it
  ASSERT_TRUE(rig.Cycle().ok());
  EXPECT_LT(rig.game_s, 0.05);
  EXPECT_GT(rig.scene.time_s(), 5.0);
  EXPECT_EQ(rig.host.sent.size(), 1u);
  ASSERT_TRUE(rig.RunUntil([&] { return rig.trainer().stage() == TrainerStage::kSettle; }, 20));
  EXPECT_LT(rig.scene.time_s(), 0.1);
  // the placement: the embedded start of episode 0, as KeepawayPlacementCommands makes it
  const auto cmds = KeepawayPlacementCommands(KeepawayStart(Config{}, 1, 0), 0.405, 0.042);
  ASSERT_TRUE(cmds.ok());
  ASSERT_EQ(rig.host.sent.size(), 1 + cmds->size());
  EXPECT_TRUE(std::equal(cmds->begin(), cmds->end(), rig.host.sent.begin() + 1));
  EXPECT_EQ(rig.host.placed, std::vector<int>{0});
  EXPECT_TRUE(rig.host.paused);
  // the robots not there yet: still settling; there within 0.3 m: play
  for (int i = 0; i < 25; ++i) ASSERT_TRUE(rig.Cycle().ok());
  EXPECT_EQ(rig.trainer().stage(), TrainerStage::kSettle);
  EXPECT_EQ(rig.host.started, 0);
  rig.PutAtStart(0);
  ASSERT_TRUE(rig.RunUntil([&] { return rig.trainer().stage() == TrainerStage::kPlay; }, 10));
  EXPECT_FALSE(rig.host.paused);
  EXPECT_EQ(rig.host.started, 1);
  const double start_s = rig.trainer().referee().referee().start_s();
  // play: the ball rolls out past keeper 1, 2 m/s
  const Vec2 out = Normalized(rig.ball) * 0.04;
  ASSERT_TRUE(rig.RunUntil([&] { rig.ball = rig.ball + out; return !rig.host.ended.empty(); }, 200));
  EXPECT_EQ(rig.host.ended[0].index, 0);
  EXPECT_EQ(rig.host.ended[0].reason, keepaway::EndReason::kOut);
  EXPECT_NEAR(rig.host.ended[0].duration_s, rig.scene.time_s() - start_s, 1e-9);
  EXPECT_GT(rig.host.judged, 10);
  EXPECT_TRUE(rig.host.paused);
  EXPECT_EQ(rig.trainer().stage(), TrainerStage::kPause);

  // the next episode: a stand of 1 s, the clock back to 0, its own placement
  const std::size_t sent = rig.host.sent.size();
  for (int i = 0; i < 45; ++i) ASSERT_TRUE(rig.Cycle().ok());
  EXPECT_EQ(rig.host.sent.size(), sent);
  ASSERT_TRUE(rig.RunUntil([&] { return rig.trainer().stage() == TrainerStage::kSettle; }, 40));
  EXPECT_EQ(rig.host.Count("(time 0)"), 2);
  const auto cmds1 = KeepawayPlacementCommands(KeepawayStart(Config{}, 1, 1), 0.405, 0.042);
  ASSERT_EQ(rig.host.sent.size(), sent + 1 + cmds1->size());
  EXPECT_TRUE(std::equal(cmds1->begin(), cmds1->end(), rig.host.sent.begin() + static_cast<long>(sent) + 1));
  EXPECT_EQ(rig.host.placed, (std::vector<int>{0, 1}));
  // nobody where they should be: the referee starts after the settle time all the same (2 s)
  rig.keepers = {{6, 6}, {7, 6}, {8, 6}};
  rig.takers = {{6, -6}};
  const double placed_at = rig.agent_s;
  ASSERT_TRUE(rig.RunUntil([&] { return rig.trainer().stage() == TrainerStage::kPlay; }, 150));
  EXPECT_NEAR(rig.agent_s - placed_at, 2.0, 0.05);
  // the taker walks onto the ball: taken
  rig.PutAtStart(1);
  ASSERT_TRUE(rig.RunUntil([&] {
    rig.takers[0] = rig.takers[0] + Normalized(rig.ball - rig.takers[0]) * 0.02;
    return rig.host.ended.size() == 2;
  }, 600));
  EXPECT_EQ(rig.host.ended[1].index, 1);
  EXPECT_EQ(rig.host.ended[1].reason, keepaway::EndReason::kTaken);
  EXPECT_EQ(rig.host.ended[1].restores, 0);
  // no episode left: done, nothing more sent
  const std::size_t last = rig.host.sent.size();
  ASSERT_TRUE(rig.Cycle().ok());
  EXPECT_TRUE(rig.trainer().done());
  ASSERT_TRUE(rig.Cycle().ok());
  EXPECT_EQ(rig.host.sent.size(), last);
  EXPECT_EQ(rig.host.ended.size(), 2u);
}

// Into play of episode 0 as quickly as the trainer allows.
void ToPlay(TrainerRig& rig) {
  rig.PutAtStart(0);
  ASSERT_TRUE(rig.RunUntil([&] { return rig.trainer().stage() == TrainerStage::kPlay; }, 200));
}

// A foul's free kick stops play: the trainer sets PlayOn again, no more
// often than every 0.2 s of game time, until the server plays on; the
// episode counts the restores.
TEST(KeepawayTrainer, SetsPlayOnAgainAfterAFoulsFreeKick) {
  TrainerRig rig(1);
  ToPlay(rig);
  const std::size_t sent = rig.host.sent.size();
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(rig.Cycle().ok());
  EXPECT_EQ(rig.host.sent.size(), sent);  // playing on: nothing to do
  rig.play_mode = simspark::ServerPlayMode::kFreeKickRight;
  for (int i = 0; i < 25; ++i) ASSERT_TRUE(rig.Cycle().ok());
  EXPECT_EQ(rig.host.sent.size(), sent + 3);  // at 0, 0.2 and 0.4 s
  EXPECT_EQ(rig.host.Count("(playMode PlayOn)"), 1 + 3);  // the placement's and three
  rig.play_mode = simspark::ServerPlayMode::kPlayOn;
  for (int i = 0; i < 25; ++i) ASSERT_TRUE(rig.Cycle().ok());
  EXPECT_EQ(rig.host.sent.size(), sent + 3);
  // an unknown mode (an agent message without one) is left alone
  rig.play_mode = simspark::ServerPlayMode::kUnknown;
  for (int i = 0; i < 25; ++i) ASSERT_TRUE(rig.Cycle().ok());
  EXPECT_EQ(rig.host.sent.size(), sent + 3);
  // the end: the restores with the episode
  const Vec2 out = Normalized(rig.ball) * 0.04;
  ASSERT_TRUE(rig.RunUntil([&] { rig.ball = rig.ball + out; return !rig.host.ended.empty(); }, 200));
  EXPECT_EQ(rig.host.ended[0].restores, 3);
}

// During play a monitor clock that stands still for the stall time (of wall
// time) is an error, one line; one that moves again in time is not.
TEST(KeepawayTrainer, AMonitorClockStandingStillIsAStall) {
  KeepawayTrainerParams p;
  p.stall_s = 10;
  TrainerRig rig(1, p);
  ToPlay(rig);
  rig.wall_step_s = 0.3;
  rig.frozen = true;
  for (int i = 0; i < 33; ++i) ASSERT_TRUE(rig.Cycle().ok()) << i;  // 9.9 s
  rig.frozen = false;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(rig.Cycle().ok());
  rig.frozen = true;
  Status st = Status::Ok();
  int cycles = 0;
  while (st.ok() && cycles < 100) st = rig.Cycle(), ++cycles;
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(cycles, 34);  // 10.2 s after the last frame
  EXPECT_NE(st.message().find("stalls"), std::string::npos) << st.message();
  EXPECT_EQ(st.message().find('\n'), std::string::npos);
  EXPECT_TRUE(rig.host.ended.empty());
}

// A server that does not set its clock back: an error after 20 s of agent time.
TEST(KeepawayTrainer, AClockThatIsNotSetBackIsAnError) {
  TrainerRig rig(1);
  ASSERT_TRUE(rig.RunUntil([&] { return !rig.host.sent.empty(); }, 100));
  // the server ignores the command: its clock and the monitor's run on
  Status st = Status::Ok();
  int cycles = 0;
  while (st.ok() && cycles < 2000) {
    st = rig.Cycle();
    ++cycles;
    if (rig.game_s < 1) rig.game_s = 12 + cycles * 0.02;  // undo the rig's own reset
  }
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("(time 0)"), std::string::npos) << st.message();
  EXPECT_NEAR(cycles * 0.02, 20.0, 0.1);
  EXPECT_TRUE(rig.host.placed.empty());
}

}  // namespace
}  // namespace ka::exp
