#include "exp/monitor_recording.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "core/gzip.h"
#include "core/io.h"
#include "exp/keepaway_episode.h"
#include "simspark/monitor.h"

namespace ka::exp {
namespace {

struct RecordingPolicies {
  std::vector<std::unique_ptr<keepaway::KeeperPolicy>> owned;
  std::vector<keepaway::KeeperPolicy*> ptrs;
  explicit RecordingPolicies(const std::string& name) {
    for (int k = 0; k < 3; ++k) {
      owned.push_back(std::move(keepaway::MakeBaselinePolicy(name, 3, 1)).value());
      ptrs.push_back(owned.back().get());
    }
  }
};

std::string RecordingTempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("ka_monitor_recording_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

EpisodeRecording Record(const Config& c, int episode, KeepawayEpisodeOutcome* outcome = nullptr) {
  RecordingPolicies p("hand-coded");
  EpisodeRecording rec(c, "hand-coded ekf episode " + std::to_string(episode));
  auto r = RunKeepawayEpisode(c, {episode, 7, "ekf", "ekf"}, p.ptrs, nullptr, &rec);
  EXPECT_TRUE(r.ok());
  if (outcome && r.ok()) *outcome = *r;
  return rec;
}

TEST(MonitorRecording, RecordingChangesNothing) {
  const Config c;
  for (int ep = 0; ep < 3; ++ep) {
    RecordingPolicies p("hand-coded");
    auto plain = RunKeepawayEpisode(c, {ep, 7, "ekf", "ekf"}, p.ptrs);
    ASSERT_TRUE(plain.ok()) << plain.status().message();
    KeepawayEpisodeOutcome recorded;
    const EpisodeRecording rec = Record(c, ep, &recorded);
    EXPECT_EQ(recorded.cycles, plain->cycles);
    EXPECT_EQ(recorded.duration_s, plain->duration_s);
    EXPECT_EQ(recorded.decisions, plain->decisions);
    EXPECT_EQ(recorded.kicks, plain->kicks);
    EXPECT_EQ(recorded.keeper_ball_error_m, plain->keeper_ball_error_m);
    // a frame every monitor step (2 cycles)
    EXPECT_EQ(static_cast<long long>(rec.frames()), (plain->cycles + 1) / 2);
  }
}

TEST(MonitorRecording, LogRoundTripsThroughTheMonitorParser) {
  const Config c;
  std::vector<EpisodeRecording> eps = {Record(c, 0), Record(c, 1)};
  const std::string path = RecordingTempPath("round_trip.log");
  ASSERT_TRUE(WriteMonitorRecordings(path, c, eps, true).ok());
  auto text = ReadFile(path);
  ASSERT_TRUE(text.ok());
  const std::vector<std::string_view> lines = SplitFields(*text, '\n');
  ASSERT_EQ(lines.size(), eps[0].frames() + eps[1].frames() + 1);  // and the final newline
  simspark::MonitorScene scene;
  std::size_t li = 0;
  double last_t = -1;
  const auto close = [](double got, double want) { return std::abs(got - want) <= 1e-5 * std::max(1.0, std::abs(want)); };
  for (const EpisodeRecording& e : eps) {
    for (const simspark::MonitorFrame& f : e.monitor_frames()) {
      ASSERT_TRUE(scene.Apply(lines[li++]).ok()) << "line " << li;
      // the clock runs on across episodes
      EXPECT_GT(scene.time_s(), last_t);
      last_t = scene.time_s();
      const Vec3 ball = *scene.Ball();
      EXPECT_TRUE(close(ball.x, f.ball_m.x) && close(ball.y, f.ball_m.y) && close(ball.z, f.ball_m.z)) << "line " << li;
      const auto robots = scene.Robots();
      ASSERT_EQ(robots.size(), 4u);
      for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(robots[k].unum, f.robots[k].unum);
        EXPECT_EQ(robots[k].side, f.robots[k].side);
        EXPECT_TRUE(close(robots[k].pose.p.x, f.robots[k].pose.p.x)) << "line " << li << " robot " << k;
        EXPECT_TRUE(close(robots[k].pose.p.y, f.robots[k].pose.p.y)) << "line " << li << " robot " << k;
      }
    }
  }
  EXPECT_EQ(scene.full_frames(), 2);  // one per episode
}

TEST(MonitorRecording, SameSeedSameBytesAndABeliefsFileNamingItsLog) {
  const Config c;
  const std::string a = RecordingTempPath("a.log.gz"), b = RecordingTempPath("b.log.gz");
  ASSERT_TRUE(WriteMonitorRecordings(a, c, {Record(c, 2)}, true).ok());
  ASSERT_TRUE(WriteMonitorRecordings(b, c, {Record(c, 2)}, true).ok());
  EXPECT_EQ(*ReadFile(a), *ReadFile(b));
  const std::string beliefs = *ReadFile(simspark::BeliefsPath(a));
  EXPECT_EQ(beliefs, *ReadFile(simspark::BeliefsPath(b)));
  // the beliefs name the log's text; one row per robot and frame
  auto log = ReadFileMaybeGzip(a);
  ASSERT_TRUE(log.ok());
  EXPECT_NE(beliefs.find("# log " + simspark::MonitorLogDigest(*log) + "\n"), std::string::npos);
  EXPECT_NE(beliefs.find("# region -3 -3 3 3\n"), std::string::npos);
  EXPECT_NE(beliefs.find(",est_ekf_x,est_ekf_y\n"), std::string::npos);
  const auto rows = SplitFields(beliefs, '\n');
  std::size_t data = 0, decisions = 0;
  for (auto r : rows) {
    if (r.empty() || r[0] == '#' || r.substr(0, 6) == "time_s") continue;
    ++data;
    const auto f = SplitFields(r);
    ASSERT_EQ(f.size(), 14u);
    decisions += !f[10].empty();
  }
  const std::size_t frames = SplitFields(*log, '\n').size() - 1;
  EXPECT_EQ(data, 4 * frames);
  EXPECT_GT(decisions, 0u);
}

TEST(MonitorRecording, EpisodeSelection) {
  EXPECT_EQ(*ParseEpisodeSelection("0"), std::vector<int>{0});
  EXPECT_EQ(*ParseEpisodeSelection("5-7,0,6"), (std::vector<int>{0, 5, 6, 7}));
  for (const char* bad : {"", "a", "1-", "3-1", "-2", "1,,2", "1.5"}) EXPECT_FALSE(ParseEpisodeSelection(bad).ok()) << bad;
  EXPECT_EQ(simspark::BeliefsPath("out/game.log.gz"), "out/game.beliefs.csv");
  EXPECT_EQ(simspark::BeliefsPath("game.txt"), "game.txt.beliefs.csv");
}

}  // namespace
}  // namespace ka::exp
