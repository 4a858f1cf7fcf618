// Measuring and optimising the walk on the real server.
//
// - RandomWalkCommand: the commands of `simspark walk --random`, drawn from
//   a seeded generator within the walk's limits, so a run is repeatable.
// - WalkTally: what the robot did against what it was asked and what its
//   odometry says, from the monitor's truth, command segment by segment.
// - OnePlusOneEs: a (1+1) evolution strategy with the 1/5th success rule
//   (Rechenberg; Beyer and Schwefel 2002), the optimiser behind
//   `simspark walk-optimize`.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "geometry/geometry.h"
#include "motion/walk.h"

namespace ka::exp {

// A random command within the walk's step limits: each of vx, vy, omega is
// asked (with probability 0.6; at least one) at a uniform share of its
// limit; one command in ten is a stop.
motion::WalkRequest RandomWalkCommand(Rng& rng, const motion::WalkParams& p);

// One command's stretch of walking.
struct WalkSegment {
  motion::WalkRequest command;
  double seconds = 0;
  Pose2 truth;     // the true motion, in the segment's start frame
  Pose2 odometry;  // the walk's odometry composed over the segment
  double true_path_m = 0;  // the length of the true path
};

class WalkTally {
 public:
  // A new segment under `command`, from the true pose `truth`.
  void Begin(const motion::WalkRequest& command, const Pose2& truth);
  // One cycle: the true pose now and the walk's odometry of the cycle.
  void Add(const Pose2& truth, const motion::WalkOdometry& odo, double dt);
  // Ends the open segment (one that lasted less than a cycle is dropped).
  void End();
  const std::vector<WalkSegment>& segments() const { return segments_; }

  double seconds() const;
  // Mean true body velocity (each segment's displacement over its time, time-weighted), torso frame.
  Pose2 MeanTrueVelocity() const;
  // Mean true speed along the path and mean |turn rate|, over all segments;
  // and the same asked by the commands.
  double MeanTrueSpeed() const;
  double MeanTrueTurnRate() const;
  double MeanAskedSpeed() const;
  double MeanAskedTurnRate() const;
  // Mean |odometry - truth| of a segment's end position, per metre walked.
  double OdometryErrorPerMetre() const;
  double MeanOdometryErrorM() const;
  double MeanOdometryYawErrorRad() const;

 private:
  std::vector<WalkSegment> segments_;
  bool open_ = false;
  Pose2 start_, last_;
};

// (1+1)-ES with the 1/5th success rule, minimising `f` over a box: from
// `x0`, one Gaussian mutation per evaluation with a step size per
// coordinate (`sigma`, scaled by one global factor), clamped into [lo, hi].
// Deterministic for a seed.
struct EsOptions {
  int evaluations = 100;
  std::uint64_t seed = 1;
};
struct EsResult {
  std::vector<double> best;
  double best_value = 0;
  int evaluations = 0;
  std::vector<double> history;  // the best value after each evaluation
};
EsResult OnePlusOneEs(const std::function<double(const std::vector<double>&)>& f, const std::vector<double>& x0,
                      const std::vector<double>& sigma, const std::vector<double>& lo, const std::vector<double>& hi,
                      const EsOptions& opt);

}  // namespace ka::exp
