// The live commands against fake servers on 127.0.0.1 that replay the
// recorded fixtures (split at random points), and against a real
// rcssserver3d when one is on PATH.
#include "exp/simspark_live.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io.h"
#include "core/rng.h"
#include "simspark/connection.h"
#include "simspark/fake_server_for_test.h"
#include "simspark/fixtures_for_test.h"
#include "simspark/framing.h"
#include "simspark/transcript.h"

namespace ka::exp {
namespace {

using simspark::testing::FakeServer;
using simspark::testing::ReadFixture;

std::vector<std::string> Chunks(const std::vector<std::string_view>& msgs, std::uint64_t seed, std::string tail = {}) {
  std::string bytes;
  for (auto m : msgs) simspark::AppendFrame(m, &bytes);
  bytes += tail;
  Rng rng(seed);
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t len = std::min<std::size_t>(bytes.size() - pos, 1 + rng.UniformInt(4000));
    out.push_back(bytes.substr(pos, len));
    pos += len;
  }
  return out;
}

std::vector<std::string> Frames(const std::string& bytes) {
  simspark::FrameDecoder d;
  d.Append(bytes);
  std::vector<std::string> out;
  std::string_view m;
  while (d.Next(&m) == simspark::FrameResult::kFrame) out.emplace_back(m);
  return out;
}

std::string TempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("ka_live_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

struct Fixture {
  std::string agent_text = ReadFixture("pair_alpha.txt");
  std::string monitor_text = ReadFixture("pair_monitor.txt");
  std::vector<std::string_view> agent_lines = simspark::TranscriptLines(agent_text);
  std::vector<std::string_view> monitor_lines = simspark::TranscriptLines(monitor_text);
};

SimsparkAgentOptions AgentOptions(int port, int monitor_port) {
  SimsparkAgentOptions o;
  o.server.agent_port = port;
  o.server.monitor_port = monitor_port;
  o.server.timeout_s = 2.0;
  o.server.team = "Alpha";
  o.seconds = 8.0;
  o.beam_x_m = -2;
  o.beam_y_m = 0;
  return o;
}

TEST(SimsparkLive, AgentRunsTheRecordedSession) {
  Fixture f;
  FakeServer agent_srv, monitor_srv;
  ASSERT_TRUE(agent_srv.ok() && monitor_srv.ok());
  agent_srv.Serve(Chunks(f.agent_lines, 1), 20000);  // held until the agent closes; long for a loaded machine
  monitor_srv.Serve(Chunks(f.monitor_lines, 2), 3000);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), monitor_srv.port());
  o.server.record_dir = TempDir("agent");
  auto r = RunSimsparkAgent(Config{}, {}, {}, o);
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
  auto r = RunSimsparkAgent(Config{}, {}, {}, o);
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
  auto r = RunSimsparkAgent(Config{}, {}, {}, AgentOptions(port, 0));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("no server listening on agent port 127.0.0.1:"), std::string::npos)
      << r.status().message();
  // the monitor is opened first in `track`
  SimsparkTrackOptions t;
  t.server.agent_port = port;
  t.server.monitor_port = port;
  auto tr = RunSimsparkTrack(Config{}, {}, {}, t);
  ASSERT_FALSE(tr.ok());
  EXPECT_NE(tr.status().message().find("no server listening on monitor port"), std::string::npos);
}

TEST(SimsparkLive, ServerClosingEarlyLosesNothingRecorded) {
  Fixture f;
  f.agent_lines.resize(50);
  FakeServer agent_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 4), 0);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), 0);
  o.server.record_dir = TempDir("closed");
  auto r = RunSimsparkAgent(Config{}, {}, {}, o);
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
  agent_srv.Serve(Chunks(f.agent_lines, 5, std::string("\xff\xff\xff\xff", 4)), 1000);
  auto r = RunSimsparkAgent(Config{}, {}, {}, AgentOptions(agent_srv.port(), 0));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("length prefix of 4294967295 bytes exceeds the limit"), std::string::npos)
      << r.status().message();
}

TEST(SimsparkLive, MalformedFrame) {
  Fixture f;
  std::vector<std::string_view> msgs(f.agent_lines.begin(), f.agent_lines.begin() + 5);
  msgs.push_back("(time (now 5.10))(See (B (pol 1.00 x 2.00)))");
  FakeServer agent_srv;
  agent_srv.Serve(Chunks(msgs, 6), 1000);
  auto r = RunSimsparkAgent(Config{}, {}, {}, AgentOptions(agent_srv.port(), 0));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("malformed message from the server on agent port"), std::string::npos)
      << r.status().message();
}

