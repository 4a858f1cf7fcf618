#include "exp/simspark_replay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/io.h"
#include "core/version.h"
#include "simspark/fixtures_for_test.h"
#include "simspark/transcript.h"

namespace ka::exp {
namespace {

using simspark::testing::CountOccurrences;
using simspark::testing::ReadFixture;

SimsparkReplayInput PairInput(bool with_monitor) {
  SimsparkReplayInput in;
  in.transcript_name = "pair_alpha.txt";
  in.transcript_text = ReadFixture("pair_alpha.txt");
  if (with_monitor) {
    in.monitor_name = "pair_monitor.txt";
    in.monitor_text = ReadFixture("pair_monitor.txt");
  }
  return in;
}

// the text between `open` and the next ')' after position p
std::string After(std::string_view line, std::string_view open) {
  const auto p = line.find(open);
  if (p == std::string_view::npos) return {};
  const auto b = p + open.size();
  return std::string(line.substr(b, line.find(')', b) - b));
}

TEST(SimsparkReplay, ExactCountsOfTheFixtures) {
  for (const char* name : {"pair_alpha.txt", "agent_solo_alpha.txt"}) {
    SimsparkReplayInput in;
    in.transcript_name = name;
    in.transcript_text = ReadFixture(name);
    ASSERT_FALSE(in.transcript_text.empty());
    auto r = RunSimsparkReplay(Config{}, in, {});
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->counts.messages, static_cast<long long>(simspark::TranscriptLines(in.transcript_text).size()));
    EXPECT_EQ(r->counts.see_messages, CountOccurrences(in.transcript_text, "(See "));
    EXPECT_EQ(r->counts.ball_percepts, CountOccurrences(in.transcript_text, "(B (pol "));
    EXPECT_EQ(r->counts.hear_messages, CountOccurrences(in.transcript_text, "(hear "));
    EXPECT_EQ(r->counts.parse_errors, 0);
    EXPECT_FALSE(r->tracking);
  }
}

TEST(SimsparkReplay, PerceptRowsAreTheBallPerceptsAsSent) {
  const SimsparkReplayInput in = PairInput(false);
  auto r = RunSimsparkReplay(Config{}, in, {});
  ASSERT_TRUE(r.ok());
  std::size_t k = 0;
  for (std::string_view line : simspark::TranscriptLines(in.transcript_text)) {
    const std::string pol = After(line, "(B (pol ");
    if (pol.empty()) continue;
    ASSERT_LT(k, r->ball_rows.size());
    const auto& row = r->ball_rows[k++];
    EXPECT_EQ(row[0], After(line, "(time (now "));
    EXPECT_EQ(row[1] + " " + row[2] + " " + row[3], pol);
  }
  EXPECT_EQ(k, r->ball_rows.size());
  EXPECT_EQ(k, 100u);  // the README's fixture: 100 ball percepts
}

TEST(SimsparkReplay, WithTheMonitorTheTrueTrajectoryAndTrackerErrors) {
  auto r = RunSimsparkReplay(Config{}, PairInput(true), {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->monitor_messages, 319);
  EXPECT_EQ(r->monitor_parse_errors, 0);
  // the truth runs in game time and ends where the rolled ball stopped
  ASSERT_GT(r->truth.size(), 100u);
  for (std::size_t i = 1; i < r->truth.size(); ++i) EXPECT_GT(r->truth[i].time_s, r->truth[i - 1].time_s);
  const Vec3 last = r->truth.back().ball;
  EXPECT_NEAR(std::atan2(last.y, last.x), std::atan2(1.0, 2.0), 0.01);
  ASSERT_TRUE(r->tracking);
  const TrackResult& t = *r->tracking;
  ASSERT_EQ(t.runs.size(), 1u);
  EXPECT_GT(t.runs[0].cycles, 200);
  ASSERT_EQ(t.summary.size(), t.trackers.size());
  for (const auto& s : t.summary) {
    EXPECT_TRUE(std::isfinite(s.mae_x_m) && std::isfinite(s.rmse_m)) << s.name;
    EXPECT_GT(s.mae_x_m + s.mae_y_m, 0) << s.name;
    // a standing robot a few metres from the ball: centimetres, not metres
    EXPECT_LT(s.inview_mae_x_m, 0.05) << s.name;
    EXPECT_LT(s.inview_mae_y_m, 0.05) << s.name;
  }
  // a wrong time alignment makes the errors worse: the alignment is real
  EvaluationOptions late;
  late.truth_time_offset_s = 0.06;
  auto shifted = RunSimsparkReplay(Config{}, PairInput(true), late);
  ASSERT_TRUE(shifted.ok());
  EXPECT_GT(shifted->tracking->summary[0].inview_mae_x_m, 1.5 * t.summary[0].inview_mae_x_m);
}

TEST(SimsparkReplay, BadLinesAreCountedAndSkipped) {
  SimsparkReplayInput in = PairInput(false);
  auto clean = RunSimsparkReplay(Config{}, in, {});
  ASSERT_TRUE(clean.ok());
  // three broken lines among the real ones
  in.transcript_text = "(time (now x))\n" + in.transcript_text + "garbage\n((((\n";
  auto r = RunSimsparkReplay(Config{}, in, {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->counts.parse_errors, 3);
  EXPECT_EQ(r->counts.messages, clean->counts.messages + 3);
  EXPECT_EQ(r->counts.ball_percepts, clean->counts.ball_percepts);
  EXPECT_EQ(r->first_error_line, 1);
}

TEST(SimsparkReplay, NothingDecodableIsBadInput) {
  SimsparkReplayInput in;
  in.transcript_name = "junk.txt";
  in.transcript_text = "hello\nworld)\n";
  auto r = RunSimsparkReplay(Config{}, in, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("no decodable SimSpark message in junk.txt"), std::string::npos);
  in.transcript_text = "";
  EXPECT_FALSE(RunSimsparkReplay(Config{}, in, {}).ok());
  // a monitor transcript with nothing decodable
  SimsparkReplayInput m = PairInput(false);
  m.monitor_name = "m.txt";
  m.monitor_text = "((time 1))(RDS 0 1)((nd))\n";
  auto rm = RunSimsparkReplay(Config{}, m, {});
  ASSERT_FALSE(rm.ok());
  EXPECT_NE(rm.status().message().find("no decodable monitor message"), std::string::npos);
}

TEST(SimsparkReplay, WritesTheOutputFiles) {
  const SimsparkReplayInput in = PairInput(true);
  auto r = RunSimsparkReplay(Config{}, in, {});
  ASSERT_TRUE(r.ok());
  const std::string dir = (std::filesystem::temp_directory_path() / ("ka_ssr_" + std::to_string(::getpid()))).string();
  ASSERT_TRUE(WriteSimsparkReplay(*r, in, {}, dir).ok());
  auto csv = ReadFile(dir + "/percepts.csv");
  ASSERT_TRUE(csv.ok());
  const auto rows = simspark::TranscriptLines(*csv);
  ASSERT_EQ(rows.size(), 101u);
  EXPECT_EQ(rows[0], "time_s,distance_m,horizontal_deg,vertical_deg");
  EXPECT_EQ(rows[1], "5.00,1.89,0.21,-57.96");  // the first ball percept of pair_alpha.txt
  auto js = ReadFile(dir + "/summary.json");
  ASSERT_TRUE(js.ok());
  const auto j = nlohmann::json::parse(*js);
  EXPECT_EQ(j["messages"], 497);
  EXPECT_EQ(j["see_messages"], 166);
  EXPECT_EQ(j["ball_percepts"], 100);
  EXPECT_EQ(j["hear_messages"], 23);
  EXPECT_EQ(j["parse_errors"], 0);
  EXPECT_TRUE(j.contains("version"));
  EXPECT_EQ(j["revision"], SourceRevision());
  EXPECT_EQ(j["source_modified"], SourceModified());
  for (const char* k : {"mae_x_m", "mae_y_m", "rmse_m", "inview_mae_x_m", "inview_mae_y_m"})
    EXPECT_TRUE(j["trackers"]["ekf"][k].is_number()) << k;
  EXPECT_TRUE(std::filesystem::exists(dir + "/truth.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/tracking.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ka::exp
