#include "rl/tile_coder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "core/rng.h"
#include "rl/test_smdps.h"

namespace ka::rl {
namespace {

TileCoder MakeCoder(int table_size = 0, int actions = 3) {
  return TileCoder(TileCoderConfig{.vars = testing::KeepawaySizedVars(), .num_actions = actions, .table_size = table_size});
}

// Tiles two single-variable inputs share, tiling by tiling.
int SharedTiles(const TileCoder& c, double x1, double x2) {
  std::vector<int> f1(static_cast<std::size_t>(c.num_tilings())), f2(f1.size());
  const double s1[1] = {x1}, s2[1] = {x2};
  c.ActiveFeatures(s1, 0, f1);
  c.ActiveFeatures(s2, 0, f2);
  int shared = 0;
  for (std::size_t t = 0; t < f1.size(); ++t) shared += f1[t] == f2[t];
  return shared;
}

TEST(TileCoder, RefusesBadConfigurations) {
  EXPECT_FALSE(TileCoder::Create({}).ok());
  EXPECT_FALSE(TileCoder::Create({.vars = {{.width = 0.0, .lo = 0, .hi = 1}}}).ok());
  EXPECT_FALSE(TileCoder::Create({.vars = {{.width = 1.0, .lo = 2, .hi = 1}}}).ok());
  // dense coding needs a finite range, hashing does not
  EXPECT_FALSE(TileCoder::Create({.vars = {{.width = 1.0, .lo = 0}}}).ok());
  EXPECT_TRUE(TileCoder::Create({.vars = {{.width = 1.0, .lo = 0}}, .table_size = 1024}).ok());
  EXPECT_FALSE(TileCoder::Create({.vars = {{.width = 1.0, .lo = 0, .hi = 1}}, .num_tilings = 0}).ok());
  EXPECT_FALSE(TileCoder::Create({.vars = {{.width = 1.0, .lo = 0, .hi = 1}}, .num_actions = 0}).ok());
  EXPECT_FALSE(TileCoder::Create({.vars = {{.width = 1e-9, .lo = 0, .hi = 1e9}}}).ok());
  EXPECT_FALSE(TileCoder::Create({.vars = std::vector<TileVariable>(3000, {.width = 1, .lo = 0, .hi = 1})}).ok());
  // every refusal is one line
  const Status s = TileCoderConfig{.vars = {{.width = -1.0, .lo = 0, .hi = 1}}}.Validate();
  EXPECT_NE(s.message().find("variable 0"), std::string::npos);
  EXPECT_EQ(s.message().find('\n'), std::string::npos);
}

TEST(TileCoder, ExactlyOneTilePerTilingOfEveryVariable) {
  const TileCoder c = MakeCoder();
  ASSERT_EQ(c.active_per_action(), 15 * 32);
  Rng rng(1);
  std::vector<double> s(15);
  std::vector<int> f(static_cast<std::size_t>(c.active_per_action()));
  for (int trial = 0; trial < 500; ++trial) {
    testing::RandomState(rng, s);
    const int a = static_cast<int>(rng.UniformInt(3));
    c.ActiveFeatures(s, a, f);
    for (int v = 0; v < 15; ++v) {
      // the variable's 32 features lie in its block, each in its tiling's
      // residue class, and form one run of adjacent indices
      const FeatureBlock b = c.Block(a, v);
      const auto first = f.begin() + v * 32;
      for (int t = 0; t < 32; ++t) {
        const int idx = first[t];
        ASSERT_GE(idx, b.begin);
        ASSERT_LT(idx, b.end);
        ASSERT_EQ((idx - b.begin) % 32, 31 - t);
      }
      EXPECT_EQ(*std::max_element(first, first + 32) - *std::min_element(first, first + 32), 31);
    }
    EXPECT_EQ(std::set<int>(f.begin(), f.end()).size(), f.size());
  }
}

TEST(TileCoder, BlocksPartitionTheDenseWeights) {
  const TileCoder c = MakeCoder();
  std::vector<FeatureBlock> blocks;
  for (int a = 0; a < 3; ++a)
    for (int v = 0; v < 15; ++v) blocks.push_back(c.Block(a, v));
  std::sort(blocks.begin(), blocks.end(), [](auto x, auto y) { return x.begin < y.begin; });
  EXPECT_EQ(blocks.front().begin, 0);
  for (std::size_t i = 1; i < blocks.size(); ++i) EXPECT_EQ(blocks[i].begin, blocks[i - 1].end);
  EXPECT_EQ(blocks.back().end, c.num_features());
}

TEST(TileCoder, NeighboursShareTilesAsTheOffsetsImply) {
  // width 2 m: one tiling offset is 2 / 32 m
  const TileCoder c({.vars = {{.width = 2.0, .lo = 0.0, .hi = 20.0}}});
  const double step = 2.0 / 32;
  Rng rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const double x = rng.Uniform(0.0, 17.0);
    // closer than one offset: at least 31 of 32
    EXPECT_GE(SharedTiles(c, x, x + rng.Uniform(0.0, 0.999 * step)), 31);
    // a tile width or more apart: none
    EXPECT_EQ(SharedTiles(c, x, x + 2.0 * rng.Uniform(1.0001, 1.4)), 0);
    // in between: 32 - (difference of the quantised coordinates)
    const double y = x + rng.Uniform(0.0, 2.0);
    const std::int64_t ds = c.Quantize(0, y) - c.Quantize(0, x);
    EXPECT_EQ(SharedTiles(c, x, y), 32 - static_cast<int>(std::min<std::int64_t>(ds, 32)));
  }
  // k offsets apart, away from rounding: exactly 32 - k shared
  for (int k = 0; k <= 32; ++k) EXPECT_EQ(SharedTiles(c, 3.5 * step, (3.5 + k) * step), 32 - k) << k;
}

TEST(TileCoder, RunsCoverExactlyTheActiveFeatures) {
  for (int table_size : {0, 1 << 16}) {
    const TileCoder c = MakeCoder(table_size);
    Rng rng(13);
    std::vector<double> s(15);
    std::vector<int> all(static_cast<std::size_t>(3 * c.active_per_action()));
    std::vector<int> runs(static_cast<std::size_t>(3 * c.runs_per_action()));
    for (int trial = 0; trial < 100; ++trial) {
      testing::RandomState(rng, s);
      c.AllActionFeatures(s, all);
      c.ActiveRuns(s, runs);
      std::multiset<int> from_runs, from_features(all.begin(), all.end());
      for (int r : runs)
        for (int k = 0; k < c.run_length(); ++k) from_runs.insert(r + k);
      ASSERT_EQ(from_runs, from_features) << table_size;
    }
  }
}

TEST(TileCoder, ActionsUseDisjointWeightsWhenDense) {
  const TileCoder c = MakeCoder();
  Rng rng(3);
  std::vector<double> s(15);
  std::vector<int> all(static_cast<std::size_t>(3 * c.active_per_action()));
  std::vector<int> one(static_cast<std::size_t>(c.active_per_action()));
  std::set<int> seen[3];
  for (int trial = 0; trial < 200; ++trial) {
    testing::RandomState(rng, s);
    c.AllActionFeatures(s, all);
    for (int a = 0; a < 3; ++a) {
      // the all-actions layout matches the per-action call
      c.ActiveFeatures(s, a, one);
      ASSERT_TRUE(std::equal(one.begin(), one.end(), all.begin() + a * c.active_per_action()));
      seen[a].insert(one.begin(), one.end());
    }
  }
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      for (int f : seen[a]) ASSERT_EQ(seen[b].count(f), 0u);
}

TEST(TileCoder, ClampsOntoTheRange) {
  const TileCoder c({.vars = {{.width = 1.0, .lo = -1.0, .hi = 3.0}}});
  EXPECT_EQ(SharedTiles(c, -50.0, -1.0), 32);
  EXPECT_EQ(SharedTiles(c, 3.0, 1e300), 32);
  EXPECT_EQ(SharedTiles(c, 2.999, 3.0), 32 - static_cast<int>(c.Quantize(0, 3.0) - c.Quantize(0, 2.999)));
}

TEST(TileCoder, HashedIndicesAreInRangeAndDeterministic) {
  const TileCoder c = MakeCoder(/*table_size=*/4096);
  const TileCoder d = MakeCoder(/*table_size=*/4096);
  Rng rng(11);
  std::vector<double> s(15);
  std::vector<int> f1(static_cast<std::size_t>(3 * c.active_per_action())), f2(f1.size());
  for (int trial = 0; trial < 200; ++trial) {
    testing::RandomState(rng, s);
    c.AllActionFeatures(s, f1);
    d.AllActionFeatures(s, f2);
    ASSERT_EQ(f1, f2);
    for (int f : f1) {
      ASSERT_GE(f, 0);
      ASSERT_LT(f, 4096);
    }
  }
}

TEST(TileCoder, HashSpreadsDistinctTilesUniformly) {
  // inputs one tile apart: 4096 x 32 distinct tiles into 4096 buckets
  const TileCoder c({.vars = {{.width = 1.0, .lo = 0.0}}, .table_size = 4096});
  std::vector<int> load(4096, 0);
  std::vector<int> f(32);
  for (int k = 0; k < 4096; ++k) {
    const double s[1] = {k + 0.5};
    c.ActiveFeatures(s, 0, f);
    for (int i : f) ++load[static_cast<std::size_t>(i)];
  }
  // chi-square against uniform: 4095 degrees of freedom, sd about 90
  const double e = 32.0;
  double chi2 = 0;
  for (int l : load) chi2 += (l - e) * (l - e) / e;
  EXPECT_LT(chi2, 4095 + 6 * 90.5);
  EXPECT_GT(chi2, 4095 - 6 * 90.5);
}

TEST(TileCoder, HashedNeighboursStillShareTiles) {
  const TileCoder c({.vars = {{.width = 2.0, .lo = 0.0}}, .table_size = 1 << 20});
  Rng rng(5);
  for (int trial = 0; trial < 500; ++trial) {
    const double x = rng.Uniform(0.0, 1000.0);
    const double y = x + rng.Uniform(0.0, 2.5);
    const std::int64_t ds = c.Quantize(0, y) - c.Quantize(0, x);
    // collisions can only add shared indices
    EXPECT_GE(SharedTiles(c, x, y), 32 - static_cast<int>(std::min<std::int64_t>(ds, 32)));
  }
}

TEST(TileCoder, HashedActionsRarelyCollide) {
  const TileCoder c = MakeCoder(/*table_size=*/1 << 20);
  Rng rng(9);
  std::vector<double> s(15);
  std::vector<int> f(static_cast<std::size_t>(3 * c.active_per_action()));
  int collisions = 0;
  for (int trial = 0; trial < 50; ++trial) {
    testing::RandomState(rng, s);
    c.AllActionFeatures(s, f);
    std::set<int> a0(f.begin(), f.begin() + c.active_per_action());
    for (int i = c.active_per_action(); i < 2 * c.active_per_action(); ++i) collisions += a0.count(f[static_cast<std::size_t>(i)]) > 0;
  }
  // 480 x 480 pairs in 2^20 buckets: about 0.2 expected per state
  EXPECT_LT(collisions, 50);
}

}  // namespace
}  // namespace ka::rl
