// An omnidirectional walk of our own design for the SimSpark Nao: a gait
// planner that places the feet step by step, in the torso (walking) frame,
// with the legs bent and the torso swaying over the support foot, and leg
// inverse kinematics for the joints.
//
// A step lasts `step_period_s`. One foot supports and stays on the ground
// (it moves backwards in the torso frame at the body's speed); the other
// swings to its next place on a smooth path, lifted `step_height_m`. The
// body's displacement is the support foot's motion, so odometry is what the
// planner believes the body moved.
//
// Sideways steps and turns open and then close: SimSpark's hip yaw-pitch
// turns a foot only outwards, and legs cannot cross, so to go left the left
// foot steps out (turns out) while the right supports, and the body moves
// (turns) as the left supports and the right closes up. The average speed is
// the command's.
//
// Parameters are ours (docs/motion.md), to be tuned on the real server.
#pragma once

#include <array>

#include "core/params.h"
#include "core/status.h"
#include "motion/leg_kinematics.h"
#include "motion/nao_model.h"

namespace ka::motion {

struct WalkParams {
  double step_period_s = 0.3;    // s, one step; ours
  double step_height_m = 0.02;   // m, the swing foot's lift; ours
  double crouch_m = 0.03;        // m, the torso lowered from the straight legs; ours
  double sway_m = 0.015;         // m, the torso shifted over the support foot; ours
  double foot_gap_m = 0.0;       // m, extra width between the feet beyond the hips; ours
  double max_step_x_m = 0.09;    // m, body advance per step forward (0.3 m/s at 0.3 s); ours
  double max_step_back_m = 0.05; // m, backwards; ours
  double max_step_y_m = 0.025;   // m, body move per step sideways (two steps open and close); ours, cut from 0.04 after live runs fell at 0.03 and 0.04 (docs/motion.md)
  double max_turn_rad = 0.3;     // rad, body turn per step (1 rad/s at 0.3 s); ours
  double cycle_s = 0.02;         // s, SimSpark's step (simspark-facts.md 2.1)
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

  // One cycle: advances the gait by cycle_s under `request` (clamped to the
  // step limits at each step's start) and returns the leg joints.
  void Step(const WalkRequest& request);

  const std::array<LegAngles, 2>& legs() const { return q_; }   // Side order
  const std::array<FootPlan, 2>& feet() const { return feet_; }  // the planned feet now
  const WalkOdometry& odometry() const { return odo_; }          // this cycle's planned body motion
  bool ik_ok() const { return ik_ok_; }                           // both legs' IK converged this cycle
  Side support() const { return support_; }
  double phase() const { return phase_; }
  // The foot pose the plan puts a foot at (torso frame).
  FootPose Target(Side s) const;

 private:
  void StartStep(const WalkRequest& r);

  NaoModel model_;
  WalkParams p_;
  std::array<FootPose, 2> neutral_;  // each foot with straight, level legs
  std::array<LegAngles, 2> q_{};
  std::array<FootPlan, 2> feet_{}, start_{}, end_{};
  Side support_ = Side::kRight;  // the first step swings the left foot
  double phase_ = 1.0;           // in [0, 1); 1: a step is due
  WalkOdometry odo_;
  bool ik_ok_ = true;
};

}  // namespace ka::motion
