#include "exp/simspark_keepaway.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io.h"
#include "exp/keepaway_episode.h"
#include "exp/monitor_frame_for_test.h"
#include "exp/real_server_for_test.h"

namespace ka::exp {
namespace {

std::string TempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("ka_kwy_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

using testing::Frame;

const std::vector<Vec2> kKeepers = {{-2, -2}, {2, -2}, {2, 2}};

TEST(SimsparkKeepaway, TruthFromTheSceneNeedsEveryPlayer) {
  simspark::MonitorScene s;
  ASSERT_TRUE(s.Apply(Frame(1.0, {0.5, 0.25}, kKeepers, {{-2, 2}})).ok());
  const auto t = KeepawayTruthFromScene(s, 3, 1);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->ball.x, 0.5, 1e-9);
  ASSERT_EQ(t->keepers.size(), 3u);
  EXPECT_NEAR(t->keepers[1].x, 2, 1e-9);
  EXPECT_NEAR(t->takers[0].y, 2, 1e-9);
  // the taker not in the scene: nothing to judge
  ASSERT_TRUE(s.Apply(Frame(1.1, {0.5, 0.25}, kKeepers, {})).ok());
  EXPECT_FALSE(KeepawayTruthFromScene(s, 3, 1));
}

// The referee fed from monitor frames: the episode ends when the ball's
// centre leaves the 6 x 6 m region, at that frame's time; frames after the
// end change nothing; a frame without a new time is not judged twice.
TEST(SimsparkKeepaway, MonitorRefereeEndsWhenTheBallLeavesTheRegion) {
  keepaway::KeepawayParams p;
  MonitorReferee ref(p);
  simspark::MonitorScene s;
  ASSERT_TRUE(s.Apply(Frame(0.5, {0, 0}, kKeepers, {{-2, 2}})).ok());
  ref.Reset(s);
  double t = 0.5;
  double x = 0;
  keepaway::EndReason r = keepaway::EndReason::kNone;
  // the ball rolls along +x at 1 m/s, 25 frames a second
  while (r == keepaway::EndReason::kNone && t < 10) {
    t += 0.04;
    x += 0.04;
    ASSERT_TRUE(s.Apply(Frame(t, {x, -0.3}, kKeepers, {{-2, 2}})).ok());
    r = ref.Update(s);
  }
  EXPECT_EQ(r, keepaway::EndReason::kOut);
  EXPECT_GT(x, 3.0);
  EXPECT_LT(x, 3.05);
  EXPECT_NEAR(ref.referee().duration_s(), t - 0.5, 1e-9);
  const long long judged = ref.judged();
  ASSERT_TRUE(s.Apply(Frame(t + 0.04, {0, 0}, kKeepers, {{-2, 2}})).ok());
  EXPECT_EQ(ref.Update(s), keepaway::EndReason::kOut);
  EXPECT_NEAR(ref.referee().duration_s(), t - 0.5, 1e-9);
  EXPECT_EQ(ref.judged(), judged);
}

// A taker walking onto the ball takes it; the fouls the server reports in the
// frames' headers after the reset are counted by type, those before are not.
TEST(SimsparkKeepaway, MonitorRefereeEndsOnATakersTouchAndCountsFouls) {
  keepaway::KeepawayParams p;
  MonitorReferee ref(p);
  simspark::MonitorScene s;
  ASSERT_TRUE(s.Apply(Frame(2.0, {1, 1}, kKeepers, {{-2, 2}}, "(foul 1 4 1 2)")).ok());
  ref.Reset(s);
  Vec2 taker{-2, 2};
  double t = 2.0;
  keepaway::EndReason r = keepaway::EndReason::kNone;
  int frame = 0;
  while (r == keepaway::EndReason::kNone && t < 20) {
    t += 0.04;
    taker = taker + Normalized(Vec2{1, 1} - taker) * 0.02;
    const std::string fouls = ++frame == 3 ? "(foul 2 1 1 3)(foul 3 6 1 1)" : frame == 4 ? "(foul 4 6 2 1)" : "";
    ASSERT_TRUE(s.Apply(Frame(t, {1, 1}, kKeepers, {taker}, fouls)).ok());
    r = ref.Update(s);
  }
  EXPECT_EQ(r, keepaway::EndReason::kTaken);
  EXPECT_LE(Distance(taker, {1, 1}), p.control_distance_m + 0.02);
  EXPECT_EQ(ref.fouls().size(), 3u);
  EXPECT_EQ(ref.fouls().at("taker_charging"), 1);
  EXPECT_EQ(ref.fouls().at("keeper_touching"), 1);
  EXPECT_EQ(ref.fouls().at("keeper_charging"), 1);
  EXPECT_EQ(ref.fouls().count("keeper_incapable"), 0u);
}

// The taker pushes keeper 1 for 2 s, then the keeper's torso is on the
// ground: the referee's contact meter counts a push fall, and its exposure.
TEST(SimsparkKeepaway, MonitorRefereeCountsAFallUnderPushing) {
  keepaway::KeepawayParams p;
  MonitorReferee ref(p);
  simspark::MonitorScene s;
  const Vec2 taker = kKeepers[0] + Vec2{0.2, 0};
  const Vec2 ball{1, 1};  // away from the taker: the episode goes on
  ASSERT_TRUE(s.Apply(Frame(1.0, ball, kKeepers, {taker})).ok());
  ref.Reset(s);
  double t = 1.0;
  for (int i = 0; i < 50; ++i) {
    t += 0.04;
    ASSERT_TRUE(s.Apply(Frame(t, ball, kKeepers, {taker})).ok());
    ASSERT_EQ(ref.Update(s), keepaway::EndReason::kNone);
  }
  EXPECT_EQ(ref.contact().counts().falls, 0);
  for (int i = 0; i < 5; ++i) {
    t += 0.04;
    ASSERT_TRUE(s.Apply(Frame(t, ball, kKeepers, {taker}, "", {0.1})).ok());
    ASSERT_EQ(ref.Update(s), keepaway::EndReason::kNone);
  }
  const keepaway::ContactCounts& c = ref.contact().counts();
  EXPECT_EQ(c.falls, 1);
  EXPECT_EQ(c.push_falls, 1);
  EXPECT_EQ(c.spells, 2);  // the keeper's and the taker's
  // the first judged frame only sets how they stand: 49 frames of 40 ms in contact each
  EXPECT_NEAR(c.contact_robot_s, 2 * 49 * 0.04, 1e-6);
  EXPECT_NEAR(c.push_robot_s, 2 * (49 * 0.04 - 0.5), 1e-6);
}

// Monitor frames 50 a second for the pass judge behind a MonitorReferee:
// the keepers stand at kKeepers, the ball starts 0.25 m in front of keeper 1.
class LivePassScene {
 public:
  explicit LivePassScene(std::vector<Vec2> takers) : ref(keepaway::KeepawayParams{}), takers_(std::move(takers)) {
    EXPECT_TRUE(s.Apply(Frame(t, ball, kKeepers, takers_)).ok());
    ref.Reset(s);
  }
  // One frame later, the ball moved at `vel` (m/s) since the last one.
  keepaway::EndReason Step(Vec2 vel) {
    t += 0.02;
    ball = ball + vel * 0.02;
    EXPECT_TRUE(s.Apply(Frame(t, ball, kKeepers, takers_)).ok());
    return ref.Update(s);
  }
  void Rest(int frames) {
    for (int i = 0; i < frames; ++i) Step({0, 0});
  }
  // The ball rolls at `vel` until the episode ends or `frames` pass.
  keepaway::EndReason Roll(Vec2 vel, int frames) {
    keepaway::EndReason r = keepaway::EndReason::kNone;
    for (int i = 0; i < frames && r == keepaway::EndReason::kNone; ++i) r = Step(vel);
    return r;
  }
  MonitorReferee ref;
  simspark::MonitorScene s;
  double t = 0.5;
  Vec2 ball{-1.75, -2};

