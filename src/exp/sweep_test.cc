#include "exp/sweep.h"

#include <algorithm>
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io.h"

namespace ka::exp {
namespace {

namespace fs = std::filesystem;

// A tiny plan: 2 x 2 configurations (a second key only to test the product), 2 seeds.
constexpr const char* kPlan = R"(
command = "track"
seeds = [3, 1]
[options]
runs = 1
[set]
"robot.push_fall_rate_per_s" = 1
[grid]
"ekf.measurement_noise" = [0.0005, 0.005]
ekf.process_noise_pos = [0.01, 0.02]
)";

SweepPlan Plan(const char* text = kPlan) {
  auto p = ParseSweepPlan(text, "plan.toml");
  EXPECT_TRUE(p.ok()) << p.status().message();
  return std::move(p).value();
}

std::string Fresh(const std::string& name) {
  const std::string d = (fs::path(::testing::TempDir()) / ("sweep_test_" + name)).string();
  fs::remove_all(d);
  return d;
}

std::string Read(const std::string& path) {
  auto t = ReadFile(path);
  return t.ok() ? *t : "(missing " + path + ")";
}

std::string Error(const std::string& text) {
  auto p = ParseSweepPlan(text, "plan.toml");
  return p.ok() ? "(accepted)" : p.status().message();
}

TEST(SweepPlanTest, GridIsTheProductFirstKeySlowest) {
  const SweepPlan p = Plan();
  EXPECT_EQ(p.command, "track");
  ASSERT_EQ(p.configurations.size(), 4u);
  EXPECT_THAT(p.swept, ::testing::ElementsAre("ekf.measurement_noise", "ekf.process_noise_pos"));
  EXPECT_EQ(p.configurations[0].id, "c00");
  EXPECT_EQ(p.configurations[1].values[1].second, "0.02");
  EXPECT_EQ(p.configurations[2].values[0].second, "0.005");
  EXPECT_THAT(ConfigurationOverrides(p, 3),
              ::testing::ElementsAre("robot.push_fall_rate_per_s=1", "ekf.measurement_noise=0.005",
                                     "ekf.process_noise_pos=0.02"));
  const auto cells = SweepCells(p);
  ASSERT_EQ(cells.size(), 8u);
  EXPECT_EQ(cells[0].id, "c00-s3");
  EXPECT_EQ(cells[1].id, "c00-s1");
  EXPECT_EQ(cells[7].id, "c03-s1");
  EXPECT_EQ(p.plot, std::vector<std::string>{"table1.x.improvement_pct"});
  EXPECT_EQ(p.track.runs, 1);
  EXPECT_EQ(p.track.seeds, 1);
}

TEST(SweepPlanTest, ListOfConfigurationsAndOtherCommands) {
  const SweepPlan p = Plan(R"(
command = "baselines"
seeds = [1]
plot = ["table2.random.improvement_pct", "table2.random.ekf.mean_s"]
[options]
episodes = 3
behaviors = ["random"]
[[configs]]
"robot.kick_max_distance_m" = 4
[[configs]]
"robot.kick_max_distance_m" = 6
"robot.kick_duration_s" = 2.5
)");
  EXPECT_FALSE(p.grid);
  EXPECT_THAT(p.swept, ::testing::ElementsAre("robot.kick_duration_s", "robot.kick_max_distance_m"));
  EXPECT_EQ(p.baselines.episodes, 3);
  EXPECT_THAT(p.headlines, ::testing::ElementsAre("table2.random.improvement_pct", "table2.random.naive.mean_s",
                                                  "table2.random.ekf.mean_s"));
  const SweepPlan l = Plan("command = \"learn\"\nseeds = [1]\n[options]\nhours = 0.05\ntracker = \"ekf\"\n"
                           "[grid]\n\"sarsa.alpha\" = [0.1, 0.2]\n");
  EXPECT_THAT(l.headlines, ::testing::ElementsAre("curves.ekf.final_mean_s", "curves.ekf.start_mean_s"));
  EXPECT_DOUBLE_EQ(l.learn.hours, 0.05);
}

TEST(SweepPlanTest, BadPlansAreRefusedWithTheReason) {
  const std::string tail = "seeds = [1]\n[grid]\n\"ekf.measurement_noise\" = [0.001]\n";
  EXPECT_THAT(Error("command = \"track\"\nfrobnicate = 1\n" + tail), ::testing::HasSubstr("unknown key 'frobnicate'"));
  EXPECT_THAT(Error("command = \"params\"\n" + tail), ::testing::HasSubstr("cannot be swept"));
  EXPECT_THAT(Error("command = \"track\"\nseeds = [1]\n[grid]\n\"ekf.nonsense\" = [1]\n"),
              ::testing::HasSubstr("ekf.nonsense"));
  EXPECT_THAT(Error("command = \"track\"\nseeds = [1]\n[grid]\n\"ekf.measurement_noise\" = []\n"),
              ::testing::HasSubstr("empty list"));
  EXPECT_THAT(Error("command = \"track\"\nseeds = [1]\n[grid]\n"), ::testing::HasSubstr("grid is empty"));
  EXPECT_THAT(Error("command = \"track\"\nseeds = [1]\n"), ::testing::HasSubstr("nothing to sweep"));
  EXPECT_THAT(Error("command = \"track\"\nseeds = []\n[grid]\n\"ekf.measurement_noise\" = [1]\n"),
              ::testing::HasSubstr("seeds is empty"));
  EXPECT_THAT(Error("command = \"track\"\nseeds = [2, 2]\n[grid]\n\"ekf.measurement_noise\" = [1]\n"),
              ::testing::HasSubstr("twice"));
  EXPECT_THAT(Error("command = \"track\"\n" + tail + "[options]\nseed = 4\n"),
              ::testing::HasSubstr("options.seed is not an option"));
  EXPECT_THAT(Error("command = \"track\"\n" + tail + "[options]\nruns = 0\n"), ::testing::HasSubstr("options.runs"));
  EXPECT_THAT(Error("command = \"track\"\nseeds = [1]\n[grid]\n\"ekf.measurement_noise\" = [-1]\n"),
              ::testing::HasSubstr("configuration c00"));
  EXPECT_THAT(Error("command = \"track\"\nplot = \"table9\"\n" + tail), ::testing::HasSubstr("plot"));
  EXPECT_THAT(Error("command = \"baselines\"\nseeds = [1]\n[options]\nbehaviors = [\"dance\"]\n"
                    "[grid]\n\"ekf.measurement_noise\" = [0.001]\n"),
              ::testing::HasSubstr("dance"));
  EXPECT_THAT(Error("command = \"track\"\n" + tail + "[[configs]]\n\"ekf.p0\" = 1\n"), ::testing::HasSubstr("not both"));
}

TEST(SweepShardTest, SpecsAndPartition) {
  EXPECT_TRUE(ParseSweepShard("1/3").ok());
  EXPECT_TRUE(ParseSweepShard("3/3").ok());
  for (const char* bad : {"0/3", "4/3", "x/y", "3", "1/0", "-1/3", "1/3/4", ""})
    EXPECT_FALSE(ParseSweepShard(bad).ok()) << bad;
  // every cell in exactly one of N shares
  const auto cells = SweepCells(Plan());
  for (int n = 1; n <= 9; ++n)
    for (const auto& c : cells) {
      int holders = 0;
      for (int i = 1; i <= n; ++i) holders += SweepShard{i, n}.Holds(c) ? 1 : 0;
      EXPECT_EQ(holders, 1);
    }
}

// The same plan run whole, and as three shares in reverse order on two
// threads, merges to the same bytes; a deleted cell is the only one rerun.
TEST(SweepRunTest, ShardsAndResumptionMergeToTheSameBytes) {
  const SweepPlan p = Plan();
  const std::string whole = Fresh("whole"), shards = Fresh("shards");
  ASSERT_TRUE(PrepareSweepDir(p, whole).ok());
  auto all = RunSweepShare(p, whole, {});
  ASSERT_TRUE(all.ok()) << all.status().message();
  EXPECT_EQ(all->run, 8);
  ASSERT_TRUE(MergeSweep(p, whole).ok());

  ASSERT_TRUE(PrepareSweepDir(p, shards).ok());
  for (int i = 3; i >= 1; --i) {
    // before the last share, the merge is refused and writes nothing
    auto early = MergeSweep(p, shards);
    EXPECT_FALSE(early.ok());
    EXPECT_FALSE(fs::exists(fs::path(shards) / "sweep.csv"));
    SweepRunOptions o;
    o.shard = {i, 3};
    o.threads = 2;
    auto r = RunSweepShare(p, shards, o);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->run, r->share);
  }
  ASSERT_TRUE(MergeSweep(p, shards).ok());
  for (const char* f : {"sweep.csv", "summary.json", "plan.json"})
    EXPECT_EQ(Read(whole + "/" + f), Read(shards + "/" + f)) << f;

