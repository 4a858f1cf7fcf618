// From a decoded SimSpark message to the percept types the embedded
// simulator produces (sim/io/percept.h), so an agent runs unchanged on the
// real server; and the ball's head-frame polar turned into the torso
// (walking) frame with the neck joint angles (sim/io/camera.h).
//
// Frames: SimSpark's torso frame has +y forward and +x to the right (the
// Nao model's local forward axis is +Y, reference/simspark-facts.md §1.3);
// ours has x forward, y left. Vision needs no change: the horizontal angle
// is already measured from the camera's forward axis, positive to the left.
#pragma once

#include <string_view>

#include "core/params.h"
#include "core/status.h"
#include "sim/io/camera.h"
#include "sim/io/percept.h"
#include "simspark/perceptors.h"

namespace ka::simspark {

struct PerceptOptions {
  // Torso roll and pitch from the accelerometer; off: an upright torso
  // (TorsoOrientation{}), right for a standing robot.
  bool tilt_from_accelerometer = false;  // ours: off, the standing robot of the measured setup (simspark-measured.md)
  double accel_tolerance_mps2 = 1.0;     // m/s^2, use ACC only when |a| is this close to g (not accelerating); ours
  // The server's field, which a live agent knows in advance as its landmarks (flags at the
  // corners, goal posts' tops): rcssserver3d 0.7.2 naosoccersim.rb and soccer.rsg. The embedded
  // simulator's field (field.*) is the 2011 server's, smaller.
  double field_length_m = 30.0;  // m, FieldLength
  double field_width_m = 20.0;   // m, FieldWidth
  double goal_width_m = 2.1;     // m, GoalWidth
  double goal_height_m = 0.8;    // m, GoalHeight
  // m, the live agent's localizer uses landmarks up to this far (localizer.max_landmark_distance_m
  // for the embedded field): on the real field they are 15-20 m from where the scenarios play;
  // ours, after live soccer runs (docs/simspark.md)
  double max_landmark_distance_m = 25.0;
  // m and rad, the live agent's localizer.fall_sd_*: after a fall on the real server the robot
  // got up as much as a metre or more from where it believed, turned; ours (docs/simspark.md)
  double fall_sd_xy_m = 0.5;
  double fall_sd_theta_rad = 1.0;
  // the live agent's localizer.landmarks_while_fallen: off, a lying robot's camera is not where
  // its torso estimate puts it; ours
  bool landmarks_while_fallen = false;
  // the live agent's perception.ball_while_fallen: on; off was no better on the real server
  // (docs/calibration.md)
  bool ball_while_fallen = true;
  // the live agent's localizer.landmarks_while_busy: off, during a get-up (and until the walk
  // resumes) the torso estimate is still off from the get-up's swings; ours (docs/calibration.md)
  bool landmarks_while_busy = false;
  // the live agent's localizer.relocalize: on, a get-up can leave the body anywhere within a
  // metre and facing anywhere, past what the belief's filter can correct; ours (docs/calibration.md)
  bool relocalize = true;
  // the live agent's torso orientation carries, as its yaw, the turn its odometry has not
  // reported yet (motion::MotionEngine::unreported_turn_rad): a kick's, or a fall's as the body
  // twists to the ground, seen by the gyro; off: yaw 0, the torso faces the localizer's heading
  bool unreported_turn = true;  // measured better on the real server (docs/calibration.md, 0.6.5); was off
  Status Validate() const;
};
void Describe(PerceptOptions& p, ParamRegistry& r);  // keys "simspark.<field>"

// SimSpark torso frame (x right, y forward) to ours (x forward, y left).
inline Vec3 FromServerTorsoFrame(Vec3 v) { return {v.y, -v.x, v.z}; }

// Roll and pitch of the torso from a resting accelerometer reading (in our
// torso frame): the reading is the up direction (reference/simspark-facts.md
// §1.4: it reads +9.81 on z at rest). Yaw is 0.
sim::TorsoOrientation TiltFromAccelerometer(Vec3 acc_torso);

// Fills `p` from the message: time (simulation time), play mode, neck
// angles, torso orientation, the vision frame (teammates are the players of
// `own_team`) and heard messages. `p->cycle` and the odometry (zero: the
// server sends none) are left to the caller.
void ToPercepts(const AgentMessage& m, std::string_view own_team, const PerceptOptions& opt, sim::Percepts* p);

// The ball's polar in the head frame placed in the walking frame below the
// torso, with the neck angles and torso orientation of the same message.
Vec3 HeadPolarToTorso(const sim::Polar& polar, double neck_yaw_rad, double neck_pitch_rad,
                      const sim::TorsoOrientation& torso, const sim::CameraGeometry& geometry = {});

}  // namespace ka::simspark
