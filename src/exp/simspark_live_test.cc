// The live commands against fake servers on 127.0.0.1 that replay the
// recorded fixtures (split at random points), and against a real
// rcssserver3d when one is on PATH.
#include "exp/simspark_live.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io.h"
#include "core/rng.h"
#include "simspark/connection.h"
#include "simspark/fake_server_for_test.h"
#include "simspark/fixtures_for_test.h"
#include "simspark/framing.h"
#include "simspark/monitor.h"
#include "simspark/transcript.h"
#include "exp/live_fixture_for_test.h"
#include "exp/real_server_for_test.h"

namespace ka::exp {
namespace {

using exp::testing::Chunks;
using exp::testing::Fixture;
using simspark::testing::FakeServer;
using exp::testing::RealServer;
using exp::testing::RealServerOptions;
using simspark::testing::ReadFixture;

std::vector<std::string> Frames(const std::string& bytes) {
  simspark::FrameDecoder d;
  d.Append(bytes);
  std::vector<std::string> out;
  std::string_view m;
  while (d.Next(&m) == simspark::FrameResult::kFrame) out.emplace_back(m);
  return out;
}

std::string LiveTempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("ka_live_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

SimsparkAgentOptions AgentOptions(int port, int monitor_port) { return exp::testing::FakeAgentOptions(port, monitor_port, 8.0); }

TEST(SimsparkLive, AgentRunsTheRecordedSession) {
  Fixture f;
  FakeServer agent_srv, monitor_srv;
  ASSERT_TRUE(agent_srv.ok() && monitor_srv.ok());
  agent_srv.Serve(Chunks(f.agent_lines, 1), 20000);  // held until the agent closes; long for a loaded machine
  monitor_srv.Serve(Chunks(f.monitor_lines, 2), 20000);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), monitor_srv.port());
  o.server.record_dir = LiveTempDir("agent");
  auto r = RunSimsparkAgent(Config{}, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  SCOPED_TRACE("monitor messages " + std::to_string(r->monitor_messages) + ", truth samples " +
               std::to_string(r->truth.samples().size()));
  // it ran 8 simulated seconds of the recording
  EXPECT_NEAR(r->sim_seconds, 8.0, 0.03);
  const SessionCounts& c = r->agents[0]->counts();
  EXPECT_EQ(c.parse_errors, 0);
  EXPECT_GT(c.see_messages, 100);
  EXPECT_GT(c.ball_percepts, 50);
  EXPECT_EQ(r->agents[0]->unum(), 1);
  // the connection sequence: scene, init, then beam with the first neck command
  const auto sent = Frames(agent_srv.received());
  ASSERT_GT(sent.size(), 10u);
  EXPECT_EQ(sent[0], "(scene rsg/agent/nao/nao_hetero.rsg 0)");
  EXPECT_EQ(sent[1], "(init (unum 1)(teamname Alpha))");
  EXPECT_EQ(sent[2].rfind("(beam -2 0 0)(he1 ", 0), 0u) << sent[2];
  // the game clock was stopped: the agent kicked off once its robot stood
  EXPECT_TRUE(r->kicked_off);
  const auto trainer = Frames(monitor_srv.received());
  ASSERT_GE(trainer.size(), 2u);
  EXPECT_EQ(trainer[0], "(kickOff Left)");
  EXPECT_EQ(trainer[1], "(playMode PlayOn)");
  for (std::size_t i = 2; i < sent.size(); ++i) EXPECT_EQ(sent[i].find("(syn)"), std::string::npos);
  // one reply per message after the first
  EXPECT_EQ(static_cast<long long>(sent.size()), c.messages + 1);
  // the trackers were scored against the monitor's ball
  ASSERT_TRUE(r->tracking);
  EXPECT_GT(r->tracking->runs[0].cycles, 100);
  // centimetres, not metres; the naive tracker is the percept itself
  for (const auto& s : r->tracking->summary) EXPECT_LT(s.inview_mae_x_m, 0.1) << s.name;
  EXPECT_LT(r->tracking->summary[0].inview_mae_x_m, 0.02);
  // the transcripts hold exactly what was received
  auto rec = ReadFile(o.server.record_dir + "/agent1.txt");
  ASSERT_TRUE(rec.ok());
  const auto lines = simspark::TranscriptLines(*rec);
  ASSERT_EQ(static_cast<long long>(lines.size()), c.messages);
  for (std::size_t i = 0; i < lines.size(); ++i) ASSERT_EQ(lines[i], f.agent_lines[i]);
  auto sent_rec = ReadFile(o.server.record_dir + "/agent1_sent.txt");
  ASSERT_TRUE(sent_rec.ok());
  EXPECT_EQ(simspark::StripWallTime(simspark::TranscriptLines(*sent_rec)[1]), sent[1]);
  EXPECT_TRUE(std::filesystem::exists(o.server.record_dir + "/monitor.txt"));
  std::filesystem::remove_all(o.server.record_dir);
}

TEST(SimsparkLive, SyncModeEndsEveryReplyWithSyn) {
  Fixture f;
  FakeServer agent_srv;
  f.agent_lines.resize(40);
  agent_srv.Serve(Chunks(f.agent_lines, 3), 20000);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), 0);
  o.server.sync = true;
  o.seconds = 0.5;
  auto r = RunSimsparkAgent(Config{}, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_FALSE(r->tracking);  // no monitor, no truth
  const auto sent = Frames(agent_srv.received());
  ASSERT_GT(sent.size(), 3u);
  for (std::size_t i = 1; i < sent.size(); ++i) EXPECT_EQ(sent[i].substr(sent[i].size() - 5), "(syn)") << sent[i];
}

TEST(SimsparkLive, NoServerListening) {
  int port = 0;
  {
    FakeServer probe;
    port = probe.port();
  }
  auto r = RunSimsparkAgent(Config{}, AgentOptions(port, 0));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("no server listening on agent port 127.0.0.1:"), std::string::npos)
      << r.status().message();
  // the monitor is opened first in `track`
  SimsparkTrackOptions t;
  t.server.agent_port = port;
  t.server.monitor_port = port;
  auto tr = RunSimsparkTrack(Config{}, t);
  ASSERT_FALSE(tr.ok());
  EXPECT_NE(tr.status().message().find("no server listening on monitor port"), std::string::npos);
}

