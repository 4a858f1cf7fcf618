#include "track/naive_odo.h"

#include "track/common.h"

namespace ka::track {

NaiveOdoTracker::NaiveOdoTracker(const DivergenceParams& p) : params_(p) {}

void NaiveOdoTracker::Reset() { est_ = BallEstimate{}; }

void NaiveOdoTracker::DivergenceReset() {
  Reset();
  ++stats_.divergence_resets;
}

void NaiveOdoTracker::Predict(const Motion& motion, double /*dt_s*/) {
  if (!est_.valid) return;
  if (!IsFinite(motion)) return DivergenceReset();
  // move the remembered ball into the new torso frame
  const FrameStep f(motion);
  est_.pos_m = f.Point(est_.pos_m);
  const Cov2 k = f.Covariance({est_.var_x, est_.cov_xy, est_.var_y});
  est_.var_x = k.xx;
  est_.cov_xy = k.xy;
  est_.var_y = k.yy;
  // an absurd motion takes the ball out of any sensible range
  if (Diverged({est_.pos_m, {}, est_.var_x, est_.var_y, 0, 0}, params_)) DivergenceReset();
}

void NaiveOdoTracker::Update(const BallMeasurement& z) {
  // a measurement that is not finite or absurdly far is numerical trouble
  if (!IsFinite(z) || Diverged({z.pos_m, {}, 0, 0, 0, 0}, params_)) {
    if (est_.valid) Reset();
    ++stats_.divergence_resets;
    return;
  }
  // the latest percept, with the covariance of its polar shape
  const Cov2 k = PolarCovarianceAt(z.pos_m, z.sigma_range_m, z.sigma_cross_m);
  est_ = BallEstimate{true, z.pos_m, {}, k.xx, k.yy, k.xy};
  ++stats_.updates;
}

std::unique_ptr<BallTracker> NaiveOdoTracker::Clone() const { return std::make_unique<NaiveOdoTracker>(params_); }

}  // namespace ka::track
