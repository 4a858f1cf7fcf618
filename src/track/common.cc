#include "track/common.h"

namespace ka::track {

Cov2 FrameStep::Covariance(const Cov2& k) const {
  // A = [c s; -s c]; A K A^T written out
  const double cc = c * c, ss = s * s, cs = c * s;
  return {cc * k.xx + 2 * cs * k.xy + ss * k.yy,  //
          cs * (k.yy - k.xx) + (cc - ss) * k.xy,  //
          ss * k.xx - 2 * cs * k.xy + cc * k.yy};
}

namespace {

// rotate diag(sr^2, sc^2) from the direction (c, s) into the torso axes
Cov2 RotatedDiagonal(double c, double s, double sigma_range_m, double sigma_cross_m) {
  const double r2 = sigma_range_m * sigma_range_m, x2 = sigma_cross_m * sigma_cross_m;
  return {c * c * r2 + s * s * x2, c * s * (r2 - x2), s * s * r2 + c * c * x2};
}

}  // namespace

Cov2 PolarCovariance(double bearing_rad, double sigma_range_m, double sigma_cross_m) {
  double s, c;
  SinCos(bearing_rad, &s, &c);
  return RotatedDiagonal(c, s, sigma_range_m, sigma_cross_m);
}

Cov2 PolarCovarianceAt(Vec2 pos_m, double sigma_range_m, double sigma_cross_m) {
  const double r = std::sqrt(pos_m.x * pos_m.x + pos_m.y * pos_m.y);
  if (!(r > 0)) return RotatedDiagonal(1, 0, sigma_range_m, sigma_cross_m);
  return RotatedDiagonal(pos_m.x / r, pos_m.y / r, sigma_range_m, sigma_cross_m);
}

BallMeasurement MakeBallMeasurement(Vec2 pos_m, double sigma_range_m, double sigma_cross_m) {
  BallMeasurement z;
  z.pos_m = pos_m;
  z.range_m = Norm(pos_m);
  z.bearing_rad = Heading(pos_m);
  z.sigma_range_m = sigma_range_m;
  z.sigma_cross_m = sigma_cross_m;
  return z;
}

bool IsFinite(const Motion& m) {
  return std::isfinite(m.dx_m) && std::isfinite(m.dy_m) && std::isfinite(m.dtheta_rad);
}

bool IsFinite(const BallMeasurement& z) {
  // the fields a tracker reads; the velocity only when it is present
  if (!std::isfinite(z.pos_m.x) || !std::isfinite(z.pos_m.y)) return false;
  if (!std::isfinite(z.sigma_range_m) || !std::isfinite(z.sigma_cross_m)) return false;
  if (z.has_velocity && (!std::isfinite(z.vel_mps.x) || !std::isfinite(z.vel_mps.y))) return false;
  return true;
}

bool Diverged(const GuardedState& s, const DivergenceParams& p) {
  // written so that a NaN anywhere fails a comparison and counts as divergence
  const bool pos_ok = std::abs(s.pos_m.x) <= p.max_position_m && std::abs(s.pos_m.y) <= p.max_position_m;
  const bool vel_ok = std::abs(s.vel_mps.x) <= p.max_speed_mps && std::abs(s.vel_mps.y) <= p.max_speed_mps;
  const bool pvar_ok = s.var_px >= 0 && s.var_px <= p.max_pos_variance_m2 && s.var_py >= 0 &&
                       s.var_py <= p.max_pos_variance_m2;
  const bool vvar_ok = s.var_vx >= 0 && s.var_vx <= p.max_vel_variance_m2ps2 && s.var_vy >= 0 &&
                       s.var_vy <= p.max_vel_variance_m2ps2;
  return !(pos_ok && vel_ok && pvar_ok && vvar_ok);
}

}  // namespace ka::track
