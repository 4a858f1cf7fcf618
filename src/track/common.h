// Small pieces every tracker shares: moving a point into the next torso
// frame, the polar shape of a measurement's covariance, building a
// consistent BallMeasurement, and the divergence guard.
#pragma once

#include <cmath>

#include "geometry/geometry.h"
#include "track/params.h"
#include "track/tracker.h"

namespace ka::track {

// A symmetric 2x2 covariance.
struct Cov2 {
  double xx = 0;
  double xy = 0;
  double yy = 0;
};

// The frame change of one Motion, with its sine and cosine computed once.
// A point p of the previous torso frame is, in the new one,
// R(-dtheta) (p - d); a velocity (a direction) is R(-dtheta) v.
struct FrameStep {
  explicit FrameStep(const Motion& m) : d{m.dx_m, m.dy_m} { SinCos(m.dtheta_rad, &s, &c); }
  Vec2 Point(Vec2 p) const { return Direction(p - d); }
  // R(-dtheta) v = [c s; -s c] v
  Vec2 Direction(Vec2 v) const { return {c * v.x + s * v.y, -s * v.x + c * v.y}; }
  // R(-dtheta) C R(-dtheta)^T
  Cov2 Covariance(const Cov2& k) const;
  Vec2 d;
  double c;
  double s;
};

// The covariance of a measurement with sd `sigma_range_m` along the bearing
// and `sigma_cross_m` across it: Rot(b) diag(sr^2, sc^2) Rot(b)^T.
Cov2 PolarCovariance(double bearing_rad, double sigma_range_m, double sigma_cross_m);
// The same with the bearing of `pos_m` (no trigonometry; straight ahead at
// the origin).
Cov2 PolarCovarianceAt(Vec2 pos_m, double sigma_range_m, double sigma_cross_m);

// A measurement of the ball at `pos_m` (torso frame) with its polar form
// filled in consistently.
BallMeasurement MakeBallMeasurement(Vec2 pos_m, double sigma_range_m, double sigma_cross_m);

bool IsFinite(const Motion& m);
bool IsFinite(const BallMeasurement& z);

// The state a tracker reports, checked against the divergence bounds
// (non-finite values, or position, speed, variances past the bounds).
struct GuardedState {
  Vec2 pos_m;
  Vec2 vel_mps;
  double var_px = 0, var_py = 0;  // position variances (m^2)
  double var_vx = 0, var_vy = 0;  // velocity variances (m^2/s^2)
};
bool Diverged(const GuardedState& s, const DivergenceParams& p);

}  // namespace ka::track
