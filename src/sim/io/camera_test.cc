#include "sim/io/camera.h"

#include <gtest/gtest.h>

namespace ka::sim {
namespace {

TEST(Camera, StandingCameraHeightMatchesMeasuredNao) {
  const CameraPose c = ComputeCameraPose({}, {}, 0, 0);
  EXPECT_NEAR(c.origin.z, 0.537, 1e-9);  // simspark-measured.md: head height 0.537 m
}

TEST(Camera, LookingDownSeesGroundAhead) {
  const CameraPose c = ComputeCameraPose({}, {}, 0, -0.5);
  const Spherical s = WalkToCamera(c, {1.0, 0, 0});
  EXPECT_GT(s.vertical, -0.5);  // point ahead is above the look-down axis
  EXPECT_NEAR(s.horizontal, 0, 1e-12);
}

TEST(Camera, NeckYawTurnsHorizontalAngle) {
  const CameraPose c = ComputeCameraPose({}, {}, 0.3, 0);
  const Spherical s = WalkToCamera(c, {2.0, 0, c.origin.z});
  EXPECT_LT(s.horizontal, 0);  // head turned left: a point straight ahead is to the right
}

TEST(Camera, RoundTripWithSway) {
  const TorsoOrientation t{0.03, -0.02, 0.05};
  const CameraPose c = ComputeCameraPose({}, t, -0.7, 0.2);
  const Vec3 p{2.5, -1.0, 0.042};
  const Vec3 q = CameraToWalk(c, WalkToCamera(c, p));
  EXPECT_NEAR(q.x, p.x, 1e-12);
  EXPECT_NEAR(q.y, p.y, 1e-12);
  EXPECT_NEAR(q.z, p.z, 1e-12);
}

TEST(Camera, OrientationErrorShiftsTheBallLaterally) {
  // the agent's yaw estimate off by 1 degree puts a ball at 3 m 5 cm aside
  const Vec3 ball{3, 0, 0.042};
  const Spherical s = WalkToCamera(ComputeCameraPose({}, {0, 0, 0.0}, 0, -0.3), ball);
  const Vec3 q = CameraToWalk(ComputeCameraPose({}, {0, 0, 1 * kDegToRad}, 0, -0.3), s);
  EXPECT_NEAR(q.y, 3 * std::sin(1 * kDegToRad), 2e-3);
}

}  // namespace
}  // namespace ka::sim