TEST(SimsparkLive, ServerClosingEarlyLosesNothingRecorded) {
  Fixture f;
  f.agent_lines.resize(50);
  FakeServer agent_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 4), 0);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), 0);
  o.server.record_dir = LiveTempDir("closed");
  auto r = RunSimsparkAgent(Config{}, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("closed the connection"), std::string::npos) << r.status().message();
  auto rec = ReadFile(o.server.record_dir + "/agent1.txt");
  ASSERT_TRUE(rec.ok());
  EXPECT_EQ(simspark::TranscriptLines(*rec).size(), 50u);
  std::filesystem::remove_all(o.server.record_dir);
}

TEST(SimsparkLive, OversizedLengthPrefix) {
  Fixture f;
  f.agent_lines.resize(10);
  FakeServer agent_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 5, std::string("\xff\xff\xff\xff", 4)), 20000);
  auto r = RunSimsparkAgent(Config{}, AgentOptions(agent_srv.port(), 0));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("length prefix of 4294967295 bytes exceeds the limit"), std::string::npos)
      << r.status().message();
}

// A message that does not decode, and the real server's nan line, are
// counted; the session goes on and every message is still answered.
TEST(SimsparkLive, BadMessagesAreCountedAndTheSessionGoesOn) {
  Fixture f;
  std::string nan_line = ReadFixture("see_nan_line.txt");
  while (!nan_line.empty() && nan_line.back() == '\n') nan_line.pop_back();
  std::vector<std::string_view> msgs(f.agent_lines.begin(), f.agent_lines.begin() + 60);
  msgs.insert(msgs.begin() + 20, "(time (now 5.10))(See (B (pol 1.00 x 2.00)))(GS (t x))");
  msgs.insert(msgs.begin() + 40, nan_line);  // last: its clock is that of another session
  FakeServer agent_srv;
  agent_srv.Serve(Chunks(msgs, 6), 20000);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), 0);
  o.seconds = 0.9;
  auto r = RunSimsparkAgent(Config{}, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const SessionCounts& c = r->agents[0]->counts();
  EXPECT_EQ(c.parse_errors, 1);
  EXPECT_EQ(c.bad_see_objects, 1);
  EXPECT_EQ(c.messages, 41);
  // one reply per message after the first, the bad one included
  EXPECT_EQ(static_cast<long long>(Frames(agent_srv.received()).size()), c.messages + 1);
  const nlohmann::json j = LiveSessionJson(*r);
  EXPECT_EQ(j["agents"][0]["parse_errors"], 1);
  EXPECT_EQ(j["agents"][0]["bad_see_objects"], 1);
  // no monitor: said so, not silently empty
  EXPECT_FALSE(j["scored"].get<bool>());
  EXPECT_NE(j["not_scored_because"].get<std::string>().find("no monitor"), std::string::npos);
}

