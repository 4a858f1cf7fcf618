// The fairer baseline (tracking-facts.md §0.4): the most recent measurement,
// moved by the odometry since it was taken, velocity 0. The covariance is
// the measurement's, rotated with the frame.
#pragma once

#include <memory>
#include <string_view>

#include "track/params.h"
#include "track/tracker.h"

namespace ka::track {

class NaiveOdoTracker final : public BallTracker {
 public:
  explicit NaiveOdoTracker(const DivergenceParams& p = {});

  std::string_view name() const override { return "naive-odo"; }
  void Reset() override;
  void Predict(const Motion& motion, double dt_s) override;
  void Update(const BallMeasurement& z) override;
  BallEstimate Estimate() const override { return est_; }
  const TrackerStats& stats() const override { return stats_; }
  std::unique_ptr<BallTracker> Clone() const override;
  std::unique_ptr<BallTracker> Copy() const override { return std::make_unique<NaiveOdoTracker>(*this); }

 private:
  void DivergenceReset();
  DivergenceParams params_;
  BallEstimate est_;
  TrackerStats stats_;
};

}  // namespace ka::track
