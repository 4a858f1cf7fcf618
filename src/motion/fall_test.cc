#include "motion/fall.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.h"

namespace ka::motion {
namespace {

constexpr double kG = 9.81;

// Lying still with `up` (torso frame) for `s` seconds.
void Lie(FallDetector& d, const Eigen::Vector3d& up, double s) {
  for (int k = 0; k < static_cast<int>(s / 0.02); ++k) d.Update(up.normalized() * kG, Eigen::Vector3d::Zero());
}

TEST(Fall, ClassifiesHowItLies) {
  EXPECT_EQ(Classify({0, 0, kG}), Lying::kUpright);
  EXPECT_EQ(Classify({-kG, 0, 0}), Lying::kFront);  // chest down: up is -x
  EXPECT_EQ(Classify({kG, 0, 1}), Lying::kBack);
  EXPECT_EQ(Classify({0, -kG, 0.5}), Lying::kLeftSide);
  EXPECT_EQ(Classify({1, kG, 0}), Lying::kRightSide);
  struct Case { Eigen::Vector3d up; Lying want; };
  for (const Case& c : {Case{{-kG, 0, 0}, Lying::kFront}, Case{{kG, 0, 0}, Lying::kBack}, Case{{0, -kG, 0}, Lying::kLeftSide},
                        Case{{0, kG, 0}, Lying::kRightSide}}) {
    FallDetector d;
    Lie(d, {0, 0, 1}, 1.0);
    EXPECT_FALSE(d.fallen());
    Lie(d, c.up, 0.6);
    EXPECT_TRUE(d.fallen());
    EXPECT_EQ(d.lying(), c.want);
    EXPECT_TRUE(d.at_rest());
    EXPECT_EQ(d.falls(), 1);
  }
}

TEST(Fall, NeedsTheTiltToLastAndClearsWithHysteresis) {
  FallDetector d;
  // a 0.06 s jolt sideways is not a fall
  Lie(d, {0, 0, 1}, 0.5);
  Lie(d, {-1, 0, 0.1}, 0.06);
  Lie(d, {0, 0, 1}, 0.5);
  EXPECT_FALSE(d.fallen());
  EXPECT_EQ(d.falls(), 0);
  Lie(d, {-1, 0, 0}, 1.0);
  ASSERT_TRUE(d.fallen());
  // between the thresholds (45 deg): still fallen
  Lie(d, {-1, 0, 1}, 2.0);
  EXPECT_TRUE(d.fallen());
  // upright, but not yet for clear_s
  Lie(d, {0, 0, 1}, 0.2);
  EXPECT_TRUE(d.fallen());
  Lie(d, {0, 0, 1}, 0.3);
  EXPECT_FALSE(d.fallen());
  EXPECT_EQ(d.falls(), 1);
}

// A walk's torso: gravity plus accelerations of up to ~1 g forward, back and
// sideways, changing every few cycles, and a torso swaying by 10 degrees.
TEST(Fall, DoesNotFireOnWalkingAccelerations) {
  FallDetector d;
  Rng rng(7);
  for (int k = 0; k < 50 * 60; ++k) {
    const double t = k * 0.02;
    const double sway = 0.17 * std::sin(2 * std::numbers::pi * t / 0.6);
    Eigen::Vector3d a(kG * std::sin(0.1 * std::sin(2 * std::numbers::pi * t / 0.3)), kG * std::sin(sway), kG * std::cos(sway));
    a += Eigen::Vector3d(rng.Uniform(-1, 1) * kG, rng.Uniform(-1, 1) * kG, rng.Uniform(-0.5, 0.5) * kG);
    d.Update(a, Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), 0));
    ASSERT_FALSE(d.fallen()) << "at " << t << " s";
  }
  EXPECT_EQ(d.falls(), 0);
}

TEST(Fall, ParamsValidate) {
  EXPECT_TRUE(FallParams{}.Validate().ok());
  FallParams p;
  p.upright_tilt_deg = 70;  // above the fallen threshold: no hysteresis
  EXPECT_FALSE(p.Validate().ok());
}

}  // namespace
}  // namespace ka::motion