// A sync-mode server sends a message or two and then waits for (syn).
TEST(SimsparkLive, ForgettingSyncIsNamed) {
  Fixture f;
  f.agent_lines.resize(2);
  FakeServer agent_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 12), 20000);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), 0);
  o.server.timeout_s = 0.3;
  auto r = RunSimsparkAgent(Config{}, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("seems to wait for (syn)"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("--sync"), std::string::npos);
}

// Deltas that do not fit the scene (a second monitor connecting as a robot
// is made) are skipped and a full frame is asked for; the scene recovers.
TEST(SimsparkLive, AMonitorOutOfStepAsksForTheFullState) {
  Fixture f;
  // the empty field's full frame, its deltas, then deltas of the two-robot
  // scene before that scene's full frame
  std::vector<std::string_view> mon(f.monitor_lines.begin(), f.monitor_lines.begin() + 17);
  for (int i = 29; i < 60; ++i) mon.push_back(f.monitor_lines[static_cast<std::size_t>(i)]);
  for (std::size_t i = 28; i < f.monitor_lines.size(); ++i) mon.push_back(f.monitor_lines[i]);
  FakeServer agent_srv, monitor_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 13), 20000);
  monitor_srv.Serve(Chunks(mon, 14), 20000);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), monitor_srv.port());
  auto r = RunSimsparkAgent(Config{}, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->monitor_errors, 31);
  EXPECT_EQ(r->full_state_requests, 2);  // at the first and again after 25 skipped
  EXPECT_NE(monitor_srv.received().find("(reqfullstate)"), std::string::npos);
  ASSERT_TRUE(r->tracking);
  EXPECT_GT(r->tracking->runs[0].cycles, 100);
}

TEST(SimsparkLive, SilentServerTimesOut) {
  Fixture f;
  f.agent_lines.resize(5);
  FakeServer agent_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 7), 20000);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), 0);
  o.server.timeout_s = 0.2;
  auto r = RunSimsparkAgent(Config{}, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("timed out"), std::string::npos) << r.status().message();
}

TEST(SimsparkLive, TrackRollsBallsThroughTheMonitorAndScores) {
  Fixture f;
  FakeServer agent_srv, monitor_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 8), 20000);
  monitor_srv.Serve(Chunks(f.monitor_lines, 9), 20000);
  Config config;
  config.standing.duration_s = 4.0;
  config.standing.interval_s = 1.0;
  SimsparkTrackOptions t;
  t.server = exp::testing::FakeServerOptions(agent_srv.port(), monitor_srv.port());
  t.seed = 5;
  auto r = RunSimsparkTrack(config, t);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->tracking);
  EXPECT_EQ(r->tracking->runs.size(), 1u);
  EXPECT_GT(r->tracking->runs[0].cycles, 50);
  EXPECT_EQ(r->tracking->options.seed, 5u);
  // the trainer: kick-off, play on, then a ball every second of game time
  const auto cmds = Frames(monitor_srv.received());
  ASSERT_GE(cmds.size(), 3u);
  EXPECT_EQ(cmds[0], "(kickOff Left)");
  EXPECT_EQ(cmds[1], "(playMode PlayOn)");
  EXPECT_EQ(cmds[2].rfind("(ball (pos ", 0), 0u);
  EXPECT_EQ(static_cast<long long>(cmds.size()) - 2, r->balls_rolled);
  EXPECT_GE(r->balls_rolled, 3);
}

