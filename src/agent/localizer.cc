#include "agent/localizer.h"

#include <algorithm>
#include <cmath>

namespace ka::agent {

Status LocalizerParams::Validate() const {
  if (!(fall_sd_xy_m >= 0 && fall_sd_theta_rad >= 0)) return Status::Error("localizer.fall_sd_* must not be negative");
  if (!(relocalize_min_separation_m > 0 && relocalize_after_gated_frames >= 1 && relocalize_sd_xy_m > 0 &&
        relocalize_sd_theta_rad > 0))
    return Status::Error("localizer.relocalize_* must be positive");
  return Status::Ok();
}

void Describe(LocalizerParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "localizer");
  r.Add("odo_sd_rel", &p.odo_sd_rel, "1", "relative sd of odometry per cycle", "ours: robot.motion_scale_sd plus drift", {0, 1});
  r.Add("odo_sd_abs_m", &p.odo_sd_abs_m, "m", "sd per cycle added to each translation", "ours", {0, 1});
  r.Add("odo_sd_theta_rad", &p.odo_sd_theta_rad, "rad", "sd per cycle of the heading increment", "ours", {0, 1});
  r.Add("meas_sd_range_rel", &p.meas_sd_range_rel, "1", "landmark range sd relative to its distance", "ours", {0, 1});
  r.Add("meas_sd_bearing_standing_rad", &p.meas_sd_bearing_standing_rad, "rad", "landmark bearing sd, standing", "ours: vision 0.15 deg + IMU 0.2 deg", {1e-5, 1});
  r.Add("meas_sd_bearing_walking_rad", &p.meas_sd_bearing_walking_rad, "rad", "landmark bearing sd, walking", "ours: sway the IMU misses", {1e-5, 1});
  r.Add("meas_sd_abs_m", &p.meas_sd_abs_m, "m", "floor of the landmark position sd", "ours", {1e-4, 10});
  r.Add("gate_sigma", &p.gate_sigma, "1", "landmarks beyond this many sd are ignored", "ours", {0.5, 100});
  r.Add("max_landmark_distance_m", &p.max_landmark_distance_m, "m", "farther landmarks are ignored (the live agent: simspark.max_landmark_distance_m)", "ours", {0.5, 100});
  r.Add("fall_sd_xy_m", &p.fall_sd_xy_m, "m", "after a fall the position sd is raised to at least this (0: off; the live agent: simspark.fall_sd_xy_m)", "ours", {0, 10});
  r.Add("fall_sd_theta_rad", &p.fall_sd_theta_rad, "rad", "after a fall the heading sd is raised to at least this (0: off; the live agent: simspark.fall_sd_theta_rad)", "ours", {0, 4});
  r.Add("landmarks_while_fallen", &p.landmarks_while_fallen, "correct the pose with landmarks seen while fallen (the live agent: simspark.landmarks_while_fallen)",
        "ours: off, a lying robot's camera is not where the upright camera model puts it; was on until 0.6.4, when the embedded robot was blind while down");
  r.Add("relocalize", &p.relocalize, "after a fall or a run of gated frames, the pose is solved anew from two landmarks of one frame (the live agent: simspark.relocalize)", "ours");
  r.Add("relocalize_min_separation_m", &p.relocalize_min_separation_m, "m", "re-localisation: the landmark pair observed at least this far apart", "ours", {0.1, 100});
  r.Add("relocalize_after_gated_frames", &p.relocalize_after_gated_frames, "frames", "re-localisation after this many frames in a row with every landmark gated out", "ours", {1, 1000});
  r.Add("relocalize_sd_xy_m", &p.relocalize_sd_xy_m, "m", "re-localisation: the solved pose's position sd", "ours", {0.001, 10});
  r.Add("relocalize_sd_theta_rad", &p.relocalize_sd_theta_rad, "rad", "re-localisation: the solved pose's heading sd", "ours", {0.001, 4});
  r.Add("landmarks_by_distance", &p.landmarks_by_distance,
        "landmarks placed at their measured distance and the field's height, on the percept's horizontal bearing, instead of along the believed camera's ray",
        "ours; measured better in both worlds (docs/calibration.md, 0.6.3); was off");
  r.Add("landmarks_while_busy", &p.landmarks_while_busy, "correct the pose with landmarks seen while a kick or a get-up runs (the live agent: simspark.landmarks_while_busy)", "ours");
}

