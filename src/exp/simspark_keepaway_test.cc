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
#include "exp/real_server_for_test.h"

namespace ka::exp {
namespace {

std::string TempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("ka_kwy_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  return b;
}

// A monitor full frame: the ball and each robot's torso at the given places
// (a robot: its body mesh with the team and number materials), `header`
// added to the header (fouls).
std::string Frame(double t, Vec2 ball, const std::vector<Vec2>& keepers, const std::vector<Vec2>& takers,
                  const std::string& header = "") {
  std::string s = "((time " + Num(t) + ")(play_mode 3)" + header + ")(RSG 0 1)(";
  s += "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 " + Num(ball.x) + " " + Num(ball.y) +
       " 0.042 1)(nd StaticMesh (setVisible 1) (load models/soccerball.obj)))";
  auto robot = [&](Vec2 p, int unum, const char* side) {
    s += "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 " + Num(p.x) + " " + Num(p.y) +
         " 0.38 1)(nd StaticMesh (load models/naobody0.obj) (resetMaterials matNum" + std::to_string(unum) + " " + side +
         " naowhite)))";
  };
  for (std::size_t k = 0; k < keepers.size(); ++k) robot(keepers[k], static_cast<int>(k) + 1, "matLeft");
  for (std::size_t j = 0; j < takers.size(); ++j) robot(takers[j], static_cast<int>(j) + 1, "matRight");
  return s + ")";
}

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
  e.session_game_s = d + 2;
  e.session_wall_s = (d + 2) / 5;
  return e;
}

TEST(SimsparkKeepaway, EpisodesRoundTripThroughJson) {
  const LiveEpisode e = MakeEpisode("hand-coded", "ekf", 4, 7.25);
  auto back = LiveEpisodeFromJson(LiveEpisodeJson(e));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(LiveEpisodeJson(*back), LiveEpisodeJson(e));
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