TEST(SimsparkLive, TrackBallsAreSeeded) {
  // the same seed gives the same trainer commands
  auto run = [](std::uint64_t seed) {
    Fixture f;
    FakeServer agent_srv, monitor_srv;
    agent_srv.Serve(Chunks(f.agent_lines, 10), 20000);
    monitor_srv.Serve(Chunks(f.monitor_lines, 11), 20000);
    Config config;
    config.standing.duration_s = 3.0;
    SimsparkTrackOptions t;
    t.server.agent_port = agent_srv.port();
    t.server.monitor_port = monitor_srv.port();
    t.seed = seed;
    auto r = RunSimsparkTrack(config, t);
    EXPECT_TRUE(r.ok()) << r.status().message();
    auto cmds = Frames(monitor_srv.received());
    return cmds.size() > 2 ? cmds[2] : std::string();
  };
  const std::string a = run(1), b = run(1), c = run(2);
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(SimsparkLive, TrackPlacesBallsWithinTheConfiguredBearing) {
  Fixture f;
  FakeServer agent_srv, monitor_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 15), 20000);
  monitor_srv.Serve(Chunks(f.monitor_lines, 16), 20000);
  Config config;
  config.standing.duration_s = 4.0;
  config.standing.interval_s = 1.0;
  config.standing.max_bearing_rad = 0;  // straight ahead of the robot
  SimsparkTrackOptions t;
  t.server.agent_port = agent_srv.port();
  t.server.monitor_port = monitor_srv.port();
  t.server.team = "Alpha";
  auto r = RunSimsparkTrack(config, t);
  ASSERT_TRUE(r.ok()) << r.status().message();
  // the robot in the latest monitor sample that shows it (under load the run
  // may end while the monitor's stream is still before the robot was made)
  std::optional<Pose2> robot;
  for (auto it = r->truth.samples().rbegin(); it != r->truth.samples().rend() && !robot; ++it)
    robot = r->truth.RobotAt(simspark::Side::kLeft, 1, it->time_s);
  ASSERT_TRUE(robot);
  int balls = 0;
  for (const std::string& c : Frames(monitor_srv.received())) {
    double x = 0, y = 0;
    if (std::sscanf(c.c_str(), "(ball (pos %lf %lf", &x, &y) != 2) continue;
    ++balls;
    // straight ahead of the recorded robot, which stands still
    const Vec2 d = Vec2{x, y} - robot->p;
    EXPECT_NEAR(NormalizeAngle(std::atan2(d.y, d.x) - robot->theta), 0.0, 0.01) << c;
    EXPECT_GT(Norm(d), config.standing.min_distance_m - 0.01) << c;
  }
  EXPECT_GE(balls, 3);
  EXPECT_EQ(static_cast<long long>(r->placements_s.size()), r->balls_rolled);
}

// Two agents fed the same recorded stream, scored against its monitor.
struct TwoAgents {
  std::vector<std::unique_ptr<live::NaoAgent>> agents;
  TruthTimeline truth;
  TwoAgents() {
    Fixture f;
    for (int i = 0; i < 2; ++i) {
      auto a = MakeNaoAgent(Config{});
      EXPECT_TRUE(a.ok());
      agents.push_back(std::move(a).value());
      for (auto l : f.agent_lines) EXPECT_TRUE(agents.back()->OnMessage(l).ok());
    }
    simspark::MonitorScene scene;
    for (auto l : f.monitor_lines) {
      EXPECT_TRUE(scene.Apply(l).ok());
      truth.Add(scene);
    }
  }
  std::vector<const live::NaoAgent*> view() const { return {agents[0].get(), agents[1].get()}; }
};

TEST(SimsparkLive, AgentsInOneWorldShareItsTime) {
  TwoAgents w;
  auto tr = ScoreLiveAgents(w.view(), w.truth, "simspark-standing", 1, {}, 8.0);
  ASSERT_TRUE(tr);
  ASSERT_EQ(tr->runs.size(), 2u);
  EXPECT_GT(tr->runs[0].sim_seconds, 8.0);  // each agent's own span
  EXPECT_EQ(tr->sim_seconds, 8.0);          // the world's, for the speed figure
}

