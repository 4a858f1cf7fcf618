// The factory, and property tests that every tracker in TrackerNames() must
// pass.
#include "track/factory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>

#include "core/rng.h"
#include "track/common.h"
#include "track/synthetic.h"

namespace ka::track {
namespace {

std::unique_ptr<BallTracker> Make(const std::string& name) {
  Result<std::unique_ptr<BallTracker>> r = MakeTracker(name, TrackParams{});
  KA_CHECK(r.ok());
  return std::move(r).value();
}

bool AllFinite(const BallEstimate& e) {
  return std::isfinite(e.pos_m.x) && std::isfinite(e.pos_m.y) && std::isfinite(e.vel_mps.x) &&
         std::isfinite(e.vel_mps.y) && std::isfinite(e.var_x) && std::isfinite(e.var_y) && std::isfinite(e.cov_xy);
}

bool SameBits(const BallEstimate& a, const BallEstimate& b) {
  return a.valid == b.valid && std::memcmp(&a.pos_m, &b.pos_m, sizeof a.pos_m) == 0 &&
         std::memcmp(&a.vel_mps, &b.vel_mps, sizeof a.vel_mps) == 0 && std::memcmp(&a.var_x, &b.var_x, 8) == 0 &&
         std::memcmp(&a.var_y, &b.var_y, 8) == 0 && std::memcmp(&a.cov_xy, &b.cov_xy, 8) == 0;
}

// a random sequence: erratic walking and turning, noisy measurements in
// bursts, occasional teleports and teammate reports
void RunRandom(BallTracker& t, Rng& rng, int cycles, const std::function<void(const BallEstimate&)>& check) {
  Vec2 ball{rng.Uniform(-5, 5), rng.Uniform(-5, 5)};
  for (int i = 0; i < cycles; ++i) {
    const Motion m{rng.Normal(0, 0.02), rng.Normal(0, 0.01), rng.Normal(0, 0.05)};
    t.Predict(m, 0.02);
    ball = FrameStep(m).Point(ball) + Vec2{rng.Normal(0, 0.01), rng.Normal(0, 0.01)};
    if (rng.Bernoulli(0.01)) ball = {rng.Uniform(-8, 8), rng.Uniform(-8, 8)};
    if (rng.Bernoulli(0.3)) {
      BallMeasurement z = MakeBallMeasurement(ball + Vec2{rng.Normal(0, 0.02), rng.Normal(0, 0.02)},
                                              rng.Uniform(0.001, 0.05), rng.Uniform(0.001, 0.05));
      if (rng.Bernoulli(0.1)) {
        z.from_teammate = true;
        z.has_velocity = rng.Bernoulli(0.5);
        z.vel_mps = {rng.Normal(0, 1), rng.Normal(0, 1)};
      }
      t.Update(z);
    }
    check(t.Estimate());
  }
}

class EveryTracker : public ::testing::TestWithParam<std::string> {};

TEST(Factory, NamesInTheDocumentedOrder) {
  const std::vector<std::string> want{"naive", "naive-odo", "ekf", "rolling-kf"};
  EXPECT_EQ(TrackerNames(), want);
  for (const std::string& n : TrackerNames()) {
    auto t = MakeTracker(n, TrackParams{});
    ASSERT_TRUE(t.ok()) << n;
    EXPECT_EQ((*t)->name(), n);
  }
}

TEST(Factory, UnknownNameAndBadParamsAreErrors) {
  auto t = MakeTracker("kalman9000", TrackParams{});
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("kalman9000"), std::string::npos);
  TrackParams bad;
  bad.rolling.gate_chi2 = -1;
  auto u = MakeTracker("rolling-kf", bad);
  ASSERT_FALSE(u.ok());
  EXPECT_NE(u.status().message().find("rolling.gate_chi2"), std::string::npos);
}

TEST_P(EveryTracker, InvalidUntilTheFirstMeasurement) {
  auto t = Make(GetParam());
  EXPECT_FALSE(t->Estimate().valid);
  for (int i = 0; i < 10; ++i) t->Predict({0.01, 0, 0.01}, 0.02);
  EXPECT_FALSE(t->Estimate().valid);
  t->Update(MakeBallMeasurement({1, 1}, 0.01, 0.01));
  EXPECT_TRUE(t->Estimate().valid);
}

TEST_P(EveryTracker, FiniteAndPsdUnderRandomSequences) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    auto t = Make(GetParam());
    Rng rng(seed);
    RunRandom(*t, rng, 3000, [&](const BallEstimate& e) {
      ASSERT_TRUE(AllFinite(e)) << GetParam() << " seed " << seed;
      if (!e.valid) return;
      ASSERT_GE(e.var_x, 0);
      ASSERT_GE(e.var_y, 0);
      ASSERT_GE(e.var_x * e.var_y - e.cov_xy * e.cov_xy, -1e-12 * (e.var_x * e.var_y + 1e-30));
    });
    EXPECT_GT(t->stats().updates, 0);
  }
}

TEST_P(EveryTracker, ConvergesOnANoiselessStaticBallFromAMovingRobot) {
  SyntheticParams sp;
  sp.cycles = 900;
  sp.noise = false;
  sp.robot_speed_mps = 0.5;
  sp.robot_turn_radps = 0.4;
  Rng rng(3);
  const auto steps = MakeSynthetic(sp, rng);
  auto t = Make(GetParam());
  double worst = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    t->Predict(steps[i].motion, sp.dt_s);
    if (!steps[i].seen) continue;
    t->Update(steps[i].z);
    if (i >= 600) worst = std::max(worst, Distance(t->Estimate().pos_m, steps[i].truth_pos_m));
  }
  EXPECT_LT(worst, 1e-3) << GetParam();
}

