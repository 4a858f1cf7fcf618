#include "motion/kick.h"

#include <gtest/gtest.h>

namespace ka::motion {
namespace {

TEST(Kick, ZonesMirror) {
  const KickZone l = ZoneFor(Side::kLeft), r = ZoneFor(Side::kRight);
  EXPECT_GT(l.y_m, 0);
  EXPECT_NEAR(l.y_m, -r.y_m, 1e-12);
  EXPECT_NEAR(l.x_m, r.x_m, 1e-12);
  EXPECT_TRUE(r.Contains(r.x_m + r.half_x_m * 0.9, r.y_m - r.half_y_m * 0.9));
  EXPECT_FALSE(r.Contains(r.x_m, l.y_m));
}

// The left kick is the right one mirrored: each leg's joints swap sides.
TEST(Kick, LeftMirrorsRight) {
  const KeyframeMotion l = KickMotion(Side::kLeft), r = KickMotion(Side::kRight);
  ASSERT_EQ(l.frames.size(), r.frames.size());
  for (std::size_t i = 0; i < l.frames.size(); ++i) {
    EXPECT_EQ(l.frames[i].pose.left_leg.hip_pitch, r.frames[i].pose.right_leg.hip_pitch) << i;
    EXPECT_EQ(l.frames[i].pose.left_leg.hip_roll, r.frames[i].pose.right_leg.hip_roll) << i;
    EXPECT_EQ(l.frames[i].pose.right_leg.knee, r.frames[i].pose.left_leg.knee) << i;
  }
  // the kicking leg swings: its knee folds, then the hip goes forward past 40 deg with the knee nearly straight
  double knee_lo = 0, hip_hi = -90;
  for (const KeyFrame& f : r.frames) {
    knee_lo = std::min(knee_lo, f.pose.right_leg.knee);
    hip_hi = std::max(hip_hi, f.pose.right_leg.hip_pitch);
  }
  EXPECT_LT(knee_lo, -60);
  EXPECT_GT(hip_hi, 40);
}

// The kick ends (Step false) after its nominal length, for both feet.
TEST(Kick, EndsWithinItsNominalDuration) {
  const NaoModel model = *NaoModel::ForType(0);
  for (Side foot : {Side::kLeft, Side::kRight}) {
    Kick k(model);
    k.Request({foot, 0, 3});
    BodySensors b;
    k.Start(b, {});
    BodyPose t;
    int n = 1;
    while (k.Step(b, &t) && n < 10000) ++n;
    EXPECT_NEAR(n * 0.02, k.nominal_s(), 0.021);
  }
  KickParams bad;
  bad.time_scale = -1;
  EXPECT_FALSE(bad.Validate().ok());
}

}  // namespace
}  // namespace ka::motion
