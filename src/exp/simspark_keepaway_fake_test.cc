// The whole `simspark keepaway` loop (RunSimsparkKeepaway: the sockets, the
// live session's handshake, the trainer's pause and placement, the referee on
// the monitor's frames, the progress file) against a fake server that plays
// along (fake_keepaway_world_for_test.h): the world ends each episode as its
// script says, so the episodes the run reports can be checked against what
// happened.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io.h"
#include "exp/fake_keepaway_world_for_test.h"
#include "exp/keepaway_episode.h"
#include "exp/simspark_keepaway.h"

namespace ka::exp {
namespace {

using testing::FakeEpisodeScript;
using testing::FakeKeepawayWorld;
using FakeEnd = FakeEpisodeScript::End;

constexpr std::uint64_t kFakeSeed = 5;
// s of game time the referee's start and end may each lag the world's frame:
// the monitor's frame of a cycle may be read after the agents' messages of
// the next (as the real server's monitor stream lags)
constexpr double kFakeLagS = 2 * 0.02 + 1e-6;

std::string FakeWorldTempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("ka_kwf_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

Config FakeConfig() {
  Config c;
  c.keepaway.max_episode_s = 10;  // s: an episode the script fails to end stops soon (by the time limit)
  return c;
}

SimsparkKeepawayOptions FakeRun(const FakeKeepawayWorld& w, int episodes, const std::string& progress) {
  SimsparkKeepawayOptions o;
  o.server.agent_port = w.agent_port();
  o.server.monitor_port = w.monitor_port();
  o.server.sync = true;
  o.server.timeout_s = 20;  // s: only a broken run waits this long (CI's sanitizer runs under load are slow)
  o.episodes = episodes;
  o.seed = kFakeSeed;
  o.behaviors = {"always-hold"};
  o.trackers = {"naive"};
  o.progress_path = progress;
  return o;
}

// The placement the world was sent is the embedded start of `episode`.
void ExpectPlacedAt(const testing::FakeEpisodeSeen& seen, const Config& config, int episode) {
  SCOPED_TRACE("episode " + std::to_string(episode));
  const keepaway::EpisodeStart start = KeepawayStart(config, kFakeSeed, episode);
  constexpr double kM = 0.01, kRad = 0.01;  // the commands' 4 decimals and the angle's 3 in degrees
  ASSERT_EQ(seen.keepers.size(), start.keepers.size());
  ASSERT_EQ(seen.takers.size(), start.takers.size());
  for (std::size_t k = 0; k < start.keepers.size(); ++k) {
    EXPECT_NEAR(Distance(seen.keepers[k].p, start.keepers[k].p), 0.0, kM) << "keeper " << k;
    EXPECT_NEAR(NormalizeAngle(seen.keepers[k].theta - start.keepers[k].theta), 0.0, kRad) << "keeper " << k;
  }
  for (std::size_t j = 0; j < start.takers.size(); ++j) {
    EXPECT_NEAR(Distance(seen.takers[j].p, start.takers[j].p), 0.0, kM) << "taker " << j;
    EXPECT_NEAR(NormalizeAngle(seen.takers[j].theta - start.takers[j].theta), 0.0, kRad) << "taker " << j;
  }
  EXPECT_NEAR(Distance(seen.ball, start.ball), 0.0, kM);
  EXPECT_EQ(seen.ball_vel, (Vec2{0, 0}));  // at rest
}

void ExpectWorldContent(const FakeKeepawayWorld& w) {
  EXPECT_TRUE(w.problems().empty()) << w.problems().front();
  EXPECT_EQ(w.agents_connected(), 4);
  EXPECT_EQ(w.replies_without_syn(), 0);
}

// Two episodes, ended by the world: the ball kicked out after 0.6 s, then
// the taker put onto the ball after 0.8 s. The run reports both, each placed
// where the embedded task starts it, with the world's durations and reasons.
TEST(SimsparkKeepawayFake, TwoEpisodesEndAsTheWorldEndsThem) {
  FakeKeepawayWorld w({{FakeEnd::kKickOut, 0.6, 6}, {FakeEnd::kTakerOnBall, 0.8}});
  ASSERT_TRUE(w.ok());
  w.Start();
  const Config config = FakeConfig();
  int seen = 0;
  auto r = RunSimsparkKeepaway(config, FakeRun(w, 2, ""), KeeperPolicySource{},
                               [&](const LiveEpisode&, int done, int total) {
                                 ++seen;
                                 EXPECT_EQ(done, seen);
                                 EXPECT_EQ(total, 2);
                               });
  w.Stop();
  ASSERT_TRUE(r.ok()) << r.status().message();
  ExpectWorldContent(w);
  EXPECT_EQ(seen, 2);
  EXPECT_EQ(r->resumed, 0);
  ASSERT_EQ(r->episodes.size(), 2u);
  ASSERT_EQ(w.episodes().size(), 2u);  // placed twice, no more

  for (int e = 0; e < 2; ++e) {
    SCOPED_TRACE("episode " + std::to_string(e));
    const LiveEpisode& ep = r->episodes[static_cast<std::size_t>(e)];
    const testing::FakeEpisodeSeen& world = w.episodes()[static_cast<std::size_t>(e)];
    ExpectPlacedAt(world, config, e);
    EXPECT_EQ(ep.behavior, "always-hold");
    EXPECT_EQ(ep.tracker, "naive");
    EXPECT_EQ(ep.outcome.episode, e);
    ASSERT_GE(world.placed_s, 0.0);
    ASSERT_GT(world.ended_s, world.placed_s);
    // the referee's episode is the world's, give or take the monitor's lag at either end
    EXPECT_NEAR(ep.outcome.duration_s, world.ended_s - world.placed_s, 2 * kFakeLagS);
    EXPECT_NEAR(ep.outcome.start_s, world.placed_s, kFakeLagS);
    EXPECT_NEAR(ep.outcome.end_s, world.ended_s, kFakeLagS);
  }
  // the kick at 0.6 s: the ball needs some cycles to the region's edge (it starts within it)
  EXPECT_EQ(r->episodes[0].outcome.reason, keepaway::EndReason::kOut);
  EXPECT_GT(w.episodes()[0].ended_s - w.episodes()[0].placed_s, 0.6);
  EXPECT_LT(w.episodes()[0].ended_s - w.episodes()[0].placed_s, 0.6 + 1.5);
  // the touch: the episode ends on the frame that shows it
  EXPECT_EQ(r->episodes[1].outcome.reason, keepaway::EndReason::kTaken);
  EXPECT_NEAR(w.episodes()[1].ended_s - w.episodes()[1].placed_s, 0.8, 1e-6);
  EXPECT_NEAR(r->episodes[1].outcome.duration_s, 0.8, 2 * kFakeLagS);

  // before each placement the trainer set the clock back, and each placement ends with play on
  const std::vector<std::string>& cmds = w.monitor_commands();
  std::size_t from = 0;
  for (int e = 0; e < 2; ++e) {
    SCOPED_TRACE("placement " + std::to_string(e));
    const auto ball = std::find_if(cmds.begin() + static_cast<std::ptrdiff_t>(from), cmds.end(),
                                   [](const std::string& c) { return c.rfind("(ball ", 0) == 0; });
    ASSERT_NE(ball, cmds.end());
    EXPECT_NE(std::find(cmds.begin() + static_cast<std::ptrdiff_t>(from), ball, "(time 0)"), ball);
    ASSERT_NE(ball + 1, cmds.end());
    EXPECT_EQ(*(ball + 1), "(playMode PlayOn)");
    from = static_cast<std::size_t>(ball - cmds.begin()) + 1;
  }
  // the table in `baselines` form
  const CellResult* cell = r->table.Find("always-hold", "naive");
  ASSERT_NE(cell, nullptr);
  EXPECT_EQ(cell->duration.n, 2);
  EXPECT_NEAR(cell->duration.mean, (r->episodes[0].outcome.duration_s + r->episodes[1].outcome.duration_s) / 2, 1e-9);
  EXPECT_GT(r->game_seconds, 0.0);
}

// A world whose game clock stops during the second episode: the run fails
// with the trainer's stall error once the monitor's clock stood still for
// --timeout s, and the first episode is kept in the progress file.
TEST(SimsparkKeepawayFake, AStalledClockFailsTheRunAndKeepsTheFinishedEpisode) {
  const std::string dir = FakeWorldTempDir("stall");
  const std::string path = dir + "/progress.jsonl";
  FakeKeepawayWorld w({{FakeEnd::kTakerOnBall, 0.5}, {FakeEnd::kClockStops, 0.4}});
  ASSERT_TRUE(w.ok());
  w.Start();
  SimsparkKeepawayOptions o = FakeRun(w, 2, path);
  o.server.timeout_s = 2;  // s: the stall is called this long after the clock stopped
  int seen = 0;
  const double wall0 = live::WallNow();
  auto r = RunSimsparkKeepaway(FakeConfig(), o, KeeperPolicySource{}, [&](const LiveEpisode&, int, int) { ++seen; });
  const double wall_s = live::WallNow() - wall0;
  w.Stop();
  ASSERT_FALSE(r.ok());
  const std::string m = r.status().message();
  EXPECT_NE(m.find("the server stalls"), std::string::npos) << m;
  EXPECT_NE(m.find("game clock stood still for 2 s"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_GE(wall_s, o.server.timeout_s);
  ExpectWorldContent(w);
  ASSERT_EQ(w.episodes().size(), 2u);
  EXPECT_LT(w.episodes()[1].ended_s, 0.0);  // the second never ended
  EXPECT_EQ(seen, 1);

  // the progress file: its header and the first episode, as the world ended it
  auto text = ReadFile(path);
  ASSERT_TRUE(text.ok()) << text.status().message();
  std::vector<std::string> lines;
  for (std::size_t at = 0, nl; (nl = text->find('\n', at)) != std::string::npos; at = nl + 1)
    lines.push_back(text->substr(at, nl - at));
  ASSERT_EQ(lines.size(), 2u) << *text;
  auto e = LiveEpisodeFromJson(nlohmann::json::parse(lines[1]));
  ASSERT_TRUE(e.ok()) << e.status().message();
  EXPECT_EQ(e->outcome.episode, 0);
  EXPECT_EQ(e->outcome.reason, keepaway::EndReason::kTaken);
  EXPECT_NEAR(e->outcome.duration_s, 0.5, 2 * kFakeLagS);
  std::filesystem::remove_all(dir);
}

// A run of one episode, then the same run with two on its progress file:
// the second plays only episode 1 (the world sees one placement, episode
// 1's start) and reports both.
TEST(SimsparkKeepawayFake, AResumedRunPlaysOnlyTheEpisodesItLacks) {
  const std::string dir = FakeWorldTempDir("resume");
  const std::string path = dir + "/progress.jsonl";
  const Config config = FakeConfig();
  {
    FakeKeepawayWorld w({{FakeEnd::kTakerOnBall, 0.5}});
    ASSERT_TRUE(w.ok());
    w.Start();
    auto r = RunSimsparkKeepaway(config, FakeRun(w, 1, path), KeeperPolicySource{}, nullptr);
    w.Stop();
    ASSERT_TRUE(r.ok()) << r.status().message();
    ExpectWorldContent(w);
    ASSERT_EQ(w.episodes().size(), 1u);
    ExpectPlacedAt(w.episodes()[0], config, 0);
  }
  FakeKeepawayWorld w({{FakeEnd::kKickOut, 0.5, 4}});
  ASSERT_TRUE(w.ok());
  w.Start();
  auto r = RunSimsparkKeepaway(config, FakeRun(w, 2, path), KeeperPolicySource{}, nullptr);
  w.Stop();
  ASSERT_TRUE(r.ok()) << r.status().message();
  ExpectWorldContent(w);
  EXPECT_EQ(r->resumed, 1);
  ASSERT_EQ(r->episodes.size(), 2u);
  EXPECT_EQ(r->episodes[0].outcome.episode, 0);
  EXPECT_EQ(r->episodes[0].outcome.reason, keepaway::EndReason::kTaken);
  EXPECT_EQ(r->episodes[1].outcome.episode, 1);
  EXPECT_EQ(r->episodes[1].outcome.reason, keepaway::EndReason::kOut);
  ASSERT_EQ(w.episodes().size(), 1u);
  ExpectPlacedAt(w.episodes()[0], config, 1);
  EXPECT_NEAR(r->episodes[1].outcome.duration_s, w.episodes()[0].ended_s - w.episodes()[0].placed_s, 2 * kFakeLagS);
  const CellResult* cell = r->table.Find("always-hold", "naive");
  ASSERT_NE(cell, nullptr);
  EXPECT_EQ(cell->duration.n, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ka::exp
