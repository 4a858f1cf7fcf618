#include "track/ekf.h"

#include <gtest/gtest.h>

#include "track/common.h"

namespace ka::track {
namespace {

TEST(PaperEkf, FirstMeasurementInitialisesWithP0) {
  PaperEkf t;
  t.Update(MakeBallMeasurement({1, 2}, 0.01, 0.01));
  EXPECT_EQ(t.x_axis().pos, 1);
  EXPECT_EQ(t.y_axis().pos, 2);
  EXPECT_EQ(t.x_axis().vel, 0);
  EXPECT_EQ(t.x_axis().p_pp, 1e-4);
  EXPECT_EQ(t.x_axis().p_pv, 1e-4);
  EXPECT_EQ(t.x_axis().p_vv, 1e-4);
}

TEST(PaperEkf, FirstPredictAndUpdateMatchHandComputation) {
  PaperEkf t;
  t.Update(MakeBallMeasurement({1, 2}, 0.01, 0.01));
  // step 0.01 m forward, no turn, dt 0.02 s
  t.Predict({0.01, 0, 0}, 0.02);
  // F P F^T + diag(0.01, 0.01) with P = 1e-4 [[1,1],[1,1]], F = [[1, 0.02],[0, 1]]
  const double pp = 1e-4 + 2 * 0.02 * 1e-4 + 0.02 * 0.02 * 1e-4 + 0.01;  // 0.01010404
  const double pv = 1e-4 + 0.02 * 1e-4;                                  // 0.000102
  const double vv = 1e-4 + 0.01;                                         // 0.0101
  EXPECT_NEAR(t.x_axis().pos, 0.99, 1e-15);
  EXPECT_NEAR(t.y_axis().pos, 2.0, 1e-15);
  EXPECT_NEAR(t.x_axis().p_pp, pp, 1e-15);
  EXPECT_NEAR(t.x_axis().p_pv, pv, 1e-15);
  EXPECT_NEAR(t.x_axis().p_vv, vv, 1e-15);

  // the ball really is at x = 1.0 in the new frame (it moved 1 cm)
  t.Update(MakeBallMeasurement({1.0, 2.0}, 0.01, 0.01));
  const double s = pp + 0.001;
  const double k0 = pp / s, k1 = pv / s;
  EXPECT_NEAR(t.x_axis().pos, 0.99 + k0 * 0.01, 1e-14);
  EXPECT_NEAR(t.x_axis().vel, k1 * 0.01, 1e-14);
  EXPECT_NEAR(t.x_axis().p_pp, (1 - k0) * pp, 1e-14);
  EXPECT_NEAR(t.x_axis().p_pv, (1 - k0) * pv, 1e-14);
  EXPECT_NEAR(t.x_axis().p_vv, vv - k1 * pv, 1e-14);
  // y saw no innovation
  EXPECT_NEAR(t.y_axis().pos, 2.0, 1e-15);
  EXPECT_NEAR(t.y_axis().vel, 0.0, 1e-15);
  EXPECT_EQ(t.stats().updates, 2);
}

TEST(PaperEkf, OdometryTranslatesAndRotatesPositionAndVelocity) {
  PaperEkf t;
  t.Update(MakeBallMeasurement({2, 0}, 0.01, 0.01));
  t.Predict({0, 0, 0}, 0.02);
  t.Update(MakeBallMeasurement({2.02, 0}, 0.01, 0.01));  // gives a +x velocity
  const double vx = t.x_axis().vel, px = t.x_axis().pos;
  ASSERT_GT(vx, 0);
  // a quarter turn left after stepping 0.5 m forward: p' = R(-pi/2)(p + v dt - d)
  t.Predict({0.5, 0, kPi / 2}, 0.02);
  EXPECT_NEAR(t.x_axis().pos, 0, 1e-12);
  EXPECT_NEAR(t.y_axis().pos, -(px + vx * 0.02 - 0.5), 1e-12);
  EXPECT_NEAR(t.x_axis().vel, 0, 1e-12);
  EXPECT_NEAR(t.y_axis().vel, -vx, 1e-12);
}

TEST(PaperEkf, AxesStayIsotropicSoDroppingCrossTermsIsExact) {
  // both axes start at P0 and get the same noises, so the joint covariance
  // is isotropic and the rotation cannot create x-y cross terms
  PaperEkf t;
  t.Update(MakeBallMeasurement({2, 0.5}, 0.01, 0.01));
  for (int i = 0; i < 300; ++i) {
    t.Predict({0.01, 0.003, 0.05 * std::sin(0.1 * i)}, 0.02);
    if (i % 3 == 0) t.Update(MakeBallMeasurement({2 + 0.1 * std::cos(0.05 * i), 0.5}, 0.01, 0.01));
    ASSERT_NEAR(t.x_axis().p_pp, t.y_axis().p_pp, 1e-15);
    ASSERT_NEAR(t.x_axis().p_pv, t.y_axis().p_pv, 1e-15);
    ASSERT_NEAR(t.x_axis().p_vv, t.y_axis().p_vv, 1e-15);
  }
  // a pure rotation keeps the total variance
  EkfParams quiet;
  quiet.process_noise_pos = quiet.process_noise_vel = 0;
  PaperEkf q(quiet);
  q.Update(MakeBallMeasurement({2, 0.5}, 0.01, 0.01));
  q.Predict({0, 0, 0.7}, 0.0);
  EXPECT_NEAR(q.x_axis().p_pp + q.y_axis().p_pp, 2e-4, 1e-18);
}

TEST(PaperEkf, TeammateBallIsAnOrdinaryMeasurement) {
  PaperEkf a, b;
  BallMeasurement z = MakeBallMeasurement({1, 1}, 0.01, 0.01);
  a.Update(z);
  z.from_teammate = true;
  z.has_velocity = true;
  z.vel_mps = {1, 1};
  b.Update(z);
  EXPECT_EQ(a.Estimate().pos_m, b.Estimate().pos_m);
  EXPECT_EQ(a.Estimate().vel_mps, b.Estimate().vel_mps);
}

TEST(PaperEkf, LongUnseenExtrapolationEventuallyResets) {
  // the paper's process noise makes the variance explode when unseen
  PaperEkf t;
  t.Update(MakeBallMeasurement({1, 0}, 0.01, 0.01));
  int cycles = 0;
  while (t.Estimate().valid && cycles < 100000) {
    t.Predict({0, 0, 0}, 0.02);
    ++cycles;
  }
  EXPECT_FALSE(t.Estimate().valid);
  EXPECT_EQ(t.stats().divergence_resets, 1);
  // the position variance grows ~ q_vel dt^2 n^3 / 3: it passes the bound
  // (1000 m^2) after ~18 s unseen, long after the 3 s comm fallback
  EXPECT_GT(cycles, 800);
  EXPECT_LT(cycles, 1000);
}

}  // namespace
}  // namespace ka::track
