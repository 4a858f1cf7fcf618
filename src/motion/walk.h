// An omnidirectional walk of our own design for the SimSpark Nao: a gait
// planner that places the feet step by step, in the torso (walking) frame,
// with the legs bent and the torso swaying over the support foot on a
// pendulum-shaped path, and leg inverse kinematics for the joints.
//
// A step lasts `step_period_s`. At its start the walk fixes the body's
// motion over the step, Δ = (sx, sy, st) in the torso frame, from the
// request (clamped to the step limits, and changed from the last step's by
// at most the acceleration limits). The support foot stays on the ground, so
// in the torso frame it moves by Δ(φ)^-1 as the phase φ runs from 0 to 1:
// the body's displacement is exactly the support foot's rigid motion, and
// the odometry is that motion cycle by cycle. The swing foot goes to its
// place relative to the body at the step's end on a smooth path, lifted
// `step_height_m`.
//
// SimSpark's hip yaw-pitch turns a foot only outwards and legs cannot cross.
// So the left foot swings out (y +sy, yaw +st) for a step to the left or a
// turn to the left, and the right one swings back to its nominal place; as
// each supports it carries the body by Δ, which brings the left foot back
// in and turns the right foot out. Every step moves the body by the same Δ.
//
// With no request and the feet together the walk stands still; a request
// starts it from the standing pose, and a zero request stops it within
// two steps once the steps have slowed to zero.
//
// Optional feedback from the body's own sensors: the gyro's yaw rate (1)
// corrects the heading the turns lose to the feet slipping (an integral
// controller on the planned minus the measured turn) and (2) replaces the
// planned turn in the odometry.
//
// Parameters: docs/motion.md, "The walk".
#pragma once

#include <array>

#include "core/params.h"
#include "core/status.h"
#include "motion/body.h"
#include "motion/leg_kinematics.h"
#include "motion/nao_model.h"

namespace ka::motion {

struct WalkParams {
  double step_period_s = 0.2;     // s, one step; ours
  double step_height_m = 0.025;   // m, the swing foot's lift; ours
  double crouch_m = 0.04;         // m, the torso lowered from the straight legs; ours
  double sway_m = 0.018;          // m, the torso's largest shift over the support foot; ours
  double pendulum_height_m = 0.25;  // m, the sway's inverted pendulum (cosh shape, k = sqrt(g/h)); ours
  double foot_gap_m = 0.0;        // m, extra width between the feet beyond the hips; ours
  double foot_x_m = 0.0;          // m, both feet ahead of the hips (negative: the torso ahead of the feet); ours
  double torso_pitch_rad = 0.0;   // rad, the torso leaned forward over the feet; ours
  double max_step_x_m = 0.1;      // m, body advance per step forward (0.5 m/s at 0.2 s); ours
  double max_step_back_m = 0.05;  // m, backwards; ours
  double max_step_y_m = 0.04;     // m, body move per step sideways (0.2 m/s at 0.2 s); ours, raised from 0.035 after live runs (docs/motion.md)
  double max_turn_rad = 0.3;      // rad, body turn per step (1.5 rad/s at 0.2 s); ours, raised from 0.25 after live runs (docs/motion.md)
  // the step's shares of the three limits above, as a length (sqrt of the sum of their squares), at
  // most this: a step at all three limits at once is scaled down along its own direction; ours, after
  // live soccer runs (docs/motion.md)
  double max_combined = 1.0;
  double accel_x_m = 0.02;        // m, the largest change of the forward step from one step to the next; ours
  double accel_y_m = 0.015;       // m, sideways; ours
  double accel_turn_rad = 0.1;    // rad, turning; ours
  double yaw_feedback = 0.5;      // 1/step, share of the heading lost (gyro) added to the next step's turn; ours, on after live turning runs (docs/motion.md)
  double max_yaw_correction_rad = 0.15;  // rad, the most the heading controller adds to a step's turn; ours
  double cycle_s = 0.02;          // s, SimSpark's step (simspark-facts.md 2.1)
  Status Validate() const;
};
void Describe(WalkParams& p, ParamRegistry& r);  // keys "walk.<field>"

// The body velocity asked for, in the torso frame (as sim::WalkCommand).
struct WalkRequest {
  double vx_mps = 0, vy_mps = 0, omega_rps = 0;
};

// The planned motion of the body over one cycle, in the torso frame at its start.
struct WalkOdometry {
  double dx_m = 0, dy_m = 0, dtheta_rad = 0;
};

// A foot's planned place: its offset from the nominal stance (x, y, yaw) and lift.
struct FootPlan {
  double x = 0, y = 0, yaw = 0, lift = 0;
};

class Walk {
 public:
  Walk(const NaoModel& model, const WalkParams& p);

  // One cycle: advances the gait by cycle_s under `request` and returns the
  // leg joints. With `sensed` (this cycle's sensors) the gyro feeds the
  // heading controller and the odometry's turn.
  void Step(const WalkRequest& request, const BodySensors* sensed = nullptr);

  const std::array<LegAngles, 2>& legs() const { return q_; }   // Side order
  const std::array<FootPlan, 2>& feet() const { return feet_; }  // the planned feet now
  const WalkOdometry& odometry() const { return odo_; }          // this cycle's body motion
  bool ik_ok() const { return ik_ok_; }                           // both legs' IK converged this cycle
  bool standing() const { return standing_; }                     // feet together, not stepping
  Side support() const { return support_; }
  double phase() const { return phase_; }
  // The body motion planned for the current step (torso frame at its start).
  const WalkOdometry& step() const { return step_; }
  // The foot pose the plan puts a foot at (torso frame).
  FootPose Target(Side s) const;

 private:
  void StartStep(const WalkRequest& r);
  void SolveLegs();

  NaoModel model_;
  WalkParams p_;
  std::array<FootPose, 2> neutral_;  // each foot with straight, level legs
  std::array<LegAngles, 2> q_{};
  std::array<FootPlan, 2> feet_{}, start_{}, end_{};
  Side support_ = Side::kRight;  // standing: the next step swings the other foot
  double phase_ = 1.0;           // in [0, 1]; 1: a step is due
  bool standing_ = true;
  WalkOdometry smoothed_;        // the request as steps, after the acceleration limits
  WalkOdometry step_;            // this step's Δ
  WalkOdometry odo_;
  double yaw_error_rad_ = 0;     // planned minus measured turn, not yet corrected
  bool ik_ok_ = true;
};

}  // namespace ka::motion
