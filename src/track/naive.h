// The paper's naive tracker: the most recent measurement is the estimate,
// kept as the numbers it was taken in (no odometry), velocity 0. Its
// covariance is the measurement's own (the polar shape of its sigmas).
#pragma once

#include <memory>
#include <string_view>

#include "track/params.h"
#include "track/tracker.h"

namespace ka::track {

class NaiveTracker final : public BallTracker {
 public:
  explicit NaiveTracker(const DivergenceParams& p = {});

  std::string_view name() const override { return "naive"; }
  void Reset() override;
  // Ignores the motion: the paper's naive tracker has no odometry.
  void Predict(const Motion& motion, double dt_s) override;
  void Update(const BallMeasurement& z) override;
  BallEstimate Estimate() const override { return est_; }
  const TrackerStats& stats() const override { return stats_; }
  std::unique_ptr<BallTracker> Clone() const override;
  std::unique_ptr<BallTracker> Copy() const override { return std::make_unique<NaiveTracker>(*this); }

 private:
  DivergenceParams params_;
  BallEstimate est_;
  TrackerStats stats_;
};

}  // namespace ka::track
