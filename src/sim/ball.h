// The free ball of the embedded simulator: flight under gravity and linear
// air drag, bounces, the loss when a spinless ball starts to roll, and the
// exponential rolling decay of the real server (rcssserver3d 0.7.2).
//
// The model and the fit of each constant to the recorded server traffic are
// described in docs/simulator-physics.md. Values come from
// reference/simspark-facts.md §4.1 (the server's configuration) and
// reference/simspark-measured.md (the server's measured behaviour).
//
// Collisions with robots are not handled here: the world pushes the ball by
// changing its velocity (SetBallVelocity for a kick or the trainer, which
// start the ball without spin; a plain velocity change for a push).
#pragma once

#include "core/params.h"
#include "core/status.h"
#include "geometry/geometry.h"

namespace ka::sim {

struct BallParams {
  double radius_m = 0.042;                   // m, ball radius (SimSpark ball.rsg, BallRadius)
  double mass_kg = 0.026;                    // kg, ball mass (SimSpark ball.rsg, BallMass)
  double gravity_mps2 = 9.81;                // m/s^2, gravity (SimSpark spark.rb, sparkResetScene)
  double air_drag_nspm = 0.01;               // N s/m, linear drag force per speed in flight (SimSpark ball.rsg DragController)
  double restitution = 0.667;                // 1, effective vertical restitution; fit to the measured bounce apexes of a 1 m drop (simspark-measured.md, testdata/ball/ball_drop_1m*.tsv); the server configures 0.8, its soft contact absorbs the rest
  double min_bounce_speed_mps = 0.8;         // m/s, impacts slower than this do not bounce (SimSpark ball contact handler, simspark-facts.md §4.1)
  double rolling_ratio = 0.719;              // 1, speed kept when a spinless ball starts rolling (measured 0.719, simspark-measured.md; 5/7 for a solid sphere)
  double rolling_decay_per_s = 1.0616;       // 1/s, exponential decay of the rolling speed, v' = -k v (simspark-measured.md)
  double rest_height_m = 0.04027;            // m, ball centre height when resting on the ground (simspark-measured.md)
  double stop_speed_mps = 0.00042;           // m/s, a rolling ball slower than this stops: ODE auto-disable at 0.01 rad/s times the radius (simspark-facts.md §2.1, ODE defaults; last motion in the recorded rolls at ~0.0005 m/s)
};

Status Validate(const BallParams& p);
// Registers every field under "ball.<field>".
void Describe(BallParams& p, ParamRegistry& r);

struct BallState {
  Vec3 pos{0, 0, 0.04027};  // m, centre in the field frame
  Vec3 vel;                 // m/s
  // Set when the ball was given a velocity without spin (kick or trainer);
  // the first ground contact turns it into rolling (losing speed).
  bool sliding = false;
};

// True while the ball lies or rolls on the ground (not in flight).
bool BallOnGround(const BallState& b, const BallParams& p);

// Advances the free ball (no robots) by dt_s: exact flight under gravity and
// linear drag; at an impact faster than min_bounce_speed_mps the vertical
// speed is reflected times the restitution, slower impacts put the ball on
// the ground; the first contact of a sliding ball keeps rolling_ratio of
// the horizontal speed; on the ground the speed decays as exp(-k t) and the
// ball stops below stop_speed_mps. Any dt_s >= 0 works: flight and rolling
// are integrated exactly and impacts are found within the step, so cutting
// a span of time into other steps changes the result only through the stop
// test (made at the end of each step) and rounding.
void StepBall(BallState& b, const BallParams& p, double dt_s);

// Starts the ball moving as a kick or the trainer does (sets `sliding`).
void SetBallVelocity(BallState& b, Vec3 vel);

}  // namespace ka::sim
