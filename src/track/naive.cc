#include "track/naive.h"

#include "track/common.h"

namespace ka::track {

NaiveTracker::NaiveTracker(const DivergenceParams& p) : params_(p) {}

void NaiveTracker::Reset() { est_ = BallEstimate{}; }

void NaiveTracker::Predict(const Motion& /*motion*/, double /*dt_s*/) {}

void NaiveTracker::Update(const BallMeasurement& z) {
  // a measurement that is not finite or absurdly far is numerical trouble
  const GuardedState g{z.pos_m, {}, 0, 0, 0, 0};
  if (!IsFinite(z) || Diverged(g, params_)) {
    if (est_.valid) Reset();
    ++stats_.divergence_resets;
    return;
  }
  // the latest percept, with the covariance of its polar shape
  const Cov2 k = PolarCovarianceAt(z.pos_m, z.sigma_range_m, z.sigma_cross_m);
  est_ = BallEstimate{true, z.pos_m, {}, k.xx, k.yy, k.xy};
  ++stats_.updates;
}

std::unique_ptr<BallTracker> NaiveTracker::Clone() const { return std::make_unique<NaiveTracker>(params_); }

}  // namespace ka::track
