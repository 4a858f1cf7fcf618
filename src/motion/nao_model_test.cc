#include "motion/nao_model.h"

#include <gtest/gtest.h>

namespace ka::motion {
namespace {

TEST(NaoModel, TypesZeroToFourAndNoOther) {
  for (int t = 0; t <= 4; ++t) EXPECT_TRUE(NaoModel::ForType(t).ok()) << t;
  for (int t : {-1, 5, 17}) {
    auto m = NaoModel::ForType(t);
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.status().message().find("unknown robot type"), std::string::npos);
  }
}

// Heights and lengths of nao-motion-facts.md 1.3-1.4, derived from naorobottypes.rb.
TEST(NaoModel, LegLengthsPerType) {
  const double torso[5] = {0.385, 0.42164, 0.385, 0.440736, 0.385};
  for (int t = 0; t <= 4; ++t) {
    const NaoModel m = *NaoModel::ForType(t);
    EXPECT_NEAR(m.torso_height_m, torso[t], 1e-5) << t;
    EXPECT_EQ(m.toes, t == 4);
  }
  const NaoModel m3 = *NaoModel::ForType(3);
  EXPECT_NEAR(m3.leg(Side::kLeft).thigh_m, 0.147868, 1e-6);
  EXPECT_NEAR(m3.leg(Side::kLeft).hip.y(), 0.072954143, 1e-9);  // the wider hip, to the left
  EXPECT_NEAR(m3.leg(Side::kRight).hip.y(), -0.072954143, 1e-9);
  // type 2: the fast ankle pitch and the slow ankle roll
  const NaoModel m2 = *NaoModel::ForType(2);
  EXPECT_NEAR(m2.leg(Side::kLeft).joints[kAnklePitch].max_speed_rps, 8.80667, 1e-9);
  EXPECT_NEAR(m2.leg(Side::kRight).joints[kAnkleRoll].max_speed_rps, 3.47234, 1e-9);
  EXPECT_NEAR(m2.leg(Side::kRight).joints[kKnee].max_speed_rps, 6.1395, 1e-9);
}

TEST(NaoModel, NamesRangesAndAxes) {
  const NaoModel m = *NaoModel::ForType(0);
  const LegGeometry& l = m.leg(Side::kLeft);
  const LegGeometry& r = m.leg(Side::kRight);
  EXPECT_EQ(l.joints[kHipPitch].perceptor, "llj3");
  EXPECT_EQ(r.joints[kAnkleRoll].effector, "rle6");
  // hip roll: the left leg goes out (left) to 45 degrees, the right one to -45
  EXPECT_NEAR(l.joints[kHipRoll].max_rad, 45 * 3.14159265358979 / 180, 1e-9);
  EXPECT_NEAR(r.joints[kHipRoll].min_rad, -45 * 3.14159265358979 / 180, 1e-9);
  // the yaw-pitch axes: 45 degrees in the lateral-vertical plane, mirrored
  EXPECT_NEAR(l.axes[kHipYawPitch].x(), 0, 1e-12);
  EXPECT_NEAR(l.axes[kHipYawPitch].y(), r.axes[kHipYawPitch].y(), 1e-12);
  EXPECT_NEAR(l.axes[kHipYawPitch].z(), -r.axes[kHipYawPitch].z(), 1e-12);
  for (const auto& a : l.axes) EXPECT_NEAR(a.norm(), 1.0, 1e-12);
  // neck and arms: names and the mirrored shoulder rolls
  EXPECT_EQ(m.upper[kNeckPitch].effector, "he2");
  EXPECT_NEAR(m.upper[kLeftShoulderRoll].max_rad, 95 * 3.14159265358979 / 180, 1e-9);
  EXPECT_NEAR(m.upper[kRightShoulderRoll].min_rad, -95 * 3.14159265358979 / 180, 1e-9);
}

}  // namespace
}  // namespace ka::motion