  // one cell lost: only it runs again, and the merge is unchanged
  const std::string before = Read(whole + "/summary.json");
  fs::remove_all(fs::path(whole) / "cells" / "c02-s1");
  EXPECT_EQ(MissingSweepCells(p, whole).size(), 1u);
  auto again = RunSweepShare(p, whole, {});
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->run, 1);
  EXPECT_EQ(again->reused, 7);
  ASSERT_TRUE(MergeSweep(p, whole).ok());
  EXPECT_EQ(Read(whole + "/summary.json"), before);
}

TEST(SweepRunTest, StoppedRunContinuesWithTheMissingCells) {
  const SweepPlan p = Plan();
  const std::string d = Fresh("stopped");
  ASSERT_TRUE(PrepareSweepDir(p, d).ok());
  SweepRunOptions o;
  o.max_cells = 3;
  auto first = RunSweepShare(p, d, o);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->run, 3);
  EXPECT_EQ(first->left, 5);
  // a killed run's temporary directory is ignored and cleared by the merge
  ASSERT_TRUE(EnsureDirectory(d + "/cells/.tmp-c03-s1-host-1").ok());
  auto rest = RunSweepShare(p, d, {});
  ASSERT_TRUE(rest.ok());
  EXPECT_EQ(rest->run, 5);
  EXPECT_EQ(rest->reused, 3);
  auto merged = MergeSweep(p, d);
  ASSERT_TRUE(merged.ok()) << merged.status().message();
  EXPECT_FALSE(fs::exists(d + "/cells/.tmp-c03-s1-host-1"));
  EXPECT_EQ((*merged)["cells"], 8);
  EXPECT_EQ((*merged)["configurations"][0]["headlines"]["table1.x.improvement_pct"]["n"], 2);
  // a cell's row holds its own summary's numbers
  const std::string csv = Read(d + "/sweep.csv");
  EXPECT_THAT(csv, ::testing::StartsWith("configuration,ekf.measurement_noise,ekf.process_noise_pos,seed,"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
}

TEST(SweepRunTest, ADifferentPlanInTheSameDirectoryIsRefused) {
  const std::string d = Fresh("other");
  ASSERT_TRUE(PrepareSweepDir(Plan(), d).ok());
  EXPECT_TRUE(PrepareSweepDir(Plan(), d).ok());
  const SweepPlan other = Plan("command = \"track\"\nseeds = [1]\n[grid]\n\"ekf.measurement_noise\" = [0.001]\n");
  const Status s = PrepareSweepDir(other, d);
  EXPECT_FALSE(s.ok());
  EXPECT_THAT(s.message(), ::testing::HasSubstr("different plan"));
}

}  // namespace
}  // namespace ka::exp
