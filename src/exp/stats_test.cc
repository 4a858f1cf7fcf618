#include "exp/stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"

namespace ka::exp {
namespace {

TEST(Stats, SpreadOfSeeds) {
  const std::vector<double> v = {3, 1, 2};
  const Spread s = SpreadOf(v);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 3);
  EXPECT_DOUBLE_EQ(s.mean_ci.mean, 2);
  EXPECT_DOUBLE_EQ(s.mean_ci.sd, 1);
  EXPECT_NEAR(s.mean_ci.ci95, 4.303 / std::sqrt(3.0), 1e-12);
}

TEST(Stats, APairedChangeIsExactWhenEveryPairChangesAlike) {
  const std::vector<double> a = {10, 20, 30, 40}, b = {11, 22, 33, 44};
  const PairedChange c = PairedRelativeChange(a, b);
  EXPECT_NEAR(c.pct, 10.0, 1e-12);
  EXPECT_NEAR(c.ci95_pct, 0.0, 1e-12);
  EXPECT_EQ(c.n, 4);
}

// Episodes that vary a lot but change alike under both trackers: pairing
// gives a narrow interval, far narrower than the cells' own CIs suggest.
TEST(Stats, PairingRemovesTheEpisodesSharedVariation) {
  Rng rng(3);
  std::vector<double> a, b;
  for (int i = 0; i < 400; ++i) {
    const double base = rng.Uniform(2, 60);
    a.push_back(base);
    b.push_back(1.05 * base + rng.Normal(0, 0.5));
  }
  const PairedChange c = PairedRelativeChange(a, b);
  EXPECT_NEAR(c.pct, 5.0, 0.5);
  const MeanCi ma = Summarize(a);
  EXPECT_LT(c.ci95_pct, 0.2 * 100 * ma.ci95 / ma.mean);
  EXPECT_GT(c.ci95_pct, 0);
  // nothing to pair
  EXPECT_EQ(PairedRelativeChange({}, {}).n, 0);
}

}  // namespace
}  // namespace ka::exp