 private:
  std::vector<Vec2> takers_;
};

// Keeper 1 decides to pass to keeper 2, its kick motion starts, the foot
// meets the ball 0.2 s later (the ball's speed jumps, 1.5 then 2 m/s); the
// ball rolls to keeper 2, who receives it. The skill time runs from the
// decision to the jump, the speed is the kick's highest.
TEST(SimsparkKeepaway, LivePassJudgeFollowsAPassToItsReceiver) {
  LivePassScene sc({{-2, 2}});
  sc.Rest(5);
  sc.ref.passes().PassDecided(0, sc.t);
  const double decided = sc.t;
  sc.Rest(5);
  sc.ref.passes().KickStarted(0, 1, sc.t);
  sc.Rest(10);  // the wind-up: the ball at rest
  EXPECT_TRUE(sc.ref.passes().passes().empty());
  const Vec2 from = sc.ball + Vec2{0.03, 0};
  sc.Step({1.5, 0});
  const double jump = sc.t;
  EXPECT_EQ(sc.Roll({2, 0}, 100), keepaway::EndReason::kNone);  // past keeper 2, still in the region
  sc.ref.passes().Finish();
  const auto& p = sc.ref.passes().passes();
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].outcome, "received");
  EXPECT_EQ(p[0].passer, 0);
  EXPECT_EQ(p[0].intended, 1);
  EXPECT_TRUE(p[0].to_intended);
  EXPECT_NEAR(p[0].skill_s, jump - decided, 1e-6);
  EXPECT_NEAR(p[0].speed_mps, 2.0, 0.02);
  // received 0.3 m before keeper 2 at (2, -2)
  EXPECT_NEAR(p[0].distance_m, 1.7 - from.x, 0.05);
  EXPECT_EQ(sc.ref.passes().kick_misses(), 0);
}