FieldKnowledge MakeFieldKnowledge(double length_m, double width_m, double goal_width_m, double goal_height_m) {
  const double hx = length_m / 2, hy = width_m / 2, gy = goal_width_m / 2;
  FieldKnowledge f;
  f.landmarks = {Vec3{-hx, hy, 0},           Vec3{-hx, -hy, 0},           Vec3{hx, hy, 0},
                 Vec3{hx, -hy, 0},           Vec3{-hx, gy, goal_height_m}, Vec3{-hx, -gy, goal_height_m},
                 Vec3{hx, gy, goal_height_m}, Vec3{hx, -gy, goal_height_m}};
  return f;
}

void Localizer::Reset(const Pose2& pose, double sd_xy, double sd_th) {
  pose_ = pose;
  for (auto& row : P_)
    for (double& v : row) v = 0;
  P_[0][0] = P_[1][1] = sd_xy * sd_xy;
  P_[2][2] = sd_th * sd_th;
}

void Localizer::Inflate(double sd_xy, double sd_th) {
  relocalize_due_ = p_.relocalize;
  const double vxy = sd_xy * sd_xy, vth = sd_th * sd_th;
  const double v[3] = {std::max(P_[0][0], vxy), std::max(P_[1][1], vxy), std::max(P_[2][2], vth)};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P_[i][j] = i == j ? v[i] : 0.0;
}

void Localizer::Predict(const sim::Odometry& odo) {
  double s, c;
  SinCos(pose_.theta, &s, &c);
  // pose update in the field frame
  pose_.p.x += c * odo.dx_m - s * odo.dy_m;
  pose_.p.y += s * odo.dx_m + c * odo.dy_m;
  pose_.theta = NormalizeAngle(pose_.theta + odo.dtheta_rad);
  // covariance: F P F^T + Q, F = d(pose')/d(pose)
  const double f02 = -s * odo.dx_m - c * odo.dy_m, f12 = c * odo.dx_m - s * odo.dy_m;
  double FP[3][3];
  for (int j = 0; j < 3; ++j) {
    FP[0][j] = P_[0][j] + f02 * P_[2][j];
    FP[1][j] = P_[1][j] + f12 * P_[2][j];
    FP[2][j] = P_[2][j];
  }
  double N[3][3];
  for (int i = 0; i < 3; ++i) {
    N[i][0] = FP[i][0] + FP[i][2] * f02;
    N[i][1] = FP[i][1] + FP[i][2] * f12;
    N[i][2] = FP[i][2];
  }
  // a standing robot barely drifts; a walking one slips and drifts
  const double step = Norm(Vec2{odo.dx_m, odo.dy_m});
  walking_ = step > 1e-3 || std::abs(odo.dtheta_rad) > 2e-3;
  const double idle = walking_ ? 1.0 : 0.05;
  const double q_xy = std::pow(p_.odo_sd_rel * step + p_.odo_sd_abs_m * idle, 2);
  const double q_th = std::pow(p_.odo_sd_rel * std::abs(odo.dtheta_rad) + p_.odo_sd_theta_rad * idle, 2);
  N[0][0] += q_xy;
  N[1][1] += q_xy;
  N[2][2] += q_th;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P_[i][j] = 0.5 * (N[i][j] + N[j][i]);
}

bool Localizer::CorrectOne(Vec2 z, Vec2 L, double sd_range, double sd_cross) {
  // h(pose) = R(-theta) (L - p)
  double s, c;
  SinCos(pose_.theta, &s, &c);
  const Vec2 d = L - pose_.p;
  const Vec2 h{c * d.x + s * d.y, -s * d.x + c * d.y};
  // Jacobian rows for hx, hy w.r.t. (x, y, theta)
  const double H[2][3] = {{-c, -s, -s * d.x + c * d.y}, {s, -c, -c * d.x - s * d.y}};
  double PHt[3][2];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 2; ++k) PHt[i][k] = P_[i][0] * H[k][0] + P_[i][1] * H[k][1] + P_[i][2] * H[k][2];
  double S[2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) S[a][b] = H[a][0] * PHt[0][b] + H[a][1] * PHt[1][b] + H[a][2] * PHt[2][b];
  // measurement covariance: range along the line of sight, bearing across it
  double sb, cb;
  SinCos(Heading(z), &sb, &cb);
  const double vr = sd_range * sd_range, vc = sd_cross * sd_cross;
  S[0][0] += cb * cb * vr + sb * sb * vc;
  S[1][1] += sb * sb * vr + cb * cb * vc;
  S[0][1] += cb * sb * (vr - vc);
  S[1][0] += cb * sb * (vr - vc);
  const double det = S[0][0] * S[1][1] - S[0][1] * S[1][0];
  if (!(det > 0)) return false;
  const double Si[2][2] = {{S[1][1] / det, -S[0][1] / det}, {-S[1][0] / det, S[0][0] / det}};
  const Vec2 innov = z - h;
  // gate on the Mahalanobis distance
  const double m2 = innov.x * (Si[0][0] * innov.x + Si[0][1] * innov.y) + innov.y * (Si[1][0] * innov.x + Si[1][1] * innov.y);
  if (m2 > p_.gate_sigma * p_.gate_sigma) return false;
  double K[3][2];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 2; ++k) K[i][k] = PHt[i][0] * Si[0][k] + PHt[i][1] * Si[1][k];
  pose_.p.x += K[0][0] * innov.x + K[0][1] * innov.y;
  pose_.p.y += K[1][0] * innov.x + K[1][1] * innov.y;
  pose_.theta = NormalizeAngle(pose_.theta + K[2][0] * innov.x + K[2][1] * innov.y);
  // P = (I - K H) P
  double N[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double kh_p = 0;
      for (int m = 0; m < 3; ++m) kh_p += (K[i][0] * H[0][m] + K[i][1] * H[1][m]) * P_[m][j];
      N[i][j] = P_[i][j] - kh_p;
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P_[i][j] = 0.5 * (N[i][j] + N[j][i]);
  ++corrections_;
  return true;
}

