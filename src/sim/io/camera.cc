#include "sim/io/camera.h"

#include <cmath>

namespace ka::sim {

namespace {

// A 3x3 rotation, rows r[i].
struct Rot3 {
  double m[3][3];
  Vec3 operator*(Vec3 v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  Rot3 operator*(const Rot3& o) const {
    Rot3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m[i][0] * o.m[0][j] + m[i][1] * o.m[1][j] + m[i][2] * o.m[2][j];
    return r;
  }
};
Rot3 Rx(double a) {
  const double c = Cos(a), s = Sin(a);
  return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
}
Rot3 Ry(double a) {
  const double c = Cos(a), s = Sin(a);
  return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
}
Rot3 Rz(double a) {
  const double c = Cos(a), s = Sin(a);
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

}  // namespace

CameraPose ComputeCameraPose(const CameraGeometry& g, const TorsoOrientation& torso, double neck_yaw_rad,
                             double neck_pitch_rad) {
  // torso relative to the walking frame: yaw, then pitch, then roll (a
  // torso-frame vector is rolled first)
  const Rot3 torso_rot = Rz(torso.yaw_rad) * (Ry(torso.pitch_rad) * Rx(torso.roll_rad));
  // head relative to the torso: neck yaw about z, then pitch (looking up is
  // positive, i.e. a negative rotation about the lateral y axis)
  const Rot3 head_rot = Rz(neck_yaw_rad) * Ry(-neck_pitch_rad);
  const Rot3 cam = torso_rot * head_rot;
  CameraPose c;
  const Vec3 head_in_torso = Vec3{0, 0, g.neck_offset_z_m} + head_rot * Vec3{0, 0, g.head_offset_z_m};
  c.origin = Vec3{0, 0, g.torso_height_m} + torso_rot * head_in_torso;
  c.fwd = {cam.m[0][0], cam.m[1][0], cam.m[2][0]};
  c.left = {cam.m[0][1], cam.m[1][1], cam.m[2][1]};
  c.up = {cam.m[0][2], cam.m[1][2], cam.m[2][2]};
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