// A pass to keeper 3 runs into the taker standing on its line: intercepted,
// not received, and the episode then ends with the taker's touch; the pass
// is not counted again at the end. The passer standing by the ball does not
// receive its own kick.
TEST(SimsparkKeepaway, LivePassJudgeSeesAnInterception) {
  LivePassScene sc({{0, 0}});
  sc.ref.passes().PassDecided(0, sc.t);
  sc.ref.passes().KickStarted(0, 2, sc.t);
  sc.Rest(10);
  const Vec2 dir = Normalized(kKeepers[2] - sc.ball);
  EXPECT_EQ(sc.Roll(dir * 2.5, 300), keepaway::EndReason::kTaken);
  sc.ref.passes().Finish();
  const auto& p = sc.ref.passes().passes();
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].outcome, "intercepted");
  EXPECT_EQ(p[0].intended, 2);
  EXPECT_FALSE(p[0].to_intended);
  EXPECT_NEAR(p[0].speed_mps, 2.5, 0.02);
}

// A kick out of the region: the pass ends "out" on the frame the referee
// ends the episode. Before it, the ball pushed by a keeper without a kick
// motion is no kick, and another keeper's kick motion that never meets the
// ball is a miss once its time has passed.
TEST(SimsparkKeepaway, LivePassJudgeSeesABallKickedOutAndCountsMisses) {
  LivePassScene sc({{-2, 2}});
  sc.Rest(3);
  sc.Roll({0.8, 0}, 5);  // a push: the speed jumps, but no kick motion runs
  sc.Rest(3);
  EXPECT_TRUE(sc.ref.passes().passes().empty());
  sc.ref.passes().KickStarted(2, 0, sc.t);  // keeper 3, far from the ball
  sc.Rest(60);
  EXPECT_EQ(sc.ref.passes().kick_misses(), 0);  // its time runs still
  sc.ref.passes().KickStarted(0, 1, sc.t);
  sc.Rest(30);
  EXPECT_EQ(sc.ref.passes().kick_misses(), 1);
  EXPECT_EQ(sc.Roll({0, -2}, 100), keepaway::EndReason::kOut);
  sc.ref.passes().Finish();
  const auto& p = sc.ref.passes().passes();
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].outcome, "out");
  EXPECT_EQ(p[0].passer, 0);
  EXPECT_EQ(sc.ref.passes().kick_misses(), 1);
}

