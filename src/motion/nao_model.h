// The SimSpark Nao, types 0-4, as the motion layer needs it: the leg chain's
// geometry, every hinge's name, range and speed limit.
//
// Frame: ours, the torso frame with x forward, y left, z up, origin at the
// torso centre. SimSpark's rsg files use x right, y forward, z up
// (nao-motion-facts.md 1.2); the axes below are turned into ours:
// SimSpark (x, y, z) -> ours (y, -x, z).
//
// Sources: naoleg.rsg, naoneckhead.rsg, nao_hetero.rsg and
// naorobottypes.rb of rcssserver3d 0.7.2, as summarised with the values in
// nao-motion-facts.md 1.3-1.6.
#pragma once

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "core/status.h"

namespace ka::motion {

enum class Side : int { kLeft = 0, kRight = 1 };

// The six leg hinges in chain order, from the hip down.
enum LegJoint : int { kHipYawPitch = 0, kHipRoll, kHipPitch, kKnee, kAnklePitch, kAnkleRoll, kNumLegJoints };

struct JointSpec {
  std::string_view perceptor;  // hj1, llj3, ...
  std::string_view effector;   // he1, lle3, ...
  double min_rad = 0, max_rad = 0;
  double max_speed_rps = 6.1395;  // 351.77 deg/s (hingejoint.rsg)
};

struct LegGeometry {
  Eigen::Vector3d hip;           // m, where the three hip axes meet, torso frame
  double thigh_m = 0.12;         // m, hip to knee (along -z at zero joints)
  double knee_forward_m = 0.005; // m, the knee (and the ankle) ahead of the hip
  double shank_m = 0.10;         // m, knee to ankle
  Eigen::Vector3d ankle_to_sole{0.03, 0.0, -0.05};  // m, the sole's centre from the ankle, foot frame
  std::array<Eigen::Vector3d, kNumLegJoints> axes;  // unit axes at zero joints, torso frame
  std::array<JointSpec, kNumLegJoints> joints;
};

// The hinges above the hips: neck and arms (their geometry is not needed yet).
enum UpperJoint : int {
  kNeckYaw = 0, kNeckPitch,
  kLeftShoulderPitch, kLeftShoulderRoll, kLeftElbowYaw, kLeftElbowRoll,
  kRightShoulderPitch, kRightShoulderRoll, kRightElbowYaw, kRightElbowRoll,
  kNumUpperJoints
};

struct NaoModel {
  int type = 0;
  std::array<LegGeometry, 2> legs;  // Side order
  std::array<JointSpec, kNumUpperJoints> upper;  // UpperJoint order
  double torso_height_m = 0.385;    // m, torso centre above the sole with straight legs
  bool toes = false;                // type 4: a toe hinge (llj7, rlj7) and the lf1/rf1 sensors
  double toe_length_m = 0;

  // The model of heterogeneous type 0-4 (naorobottypes.rb); an error for others.
  static Result<NaoModel> ForType(int type);
  const LegGeometry& leg(Side s) const { return legs[static_cast<int>(s)]; }
};

}  // namespace ka::motion
