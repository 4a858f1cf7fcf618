#include "exp/learn.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/io.h"
#include "exp/golden_for_test.h"
#include "keepaway/state.h"
#include "rl/serialize.h"

namespace ka::exp {
namespace {

// A short run: a few simulated minutes, two trackers, two seeds.
LearnOptions Small() {
  LearnOptions o;
  o.hours = 0.05;
  o.seeds = 2;
  o.seed = 7;
  o.baseline_episodes = 0;
  return o;
}

Config SmallConfig() {
  Config c;
  c.learn.eval_episodes = 0;
  c.learn.window_episodes = 5;
  c.learn.curve_points = 10;
  return c;
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("ka_learn_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

// Every bit of every run: weights and history.
void ExpectSameRuns(const LearnResult& a, const LearnResult& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    const auto& ra = *a.runs[i];
    const auto& rb = *b.runs[i];
    ASSERT_EQ(ra.episodes(), rb.episodes());
    for (std::size_t e = 0; e < ra.history().size(); ++e) {
      EXPECT_EQ(ra.history()[e].end_h, rb.history()[e].end_h);
      EXPECT_EQ(ra.history()[e].duration_s, rb.history()[e].duration_s);
      EXPECT_EQ(ra.history()[e].decisions, rb.history()[e].decisions);
    }
    const auto la = ra.learners(), lb = rb.learners();
    ASSERT_EQ(la.size(), lb.size());
    for (std::size_t k = 0; k < la.size(); ++k) {
      ASSERT_EQ(la[k]->weights().size(), lb[k]->weights().size());
      EXPECT_EQ(std::memcmp(la[k]->weights().data(), lb[k]->weights().data(), la[k]->weights().size() * sizeof(double)),
                0)
          << "run " << i << " keeper " << k;
      EXPECT_EQ(la[k]->decisions(), lb[k]->decisions());
    }
  }
}

TEST(LearnTileVariablesTest, OnePerStateVariableWithFiniteRanges) {
  keepaway::KeepawayParams p;
  const auto v = KeepawayTileVariables(p);
  ASSERT_EQ(static_cast<int>(v.size()), keepaway::NumStateVars(3, 1));
  for (const auto& t : v) {
    EXPECT_GT(t.width, 0);
    EXPECT_TRUE(std::isfinite(t.hi));
    EXPECT_GT(t.hi, t.lo + t.width);
  }
  // the angles are the last four of the 3 vs 1 layout, 10 degrees wide
  EXPECT_NEAR(v.back().width, 10.0 * M_PI / 180, 1e-12);
  // a region twice as large has twice the distance widths
  p.region_length_m = p.region_width_m = 12;
  EXPECT_NEAR(KeepawayTileVariables(p)[0].width, 2 * v[0].width, 1e-12);
}

TEST(LearnCurveTest, MovingAverageOverTheLastWindowEpisodes) {
  const std::vector<EpisodePoint> h = {{0.1, 2}, {0.2, 4}, {0.3, 6}, {0.4, 8}};
  const auto m = MovingAverage(h, {0.05, 0.1, 0.25, 0.4, 1.0}, 2);
  EXPECT_TRUE(std::isnan(m[0]));
  EXPECT_DOUBLE_EQ(m[1], 2);
  EXPECT_DOUBLE_EQ(m[2], 3);
  EXPECT_DOUBLE_EQ(m[3], 7);
  EXPECT_DOUBLE_EQ(m[4], 7);
}

TEST(LearnTest, RunsReachTheHoursAndSameSeedGivesSameBitsWhateverTheThreads) {
  const Config c = SmallConfig();
  LearnOptions o = Small();
  o.threads = 1;
  auto one = RunLearn(c, o);
  ASSERT_TRUE(one.ok()) << one.status().message();
  o.threads = 3;
  auto three = RunLearn(c, o);
  ASSERT_TRUE(three.ok()) << three.status().message();
  ExpectSameRuns(*one, *three);
  for (const auto& r : one->runs) {
    EXPECT_TRUE(r->done());
    EXPECT_GE(r->sim_seconds(), o.hours * 3600);
    // the learners learned: some weight moved from its start
    bool moved = false;
    for (double w : r->learners()[0]->weights()) moved = moved || w != 0.0;
    EXPECT_TRUE(moved);
  }
  ASSERT_EQ(one->curves.size(), 2u);
  EXPECT_GT(one->curves[0].final_level.mean, 0);
  // a different seed plays other episodes
  o.seed = 8;
  auto other = RunLearn(c, o);
  ASSERT_TRUE(other.ok());
  EXPECT_NE(other->runs[0]->history()[0].duration_s, one->runs[0]->history()[0].duration_s);
}

// Figure 5's golden run: a few simulated minutes of learning, every
// episode's length and the final levels, bit for bit.
TEST(LearnTest, GoldenSmallRun) {
  auto r = RunLearn(SmallConfig(), Small());
  ASSERT_TRUE(r.ok()) << r.status().message();
  nlohmann::json got;
  for (const auto& c : r->curves) {
    got[c.tracker]["final_mean_s"] = c.final_level.mean;
    got[c.tracker]["final_per_seed_s"] = c.final_per_seed;
  }
  for (const auto& run : r->runs) {
    nlohmann::json& d = got["episodes"][run->tracker() + "/" + std::to_string(run->seed_index())];
    for (const EpisodePoint& e : run->history()) d.push_back(e.duration_s);
  }
  testing::ExpectGolden("learn_small.json", got);
}

TEST(LearnTest, ResumedFromACheckpointEqualsARunStraightThrough) {
  const Config c = SmallConfig();
  LearnOptions o = Small();
  auto straight = RunLearn(c, o);
  ASSERT_TRUE(straight.ok()) << straight.status().message();

  // stopped after 3 episodes per run, with a checkpoint
  const std::string path = TempPath("resume.ckpt");
  LearnOptions first = o;
  first.checkpoint_path = path;
  first.stop_after_episodes = 3;
  auto part = RunLearn(c, first);
  ASSERT_TRUE(part.ok()) << part.status().message();
  EXPECT_FALSE(part->complete);
  for (const auto& r : part->runs) EXPECT_EQ(r->episodes(), 3);

  // a fresh process state: everything comes from the file
  LearnOptions second = o;
  second.resume_path = path;
  auto resumed = RunLearn(c, second);
  ASSERT_TRUE(resumed.ok()) << resumed.status().message();
  EXPECT_TRUE(resumed->complete);
  ExpectSameRuns(*straight, *resumed);
  EXPECT_EQ(straight->curves[1].final_level.mean, resumed->curves[1].final_level.mean);
  std::filesystem::remove(path);
}

TEST(LearnTest, OneRunEncodedAndRestoredContinuesBitForBit) {
  const Config c = SmallConfig();
  const LearnOptions o = Small();
  auto a = LearnRun::Create(c, o, "ekf", 1);
  auto b = LearnRun::Create(c, o, "ekf", 1);
  ASSERT_TRUE(a.ok() && b.ok());
  for (int i = 0; i < 2; ++i) ASSERT_TRUE((*a)->PlayEpisode().ok());
  ASSERT_TRUE((*b)->Restore((*a)->Encode(), "blob").ok());
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE((*a)->PlayEpisode().ok());
    ASSERT_TRUE((*b)->PlayEpisode().ok());
  }
  EXPECT_TRUE((*a)->Encode() == (*b)->Encode());
  // a run of another seed index refuses nothing structurally but plays other episodes
  auto other = LearnRun::Create(c, o, "ekf", 0);
  ASSERT_TRUE((*other)->PlayEpisode().ok());
  EXPECT_NE((*other)->history()[0].duration_s, (*a)->history()[0].duration_s);
}

TEST(LearnTest, BadCheckpointsAreRefusedWithOneLine) {
  const Config c = SmallConfig();
  LearnOptions o = Small();
  o.seeds = 1;
  o.trackers = {"ekf"};
  const std::string path = TempPath("bad.ckpt");
  o.checkpoint_path = path;
  o.stop_after_episodes = 2;
  ASSERT_TRUE(RunLearn(c, o).ok());
  auto good = ReadFile(path);
  ASSERT_TRUE(good.ok());

  LearnOptions r = o;
  r.checkpoint_path.clear();
  r.stop_after_episodes = 1;
  r.resume_path = path;
  ASSERT_TRUE(RunLearn(c, r).ok());
  auto refused = [&](const std::string& bytes) {
    EXPECT_TRUE(WriteFileAtomic(path, bytes).ok());
    auto res = RunLearn(c, r);
    EXPECT_FALSE(res.ok());
    if (res.ok()) return std::string();
    EXPECT_EQ(res.status().message().find('\n'), std::string::npos);
    EXPECT_NE(res.status().message().find(path), std::string::npos);
    return res.status().message();
  };
  // truncated, a flipped byte deep in the weights, empty
  refused(good->substr(0, good->size() / 2));
  std::string flipped = *good;
  flipped[flipped.size() / 2] ^= 0x10;
  refused(flipped);
  refused("");
  // a checkpoint of other options
  EXPECT_TRUE(WriteFileAtomic(path, *good).ok());
  r.seed = 99;
  const std::string msg = refused(*good);
  EXPECT_NE(msg.find("--seed"), std::string::npos) << msg;
  // a missing file
  r.resume_path = path + ".missing";
  EXPECT_FALSE(RunLearn(c, r).ok());
  std::filesystem::remove(path);
}

TEST(LearnTest, EvaluationWithLearningOffChangesNoWeight) {
  const Config c = SmallConfig();
  const LearnOptions o = Small();
  auto run = LearnRun::Create(c, o, "naive", 0);
  ASSERT_TRUE(run.ok());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE((*run)->PlayEpisode().ok());
  auto ls = (*run)->learners();
  std::vector<std::vector<double>> before;
  for (auto* l : ls) before.emplace_back(l->weights().begin(), l->weights().end());
  auto m = EvaluateLearners(c, ls, "naive", "ekf", 4, 3);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->n, 4);
  EXPECT_GT(m->mean, 0);
  // flags restored, weights, traces and counters untouched
  EXPECT_TRUE(ls[0]->learning());
  EXPECT_EQ(ls[0]->epsilon(), c.learn.sarsa.epsilon);
  for (std::size_t k = 0; k < ls.size(); ++k)
    EXPECT_EQ(std::memcmp(before[k].data(), ls[k]->weights().data(), before[k].size() * sizeof(double)), 0);
  EXPECT_EQ(ls[0]->traces().size(), 0);
  // the same evaluation again gives the same number (greedy, same episodes)
  auto again = EvaluateLearners(c, ls, "naive", "ekf", 4, 3);
  EXPECT_EQ(again->mean, m->mean);
}

TEST(LearnTest, PoliciesSavedByTheOutputsLoadAndDecideAsTheLearners) {
  Config c = SmallConfig();
  LearnOptions o = Small();
  o.seeds = 1;
  o.trackers = {"ekf"};
  o.hours = 0.02;
  auto res = RunLearn(c, o);
  ASSERT_TRUE(res.ok());
  const std::string dir = TempPath("out");
  ASSERT_TRUE(WriteLearnOutputs(*res, {}, dir).ok());
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/curve.csv"));
  auto p = rl::LoadPolicy(dir + "/policies/" + PolicyFileName("ekf", 0, 1));
  ASSERT_TRUE(p.ok()) << p.status().message();
  const auto* l = res->runs[0]->learners()[1];
  ASSERT_EQ((*p)->weights().size(), l->weights().size());
  EXPECT_EQ(std::memcmp((*p)->weights().data(), l->weights().data(), l->weights().size() * sizeof(double)), 0);
  std::filesystem::remove_all(dir);
}

TEST(LearnTest, BadOptionsAreRefused) {
  const Config c = SmallConfig();
  LearnOptions o = Small();
  o.hours = 0;
  EXPECT_FALSE(RunLearn(c, o).ok());
  o = Small();
  o.trackers = {"no-such-tracker"};
  EXPECT_FALSE(RunLearn(c, o).ok());
  o = Small();
  o.learner = "q-learning";
  EXPECT_FALSE(RunLearn(c, o).ok());
  o = Small();
  o.trackers = {"ekf", "ekf"};
  EXPECT_FALSE(RunLearn(c, o).ok());
}

}  // namespace
}  // namespace ka::exp
