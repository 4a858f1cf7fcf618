#include "sim/io/camera.h"

namespace ka::sim {

// Rotation of the torso relative to the walking frame: yaw, then pitch, then
// roll (applied to a torso-frame vector in the order roll, pitch, yaw).
static Vec3 TorsoToWalk(const TorsoOrientation& t, Vec3 v) {
  return RotateZ(RotateY(RotateX(v, t.roll_rad), t.pitch_rad), t.yaw_rad);
}

CameraPose ComputeCameraPose(const CameraGeometry& g, const TorsoOrientation& torso, double neck_yaw_rad,
                             double neck_pitch_rad) {
  // head axes in the torso frame: yaw about z, then pitch (looking up is
  // positive, i.e. a negative rotation about the lateral y axis)
  auto head_axis = [&](Vec3 v) { return RotateZ(RotateY(v, -neck_pitch_rad), neck_yaw_rad); };
  const Vec3 neck{0, 0, g.neck_offset_z_m};
  const Vec3 head_in_torso = neck + head_axis({0, 0, g.head_offset_z_m});
  CameraPose c;
  c.origin = Vec3{0, 0, g.torso_height_m} + TorsoToWalk(torso, head_in_torso);
  c.fwd = TorsoToWalk(torso, head_axis({1, 0, 0}));
  c.left = TorsoToWalk(torso, head_axis({0, 1, 0}));
  c.up = TorsoToWalk(torso, head_axis({0, 0, 1}));
  return c;
}

Spherical WalkToCamera(const CameraPose& cam, Vec3 p_walk) {
  const Vec3 d = p_walk - cam.origin;
  return ToSpherical(Vec3{Dot(d, cam.fwd), Dot(d, cam.left), Dot(d, cam.up)});
}

Vec3 CameraToWalk(const CameraPose& cam, const Spherical& s) {
  const Vec3 c = FromSpherical(s);
  return cam.origin + cam.fwd * c.x + cam.left * c.y + cam.up * c.z;
}

CameraPose ToField(const CameraPose& c, const Pose2& robot) {
  auto rot = [&](Vec3 v) { return RotateZ(v, robot.theta); };
  CameraPose f;
  f.origin = rot(c.origin) + Vec3{robot.p.x, robot.p.y, 0};
  f.fwd = rot(c.fwd);
  f.left = rot(c.left);
  f.up = rot(c.up);
  return f;
}

}  // namespace ka::sim
