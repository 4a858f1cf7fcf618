// The ball-tracker interface. Trackers live in the agent's torso frame (the
// ground projection of the torso: x forward, y left, origin below the
// torso), are moved every 20 ms cycle by odometry, and are corrected by a
// ball measurement when a camera frame (every third cycle) or, through the
// communication fallback, a teammate's report provides one.
//
// track/ knows nothing of the simulator or of keepaway: it sees only these
// types.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/geometry.h"

namespace ka::track {

// The motion of the torso frame over one cycle, in the previous torso frame.
struct Motion {
  double dx_m = 0;
  double dy_m = 0;
  double dtheta_rad = 0;
};

// A ball position measured in the current torso frame. `range_m` and
// `bearing_rad` are the same measurement in polar form (trackers that model
// the camera's noise shape use them); `sigma_*` is the measurement model the
// producer believes (per-percept standard deviations of range and of the
// cross-range direction).
struct BallMeasurement {
  Vec2 pos_m;
  double range_m = 0;
  double bearing_rad = 0;
  double sigma_range_m = 0.01;
  double sigma_cross_m = 0.01;
  bool from_teammate = false;  // a communicated ball state, not the own camera
  Vec2 vel_mps;                // velocity, when the source has one (teammates)
  bool has_velocity = false;
};

struct BallEstimate {
  bool valid = false;  // false until the first measurement (and after a reset)
  Vec2 pos_m;          // torso frame
  Vec2 vel_mps;        // torso frame
  double var_x = 0;    // position variance along torso x (m^2)
  double var_y = 0;    // along torso y
  double cov_xy = 0;   // cross covariance (0 for per-axis filters)
};

// Counters for numerical trouble and robustness events.
struct TrackerStats {
  long long updates = 0;
  long long rejected = 0;            // measurements gated out
  long long divergence_resets = 0;   // non-finite or exploding state reset
  long long jump_resets = 0;         // re-initialised on a confirmed jump (kick)
  long long kick_updates = 0;        // gated measurements accepted under a kick model
};

class BallTracker {
 public:
  virtual ~BallTracker() = default;

  // Short identifier used in outputs (`naive`, `ekf`, ...).
  virtual std::string_view name() const = 0;

  // Forgets everything; Estimate().valid becomes false.
  virtual void Reset() = 0;

  // Advances one cycle of dt_s: the torso frame moved by `motion`; the ball
  // model moves the ball. Called exactly once per cycle, before Update.
  virtual void Predict(const Motion& motion, double dt_s) = 0;

  // Corrects with a measurement taken at the current cycle. Never called
  // without one: a tracker must not change its estimate on its own beyond
  // what Predict does.
  virtual void Update(const BallMeasurement& z) = 0;

  virtual BallEstimate Estimate() const = 0;
  virtual const TrackerStats& stats() const = 0;

  // A fresh tracker of the same kind and parameters.
  virtual std::unique_ptr<BallTracker> Clone() const = 0;
  // A copy of this tracker, its state included (a copied episode goes on
  // from the same beliefs).
  virtual std::unique_ptr<BallTracker> Copy() const = 0;
};

}  // namespace ka::track