// A weak kick that stops short of everyone is "stopped"; a reset starts
// the next episode with no passes and no misses.
TEST(SimsparkKeepaway, LivePassJudgeSeesAStoppedPassAndStartsAfreshEachEpisode) {
  LivePassScene sc({{-2, 2}});
  sc.ref.passes().KickStarted(0, 1, sc.t);
  sc.Rest(5);
  sc.Roll({1, 0}, 10);
  sc.Rest(2);
  sc.ref.passes().KickStarted(1, 0, sc.t);
  sc.Rest(100);
  sc.ref.passes().Finish();
  ASSERT_EQ(sc.ref.passes().passes().size(), 1u);
  EXPECT_EQ(sc.ref.passes().passes()[0].outcome, "stopped");
  EXPECT_NEAR(sc.ref.passes().passes()[0].distance_m, 0.2 - 0.02, 1e-3);
  EXPECT_EQ(sc.ref.passes().kick_misses(), 1);
  sc.ref.Reset(sc.s);
  sc.ref.passes().Finish();
  EXPECT_TRUE(sc.ref.passes().passes().empty());
  EXPECT_EQ(sc.ref.passes().kick_misses(), 0);
}

// The placement: every robot moved upright to the start the embedded task
// draws for the same seed and episode, the ball, play on.
TEST(SimsparkKeepaway, PlacementCommandsPutTheEmbeddedStart) {
  const keepaway::EpisodeStart st = KeepawayStart(Config{}, 7, 3);
  auto cmds = KeepawayPlacementCommands(st, 0.405, 0.042);
  ASSERT_TRUE(cmds.ok());
  ASSERT_EQ(cmds->size(), 6u);
  EXPECT_NE((*cmds)[0].find("(team Left)"), std::string::npos) << (*cmds)[0];
  EXPECT_NE((*cmds)[0].find("(unum 1)"), std::string::npos);
  EXPECT_NE((*cmds)[3].find("(team Right)"), std::string::npos) << (*cmds)[3];
  EXPECT_EQ((*cmds)[4].rfind("(ball (pos", 0), 0u) << (*cmds)[4];
  EXPECT_EQ((*cmds)[5], "(playMode PlayOn)");
  // the same seed and episode: the same commands
  auto again = KeepawayPlacementCommands(KeepawayStart(Config{}, 7, 3), 0.405, 0.042);
  EXPECT_EQ(*cmds, *again);
  auto other = KeepawayPlacementCommands(KeepawayStart(Config{}, 7, 4), 0.405, 0.042);
  EXPECT_NE(*cmds, *other);
}

LiveEpisode MakeEpisode(const std::string& b, const std::string& t, int ep, double d) {
  LiveEpisode e;
  e.behavior = b;
  e.tracker = t;
  e.outcome.episode = ep;
  e.outcome.start_s = 0.5;
  e.outcome.end_s = 0.5 + d;
  e.outcome.duration_s = d;
  e.outcome.reason = keepaway::EndReason::kTaken;
  e.outcome.decisions = 3;
  e.fouls["touching"] = ep;
  e.outcome.kick_misses = ep % 2;
  e.outcome.passes.push_back({0, 1, 0.75, 2.5, 3.25, "received", true});
  e.outcome.passes.push_back({1, 2, 1.5, 1.0, 0.5, "stopped", false});
  e.session_game_s = d + 2;
  e.session_wall_s = (d + 2) / 5;
  return e;
}

