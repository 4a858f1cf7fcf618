#include "motion/body.h"

#include <cmath>

#include <gtest/gtest.h>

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