TEST_P(EveryTracker, NoDriftWithoutUpdatesOnAStaticRobot) {
  auto t = Make(GetParam());
  t->Update(MakeBallMeasurement({2, -1}, 0.01, 0.02));
  const BallEstimate e0 = t->Estimate();
  ASSERT_EQ(e0.vel_mps, (Vec2{0, 0}));
  for (int i = 0; i < 250; ++i) t->Predict({}, 0.02);
  EXPECT_EQ(t->Estimate().pos_m, e0.pos_m) << GetParam();
  EXPECT_EQ(t->Estimate().vel_mps, e0.vel_mps) << GetParam();
}

TEST_P(EveryTracker, ResetForgetsEverything) {
  auto used = Make(GetParam());
  Rng rng(11);
  RunRandom(*used, rng, 500, [](const BallEstimate&) {});
  used->Reset();
  EXPECT_FALSE(used->Estimate().valid);
  // after Reset it behaves exactly like a fresh tracker
  auto fresh = Make(GetParam());
  Rng a(12), b(12);
  std::vector<BallEstimate> ea, eb;
  RunRandom(*used, a, 500, [&](const BallEstimate& e) { ea.push_back(e); });
  RunRandom(*fresh, b, 500, [&](const BallEstimate& e) { eb.push_back(e); });
  ASSERT_EQ(ea.size(), eb.size());
  for (std::size_t i = 0; i < ea.size(); ++i) ASSERT_TRUE(SameBits(ea[i], eb[i])) << GetParam() << " cycle " << i;
}

TEST_P(EveryTracker, CloneIsAnIndependentFreshCopy) {
  auto t = Make(GetParam());
  t->Update(MakeBallMeasurement({2, 0}, 0.01, 0.01));
  auto c = t->Clone();
  EXPECT_EQ(c->name(), t->name());
  EXPECT_FALSE(c->Estimate().valid);
  // using the clone leaves the original alone
  const BallEstimate before = t->Estimate();
  c->Update(MakeBallMeasurement({-3, 4}, 0.01, 0.01));
  c->Predict({0.1, 0, 0.3}, 0.02);
  EXPECT_TRUE(SameBits(t->Estimate(), before));
  EXPECT_EQ(t->stats().updates, 1);
  // same parameters: a clone and a fresh tracker agree bit for bit
  TrackParams p;
  p.ekf.measurement_noise = 0.003;
  p.rolling.accel_sigma_mps2 = 1.0;
  auto custom = std::move(MakeTracker(GetParam(), p)).value();
  auto clone = custom->Clone(), fresh = std::move(MakeTracker(GetParam(), p)).value();
  Rng a(5), b(5);
  std::vector<BallEstimate> ea, eb;
  RunRandom(*clone, a, 300, [&](const BallEstimate& e) { ea.push_back(e); });
  RunRandom(*fresh, b, 300, [&](const BallEstimate& e) { eb.push_back(e); });
  for (std::size_t i = 0; i < ea.size(); ++i) ASSERT_TRUE(SameBits(ea[i], eb[i])) << GetParam() << " cycle " << i;
}

TEST_P(EveryTracker, NanMeasurementResetsAndIsCounted) {
  auto t = Make(GetParam());
  t->Update(MakeBallMeasurement({2, 0}, 0.01, 0.01));
  BallMeasurement z = MakeBallMeasurement({2, 0}, 0.01, 0.01);
  z.pos_m.y = std::nan("");
  t->Update(z);
  EXPECT_TRUE(AllFinite(t->Estimate()));
  EXPECT_FALSE(t->Estimate().valid);
  EXPECT_EQ(t->stats().divergence_resets, 1);
  // and it recovers with the next good measurement
  t->Update(MakeBallMeasurement({2, 0}, 0.01, 0.01));
  EXPECT_TRUE(t->Estimate().valid);
}

TEST_P(EveryTracker, AbsurdMotionNeverGivesNan) {
  auto probe = Make(GetParam());
  probe->Update(MakeBallMeasurement({2, 0}, 0.01, 0.01));
  probe->Predict({0.1, 0, 0}, 0.02);
  const bool uses_odometry = probe->Estimate().pos_m != Vec2{2, 0};
  for (const Motion& m : {Motion{1e9, 0, 0}, Motion{0, std::nan(""), 0}, Motion{0, 0, INFINITY}}) {
    auto t = Make(GetParam());
    t->Update(MakeBallMeasurement({2, 0}, 0.01, 0.01));
    t->Predict(m, 0.02);
    EXPECT_TRUE(AllFinite(t->Estimate())) << GetParam();
    if (uses_odometry) {
      EXPECT_FALSE(t->Estimate().valid) << GetParam();
      EXPECT_EQ(t->stats().divergence_resets, 1) << GetParam();
    } else {
      EXPECT_EQ(t->Estimate().pos_m, (Vec2{2, 0})) << GetParam();
    }
  }
}

TEST_P(EveryTracker, SameInputsSameBits) {
  auto a = Make(GetParam()), b = Make(GetParam());
  Rng ra(21), rb(21);
  std::vector<BallEstimate> ea, eb;
  RunRandom(*a, ra, 1000, [&](const BallEstimate& e) { ea.push_back(e); });
  RunRandom(*b, rb, 1000, [&](const BallEstimate& e) { eb.push_back(e); });
  for (std::size_t i = 0; i < ea.size(); ++i) ASSERT_TRUE(SameBits(ea[i], eb[i])) << GetParam() << " cycle " << i;
}

INSTANTIATE_TEST_SUITE_P(Track, EveryTracker, ::testing::ValuesIn(TrackerNames()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string s = i.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

}  // namespace
}  // namespace ka::track
