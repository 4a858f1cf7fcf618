#include "rl/traces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/rng.h"

namespace ka::rl {
namespace {

// The list holds exactly the nonzero traces.
void ExpectConsistent(const SparseTraces& t) {
  std::vector<int> listed(t.indices().begin(), t.indices().end());
  std::sort(listed.begin(), listed.end());
  std::vector<int> nonzero;
  for (int f = 0; f < t.num_features(); ++f)
    if (t.Get(f) != 0.0) nonzero.push_back(f);
  EXPECT_EQ(listed, nonzero);
}

TEST(SparseTraces, ListMatchesTheNonzeroTracesUnderRandomOperations) {
  SparseTraces t(200, 1000, 0.01);
  Rng rng(4);
  for (int i = 0; i < 5000; ++i) {
    const int f = static_cast<int>(rng.UniformInt(200));
    switch (rng.UniformInt(5)) {
      case 0: t.Set(f, 1.0); break;
      case 1: t.Add(f, 0.5); break;
      case 2: t.Remove(f); break;
      case 3: t.Scale(rng.Uniform(0.3, 1.0)); break;
      default: if (rng.Bernoulli(0.05)) t.Clear(); break;
    }
  }
  ExpectConsistent(t);
}

TEST(SparseTraces, ScaleDropsTracesBelowTheMinimum) {
  SparseTraces t(10, 100, 0.1);
  t.Set(1, 1.0);
  t.Set(2, 0.15);
  t.Scale(0.5);
  EXPECT_DOUBLE_EQ(t.Get(1), 0.5);
  EXPECT_EQ(t.Get(2), 0.0);
  EXPECT_EQ(t.size(), 1);
  t.Scale(0.0);
  EXPECT_EQ(t.size(), 0);
  EXPECT_EQ(t.Get(1), 0.0);
}

TEST(SparseTraces, FullListRaisesTheMinimumAndKeepsTheNewTrace) {
  SparseTraces t(100, 10, 0.01);
  for (int f = 0; f < 10; ++f) t.Set(f, 0.02 + 0.01 * f);
  t.Set(50, 1.0);
  EXPECT_LE(t.size(), 10);
  EXPECT_GT(t.min_trace(), 0.01);
  EXPECT_EQ(t.Get(50), 1.0);
  // the smallest went first
  EXPECT_EQ(t.Get(0), 0.0);
  EXPECT_GT(t.Get(9), 0.0);
  ExpectConsistent(t);
}

TEST(SparseTraces, RestoreRebuildsInOrderAndRefusesBadLists) {
  SparseTraces t(10, 5, 0.01);
  const int idx[3] = {7, 2, 5};
  const double val[3] = {0.5, 1.0, -0.25};
  ASSERT_TRUE(t.Restore(idx, val, 0.02));
  EXPECT_EQ(std::vector<int>(t.indices().begin(), t.indices().end()), std::vector<int>({7, 2, 5}));
  EXPECT_EQ(t.Get(5), -0.25);
  EXPECT_EQ(t.min_trace(), 0.02);
  const int dup[2] = {1, 1};
  const double two[2] = {1, 1};
  EXPECT_FALSE(t.Restore(dup, two, 0.01));
  const int out[1] = {10};
  const double one[1] = {1};
  EXPECT_FALSE(t.Restore(out, one, 0.01));
  const double zero[1] = {0};
  const int ok[1] = {3};
  EXPECT_FALSE(t.Restore(ok, zero, 0.01));
  EXPECT_EQ(t.size(), 0);
}

}  // namespace
}  // namespace ka::rl
