// `simspark agent --draw`: the agent's beliefs drawn in RoboViz, against the
// fake server replaying the recorded fixtures and a UDP socket standing for
// the viewer.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "exp/live_fixture_for_test.h"
#include "exp/simspark_live.h"
#include "simspark/fake_server_for_test.h"
#include "simspark/fixtures_for_test.h"
#include "simspark/framing.h"
#include "simspark/rvdraw_for_test.h"
#include "simspark/transcript.h"

// a namespace of its own: in a unity build this file shares a translation
// unit with simspark_live_test.cc, whose helpers have the same names
namespace ka::exp::draw_test {
namespace {

using exp::testing::Chunks;
using exp::testing::Fixture;
using simspark::testing::DecodeRvDatagram;
using simspark::testing::FakeServer;
using simspark::testing::RvCommand;
using simspark::testing::UdpViewer;

SimsparkAgentOptions AgentOptions(int port, int monitor_port) { return exp::testing::FakeAgentOptions(port, monitor_port, 3.0); }

// Reads the viewer's socket in a thread while the agent runs, so that no
// datagram waits in (or overflows) the socket buffer.
class Collector {
 public:
  explicit Collector(UdpViewer* v) : thread_([this, v] {
      while (!stop_) {
        auto got = v->Receive(1000, 20, 50);
        std::lock_guard<std::mutex> lock(mu_);
        for (auto& d : got) datagrams_.push_back(std::move(d));
      }
      // what is still queued after the run
      auto rest = v->Receive(100000, 50, 200);
      std::lock_guard<std::mutex> lock(mu_);
      for (auto& d : rest) datagrams_.push_back(std::move(d));
    }) {}
  ~Collector() { Stop(); }
  std::vector<std::string> Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    std::lock_guard<std::mutex> lock(mu_);
    return datagrams_;
  }

 private:
  std::atomic<bool> stop_{false};
  std::mutex mu_;
  std::vector<std::string> datagrams_;
  std::thread thread_;
};

TEST(SimsparkDraw, TheAgentDrawsItsOwnBeliefsInRoboViz) {
  Fixture f;
  FakeServer agent_srv, monitor_srv;
  UdpViewer viewer;
  ASSERT_TRUE(agent_srv.ok() && monitor_srv.ok() && viewer.ok());
  agent_srv.Serve(Chunks(f.agent_lines, 11), 20000);
  monitor_srv.Serve(Chunks(f.monitor_lines, 12), 20000);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), monitor_srv.port());
  o.draw.target = viewer.address();
  o.draw.every_cycles = 1;  // so that the last frame shows the agent's final beliefs
  Collector collector(&viewer);
  auto r = RunSimsparkAgent(Config{}, o);
  const std::vector<std::string> got = collector.Stop();
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->draw);
  EXPECT_EQ(r->draw->peer, viewer.address());
  EXPECT_EQ(r->draw->dropped, 0);
  // at most a frame each cycle (one per read of the socket, which may bring
  // several of the fake server's messages at once), every datagram received
  EXPECT_GE(r->draw->frames, 1);
  EXPECT_LE(r->draw->frames, r->agents[0]->counts().messages);
  EXPECT_EQ(static_cast<long long>(got.size()), r->draw->datagrams);

  // every datagram is a sequence of whole RoboViz commands in the agent's sets
  std::vector<std::vector<RvCommand>> frames(1);
  std::set<std::string> sets;
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_LE(got[i].size(), simspark::kRvMaxDatagram);
    bool ok = false;
    for (RvCommand& c : DecodeRvDatagram(got[i], &ok)) {
      EXPECT_EQ(c.set.rfind("keepaway3d.L1", 0), 0u) << c.set;
      sets.insert(c.set);
      const bool swap = c.type == 0;
      frames.back().push_back(std::move(c));
      if (swap) frames.emplace_back();  // a frame ends with its swap
    }
    ASSERT_TRUE(ok) << "datagram " << i << " does not decode";
  }
  EXPECT_TRUE(frames.back().empty());  // the last datagram ended with a swap
  frames.pop_back();
  EXPECT_EQ(static_cast<long long>(frames.size()), r->draw->frames);
  for (const auto& fr : frames) {
    ASSERT_FALSE(fr.empty());
    EXPECT_EQ(fr.back().set, "keepaway3d.L1");  // the swap of all the agent's sets
  }
  EXPECT_TRUE(sets.count("keepaway3d.L1.cone"));
  EXPECT_TRUE(sets.count("keepaway3d.L1.self"));

  // the last frame is what the agent's world model believes at the end:
  // each tracker's ball (a sphere in its own set), its pose
  const live::NaoAgent& agent = *r->agents[0];
  const agent::WorldModel& wm = agent.world();
  const simspark::RvBeliefs want = LiveBeliefs(agent, "L1", kPi / 3);
  ASSERT_EQ(want.balls.size(), agent.tracker_names().size()) << "every tracker has an estimate at the end";
  ASSERT_GE(want.balls.size(), 2u);
  std::map<std::string, Vec2> drawn;
  Vec2 self{1e9, 1e9};
  for (const RvCommand& c : frames.back()) {
    if (c.type == 1 && c.subtype == 3) drawn[c.set] = {c.floats[0], c.floats[1]};
    if (c.type == 1 && c.subtype == 0 && c.set == "keepaway3d.L1.self") self = {c.floats[0], c.floats[1]};
  }
  EXPECT_EQ(drawn.size(), want.balls.size());
  std::set<std::pair<long, long>> distinct;
  for (int k = 0; k < wm.num_trackers(); ++k) {
    const std::string set = "keepaway3d.L1.ball." + std::string(wm.tracker(k).name());
    ASSERT_TRUE(drawn.count(set)) << set;
    const Vec2 b = wm.ball_global(k);
    EXPECT_NEAR(drawn[set].x, b.x, 2e-3) << set;
    EXPECT_NEAR(drawn[set].y, b.y, 2e-3) << set;
    distinct.insert({std::lround(b.x * 1e4), std::lround(b.y * 1e4)});
  }
  // beliefs, not the one true ball: the trackers do not all agree
  EXPECT_GT(distinct.size(), 1u);
  EXPECT_NEAR(self.x, wm.self().p.x, 2e-3);
  EXPECT_NEAR(self.y, wm.self().p.y, 2e-3);
  // the cone starts at the believed head, above the believed position
  EXPECT_NEAR(want.head_m.x, wm.self().p.x, 0.15);
  EXPECT_NEAR(want.head_m.y, wm.self().p.y, 0.15);
  EXPECT_GT(want.head_m.z, 0.3);

  // the summary says what was drawn
  const nlohmann::json j = LiveSessionJson(*r);
  EXPECT_EQ(j["draw"]["datagrams"], r->draw->datagrams);
  EXPECT_EQ(j["draw"]["dropped"], 0);
  EXPECT_EQ(j["draw"]["to"], viewer.address());
  EXPECT_EQ(SimsparkAgentSummary(*r, o, {})["draw"]["frames"], r->draw->frames);  // summary.json
}

