#include "track/ekf.h"

#include "track/common.h"

namespace ka::track {
namespace {

// constant-velocity prediction of one axis with per-cycle process noise
void PredictAxis(PaperEkf::Axis& a, double dt, double q_pos, double q_vel) {
  a.pos += a.vel * dt;
  a.p_pp = a.p_pp + 2 * dt * a.p_pv + dt * dt * a.p_vv + q_pos;
  a.p_pv = a.p_pv + dt * a.p_vv;
  a.p_vv = a.p_vv + q_vel;
}

// scalar position update with measurement variance r, Joseph form
void UpdateAxis(PaperEkf::Axis& a, double z, double r) {
  const double s = a.p_pp + r;
  const double k0 = a.p_pp / s, k1 = a.p_pv / s;
  const double innov = z - a.pos;
  a.pos += k0 * innov;
  a.vel += k1 * innov;
  // P' = (I - K H) P (I - K H)^T + K r K^T written out for H = [1 0]
  const double g = 1 - k0;
  const double pp = g * g * a.p_pp + k0 * k0 * r;
  const double pv = g * (a.p_pv - k1 * a.p_pp) + k0 * k1 * r;
  const double vv = a.p_vv - 2 * k1 * a.p_pv + k1 * k1 * a.p_pp + k1 * k1 * r;
  a.p_pp = pp;
  a.p_pv = pv;
  a.p_vv = vv;
}

}  // namespace

PaperEkf::PaperEkf(const EkfParams& p, const DivergenceParams& d) : params_(p), guard_(d) {}

void PaperEkf::Reset() {
  valid_ = false;
  x_ = Axis{};
  y_ = Axis{};
}

void PaperEkf::DivergenceReset() {
  Reset();
  ++stats_.divergence_resets;
}

bool PaperEkf::Diverged() const {
  return track::Diverged({{x_.pos, y_.pos}, {x_.vel, y_.vel}, x_.p_pp, y_.p_pp, x_.p_vv, y_.p_vv}, guard_);
}

void PaperEkf::Predict(const Motion& motion, double dt_s) {
  if (!valid_) return;
  if (!IsFinite(motion) || !std::isfinite(dt_s)) return DivergenceReset();

  // the ball model, in the previous torso frame
  PredictAxis(x_, dt_s, params_.process_noise_pos, params_.process_noise_vel);
  PredictAxis(y_, dt_s, params_.process_noise_pos, params_.process_noise_vel);

  // the frame change: position and velocity rotate, position translates
  const FrameStep f(motion);
  const Vec2 p = f.Point({x_.pos, y_.pos});
  const Vec2 v = f.Direction({x_.vel, y_.vel});
  x_.pos = p.x;
  y_.pos = p.y;
  x_.vel = v.x;
  y_.vel = v.y;

  // the exact diagonal blocks of the rotated block-diagonal covariance
  const double cc = f.c * f.c, ss = f.s * f.s;
  const Axis ox = x_, oy = y_;
  x_.p_pp = cc * ox.p_pp + ss * oy.p_pp;
  x_.p_pv = cc * ox.p_pv + ss * oy.p_pv;
  x_.p_vv = cc * ox.p_vv + ss * oy.p_vv;
  y_.p_pp = ss * ox.p_pp + cc * oy.p_pp;
  y_.p_pv = ss * ox.p_pv + cc * oy.p_pv;
  y_.p_vv = ss * ox.p_vv + cc * oy.p_vv;

  if (Diverged()) DivergenceReset();
}

void PaperEkf::Update(const BallMeasurement& z) {
  if (!IsFinite(z)) {
    if (valid_) Reset();
    ++stats_.divergence_resets;
    return;
  }
  ++stats_.updates;

  // the first measurement initialises: x = [z, 0], P = P0
  if (!valid_) {
    const double p0 = params_.p0;
    x_ = Axis{z.pos_m.x, 0, p0, p0, p0};
    y_ = Axis{z.pos_m.y, 0, p0, p0, p0};
    valid_ = true;
  } else {
    // one scalar update per axis with the paper's fixed measurement noise
    UpdateAxis(x_, z.pos_m.x, params_.measurement_noise);
    UpdateAxis(y_, z.pos_m.y, params_.measurement_noise);
  }
  if (Diverged()) DivergenceReset();
}

BallEstimate PaperEkf::Estimate() const {
  if (!valid_) return {};
  return BallEstimate{true, {x_.pos, y_.pos}, {x_.vel, y_.vel}, x_.p_pp, y_.p_pp, 0};
}

std::unique_ptr<BallTracker> PaperEkf::Clone() const { return std::make_unique<PaperEkf>(params_, guard_); }

}  // namespace ka::track