TEST(SimsparkLive, CyclesJustAfterAPlacementAreNotScored) {
  EXPECT_FALSE(InPlacementWindow({}, 0.2, 1.0));
  EXPECT_FALSE(InPlacementWindow({1.0, 4.0}, 0.2, 0.99));
  EXPECT_TRUE(InPlacementWindow({1.0, 4.0}, 0.2, 1.0));
  EXPECT_TRUE(InPlacementWindow({1.0, 4.0}, 0.2, 1.19));
  EXPECT_FALSE(InPlacementWindow({1.0, 4.0}, 0.2, 1.2));
  EXPECT_TRUE(InPlacementWindow({1.0, 4.0}, 0.2, 4.1));
  EXPECT_FALSE(InPlacementWindow({1.0, 4.0}, 0.0, 1.0));
  TwoAgents w;
  EvaluationOptions all, cut;
  cut.placements_s = {3.0, 5.0};
  cut.exclude_after_placement_s = 0.2;
  const RunOutcome a = Evaluate(*w.agents[0], w.truth, all);
  const RunOutcome b = Evaluate(*w.agents[0], w.truth, cut);
  // two windows of 0.2 s: at most 10 agent cycles each
  EXPECT_GT(a.cycles - b.cycles, 10);
  EXPECT_LE(a.cycles - b.cycles, 20);
  // every scored cycle is in the split by activity (a standing agent: all walking)
  EXPECT_EQ(a.by_activity[0].cycles + a.by_activity[1].cycles + a.by_activity[2].cycles, a.cycles);
  EXPECT_EQ(a.by_activity[0].cycles, a.cycles);
}

// --set camera.* reaches the live agent: with the head pitched 20 degrees
// down, a pitch axis at the neck (0.065 m below the head centre, the old
// geometry) puts the camera, and so the ball, 0.06 sin(20 deg) farther
// forward than SimSpark's axis 0.005 m below the centre (the ball placed along
// the camera's ray, not by its distance).
TEST(SimsparkLive, TheConfiguredCameraGeometryPlacesThePercepts) {
  Config ray;
  ray.perception.ball_by_distance = false;
  Config neck = ray;
  neck.sim.camera.pitch_axis_below_head_m = 0.065;
  auto a = MakeNaoAgent(ray);
  auto b = MakeNaoAgent(neck);
  ASSERT_TRUE(a.ok() && b.ok());
  const char* msg = "(time (now 1.00))(HJ (n hj1) (ax 0.00))(HJ (n hj2) (ax -20.00))(See (B (pol 2.00 0.00 -10.00)))";
  ASSERT_TRUE((*a)->OnMessage(msg).ok());
  ASSERT_TRUE((*b)->OnMessage(msg).ok());
  ASSERT_TRUE((*a)->cycles().back().seen && (*b)->cycles().back().seen);
  EXPECT_NEAR((*b)->cycles().back().meas_m.x - (*a)->cycles().back().meas_m.x, 0.06 * std::sin(20 * kDegToRad), 1e-9);
  EXPECT_NEAR((*b)->cycles().back().meas_m.y, (*a)->cycles().back().meas_m.y, 1e-12);
}

TEST(SimsparkLive, TheAgentsAccelerometerCountsFalls) {
  auto a = MakeNaoAgent(Config{});
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE((*a)->OnMessage("(time (now 1.00))(ACC (n torso) (a 0.00 0.00 9.81))").ok());
  ASSERT_TRUE((*a)->OnMessage("(time (now 1.02))(ACC (n torso) (a 0.00 9.81 0.00))").ok());
  ASSERT_TRUE((*a)->OnMessage("(time (now 1.04))(ACC (n torso) (a 0.00 9.81 0.00))").ok());
  ASSERT_TRUE((*a)->OnMessage("(time (now 1.06))(ACC (n torso) (a 0.00 0.00 9.81))").ok());
  EXPECT_EQ((*a)->counts().falls, 1);
  EXPECT_EQ((*a)->counts().fallen_cycles, 2);
}