TEST(SimsparkDraw, TrackDrawsTheStandingAgent) {
  Fixture f;
  FakeServer agent_srv, monitor_srv;
  UdpViewer viewer;
  ASSERT_TRUE(agent_srv.ok() && monitor_srv.ok() && viewer.ok());
  agent_srv.Serve(Chunks(f.agent_lines, 14), 20000);
  monitor_srv.Serve(Chunks(f.monitor_lines, 15), 20000);
  Config config;
  config.standing.duration_s = 2.0;
  SimsparkTrackOptions t;
  t.server = exp::testing::FakeServerOptions(agent_srv.port(), monitor_srv.port());
  t.draw.target = viewer.address();
  Collector collector(&viewer);
  auto r = RunSimsparkTrack(config, t);
  const std::vector<std::string> got = collector.Stop();
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->draw);
  EXPECT_GE(r->draw->frames, 1);
  EXPECT_EQ(static_cast<long long>(got.size()), r->draw->datagrams);
  long long swaps = 0;
  for (const std::string& d : got) {
    bool ok = false;
    for (const RvCommand& c : DecodeRvDatagram(d, &ok)) {
      EXPECT_EQ(c.set.rfind("keepaway3d.L1", 0), 0u) << c.set;
      swaps += c.type == 0 && c.set == "keepaway3d.L1";
    }
    ASSERT_TRUE(ok);
  }
  EXPECT_EQ(swaps, r->draw->frames);
  EXPECT_EQ(LiveSessionJson(*r)["draw"]["datagrams"], r->draw->datagrams);
}

TEST(SimsparkDraw, WithoutAViewerTheAgentRunsOn) {
  int port = 0;
  {
    UdpViewer probe;  // free a moment ago, closed now: nobody listens
    port = probe.port();
  }
  Fixture f;
  f.agent_lines.resize(60);
  FakeServer agent_srv;
  agent_srv.Serve(Chunks(f.agent_lines, 13), 20000);
  SimsparkAgentOptions o = AgentOptions(agent_srv.port(), 0);
  o.seconds = 0.8;
  o.draw.target = "127.0.0.1:" + std::to_string(port);
  auto r = RunSimsparkAgent(Config{}, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_TRUE(r->draw);
  EXPECT_NEAR(r->sim_seconds, 0.8, 0.03);
  EXPECT_GE(r->draw->frames, 1);
  EXPECT_LE(r->draw->frames, (r->agents[0]->counts().messages + 2) / 3);  // at most one each 3 cycles
  EXPECT_GT(r->draw->datagrams + r->draw->dropped, r->draw->frames);
}

TEST(SimsparkDraw, ABadTargetIsRefusedBeforeConnecting) {
  int port = 0;
  {
    FakeServer probe;  // no server: a connection attempt would say so instead
    port = probe.port();
  }
  for (const std::string bad : {"127.0.0.1:x", "127.0.0.1:99999", ":32769"}) {
    SimsparkAgentOptions o = AgentOptions(port, port);
    o.draw.target = bad;
    auto r = RunSimsparkAgent(Config{}, o);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.status().message().rfind("--draw: bad ", 0), 0u) << r.status().message();
    SimsparkTrackOptions t;
    t.server = o.server;
    t.draw.target = bad;
    auto tr = RunSimsparkTrack(Config{}, t);
    ASSERT_FALSE(tr.ok()) << bad;
    EXPECT_EQ(tr.status().message().rfind("--draw: bad ", 0), 0u) << tr.status().message();
  }
  SimsparkAgentOptions o = AgentOptions(port, port);
  o.draw.target = "127.0.0.1:" + std::to_string(port);
  auto r = RunSimsparkAgent(Config{}, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message().find("--draw"), std::string::npos) << "a good target, then no server: "
                                                                      << r.status().message();
}

}  // namespace
}  // namespace ka::exp::draw_test
