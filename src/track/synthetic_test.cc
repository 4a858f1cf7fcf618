#include "track/synthetic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ka::track {
namespace {

TEST(Synthetic, NoiselessMeasurementsAreTheTruthEveryThirdCycle) {
  SyntheticParams p;
  p.cycles = 30;
  p.noise = false;
  Rng rng(1);
  const auto s = MakeSynthetic(p, rng);
  ASSERT_EQ(s.size(), 30u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].seen, i % 3 == 0);
    if (s[i].seen) {
      EXPECT_EQ(s[i].z.pos_m, s[i].truth_pos_m);
    }
  }
}

TEST(Synthetic, BallRollsOutAtTheDecayRate) {
  SyntheticParams p;
  p.cycles = 2000;
  p.robot_speed_mps = 0;
  p.robot_turn_radps = 0;
  p.ball_start_m = {0, 0};
  p.ball_vel_mps = {2, 0};
  Rng rng(1);
  const auto s = MakeSynthetic(p, rng);
  // an exponential decay rolls v0 / k in total
  EXPECT_NEAR(s.back().truth_pos_m.x, 2 / p.decay_per_s, 1e-6);
  EXPECT_NEAR(s[49].truth_vel_mps.x, 2 * std::exp(-p.decay_per_s * 1.0), 1e-12);
}

TEST(Synthetic, NoiseHasTheRequestedSize) {
  SyntheticParams p;
  p.cycles = 30000;
  p.robot_speed_mps = 0;
  p.robot_turn_radps = 0;
  p.ball_start_m = {4, 0};  // straight ahead: x is range, y is cross-range
  Rng rng(2);
  double sx = 0, sy = 0;
  int n = 0;
  for (const SyntheticStep& st : MakeSynthetic(p, rng)) {
    if (!st.seen) continue;
    sx += std::pow(st.z.pos_m.x - 4, 2);
    sy += std::pow(st.z.pos_m.y, 2);
    ++n;
  }
  EXPECT_NEAR(std::sqrt(sx / n), std::max(4 * p.range_sigma_frac, p.range_sigma_min_m), 2e-4);
  EXPECT_NEAR(std::sqrt(sy / n), 4 * p.angle_sigma_rad, 2e-4);
}

}  // namespace
}  // namespace ka::track
