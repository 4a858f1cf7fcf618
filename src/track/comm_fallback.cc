#include "track/comm_fallback.h"

#include <algorithm>
#include <cmath>

#include "core/status.h"
#include "track/common.h"

namespace ka::track {

CommFallback::CommFallback(const CommParams& p) : params_(p) { KA_CHECK_MSG(p.Validate().ok(), "CommParams"); }

bool CommFallback::UseHeard(double since_own_seen_s, const CommBall& heard, double heard_age_s) const {
  // the own camera has priority until the timeout (NaN compares false)
  if (!(since_own_seen_s > params_.fallback_timeout_s)) return false;
  // a stale or empty report is no percept
  return heard.valid && heard_age_s >= 0 && heard_age_s <= params_.max_heard_age_s;
}

BallMeasurement HeardToMeasurement(const CommBall& heard, double age_s, const Pose2& self, double decay_per_s,
                                   double sigma_m) {
  // roll the ball forward to now: p + v (1 - e^{-k t}) / k, v e^{-k t}
  const double t = std::max(age_s, 0.0);
  const double k = decay_per_s;
  const double a = k > 1e-12 ? -std::expm1(-k * t) / k : t;
  const Vec2 pos_g = heard.pos_m + heard.vel_mps * a;
  const Vec2 vel_g = heard.vel_mps * std::exp(-k * t);

  // into the listener's torso frame
  BallMeasurement z = MakeBallMeasurement(ToLocal(self, pos_g), sigma_m, sigma_m);
  z.from_teammate = true;
  z.vel_mps = Rotate(vel_g, -self.theta);
  z.has_velocity = true;
  return z;
}

}  // namespace ka::track
