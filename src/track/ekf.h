// The paper's ball filter, exactly as Section III describes it: two
// independent per-axis filters with state [pos, vel] in the torso frame, a
// constant-velocity model, odometry prediction every cycle and an update on
// every measurement (own camera or a teammate's ball alike).
//
//   predict:  x <- x + v dt,  P <- F P F^T + Qp,   F = [1 dt; 0 1]
//             then the frame change by odometry (below)
//   update:   K = P H^T / (H P H^T + r),  H = [1 0]  (Joseph form for P)
//   first measurement: x = [z, 0], P = P0
//
// Naming: Qp (`process_noise_*`) is what the paper calls R, and r
// (`measurement_noise`) is what the paper calls Q.
//
// Odometry: the paper's printed prediction matrix multiplies the homogeneous
// vector [x, y, 0, 0]^T, so its translation column (-dx, -dy) drops out and
// only the rotation survives. We implement the geometrically correct
// transform of tracker.h's Motion (expressed in the previous torso frame):
// p' = R(-dtheta) (p - d) and v' = R(-dtheta) v.
//
// Per-axis covariance under rotation: the two filters hold the diagonal
// blocks Px, Py of a block-diagonal joint covariance. Rotating that joint
// covariance by R(-dtheta) gives new diagonal blocks c^2 Px + s^2 Py and
// s^2 Px + c^2 Py (exactly), plus an x-y cross block that per-axis filters
// cannot hold; we keep the exact diagonal blocks and drop the cross block.
#pragma once

#include <memory>
#include <string_view>

#include "track/params.h"
#include "track/tracker.h"

namespace ka::track {

class PaperEkf final : public BallTracker {
 public:
  explicit PaperEkf(const EkfParams& p = {}, const DivergenceParams& d = {});

  std::string_view name() const override { return "ekf"; }
  void Reset() override;
  void Predict(const Motion& motion, double dt_s) override;
  void Update(const BallMeasurement& z) override;
  BallEstimate Estimate() const override;
  const TrackerStats& stats() const override { return stats_; }
  std::unique_ptr<BallTracker> Clone() const override;
  std::unique_ptr<BallTracker> Copy() const override { return std::make_unique<PaperEkf>(*this); }

  // One axis: state [pos, vel] and its symmetric covariance.
  struct Axis {
    double pos = 0, vel = 0;
    double p_pp = 0, p_pv = 0, p_vv = 0;
  };
  const Axis& x_axis() const { return x_; }
  const Axis& y_axis() const { return y_; }

 private:
  void DivergenceReset();
  bool Diverged() const;
  EkfParams params_;
  DivergenceParams guard_;
  bool valid_ = false;
  Axis x_, y_;
  TrackerStats stats_;
};

}  // namespace ka::track