Vec2 Localizer::PlaceLandmark(const sim::LandmarkPercept& lm, const sim::CameraPose& camera) const {
  const Spherical sph = sim::ToSpherical(lm.polar);
  const Vec3 w = p_.landmarks_by_distance
                     ? sim::CameraToWalkAtHeight(camera, sph, field_.landmarks[static_cast<int>(lm.id)].z, p_.by_distance_max_steep)
                     : sim::CameraToWalk(camera, sph);
  return {w.x, w.y};
}

Localizer::Observations Localizer::Observe(const sim::VisionFrame& frame, const sim::CameraPose& camera) const {
  Observations o;
  for (const auto& lm : frame.landmarks) {
    if (lm.polar.distance_m > p_.max_landmark_distance_m || o.n == sim::kNumLandmarks) continue;
    const Vec3 L = field_.landmarks[static_cast<int>(lm.id)];
    o.at[static_cast<std::size_t>(o.n++)] = {PlaceLandmark(lm, camera), {L.x, L.y}};
  }
  return o;
}

std::optional<Pose2> Localizer::SolveFromFrame(const sim::VisionFrame& frame, const sim::CameraPose& camera) const {
  const Observations o = Observe(frame, camera);
  // the pair farthest apart fixes the heading best
  double best = p_.relocalize_min_separation_m;
  std::optional<Pose2> out;
  for (int i = 0; i < o.n; ++i)
    for (int j = i + 1; j < o.n; ++j) {
      const Observation &a = o.at[static_cast<std::size_t>(i)], &b = o.at[static_cast<std::size_t>(j)];
      const Vec2 dz = b.z - a.z, dl = b.landmark - a.landmark;
      const double sep = Norm(dz);
      if (sep < best) continue;
      best = sep;
      // the rotation taking the observed pair onto the field's, then the translation (both ends averaged)
      const double theta = NormalizeAngle(Heading(dl) - Heading(dz));
      out = Pose2{0.5 * (a.landmark + b.landmark) - Rotate(0.5 * (a.z + b.z), theta), theta};
    }
  return out;
}

void Localizer::Correct(const sim::VisionFrame& frame, const sim::CameraPose& camera) {
  if (relocalize_due_) {
    if (auto pose = SolveFromFrame(frame, camera)) {
      Reset(*pose, p_.relocalize_sd_xy_m, p_.relocalize_sd_theta_rad);
      relocalize_due_ = false;
      gated_frames_ = 0;
      ++relocalizations_;
    }
  }
  const Observations o = Observe(frame, camera);
  const double bearing_sd = walking_ ? p_.meas_sd_bearing_walking_rad : p_.meas_sd_bearing_standing_rad;
  int used = 0;
  for (int i = 0; i < o.n; ++i) {
    const Observation& ob = o.at[static_cast<std::size_t>(i)];
    const double d = Norm(ob.z);
    used += CorrectOne(ob.z, ob.landmark, p_.meas_sd_abs_m + p_.meas_sd_range_rel * d, p_.meas_sd_abs_m + bearing_sd * d);
  }
  // a belief that rejects every landmark it sees, frame after frame, is lost
  if (o.n >= 2 && used == 0) {
    if (++gated_frames_ >= p_.relocalize_after_gated_frames && p_.relocalize) relocalize_due_ = true;
  } else if (used > 0) {
    gated_frames_ = 0;
  }
}

}  // namespace ka::agent
