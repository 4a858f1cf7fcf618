// The paper's communication fallback (Section III): "if a robot does not
// perceive the ball percept for more than 3000 ms, we use the ball state in
// the communication message as the new percept".
//
// CommFallback decides; HeardToMeasurement turns a heard global ball state
// into a measurement in the listener's torso frame (from_teammate set), so
// every tracker can take it through Update.
#pragma once

#include "geometry/geometry.h"
#include "track/ball_codec.h"
#include "track/params.h"
#include "track/tracker.h"

namespace ka::track {

class CommFallback {
 public:
  // `p` must be valid (p.Validate().ok()); checked.
  explicit CommFallback(const CommParams& p);

  // Whether `heard`, estimated `heard_age_s` ago by a teammate, is to be
  // used as the percept when the own camera last saw the ball
  // `since_own_seen_s` ago: only when the own sighting is older than the
  // timeout, the heard ball is valid and it is not older than max_heard_age_s.
  bool UseHeard(double since_own_seen_s, const CommBall& heard, double heard_age_s) const;

  const CommParams& params() const { return params_; }

 private:
  CommParams params_;
};

// The heard ball moved forward by `age_s` with the rolling decay
// (`decay_per_s`), expressed in the torso frame of a robot at `self` (its
// global pose estimate); sds `sigma_m` in both directions, from_teammate
// and the velocity set.
BallMeasurement HeardToMeasurement(const CommBall& heard, double age_s, const Pose2& self, double decay_per_s,
                                   double sigma_m);

}  // namespace ka::track
