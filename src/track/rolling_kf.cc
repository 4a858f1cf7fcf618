#include "track/rolling_kf.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "track/common.h"

namespace ka::track {
namespace {

using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;
using Mat2 = Eigen::Matrix2d;
using Eigen::Map;

Mat2 ToMat(const double r[3]) {
  Mat2 m;
  m << r[0], r[1], r[1], r[2];
  return m;
}

// inverse of a symmetric 2x2; false when it is not positive definite
bool InverseSpd(const Mat2& s, Mat2* inv) {
  const double det = s(0, 0) * s(1, 1) - s(0, 1) * s(1, 0);
  if (!(det > 0) || !(s(0, 0) > 0)) return false;
  *inv << s(1, 1) / det, -s(0, 1) / det, -s(1, 0) / det, s(0, 0) / det;
  return true;
}

// a linear update of the block [off, off+2) of the state with a 2-D
// measurement y of covariance r; the covariance stays symmetric
bool UpdateBlock(Map<Vec4>& x, Map<Mat4>& p, int off, const Eigen::Vector2d& z, const Mat2& r) {
  const Eigen::Vector2d innov = z - x.segment<2>(off);
  const Mat2 s = p.block<2, 2>(off, off) + r;
  Mat2 s_inv;
  if (!InverseSpd(s, &s_inv)) return false;
  const Eigen::Matrix<double, 4, 2> k = p.middleCols<2>(off) * s_inv;
  x += k * innov;
  // P - K S K^T, the optimal-gain form of (I - KH) P (I - KH)^T + K R K^T
  p -= k * s * k.transpose();
  p = 0.5 * (p + p.transpose()).eval();
  return true;
}

}  // namespace

RollingKf::RollingKf(const RollingKfParams& p, const DivergenceParams& d) : params_(p), guard_(d) {}

void RollingKf::Reset() {
  valid_ = false;
  std::fill(std::begin(x_), std::end(x_), 0.0);
  std::fill(std::begin(cov_), std::end(cov_), 0.0);
  gated_run_ = 0;
  pending_ = false;
  since_update_s_ = 0;
}

void RollingKf::DivergenceReset() {
  Reset();
  ++stats_.divergence_resets;
}

bool RollingKf::Diverged() const {
  const Map<const Mat4> p(cov_);
  if (!p.allFinite()) return true;
  return track::Diverged({{x_[0], x_[1]}, {x_[2], x_[3]}, p(0, 0), p(1, 1), p(2, 2), p(3, 3)}, guard_);
}

void RollingKf::Predict(const Motion& motion, double dt_s) {
  if (!valid_) return;
  if (!IsFinite(motion) || !std::isfinite(dt_s) || dt_s < 0) return DivergenceReset();

  // the decay factors, recomputed only when dt changes
  if (dt_s != cached_dt_) {
    const double k = params_.decay_per_s;
    cached_dt_ = dt_s;
    b_ = std::exp(-k * dt_s);
    a_ = k > 1e-12 ? -std::expm1(-k * dt_s) / k : dt_s;
  }
  const FrameStep f(motion);
  const double c = f.c, s = f.s, a = a_, b = b_;

  // state: roll and decay in the previous frame, then change frame
  Map<Vec4> x(x_);
  const Vec2 p = f.Point({x[0] + a * x[2], x[1] + a * x[3]});
  const Vec2 v = f.Direction({b * x[2], b * x[3]});
  x << p.x, p.y, v.x, v.y;

  // covariance: F = T A with A = [I aI; 0 bI], T = blockdiag(R, R)
  Mat4 fm;
  fm << c, s, a * c, a * s,  //
      -s, c, -a * s, a * c,  //
      0, 0, b * c, b * s,    //
      0, 0, -b * s, b * c;
  Map<Mat4> pm(cov_);
  Mat4 np = fm * pm * fm.transpose();

  // white acceleration (isotropic, so the frame does not matter)
  const double q = params_.accel_sigma_mps2 * params_.accel_sigma_mps2;
  const double dt2 = dt_s * dt_s;
  const double qpp = q * dt2 * dt2 / 4, qpv = q * dt2 * dt_s / 2, qvv = q * dt2;
  np(0, 0) += qpp;
  np(1, 1) += qpp;
  np(0, 2) += qpv;
  np(2, 0) += qpv;
  np(1, 3) += qpv;
  np(3, 1) += qpv;
  np(2, 2) += qvv;
  np(3, 3) += qvv;

  // odometry error: translation shifts the ball, rotation swings it around
  const double st = params_.odo_trans_noise_frac * Norm(f.d);
  np(0, 0) += st * st;
  np(1, 1) += st * st;
  const double sr = params_.odo_rot_noise_frac * std::abs(motion.dtheta_rad);
  const Vec4 j(x[1], -x[0], x[3], -x[2]);
  np.noalias() += (sr * sr) * j * j.transpose();
  pm = 0.5 * (np + np.transpose());

  since_update_s_ += dt_s;

  // a pending gated measurement travels with the frame
  if (pending_) {
    pending_pos_ = f.Point(pending_pos_);
    const Cov2 r = f.Covariance({pending_r_[0], pending_r_[1], pending_r_[2]});
    pending_r_[0] = r.xx;
    pending_r_[1] = r.xy;
    pending_r_[2] = r.yy;
    pending_age_s_ += dt_s;
  }

  if (Diverged()) DivergenceReset();
}

void RollingKf::Initialise(const BallMeasurement& z, const double r[3]) {
  // position from the measurement; velocity 0 unless a teammate sent one
  Map<Vec4> x(x_);
  Map<Mat4> p(cov_);
  p.setZero();
  p.topLeftCorner<2, 2>() = ToMat(r);
  if (z.from_teammate && z.has_velocity) {
    x << z.pos_m.x, z.pos_m.y, z.vel_mps.x, z.vel_mps.y;
    p(2, 2) = p(3, 3) = params_.comm_vel_sigma_mps * params_.comm_vel_sigma_mps;
  } else {
    x << z.pos_m.x, z.pos_m.y, 0, 0;
    p(2, 2) = p(3, 3) = params_.init_vel_sigma_mps * params_.init_vel_sigma_mps;
  }
  valid_ = true;
  gated_run_ = 0;
  pending_ = false;
  since_update_s_ = 0;
}

void RollingKf::Reinitialise(const BallMeasurement& z, const double r[3]) {
  const double tau = pending_age_s_;
  if (!pending_ || !(tau > 0) || (z.from_teammate && z.has_velocity)) return Initialise(z, r);

  // the velocity that rolls the ball from the pending measurement to this one
  // in tau: displacement = v0 (1 - e^{-k tau}) / k, now v = v0 e^{-k tau}
  const double k = params_.decay_per_s;
  const double g = k > 1e-12 ? k * std::exp(-k * tau) / -std::expm1(-k * tau) : 1.0 / tau;
  const Vec2 vel = (z.pos_m - pending_pos_) * g;
  Map<Vec4> x(x_);
  Map<Mat4> p(cov_);
  x << z.pos_m.x, z.pos_m.y, vel.x, vel.y;

  // v = g (z - zp): Cov(p, v) = g R, Cov(v, v) = g^2 (R + Rp)
  const Mat2 rz = ToMat(r), rp = ToMat(pending_r_);
  p.setZero();
  p.topLeftCorner<2, 2>() = rz;
  p.block<2, 2>(0, 2) = g * rz;
  p.block<2, 2>(2, 0) = g * rz;
  p.bottomRightCorner<2, 2>() = g * g * (rz + rp);
  valid_ = true;
  gated_run_ = 0;
  pending_ = false;
  since_update_s_ = 0;
}

void RollingKf::Update(const BallMeasurement& z) {
  if (!IsFinite(z)) {
    if (valid_) Reset();
    ++stats_.divergence_resets;
    return;
  }

  // the measurement covariance: polar shape, floored sds
  double floor = params_.meas_sigma_floor_m;
  if (z.from_teammate) floor = std::max(floor, params_.comm_sigma_floor_m);
  const double sr = std::max(std::abs(z.sigma_range_m), floor);
  const double sc = std::max(std::abs(z.sigma_cross_m), floor);
  const Cov2 rc = PolarCovarianceAt(z.pos_m, sr, sc);
  const double r[3] = {rc.xx, rc.xy, rc.yy};

  // the first measurement initialises
  if (!valid_) {
    Initialise(z, r);
    ++stats_.updates;
    if (Diverged()) DivergenceReset();
    return;
  }

  // gate on the squared Mahalanobis innovation
  Map<Vec4> x(x_);
  Map<Mat4> p(cov_);
  const Eigen::Vector2d zp(z.pos_m.x, z.pos_m.y);
  const Eigen::Vector2d innov = zp - x.head<2>();
  Mat2 s_inv;
  if (!InverseSpd(p.topLeftCorner<2, 2>() + ToMat(r), &s_inv)) return DivergenceReset();
  const double d2 = innov.dot(s_inv * innov);
  // a camera ball far from the prediction is a new ball (a kick we could not
  // follow, the trainer): SimSpark sends no false percepts, so start over now
  if (!(d2 <= params_.gate_chi2) && !z.from_teammate && params_.jump_distance_m > 0 &&
      innov.norm() > params_.jump_distance_m) {
    ++stats_.rejected;
    Reinitialise(z, r);
    ++stats_.jump_resets;
    ++stats_.updates;
    if (Diverged()) DivergenceReset();
    return;
  }
  if (!(d2 <= params_.gate_chi2) && !z.from_teammate && params_.kick_sigma_mps > 0) {
    // the kick model: an unknown velocity change since the last update
    const double q = params_.kick_sigma_mps * params_.kick_sigma_mps, tau = since_update_s_;
    Mat4 pk = p;
    pk.topLeftCorner<2, 2>() += Mat2::Identity() * (q * tau * tau);
    pk.block<2, 2>(0, 2) += Mat2::Identity() * (q * tau);
    pk.block<2, 2>(2, 0) += Mat2::Identity() * (q * tau);
    pk.bottomRightCorner<2, 2>() += Mat2::Identity() * q;
    Mat2 sk_inv;
    if (InverseSpd(pk.topLeftCorner<2, 2>() + ToMat(r), &sk_inv) && innov.dot(sk_inv * innov) <= params_.gate_chi2) {
      p = pk;
      if (!UpdateBlock(x, p, 0, zp, ToMat(r))) return DivergenceReset();
      ++stats_.kick_updates;
      ++stats_.updates;
      gated_run_ = 0;
      pending_ = false;
      since_update_s_ = 0;
      if (Diverged()) DivergenceReset();
      return;
    }
  }
  if (!(d2 <= params_.gate_chi2)) {
    ++stats_.rejected;
    ++gated_run_;
    if (gated_run_ >= params_.jump_confirm) {
      // consecutive rejections: the ball was kicked or pushed
      Reinitialise(z, r);
      ++stats_.jump_resets;
      ++stats_.updates;
      if (Diverged()) DivergenceReset();
      return;
    }
    // remember it for the velocity of a confirmed jump
    pending_ = true;
    pending_pos_ = z.pos_m;
    std::copy(r, r + 3, pending_r_);
    pending_age_s_ = 0;
    return;
  }
  gated_run_ = 0;
  pending_ = false;
  since_update_s_ = 0;

  // position update, then a teammate's velocity as a second measurement
  if (!UpdateBlock(x, p, 0, zp, ToMat(r))) return DivergenceReset();
  if (z.from_teammate && z.has_velocity) {
    const double sv2 = params_.comm_vel_sigma_mps * params_.comm_vel_sigma_mps;
    const Mat2 rv = Mat2::Identity() * sv2;
    if (!UpdateBlock(x, p, 2, {z.vel_mps.x, z.vel_mps.y}, rv)) return DivergenceReset();
  }
  ++stats_.updates;
  if (Diverged()) DivergenceReset();
}

BallEstimate RollingKf::Estimate() const {
  if (!valid_) return {};
  const Map<const Mat4> p(cov_);
  return BallEstimate{true, {x_[0], x_[1]}, {x_[2], x_[3]}, p(0, 0), p(1, 1), p(0, 1)};
}

std::unique_ptr<BallTracker> RollingKf::Clone() const { return std::make_unique<RollingKf>(params_, guard_); }

}  // namespace ka::track
