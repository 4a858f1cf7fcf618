#include "exp/baselines.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "core/io.h"
#include "exp/golden_for_test.h"

namespace ka::exp {
namespace {

BaselinesOptions Small(int threads) {
  BaselinesOptions o;
  o.episodes = 3;
  o.seed = 4;
  o.threads = threads;
  return o;
}

// Table II's golden run: every episode of every cell, bit for bit.
TEST(Baselines, GoldenSmallRun) {
  const Config c;
  BaselinesOptions o = Small(2);
  o.episodes = 4;
  auto r = RunBaselines(c, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  nlohmann::json got;
  for (const auto& cell : r->cells) {
    nlohmann::json& j = got[cell.behavior + "/" + cell.tracker];
    j["mean_s"] = cell.duration.mean;
    for (const auto& e : cell.episodes) j["episodes"].push_back({e.duration_s, static_cast<int>(e.reason), e.decisions, e.kicks, e.falls});
  }
  testing::ExpectGolden("baselines_small.json", got);
}

TEST(Baselines, ThreadCountDoesNotChangeTheResults) {
  const Config c;
  auto one = RunBaselines(c, Small(1));
  auto two = RunBaselines(c, Small(2));
  ASSERT_TRUE(one.ok() && two.ok());
  ASSERT_EQ(one->cells.size(), 6u);
  for (std::size_t i = 0; i < one->cells.size(); ++i) {
    ASSERT_EQ(one->cells[i].episodes.size(), 3u);
    for (std::size_t e = 0; e < 3; ++e) {
      EXPECT_EQ(one->cells[i].episodes[e].duration_s, two->cells[i].episodes[e].duration_s);
      EXPECT_EQ(one->cells[i].episodes[e].reason, two->cells[i].episodes[e].reason);
    }
  }
  EXPECT_EQ(one->sim_seconds, two->sim_seconds);
}

TEST(Baselines, SummaryHoldsTheContractKeys) {
  const Config c;
  auto r = RunBaselines(c, Small(2));
  ASSERT_TRUE(r.ok());
  const auto j = BaselinesSummaryJson(*r, {"keepaway.keepers=3"});
  EXPECT_EQ(j["episodes"], 3);
  EXPECT_EQ(j["seed"], 4u);
  EXPECT_GT(j["sim_seconds"].get<double>(), 0.0);
  for (const char* b : {"random", "always-hold", "hand-coded"}) {
    for (const char* t : {"naive", "ekf"}) {
      EXPECT_EQ(j["table2"][b][t]["n"], 3);
      EXPECT_GE(j["table2"][b][t]["ci95_s"].get<double>(), 0.0);
      EXPECT_EQ(j["table2"][b][t]["mean_s"].get<double>(), r->Find(b, t)->duration.mean);
    }
    const double naive = r->Find(b, "naive")->duration.mean, ekf = r->Find(b, "ekf")->duration.mean;
    EXPECT_DOUBLE_EQ(j["table2"][b]["improvement_pct"].get<double>(), 100 * (ekf - naive) / naive);
    EXPECT_TRUE(j["table2"][b]["improvement_ci95_pct"].is_number());
  }
  // no kicks, no pass statistics: null, not 0
  EXPECT_EQ(j["table2"]["always-hold"]["naive"]["passes"]["kicks"], 0);
  EXPECT_TRUE(j["table2"]["always-hold"]["naive"]["passes"]["mean_skill_s"].is_null());
  EXPECT_TRUE(j["table2"]["always-hold"]["naive"]["passes"]["success_rate"].is_null());
  EXPECT_NE(FormatBaselinesTable(*r).find("always-hold"), std::string::npos);
}

TEST(Baselines, WritesLogsHistogramAndSummary) {
  const Config c;
  BaselinesOptions o = Small(2);
  o.behaviors = {"always-hold"};
  auto r = RunBaselines(c, o);
  ASSERT_TRUE(r.ok());
  const auto dir = std::filesystem::temp_directory_path() / ("ka_baselines_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(WriteBaselinesOutputs(*r, {}, dir.string()).ok());
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "durations_histogram.csv"));
  auto log = ReadFile((dir / "episodes_always-hold_ekf.csv").string());
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(log->rfind("episode,start_s,end_s,duration_s,ended", 0), 0u);
  EXPECT_EQ(std::count(log->begin(), log->end(), '\n'), 4);  // header and three episodes
  std::filesystem::remove_all(dir);
}

TEST(Baselines, BadInputIsOneClearError) {
  Config c;
  BaselinesOptions o = Small(1);
  o.episodes = 0;
  auto r = RunBaselines(c, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("--episodes"), std::string::npos);
  o = Small(1);
  c.keepaway.keepers = 12;
  EXPECT_FALSE(RunBaselines(c, o).ok());
  c = Config{};
  c.keepaway.region_width_m = 0.2;
  r = RunBaselines(c, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("too small"), std::string::npos);
  c = Config{};
  o.behaviors = {"always-pass"};
  EXPECT_FALSE(RunBaselines(c, o).ok());
}

// Trackers beyond the paper's two run on the same episodes and are compared with naive.
TEST(Baselines, OtherTrackersAreComparedWithNaive) {
  const Config c;
  BaselinesOptions o = Small(2);
  o.behaviors = {"always-hold"};
  o.trackers = {"naive", "ekf", "rolling-kf"};
  auto r = RunBaselines(c, o);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->cells.size(), 3u);
  const CellResult* naive = r->Find("always-hold", "naive");
  const CellResult* rk = r->Find("always-hold", "rolling-kf");
  ASSERT_TRUE(naive && rk);
  const nlohmann::json j = BaselinesSummaryJson(*r, {});
  EXPECT_DOUBLE_EQ(j["table2"]["always-hold"]["rolling-kf"]["improvement_over_naive_pct"].get<double>(),
                   ImprovementPct(naive->duration.mean, rk->duration.mean));
  const std::string table = FormatBaselinesTable(*r);
  EXPECT_NE(table.find("other trackers"), std::string::npos);
  EXPECT_NE(table.find("rolling-kf"), std::string::npos);
  // the paper's two alone print no such section
  o.trackers = {"naive", "ekf"};
  auto plain = RunBaselines(c, o);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(FormatBaselinesTable(*plain).find("other trackers"), std::string::npos);
}

TEST(Baselines, ImprovementIsRelativeToNaive) {
  EXPECT_DOUBLE_EQ(ImprovementPct(9.26, 11.66), 100 * (11.66 - 9.26) / 9.26);
  EXPECT_EQ(ImprovementPct(0, 3), 0.0);
  EXPECT_EQ(PaperTable2Rows().size(), 3u);
}

}  // namespace
}  // namespace ka::exp
