// Beyond the paper: one joint Kalman filter over [x, y, vx, vy] in the torso
// frame with the real ball's rolling decay (simspark-measured.md: v' = -k v,
// k = 1.0616 /s). Over a cycle of dt the model is linear and exact:
//
//   p+ = p + v (1 - e^{-k dt}) / k,   v+ = e^{-k dt} v
//
// followed by the odometry frame change p' = R(-dtheta)(p+ - d),
// v' = R(-dtheta) v+, applied to the joint covariance (no per-axis
// approximation). Process noise: a small white acceleration, and odometry
// error proportional to the step (translation) and to the turn (rotation,
// which moves a far ball sideways).
//
// Measurements: the covariance is the polar shape of the measurement (range
// sd along the bearing, cross-range sd across it), each sd floored at the
// calibration offset. A teammate's ball (`from_teammate`) is fused the same
// way with its sds floored at `comm_sigma_floor_m`, and its velocity, when
// present, as a second measurement.
//
// Robustness: a measurement whose squared Mahalanobis innovation exceeds
// `gate_chi2` is gated. A gated camera measurement is first tried under the
// kick model: the ball may have been kicked since the last accepted update
// tau ago, so the velocity block gets kick_sigma^2, the position block
// (kick_sigma tau)^2 and the cross block kick_sigma^2 tau; if the innovation
// passes the gate then, it is accepted (counted in kick_updates) and the
// velocity follows at once (SimSpark has no false ball percepts,
// tracking-facts.md §1). Otherwise, and always for a teammate's ball, it is
// rejected (counted); `jump_confirm` consecutive rejected ones mean the ball
// really is elsewhere (teleported, or long lost) and re-initialise the
// filter at the latest one with the velocity of the last two (counted as a
// jump reset). Non-finite or exploding states reset (counted).
#pragma once

#include <memory>
#include <string_view>

#include "track/params.h"
#include "track/tracker.h"

namespace ka::track {

class RollingKf final : public BallTracker {
 public:
  explicit RollingKf(const RollingKfParams& p = {}, const DivergenceParams& d = {});

  std::string_view name() const override { return "rolling-kf"; }
  void Reset() override;
  void Predict(const Motion& motion, double dt_s) override;
  // Counts in stats().updates every measurement that changed the estimate
  // (accepted, or the one that re-initialised after a jump).
  void Update(const BallMeasurement& z) override;
  BallEstimate Estimate() const override;
  const TrackerStats& stats() const override { return stats_; }
  std::unique_ptr<BallTracker> Clone() const override;
  std::unique_ptr<BallTracker> Copy() const override { return std::make_unique<RollingKf>(*this); }

  // The full 4x4 covariance of [x, y, vx, vy], column-major.
  const double* covariance() const { return cov_; }

 private:
  void DivergenceReset();
  void Initialise(const BallMeasurement& z, const double r[3]);
  void Reinitialise(const BallMeasurement& z, const double r[3]);
  bool Diverged() const;

  RollingKfParams params_;
  DivergenceParams guard_;
  bool valid_ = false;
  // state [x, y, vx, vy] and covariance (column-major; Eigen maps them in the
  // .cc so this header stays free of Eigen)
  double x_[4] = {};
  double cov_[16] = {};
  // the decay factors of the last dt: b = e^{-k dt}, a = (1 - b) / k
  double cached_dt_ = -1, a_ = 0, b_ = 1;
  // the last gated measurement, moved with the frame, for the jump velocity
  int gated_run_ = 0;
  bool pending_ = false;
  Vec2 pending_pos_;
  double pending_r_[3] = {};  // its covariance xx, xy, yy
  double pending_age_s_ = 0;
  double since_update_s_ = 0;  // time since the last accepted measurement
  TrackerStats stats_;
};

}  // namespace ka::track
