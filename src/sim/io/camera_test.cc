#include "sim/io/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ka::sim {
namespace {

TEST(Camera, StandingCameraHeightMatchesMeasuredNao) {
  const CameraPose c = ComputeCameraPose({}, {}, 0, 0);
  EXPECT_NEAR(c.origin.z, 0.537, 1e-9);  // simspark-measured.md: head height 0.537 m
}

// A torso lying on its back, turned: its centre lies the offset behind, along its own up axis,
// at the given height, and the camera keeps the same axes and its place on the head; a torso
// whose up axis is vertical is only lowered.
TEST(Camera, ALyingCameraSitsOnTheLyingTorso) {
  const CameraGeometry g;
  for (double yaw : {0.0, 1.2, -2.5}) {
    const TorsoOrientation back{0.1, -1.3, yaw};  // on its back, rolled a little, turned
    const CameraPose up = ComputeCameraPose(g, back, 0.4, -0.3);
    const CameraPose lying = ComputeLyingCameraPose(g, back, 0.4, -0.3, 0.27, 0.086);
    const Vec3 shift = lying.origin - up.origin;
    EXPECT_NEAR(shift.z, 0.086 - g.torso_height_m, 1e-12);
    EXPECT_NEAR(std::hypot(shift.x, shift.y), 0.27, 1e-12);
    // along the torso's up axis, horizontally: behind where it faced
    const Vec3 torso_up{std::cos(yaw) * std::sin(-1.3) * std::cos(0.1) + std::sin(yaw) * std::sin(0.1),
                        std::sin(yaw) * std::sin(-1.3) * std::cos(0.1) - std::cos(yaw) * std::sin(0.1), 0};
    EXPECT_GT(shift.x * torso_up.x + shift.y * torso_up.y, 0.2699 * std::hypot(torso_up.x, torso_up.y));
    EXPECT_LT(shift.x * std::cos(yaw) + shift.y * std::sin(yaw), -0.25);  // behind where it faced
    EXPECT_NEAR(Dot(lying.fwd, up.fwd), 1.0, 1e-12);
    EXPECT_NEAR(Dot(lying.up, up.up), 1.0, 1e-12);
  }
  const CameraPose upright = ComputeLyingCameraPose(g, {}, 0, 0, 0.27, 0.1);
  EXPECT_NEAR(upright.origin.x, ComputeCameraPose(g, {}, 0, 0).origin.x, 1e-12);
  EXPECT_NEAR(upright.origin.y, 0.0, 1e-12);
  EXPECT_NEAR(upright.origin.z, ComputeCameraPose(g, {}, 0, 0).origin.z - g.torso_height_m + 0.1, 1e-12);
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

// A believed torso leaning back by 5 degrees (the live IMU estimate's walking lean) tilts the
// camera's ray up: along the ray a ball 2 m ahead lands 2 centimetres off, placed by its
// distance and known height it lands within a millimetre of where it is (the tilt moves it by
// the believed camera's own offset only, 0.155 sin 5 deg behind the torso).
TEST(Camera, APointOfKnownHeightPlacedByItsDistanceIgnoresTheTilt) {
  const Vec3 ball{2.0, 0.0, 0.042};
  const Spherical s = WalkToCamera(ComputeCameraPose({}, {}, 0, -0.4), ball);
  const CameraPose tilted = ComputeCameraPose({}, {0, -5 * kDegToRad, 0}, 0, -0.4);
  const Vec3 ray = CameraToWalk(tilted, s);
  const Vec3 by_distance = CameraToWalkAtHeight(tilted, s, ball.z, 1.0);
  const double offset = -0.155 * std::sin(5 * kDegToRad);
  EXPECT_GT(std::abs(ray.x - ball.x - offset), 0.015);
  EXPECT_NEAR(by_distance.z, ball.z, 1e-12);
  EXPECT_NEAR(by_distance.x, ball.x + offset, 2e-3);
  EXPECT_NEAR(by_distance.y, ball.y, 1e-9);
  // the exact camera gives the point back exactly
  const Vec3 exact = CameraToWalkAtHeight(ComputeCameraPose({}, {}, 0, -0.4), s, ball.z, 1.0);
  EXPECT_NEAR(exact.x, ball.x, 1e-12);
  EXPECT_NEAR(exact.y, ball.y, 1e-12);
}

// A point seen steeper than the limit (a ball at the feet) is placed along the ray, as is one
// whose distance is shorter than the height difference.
TEST(Camera, ASteepPointIsPlacedAlongTheRay) {
  const CameraPose c = ComputeCameraPose({}, {0, -0.05, 0}, 0, -0.7);
  const Spherical s = WalkToCamera(ComputeCameraPose({}, {}, 0, -0.7), {0.3, 0, 0.042});
  const Vec3 ray = CameraToWalk(c, s);
  const Vec3 q = CameraToWalkAtHeight(c, s, 0.042, 1.0);
  EXPECT_EQ(q.x, ray.x);
  EXPECT_EQ(q.y, ray.y);
  const Vec3 r = CameraToWalkAtHeight(c, {0.2, 0, -1.0}, 0.042, 100.0);
  EXPECT_EQ(r.x, CameraToWalk(c, {0.2, 0, -1.0}).x);
}

// The closed form against the rotations applied one by one: torso
// T = Rz(yaw) Ry(pitch) Rx(roll), head H = Rz(neck yaw) Ry(-neck pitch), the
// camera centre at torso height + T (the pitch axis + H (0, 0, its distance
// below the head centre)).
TEST(Camera, ClosedFormEqualsTheComposedRotations) {
  const CameraGeometry g;
  for (int i = 0; i < 200; ++i) {
    const TorsoOrientation t{0.3 * std::sin(1.3 * i), 0.2 * std::cos(0.7 * i), 0.4 * std::sin(0.31 * i + 1)};
    const double yaw = 2.0 * std::sin(0.11 * i), pitch = 0.7 * std::cos(0.23 * i);
    auto torso = [&](Vec3 v) { return RotateZ(RotateY(RotateX(v, t.roll_rad), t.pitch_rad), t.yaw_rad); };
    auto head = [&](Vec3 v) { return RotateZ(RotateY(v, -pitch), yaw); };
    const CameraPose c = ComputeCameraPose(g, t, yaw, pitch);
    const Vec3 axes[3][2] = {{c.fwd, torso(head({1, 0, 0}))}, {c.left, torso(head({0, 1, 0}))}, {c.up, torso(head({0, 0, 1}))}};
    for (const auto& a : axes) {
      EXPECT_NEAR(a[0].x, a[1].x, 1e-14) << i;
      EXPECT_NEAR(a[0].y, a[1].y, 1e-14) << i;
      EXPECT_NEAR(a[0].z, a[1].z, 1e-14) << i;
    }
    const double axis_z = g.neck_offset_z_m + g.head_offset_z_m - g.pitch_axis_below_head_m;
    const Vec3 o = Vec3{0, 0, g.torso_height_m} + torso(Vec3{0, 0, axis_z} + head({0, 0, g.pitch_axis_below_head_m}));
    EXPECT_NEAR(c.origin.x, o.x, 1e-14) << i;
    EXPECT_NEAR(c.origin.y, o.y, 1e-14) << i;
    EXPECT_NEAR(c.origin.z, o.z, 1e-14) << i;
  }
}

// SimSpark's head pitches about hj2's anchor, 0.005 m below the head centre
// (naoneckhead.rsg), not about the neck: pitching the head by 15 degrees
// moves the camera 1.3 mm forward, not 17 mm.
TEST(Camera, TheHeadPitchesAboutTheAnchorJustBelowItsCentre) {
  const CameraGeometry g;
  const CameraPose level = ComputeCameraPose(g, {}, 0, 0);
  const double p = -15 * kDegToRad;  // looking down
  const CameraPose down = ComputeCameraPose(g, {}, 0, p);
  EXPECT_NEAR(down.origin.x - level.origin.x, 0.005 * std::sin(-p), 1e-12);
  EXPECT_NEAR(level.origin.z - down.origin.z, 0.005 * (1 - std::cos(p)), 1e-12);
  // with the neck yawed the head still turns about the torso's vertical axis
  const CameraPose turned = ComputeCameraPose(g, {}, 0.8, p);
  EXPECT_NEAR(std::hypot(turned.origin.x, turned.origin.y), 0.005 * std::sin(-p), 1e-12);
}

}  // namespace
}  // namespace ka::sim