TEST(SimsparkKeepaway, EpisodesRoundTripThroughJson) {
  LiveEpisode e = MakeEpisode("hand-coded", "ekf", 4, 7.25);
  e.outcome.contact.contact_robot_s = 3.5;
  e.outcome.contact.push_robot_s = 1.25;
  e.outcome.contact.spells = 4;
  e.outcome.contact.falls = 3;
  e.outcome.contact.push_falls = 2;
  auto back = LiveEpisodeFromJson(LiveEpisodeJson(e));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(LiveEpisodeJson(*back), LiveEpisodeJson(e));
  EXPECT_EQ(back->outcome.contact.push_falls, 2);
  EXPECT_DOUBLE_EQ(back->outcome.contact.push_fall_rate_per_s(), 1.6);
  ASSERT_EQ(back->outcome.passes.size(), 2u);
  EXPECT_EQ(back->outcome.passes[1].outcome, "stopped");
  EXPECT_DOUBLE_EQ(back->outcome.passes[0].skill_s, 0.75);
  // a line of a run before the passes were judged live reads with none
  nlohmann::json old = LiveEpisodeJson(e);
  old.erase("passes");
  old.erase("kick_misses");
  old.erase("contact");
  auto before = LiveEpisodeFromJson(old);
  ASSERT_TRUE(before.ok()) << before.status().message();
  EXPECT_TRUE(before->outcome.passes.empty());
  EXPECT_EQ(before->outcome.contact.spells, 0);
  nlohmann::json bad = LiveEpisodeJson(e);
  bad["ended"] = "never";
  EXPECT_FALSE(LiveEpisodeFromJson(bad).ok());
  bad.erase("ended");
  EXPECT_FALSE(LiveEpisodeFromJson(bad).ok());
}

SimsparkKeepawayOptions SmallRun(const std::string& progress) {
  SimsparkKeepawayOptions o;
  o.episodes = 2;
  o.behaviors = {"always-hold"};
  o.trackers = {"naive", "ekf"};
  o.progress_path = progress;
  o.server.agent_port = 1;  // nothing listens there
  o.server.monitor_port = 1;
  o.server.timeout_s = 1;
  return o;
}

// Writes a progress file as a run killed after `n` of its episodes leaves it.
void WriteProgress(const std::string& path, const SimsparkKeepawayOptions& o, int n, bool torn_last_line) {
  std::string text = nlohmann::json{{"progress", "simspark keepaway"}, {"version", 1}, {"seed", o.seed},
                                    {"behaviors", o.behaviors}, {"trackers", o.trackers},
                                    {"taker_tracker", o.taker_tracker}, {"robot_type", o.robot_type},
                                    {"policies", std::vector<std::string>{}}}
                         .dump() +
                     "\n";
  const char* trackers[] = {"naive", "ekf"};
  for (int i = 0; i < n; ++i)
    text += LiveEpisodeJson(MakeEpisode("always-hold", trackers[i % 2], i / 2, 5.0 + i)).dump() + "\n";
  if (torn_last_line) text += "{\"behavior\": \"always-ho";
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  ASSERT_TRUE(WriteFileAtomic(path, text).ok());
}

// A run whose every episode is in its progress file needs no server: the
// table comes from the file, in `baselines` form.
TEST(SimsparkKeepaway, ResumesAFinishedRunFromItsProgressFile) {
  const std::string dir = TempDir("done");
  const std::string path = dir + "/progress.jsonl";
  const SimsparkKeepawayOptions o = SmallRun(path);
  WriteProgress(path, o, 4, false);
  auto r = RunSimsparkKeepaway(Config{}, o, KeeperPolicySource{}, nullptr);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->resumed, 4);
  const CellResult* naive = r->table.Find("always-hold", "naive");
  const CellResult* ekf = r->table.Find("always-hold", "ekf");
  ASSERT_TRUE(naive && ekf);
  EXPECT_EQ(naive->duration.n, 2);
  EXPECT_NEAR(naive->duration.mean, (5.0 + 7.0) / 2, 1e-12);
  EXPECT_NEAR(ekf->duration.mean, (6.0 + 8.0) / 2, 1e-12);
  EXPECT_EQ(r->fouls.at("touching"), 0 + 0 + 1 + 1);
  // the run's pace from the episodes' own costs: 5x real time
  EXPECT_NEAR(r->run_game_seconds / r->run_wall_seconds, 5.0, 1e-9);
  // the outputs in `baselines` form, plus the live keys
  ASSERT_TRUE(WriteSimsparkKeepawayOutputs(*r, o, nullptr, {}, dir).ok());
  auto text = ReadFile(dir + "/summary.json");
  ASSERT_TRUE(text.ok());
  const nlohmann::json j = nlohmann::json::parse(*text);
  EXPECT_EQ(j["command"], "simspark keepaway");
  EXPECT_EQ(j["table2"]["always-hold"]["naive"]["n"], 2);
  EXPECT_TRUE(j["table2"]["always-hold"].contains("improvement_pct"));
  EXPECT_EQ(j["fouls"]["touching"], 2);
  EXPECT_TRUE(j["server"].contains("sync"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/episodes_always-hold_naive.csv"));
  std::filesystem::remove_all(dir);
}

// A run killed mid-way (its last line torn) continues from its last finished
// episode: with no server the next episode fails, and the finished ones stay
// in the file, the torn line is not taken.
TEST(SimsparkKeepaway, AKilledRunKeepsItsEpisodesAndAsksOnlyForTheRest) {
  const std::string dir = TempDir("killed");
  const std::string path = dir + "/progress.jsonl";
  const SimsparkKeepawayOptions o = SmallRun(path);
  WriteProgress(path, o, 3, true);
  const auto before = ReadFile(path);
  auto r = RunSimsparkKeepaway(Config{}, o, KeeperPolicySource{}, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message().find('\n'), std::string::npos) << r.status().message();
  EXPECT_EQ(*ReadFile(path), *before);
  // another seed on the same file is refused, naming it
  SimsparkKeepawayOptions other = o;
  other.seed = 9;
  auto refused = RunSimsparkKeepaway(Config{}, other, KeeperPolicySource{}, nullptr);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("seed"), std::string::npos) << refused.status().message();
  std::filesystem::remove_all(dir);
}

