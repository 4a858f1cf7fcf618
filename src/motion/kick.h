// A kick from a stand in front of the ball: the weight shifted onto the
// support foot, the kicking foot lifted behind (knee folded) and swung
// through the ball with hip and knee at their speed limit, then back to the
// stand (key frames of our own, measured on rcssserver3d 0.7.2, docs/motion.md).
//
// The kick has one strength and kicks along the kicking foot (the torso's
// forward axis): the caller lines the torso up with the direction it wants
// and places the ball in the foot's KickZone.
#pragma once

#include "core/params.h"
#include "core/status.h"
#include "motion/keyframe.h"

namespace ka::motion {

struct KickParams {
  // ours, measured on rcssserver3d 0.7.2, docs/motion.md: the ball 0.18-0.22 m ahead and within
  // 0.02 m of the foot's line kicked as far (2.4-2.9 m) with no miss and no fall
  double ball_x_m = 0.20;       // m, the ball's centre ahead of the torso centre (torso frame)
  double ball_y_m = 0.055;      // m, to the kicking foot's side of the torso centre (the hip's half-width)
  double zone_half_x_m = 0.02;  // m, the zone's half-depth the kick tolerates
  double zone_half_y_m = 0.02;  // m, its half-width
  double shift_roll_deg = 10;   // deg, hip and ankle roll that put the torso over the support foot (14 fell)
  double windup_hip_deg = 25;   // deg, the kicking hip with the foot lifted behind (a draw-back below 15 fell)
  double swing_hip_deg = 70;    // deg, the kicking hip at the end of the swing
  double time_scale = 1.0;      // the frames' times multiplied by this (the swing's is not); ours
  Status Validate() const;
};
void Describe(KickParams& p, ParamRegistry& r);  // keys "kick.<field>"

// As sim::KickCommand: which foot, where to (torso frame), how far.
struct KickRequest {
  Side foot = Side::kRight;
  double direction_rad = 0;  // rad, the ball's direction wanted, torso frame (the kick goes along 0)
  double distance_m = 0;     // m, wanted; the kick has one strength
};

// Where the ball must be, in the torso frame, for a foot to kick it.
struct KickZone {
  double x_m = 0, y_m = 0;            // the centre
  double half_x_m = 0, half_y_m = 0;  // the tolerated offsets
  bool Contains(double x, double y) const;
};
KickZone ZoneFor(Side foot, const KickParams& p = {});

// The key frames for a foot (the left mirrors the right).
KeyframeMotion KickMotion(Side foot, const KickParams& p = {});

class Kick : public Skill {
 public:
  Kick(const NaoModel& model, const KickParams& p = {}, double cycle_s = 0.02);
  // The next Start kicks with this request's foot.
  void Request(const KickRequest& r) { request_ = r; }
  void Start(const BodySensors& sensed, const BodyPose& last_targets) override;
  bool Step(const BodySensors& sensed, BodyPose* targets) override;
  double nominal_s() const;

 private:
  NaoModel model_;
  KickParams p_;
  double cycle_s_;
  KickRequest request_;
  KeyframePlayer player_;
};

}  // namespace ka::motion
