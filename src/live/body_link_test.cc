#include "live/body_link.h"

#include <cmath>

#include <gtest/gtest.h>

#include "geometry/geometry.h"
#include "simspark/sexp.h"

namespace ka::live {
namespace {


simspark::AgentMessage Decode(const std::string& text) {
  simspark::SexpDoc doc;
  simspark::AgentMessage m;
  EXPECT_TRUE(simspark::DecodeAgentMessage(text, &doc, &m).ok()) << text;
  return m;
}

TEST(ReadBody, HingesGyroAccAndFeetInOurUnitsAndFrame) {
  const auto m = Decode(
      "(time (now 1.50))(GYR (n torso) (rt 10.00 20.00 30.00))(ACC (n torso) (a 1.00 2.00 9.80))"
      "(HJ (n hj2) (ax -20.00))(HJ (n raj2) (ax -30.00))(HJ (n laj4) (ax -5.00))(HJ (n llj3) (ax 45.00))"
      "(HJ (n rlj6) (ax 7.00))(HJ (n llj7) (ax 10.00))(FRP (n lf) (c 0.00 0.00 -0.01) (f 0.00 0.00 20.00))");
  motion::BodySensors b;
  ReadBody(m, &b);
  EXPECT_DOUBLE_EQ(b.time_s, 1.5);
  EXPECT_NEAR(b.joints.up(motion::kNeckPitch), -20 * kDegToRad, 1e-12);
  EXPECT_NEAR(b.joints.up(motion::kRightShoulderRoll), -30 * kDegToRad, 1e-12);
  EXPECT_NEAR(b.joints.up(motion::kLeftElbowRoll), -5 * kDegToRad, 1e-12);
  EXPECT_NEAR(b.joints.leg(motion::Side::kLeft, motion::kHipPitch), 45 * kDegToRad, 1e-12);
  EXPECT_NEAR(b.joints.leg(motion::Side::kRight, motion::kAnkleRoll), 7 * kDegToRad, 1e-12);
  EXPECT_NEAR(b.joints.toes[0], 10 * kDegToRad, 1e-12);
  // SimSpark's torso frame (x right, y forward, z up) -> ours (x forward, y left, z up)
  EXPECT_NEAR(b.gyro_rps.x(), 20 * kDegToRad, 1e-12);
  EXPECT_NEAR(b.gyro_rps.y(), -10 * kDegToRad, 1e-12);
  EXPECT_NEAR(b.gyro_rps.z(), 30 * kDegToRad, 1e-12);
  EXPECT_DOUBLE_EQ(b.acc_mps2.x(), 2.0);
  EXPECT_DOUBLE_EQ(b.acc_mps2.y(), -1.0);
  EXPECT_TRUE(b.foot_contact[0]);
  EXPECT_FALSE(b.foot_contact[1]);
  // a later message without the hinge keeps its angle; the foot without FRP has no contact
  ReadBody(Decode("(time (now 1.52))(HJ (n llj3) (ax 40.00))"), &b);
  EXPECT_NEAR(b.joints.leg(motion::Side::kLeft, motion::kHipPitch), 40 * kDegToRad, 1e-12);
  EXPECT_NEAR(b.joints.up(motion::kNeckPitch), -20 * kDegToRad, 1e-12);
  EXPECT_FALSE(b.foot_contact[0]);
}

TEST(HingeSpeedsMessage, OneEffectorPerHingeWithItsSpeed) {
  auto model = motion::NaoModel::ForType(4);
  ASSERT_TRUE(model.ok());
  const auto hinges = motion::Hinges(*model);
  ASSERT_EQ(hinges.size(), 24u);  // 22 and the two toes
  std::vector<double> speeds(hinges.size(), 0.0);
  speeds[0] = 1.5;
  const std::string msg = HingeSpeedsMessage(hinges, speeds);
  EXPECT_NE(msg.find("(lle1 1.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(rle7 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(he2 0"), std::string::npos) << msg;
}

}  // namespace
}  // namespace ka::live
