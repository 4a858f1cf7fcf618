#include "sim/io/camera.h"

#include <cmath>

namespace ka::sim {

namespace {

// The camera of a torso whose centre is `centre_z` above the walking frame's origin; `torso_up`
// gets the torso's up axis in the walking frame.
CameraPose OnTorso(const CameraGeometry& g, const TorsoOrientation& torso, double neck_yaw_rad, double neck_pitch_rad,
                   double centre_z, Vec3* torso_up) {
  // torso relative to the walking frame: T = Rz(yaw) Ry(pitch) Rx(roll) (a
  // torso-frame vector is rolled first), written out
  double sr, cr, sp, cp, sy, cy;
  SinCos(torso.roll_rad, &sr, &cr);
  SinCos(torso.pitch_rad, &sp, &cp);
  SinCos(torso.yaw_rad, &sy, &cy);
  const double t00 = cy * cp, t01 = cy * sp * sr - sy * cr, t02 = cy * sp * cr + sy * sr;
  const double t10 = sy * cp, t11 = sy * sp * sr + cy * cr, t12 = sy * sp * cr - cy * sr;
  const double t20 = -sp, t21 = cp * sr, t22 = cp * cr;
  // head relative to the torso: H = Rz(neck yaw) Ry(-neck pitch) (looking
  // up is positive, a negative rotation about the lateral y axis)
  double sa, ca, sb, cb;
  SinCos(neck_yaw_rad, &sa, &ca);
  SinCos(-neck_pitch_rad, &sb, &cb);
  const double h00 = ca * cb, h01 = -sa, h02 = ca * sb;
  const double h10 = sa * cb, h11 = ca, h12 = sa * sb;
  const double h20 = -sb, h22 = cb;  // h21 = 0
  // the camera axes are the columns of T H
  CameraPose c;
  c.fwd = {t00 * h00 + t01 * h10 + t02 * h20, t10 * h00 + t11 * h10 + t12 * h20, t20 * h00 + t21 * h10 + t22 * h20};
  c.left = {t00 * h01 + t01 * h11, t10 * h01 + t11 * h11, t20 * h01 + t21 * h11};
  c.up = {t00 * h02 + t01 * h12 + t02 * h22, t10 * h02 + t11 * h12 + t12 * h22, t20 * h02 + t21 * h12 + t22 * h22};
  // the camera centre: the pitch axis above the torso centre (on the yaw
  // axis), then the head centre along the head's z from it
  const double a = g.pitch_axis_below_head_m;
  const Vec3 head{h02 * a, h12 * a, g.neck_offset_z_m + g.head_offset_z_m - a + h22 * a};
  c.origin = {t00 * head.x + t01 * head.y + t02 * head.z, t10 * head.x + t11 * head.y + t12 * head.z,
              centre_z + t20 * head.x + t21 * head.y + t22 * head.z};
  *torso_up = {t02, t12, t22};
  return c;
}

}  // namespace

CameraPose ComputeCameraPose(const CameraGeometry& g, const TorsoOrientation& torso, double neck_yaw_rad,
                             double neck_pitch_rad) {
  Vec3 up;
  return OnTorso(g, torso, neck_yaw_rad, neck_pitch_rad, g.torso_height_m, &up);
}

CameraPose ComputeLyingCameraPose(const CameraGeometry& g, const TorsoOrientation& torso, double neck_yaw_rad,
                                  double neck_pitch_rad, double offset_m, double height_m) {
  Vec3 up;
  CameraPose c = OnTorso(g, torso, neck_yaw_rad, neck_pitch_rad, height_m, &up);
  // the torso centre offset_m along the horizontal part of its up axis
  const double n = std::hypot(up.x, up.y);
  const double k = n > 1e-9 ? offset_m / n : 0.0;
  c.origin.x += up.x * k;
  c.origin.y += up.y * k;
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

Vec3 CameraToWalkAtHeight(const CameraPose& cam, const Spherical& s, double z_m, double max_steep) {
  const Vec3 w = CameraToWalk(cam, s);
  const double dx = w.x - cam.origin.x, dy = w.y - cam.origin.y, dz = z_m - cam.origin.z;
  const double ray_h = std::sqrt(dx * dx + dy * dy);
  const double h2 = s.distance * s.distance - dz * dz;
  if (ray_h < 1e-9 || h2 <= 0 || std::abs(dz) > max_steep * std::sqrt(h2)) return w;
  const double k = std::sqrt(h2) / ray_h;
  return {cam.origin.x + k * dx, cam.origin.y + k * dy, z_m};
}

CameraPose ToField(const CameraPose& c, const Pose2& robot) {
  // one rotation about z for the origin and the three axes
  double sn, cs;
  SinCos(robot.theta, &sn, &cs);
  auto rot = [&](Vec3 v) { return Vec3{cs * v.x - sn * v.y, sn * v.x + cs * v.y, v.z}; };
  CameraPose f;
  f.origin = rot(c.origin) + Vec3{robot.p.x, robot.p.y, 0};
  f.fwd = rot(c.fwd);
  f.left = rot(c.left);
  f.up = rot(c.up);
  return f;
}

}  // namespace ka::sim
