#include "track/rolling_kf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/rng.h"
#include "track/common.h"
#include "track/ekf.h"
#include "track/naive_odo.h"
#include "track/synthetic.h"

namespace ka::track {
namespace {

BallMeasurement Teammate(Vec2 pos, Vec2 vel) {
  BallMeasurement z = MakeBallMeasurement(pos, 0.1, 0.1);
  z.from_teammate = true;
  z.has_velocity = true;
  z.vel_mps = vel;
  return z;
}

TEST(RollingKf, FirstMeasurementInitialisesWithItsPolarCovariance) {
  RollingKf t;
  t.Update(MakeBallMeasurement({0, 2}, 0.01, 0.02));  // to the left
  const BallEstimate e = t.Estimate();
  ASSERT_TRUE(e.valid);
  EXPECT_EQ(e.pos_m, (Vec2{0, 2}));
  EXPECT_EQ(e.vel_mps, (Vec2{0, 0}));
  EXPECT_NEAR(e.var_x, 4e-4, 1e-15);  // cross-range along x
  EXPECT_NEAR(e.var_y, 1e-4, 1e-15);  // range along y
  EXPECT_NEAR(t.covariance()[10], 1.0, 1e-15);  // init_vel_sigma^2
}

TEST(RollingKf, PredictIsTheExactDecayModel) {
  RollingKfParams p;
  RollingKf t(p);
  t.Update(Teammate({1, 0}, {2, -1}));
  const double k = p.decay_per_s, dt = 0.02;
  const double b = std::exp(-k * dt), a = (1 - b) / k;
  t.Predict({0, 0, 0}, dt);
  EXPECT_NEAR(t.Estimate().pos_m.x, 1 + 2 * a, 1e-12);
  EXPECT_NEAR(t.Estimate().pos_m.y, -a, 1e-12);
  EXPECT_NEAR(t.Estimate().vel_mps.x, 2 * b, 1e-12);
  // after 100 cycles the speed has decayed by e^{-k t}
  for (int i = 1; i < 100; ++i) t.Predict({0, 0, 0}, dt);
  EXPECT_NEAR(t.Estimate().vel_mps.x, 2 * std::exp(-k * 2.0), 1e-9);
  EXPECT_NEAR(t.Estimate().pos_m.x, 1 + 2 * (1 - std::exp(-k * 2.0)) / k, 1e-9);
}

TEST(RollingKf, OdometryRotatesPositionAndVelocity) {
  RollingKf t;
  t.Update(Teammate({2, 0}, {1, 0}));
  t.Predict({0.1, 0, kPi / 2}, 0.0);  // dt 0: only the frame change
  EXPECT_NEAR(t.Estimate().pos_m.x, 0, 1e-12);
  EXPECT_NEAR(t.Estimate().pos_m.y, -1.9, 1e-12);
  EXPECT_NEAR(t.Estimate().vel_mps.x, 0, 1e-12);
  EXPECT_NEAR(t.Estimate().vel_mps.y, -1, 1e-12);
}

struct Errors {
  double pos_rmse = 0;
  double vel_rmse = 0;
};

// rms errors over the cycles after the first second
Errors Evaluate(BallTracker& t, const std::vector<SyntheticStep>& steps) {
  double se = 0, sv = 0;
  int n = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    t.Predict(steps[i].motion, 0.02);
    if (steps[i].seen) t.Update(steps[i].z);
    if (i < 50) continue;
    const BallEstimate e = t.Estimate();
    se += SquaredNorm(e.pos_m - steps[i].truth_pos_m);
    sv += SquaredNorm(e.vel_mps - steps[i].truth_vel_mps);
    ++n;
  }
  return {std::sqrt(se / n), std::sqrt(sv / n)};
}

TEST(RollingKf, FollowsADecayingRollingBallBetterThanThePapersFilter) {
  SyntheticParams sp;
  sp.cycles = 3000;
  sp.ball_vel_mps = {-1.0, 0.8};
  sp.kick_interval_s = 4.0;
  sp.extra_sigma_m = 0.005;
  Rng rng(42);
  const std::vector<SyntheticStep> steps = MakeSynthetic(sp, rng);
  RollingKf rolling;
  PaperEkf ekf;
  NaiveOdoTracker naive_odo;
  const Errors r = Evaluate(rolling, steps), e = Evaluate(ekf, steps), n = Evaluate(naive_odo, steps);
  EXPECT_LT(r.pos_rmse, 0.8 * e.pos_rmse) << "rolling " << r.pos_rmse << " ekf " << e.pos_rmse;
  EXPECT_LT(r.pos_rmse, 0.8 * n.pos_rmse) << "rolling " << r.pos_rmse << " naive-odo " << n.pos_rmse;
  EXPECT_LT(r.vel_rmse, 0.5 * e.vel_rmse) << "rolling " << r.vel_rmse << " ekf " << e.vel_rmse;
  EXPECT_GT(rolling.stats().kick_updates, 0);  // the kicks were detected
  std::printf("pos rmse rolling %.4f ekf %.4f naive-odo %.4f; vel rmse rolling %.3f ekf %.3f\n", r.pos_rmse,
              e.pos_rmse, n.pos_rmse, r.vel_rmse, e.vel_rmse);
}

// a filter converged on a ball resting at (2, 0), 60 ms after its last update
RollingKf RestingAt2(const RollingKfParams& p = {}) {
  RollingKf t(p);
  for (int i = 0; i < 61; ++i) {
    if (i % 3 == 0 && i > 0) t.Update(MakeBallMeasurement({2, 0}, 0.004, 0.006));
    t.Predict({}, 0.02);
  }
  t.Predict({}, 0.02);
  t.Predict({}, 0.02);
  return t;
}

TEST(RollingKf, KickIsFollowedAtTheFirstGatedMeasurement) {
  RollingKf t = RestingAt2();
  // the ball was kicked: 0.12 m further in the 60 ms since the last frame
  t.Update(MakeBallMeasurement({2.12, 0}, 0.004, 0.006));
  EXPECT_EQ(t.stats().kick_updates, 1);
  EXPECT_EQ(t.stats().rejected, 0);
  EXPECT_NEAR(t.Estimate().pos_m.x, 2.12, 0.005);
  // velocity ~ innovation / 60 ms, i.e. ~2 m/s
  EXPECT_GT(t.Estimate().vel_mps.x, 1.5);
  EXPECT_NEAR(t.Estimate().vel_mps.y, 0, 0.01);
}

TEST(RollingKf, FarCameraBallStartsOverAtOnce) {
  RollingKf t = RestingAt2();
  // 1.4 m away: no kick could explain it, and SimSpark has no false percepts
  t.Update(MakeBallMeasurement({3, 1}, 0.004, 0.006));
  EXPECT_EQ(t.stats().jump_resets, 1);
  EXPECT_EQ(t.stats().kick_updates, 0);
  EXPECT_EQ(t.Estimate().pos_m, (Vec2{3, 1}));
}

TEST(RollingKf, WildOutlierIsRejectedAndTwoConfirmAJump) {
  // with the immediate restart off, an outlier needs a second one to confirm it
  RollingKfParams p;
  p.jump_distance_m = 0;
  RollingKf t = RestingAt2(p);
  const BallEstimate before = t.Estimate();
  // 1.4 m away in 60 ms is no kick: rejected, nothing changes
  t.Update(MakeBallMeasurement({3, 1}, 0.004, 0.006));
  EXPECT_EQ(t.stats().rejected, 1);
  EXPECT_EQ(t.stats().kick_updates, 0);
  EXPECT_EQ(t.Estimate().pos_m, before.pos_m);
  // the ball really was moved there (e.g. placed): a second one confirms
  for (int i = 0; i < 3; ++i) t.Predict({}, 0.02);
  t.Update(MakeBallMeasurement({3.06, 1}, 0.004, 0.006));
  EXPECT_EQ(t.stats().rejected, 2);
  EXPECT_EQ(t.stats().jump_resets, 1);
  EXPECT_EQ(t.Estimate().pos_m, (Vec2{3.06, 1}));
  // 0.06 m in 0.06 s with decay: just under 1 m/s now
  const double k = 1.0616, tau = 0.06;
  EXPECT_NEAR(t.Estimate().vel_mps.x, 0.06 * k * std::exp(-k * tau) / (1 - std::exp(-k * tau)), 1e-6);
  EXPECT_NEAR(t.Estimate().vel_mps.y, 0, 1e-9);
}

TEST(RollingKf, TeammateOutlierIsNeverTakenForAKick) {
  RollingKf t = RestingAt2();
  BallMeasurement z = MakeBallMeasurement({3.5, 0}, 0.1, 0.1);
  z.from_teammate = true;
  t.Update(z);
  EXPECT_EQ(t.stats().rejected, 1);
  EXPECT_EQ(t.stats().kick_updates, 0);
  EXPECT_NEAR(t.Estimate().pos_m.x, 2, 0.01);
}

TEST(RollingKf, TeammateBallWeighsLessThanTheOwnCamera) {
  auto converged = [] {
    RollingKf t;
    for (int i = 0; i < 30; ++i) {
      t.Predict({}, 0.02);
      if (i % 3 == 0) t.Update(MakeBallMeasurement({2, 0}, 0.004, 0.006));
    }
    return t;
  };
  RollingKf own = converged(), mate = converged();
  own.Predict({}, 0.02);
  mate.Predict({}, 0.02);
  BallMeasurement z = MakeBallMeasurement({2, 0.01}, 0.004, 0.006);
  own.Update(z);
  z.from_teammate = true;
  mate.Update(z);
  EXPECT_EQ(mate.stats().rejected, 0);
  EXPECT_GT(own.Estimate().pos_m.y, 5 * mate.Estimate().pos_m.y);
  EXPECT_GT(mate.Estimate().pos_m.y, 0);
}

TEST(RollingKf, FullCovarianceStaysSymmetricPositiveDefinite) {
  SyntheticParams sp;
  sp.cycles = 600;
  sp.kick_interval_s = 2.0;
  Rng rng(7);
  RollingKf t;
  for (const SyntheticStep& s : MakeSynthetic(sp, rng)) {
    t.Predict(s.motion, 0.02);
    if (s.seen) t.Update(s.z);
    const double* p = t.covariance();
    for (int r = 0; r < 4; ++r) {
      ASSERT_GT(p[r * 5], 0);
      for (int c = 0; c < 4; ++c) ASSERT_EQ(p[r * 4 + c], p[c * 4 + r]);
    }
    // 2x2 leading minors of position and velocity blocks
    ASSERT_GT(p[0] * p[5] - p[1] * p[4], 0);
    ASSERT_GT(p[10] * p[15] - p[11] * p[14], 0);
  }
}

}  // namespace
}  // namespace ka::track