TEST(SimsparkLive, SilentServerTimesOut) {
  Fixture f;
  f.agent_lines.resize(5);
  FakeServer agent_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 7), 1500);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), 0);
  o.server.timeout_s = 0.2;
  auto r = RunSimsparkAgent(Config{}, {}, {}, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("timed out"), std::string::npos) << r.status().message();
}

TEST(SimsparkLive, TrackRollsBallsThroughTheMonitorAndScores) {
  Fixture f;
  FakeServer agent_srv, monitor_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 8), 20000);
  monitor_srv.Serve(Chunks(f.monitor_lines, 9), 3000);
  Config config;
  config.standing.duration_s = 4.0;
  config.standing.interval_s = 1.0;
  SimsparkTrackOptions t;
  t.server.agent_port = agent_srv.port();
  t.server.monitor_port = monitor_srv.port();
  t.server.timeout_s = 2.0;
  t.server.team = "Alpha";
  t.seed = 5;
  auto r = RunSimsparkTrack(config, {}, {}, t);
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
    monitor_srv.Serve(Chunks(f.monitor_lines, 11), 3000);
    Config config;
    config.standing.duration_s = 3.0;
    SimsparkTrackOptions t;
    t.server.agent_port = agent_srv.port();
    t.server.monitor_port = monitor_srv.port();
    t.seed = seed;
    auto r = RunSimsparkTrack(config, {}, {}, t);
    EXPECT_TRUE(r.ok()) << r.status().message();
    auto cmds = Frames(monitor_srv.received());
    return cmds.size() > 2 ? cmds[2] : std::string();
  };
  const std::string a = run(1), b = run(1), c = run(2);
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// With a real rcssserver3d on PATH: start it in agent sync mode with
// real-time off (user copies of spark.rb and rcssserver3d.rb under a
// private HOME, which SimSpark honours: simspark-facts.md §2.2), run
// `simspark agent` and the live Table I for a few simulated seconds.
TEST(SimsparkLive, RealServerIntegration) {
  if (std::system("command -v rcssserver3d > /dev/null 2>&1") != 0) GTEST_SKIP() << "rcssserver3d is not on PATH";
  const std::string dir = TempDir("real");
  std::filesystem::create_directories(dir + "/.simspark");
  // the installed scripts with sync on and real-time off
  const std::string prep =
      "p=$(dirname $(command -v rcssserver3d))/..; "
      "f=$(find $p/share -name spark.rb 2>/dev/null | head -1); g=$(find $p/share -name rcssserver3d.rb 2>/dev/null | head -1); "
      "[ -n \"$f\" ] && sed 's/\\$agentSyncMode *= *false/$agentSyncMode = true/' \"$f\" > " + dir + "/.simspark/spark.rb; "
      "[ -n \"$g\" ] && sed 's/\\$enableRealTimeMode *= *true/$enableRealTimeMode = false/' \"$g\" > " + dir +
      "/.simspark/rcssserver3d.rb; true";
  ASSERT_EQ(std::system(prep.c_str()), 0);
  const bool sync = std::filesystem::exists(dir + "/.simspark/spark.rb");
  const std::string cmd = "cd " + dir + " && (HOME=" + dir + " rcssserver3d > server.log 2>&1 & echo $! > server.pid)";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  auto stop = [&] { (void)std::system(("kill $(cat " + dir + "/server.pid) 2>/dev/null").c_str()); };
  // wait for the server to listen (bounded)
  Result<simspark::Connection> probe = Status::Error("not tried");
  for (int i = 0; i < 50 && !probe.ok(); ++i) {
    probe = simspark::Connection::Open("127.0.0.1", 3200, 0.2, "monitor port");
    if (!probe.ok()) ::usleep(200000);
  }
  if (!probe.ok()) {
    stop();
    FAIL() << "rcssserver3d did not start listening: " << probe.status().message();
  }
  probe->Close();
  // the agent alone, then the live Table I
  SimsparkAgentOptions ao;
  ao.server.sync = sync;
  ao.seconds = 3.0;
  auto a = RunSimsparkAgent(Config{}, {}, {}, ao);
  Config config;
  config.standing.duration_s = 6.0;
  SimsparkTrackOptions t;
  t.server.sync = sync;
  t.server.timeout_s = 10;
  auto r = RunSimsparkTrack(config, {}, {}, t);
  stop();
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_GT(a->agents[0]->counts().see_messages, 0);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->tracking);
  for (const auto& s : r->tracking->summary) {
    EXPECT_TRUE(std::isfinite(s.mae_x_m));
    EXPECT_LT(s.inview_mae_x_m, 0.1) << s.name;  // a standing robot tracks to centimetres (simspark-measured.md)
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ka::exp