// `simspark agent` kicks off by itself and is scored; the live Table I with
// one robot and with two, made one at a time: no fall, errors of a
// standing robot's size (simspark-measured.md: millimetres in view).
TEST(SimsparkLive, RealServerIntegration) {
  RealServer srv(LiveTempDir("real"));
  if (srv.not_installed()) GTEST_SKIP() << "no rcssserver3d installed: " << srv.error();
  ASSERT_TRUE(srv.running()) << srv.error();
  SimsparkAgentOptions ao;
  ao.server = RealServerOptions(srv);
  ao.seconds = 4.0;
  auto a = RunSimsparkAgent(Config{}, ao);
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_GT(a->agents[0]->counts().see_messages, 0);
  EXPECT_TRUE(a->kicked_off);
  ASSERT_TRUE(a->tracking) << a->not_scored_because;
  EXPECT_GT(a->tracking->runs[0].cycles, 50);
  for (int agents : {1, 2}) {
    SCOPED_TRACE("agents " + std::to_string(agents));
    Config config;
    config.standing.duration_s = 7.0;
    SimsparkTrackOptions t;
    t.server = RealServerOptions(srv);
    t.agents = agents;
    t.seed = 3;
    auto r = RunSimsparkTrack(config, t);
    ASSERT_TRUE(r.ok()) << r.status().message();
    ASSERT_TRUE(r->tracking);
    ASSERT_EQ(r->tracking->runs.size(), static_cast<std::size_t>(agents));
    EXPECT_GE(r->balls_rolled, 2);
    for (std::size_t i = 0; i < r->agents.size(); ++i) {
      EXPECT_EQ(r->agents[i]->counts().falls, 0) << "robot " << i + 1;
      EXPECT_EQ(r->reports[i].monitor_falls, 0) << "robot " << i + 1;
    }
    for (const auto& s : r->tracking->summary) {
      EXPECT_TRUE(std::isfinite(s.mae_x_m));
      EXPECT_LT(s.inview_mae_x_m, 0.1) << s.name;
    }
    // the world's simulated time, not one per agent
    EXPECT_NEAR(r->tracking->sim_seconds, r->sim_seconds, 1e-9);
  }
}

// The walk on the real server: 8 s forward at 0.4 m/s covers more than 2 m
// without a fall (measured: 4.4 m in 10 s at 0.5, docs/motion.md).
TEST(SimsparkLive, RealServerWalksForwardWithoutFalling) {
  RealServer srv(LiveTempDir("walk"));
  if (srv.not_installed()) GTEST_SKIP() << "no rcssserver3d installed: " << srv.error();
  ASSERT_TRUE(srv.running()) << srv.error();
  SimsparkWalkOptions wo;
  wo.server = RealServerOptions(srv);
  wo.vx_mps = 0.4;
  wo.seconds = 8;
  auto r = RunSimsparkWalk(Config{}, wo);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->falls, 0);
  EXPECT_GT(r->true_dx_m, 2.0);  // 2 m, the smoke test
  EXPECT_GT(r->min_torso_z_m, 0.3);
  EXPECT_EQ(r->ik_failures, 0);
  // the walk believes it moved about as far as it did (it reads 6-20 % long: the feet slip back)
  EXPECT_NEAR(r->odometry_x_m, r->true_dx_m, 0.25 * r->true_dx_m);
}

// The soccer behaviour on the real server, the same agent as embedded: from
// its beam 3 m behind the ball it walks to the ball on its own perception.
TEST(SimsparkLive, RealServerSoccerAgentWalksToTheBall) {
  RealServer srv(LiveTempDir("soccer"));
  if (srv.not_installed()) GTEST_SKIP() << "no rcssserver3d installed: " << srv.error();
  ASSERT_TRUE(srv.running()) << srv.error();
  SimsparkAgentOptions ao;
  ao.server = RealServerOptions(srv);
  ao.behavior = live::Behavior::kSoccer;
  ao.seconds = 8.0;
  auto a = RunSimsparkAgent(Config{}, ao);
  ASSERT_TRUE(a.ok()) << a.status().message();
  const auto& samples = a->truth.samples();
  ASSERT_GT(samples.size(), 20u);
  auto distance = [](const live::TruthTimeline::Sample& s) {
    for (const auto& r : s.robots)
      if (r.unum == 1) return Norm(r.pose.p - XY(s.ball));
    return -1.0;
  };
  const double d0 = distance(samples.front()), d1 = distance(samples.back());
  ASSERT_GT(d0, 0);
  EXPECT_LT(d1, d0 - 0.8) << "from " << d0 << " m to " << d1 << " m";
  EXPECT_GT(a->agents[0]->motion().kicks() + a->agents[0]->counts().ball_percepts, 0);
  // it localises itself: its pose belief is scored against the monitor's, near but not exact
  ASSERT_TRUE(a->tracking);
  ASSERT_FALSE(a->tracking->runs.empty());
  const RunOutcome& run = a->tracking->runs[0];
  ASSERT_GT(run.cycles, 100);
  const double self_x = run.self_loc_abs_x / static_cast<double>(run.cycles);
  EXPECT_GT(self_x, 0.0);
  EXPECT_LT(self_x, 1.0);
}

}  // namespace
}  // namespace ka::exp