TEST(SimsparkKeepaway, BadInputIsRefusedBeforeConnecting) {
  SimsparkKeepawayOptions o = SmallRun("");
  o.behaviors = {"dance"};
  auto r = RunSimsparkKeepaway(Config{}, o, KeeperPolicySource{}, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("dance"), std::string::npos);
  o.behaviors = {"learned"};
  r = RunSimsparkKeepaway(Config{}, o, KeeperPolicySource{}, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("--policy"), std::string::npos);
  o.behaviors = {"random"};
  o.trackers = {"telepathy"};
  EXPECT_FALSE(RunSimsparkKeepaway(Config{}, o, KeeperPolicySource{}, nullptr).ok());
  o.trackers = {"naive"};
  o.server.monitor_port = 0;
  EXPECT_FALSE(RunSimsparkKeepaway(Config{}, o, KeeperPolicySource{}, nullptr).ok());
}

// On the real server (skipped when none is installed): one short episode
// per behaviour, judged from the monitor, and a kill-free resume that asks
// for nothing more.
TEST(SimsparkKeepaway, RealServerPlaysOneEpisodePerBehaviour) {
  const std::string dir = TempDir("real");
  testing::RealServer srv(dir + "/server");
  if (srv.not_installed()) GTEST_SKIP() << "no rcssserver3d installed: " << srv.error();
  ASSERT_TRUE(srv.running()) << srv.error();
  Config config;
  config.keepaway.max_episode_s = 8;  // s: short episodes keep the test short
  SimsparkKeepawayOptions o;
  o.server = testing::RealServerOptions(srv);
  o.episodes = 1;
  o.trackers = {"ekf"};
  o.progress_path = dir + "/progress.jsonl";
  int seen = 0;
  auto r = RunSimsparkKeepaway(config, o, KeeperPolicySource{}, [&](const LiveEpisode&, int, int) { ++seen; });
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(seen, 3);
  ASSERT_EQ(r->episodes.size(), 3u);
  for (const auto& e : r->episodes) {
    SCOPED_TRACE(e.behavior);
    EXPECT_GT(e.outcome.duration_s, 0.0);
    EXPECT_LE(e.outcome.duration_s, 8.0 + 0.1);
    EXPECT_NE(e.outcome.reason, keepaway::EndReason::kNone);
  }
  EXPECT_GT(r->game_seconds, 0.0);
  // run again on the same file: nothing left to play, no server needed
  o.server.agent_port = 1;
  auto again = RunSimsparkKeepaway(config, o, KeeperPolicySource{}, nullptr);
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_EQ(again->resumed, 3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ka::exp
