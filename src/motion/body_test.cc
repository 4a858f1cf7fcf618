#include "motion/body.h"

#include <cmath>

#include <gtest/gtest.h>

#include "geometry/geometry.h"

namespace ka::motion {
namespace {

TEST(BodyPose, BlendIsLinearInEveryHinge) {
  BodyPose a, b;
  a.leg(Side::kLeft, kKnee) = -1.0;
  b.leg(Side::kLeft, kKnee) = 1.0;
  b.up(kNeckYaw) = 0.5;
  b.toes[1] = 0.2;
  const BodyPose m = Blend(a, b, 0.25);
  EXPECT_DOUBLE_EQ(m.leg(Side::kLeft, kKnee), -0.5);
  EXPECT_DOUBLE_EQ(m.up(kNeckYaw), 0.125);
  EXPECT_DOUBLE_EQ(m.toes[1], 0.05);
  EXPECT_DOUBLE_EQ(Blend(a, b, 1.0).leg(Side::kLeft, kKnee), 1.0);
}

TEST(TorsoHeightOnFeet, TheLegsStraightUnderAnUprightTorsoAndNoFootDown) {
  for (int type = 0; type <= 4; ++type) {
    auto model = NaoModel::ForType(type);
    ASSERT_TRUE(model.ok());
    BodySensors s;
    EXPECT_LT(TorsoHeightOnFeet(*model, s, 0, 0), 0) << type;
    s.foot_contact = {true, false};
    const LegGeometry& g = model->leg(Side::kLeft);
    // zero joints: the hip's depth, the thigh, the shank and the ankle's height over the sole
    EXPECT_NEAR(TorsoHeightOnFeet(*model, s, 0, 0), -g.hip.z() + g.thigh_m + g.shank_m - g.ankle_to_sole.z(), 1e-9) << type;
    if (type == 0) {
      EXPECT_NEAR(TorsoHeightOnFeet(*model, s, 0, 0), 0.385, 1e-9);
    }
    // a torso pitched 30 deg on straight legs (a foot on its toe): the soles come up towards the torso
    const double upright = TorsoHeightOnFeet(*model, s, 0, 0);
    EXPECT_LT(TorsoHeightOnFeet(*model, s, 0, 30 * ka::kDegToRad), upright * std::cos(25 * ka::kDegToRad)) << type;
    EXPECT_LT(TorsoHeightOnFeet(*model, s, 30 * ka::kDegToRad, 0), upright * std::cos(25 * ka::kDegToRad)) << type;
  }
}

TEST(TorsoHeightOnFeet, ASquatOnFlatFeetIsLowAndRisesWithTheLegs) {
  auto model = NaoModel::ForType(0);
  ASSERT_TRUE(model.ok());
  // the back get-up's squat and its stand (deg; the torso pitched by the legs' chain, feet flat)
  const auto pose = [](double hip, double knee, double ankle) {
    BodySensors s;
    s.foot_contact = {true, true};
    for (auto& leg : s.joints.legs) leg[kHipPitch] = hip * ka::kDegToRad, leg[kKnee] = knee * ka::kDegToRad, leg[kAnklePitch] = ankle * ka::kDegToRad;
    return s;
  };
  double last = 0;
  for (double w = 0; w <= 1.0 + 1e-9; w += 0.25) {
    const double hip = 64 + (20 - 64) * w, knee = -130 + (-40 + 130) * w, ankle = 72 + (20 - 72) * w;
    const double h = TorsoHeightOnFeet(*model, pose(hip, knee, ankle), 0, (hip + knee + ankle) * ka::kDegToRad);
    // from about 0.26 m in the squat (the hip 0.14 m up, the torso over it) to 0.37 m in the stand
    if (w == 0) {
      EXPECT_NEAR(h, 0.26, 0.02);
    }
    if (w == 1.0) {
      EXPECT_NEAR(h, 0.37, 0.01);
    }
    EXPECT_GT(h, last) << w;
    last = h;
  }
  // one foot lifted: the other carries it
  BodySensors one = pose(20, -40, 20);
  const double both = TorsoHeightOnFeet(*model, one, 0, 0);
  one.foot_contact = {false, true};
  EXPECT_DOUBLE_EQ(TorsoHeightOnFeet(*model, one, 0, 0), both);
}

TEST(Hinges, EveryHingeOnceWithItsOwnSlot) {
  for (int type = 0; type <= 4; ++type) {
    auto model = NaoModel::ForType(type);
    ASSERT_TRUE(model.ok());
    const auto hinges = Hinges(*model);
    EXPECT_EQ(hinges.size(), type == 4 ? 24u : 22u) << type;
    // writing i into each slot and reading it back finds each hinge in its own slot
    BodyPose p;
    for (std::size_t i = 0; i < hinges.size(); ++i) hinges[i].in(p) = static_cast<double>(i + 1);
    for (std::size_t i = 0; i < hinges.size(); ++i) EXPECT_EQ(hinges[i].in(p), static_cast<double>(i + 1));
  }
}

TEST(BodyController, ReachesTheTargetUnderTheOneCycleDelay) {
  auto model = NaoModel::ForType(0);
  ASSERT_TRUE(model.ok());
  BodyController ctl(*model);
  BodyPose target, actual, reported;
  target.leg(Side::kRight, kKnee) = -1.0;
  target.up(kLeftShoulderPitch) = -1.5;
  for (int cycle = 0; cycle < 40; ++cycle) {
    const auto& speeds = ctl.Command(target, reported);
    reported = actual;  // the server reports the angle before this command acts
    for (std::size_t i = 0; i < ctl.hinges().size(); ++i) ctl.hinges()[i].in(actual) += speeds[i] * 0.02;
  }
  EXPECT_NEAR(actual.leg(Side::kRight, kKnee), -1.0, 1e-9);
  EXPECT_NEAR(actual.up(kLeftShoulderPitch), -1.5, 1e-9);
  EXPECT_NEAR(actual.leg(Side::kLeft, kKnee), 0.0, 1e-9);
}

}  // namespace
}  // namespace ka::motion
