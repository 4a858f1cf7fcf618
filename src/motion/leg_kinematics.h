// Leg forward and inverse kinematics of the SimSpark Nao.
//
// A foot pose is the ankle joint's position and the foot's orientation in
// the torso frame (x forward, y left, z up); at zero joints the foot is
// level and points forward, straight below the hip. The sole's centre is
// LegGeometry::ankle_to_sole from the ankle, in the foot's frame.
//
// Forward kinematics composes the six hinges in chain order (hip
// yaw-pitch about its 45 degree axis, hip roll, hip pitch, knee, ankle
// pitch, ankle roll). Inverse kinematics solves for the joints with
// Gauss-Newton steps on the exact chain Jacobian, damped near
// singularities, from a seed (the previous cycle's solution when walking).
// The hip yaw-pitch joint couples yaw with pitch and roll, so the six
// joints reach every pose of the workspace, and IK then FK returns it.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "motion/nao_model.h"

namespace ka::motion {

using LegAngles = std::array<double, kNumLegJoints>;  // rad, LegJoint order

struct FootPose {
  Eigen::Vector3d ankle = Eigen::Vector3d::Zero();        // m, torso frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // the foot's axes in the torso frame
};

// The ankle and the foot's orientation for `q`.
FootPose LegForward(const LegGeometry& g, const LegAngles& q);
// The sole's centre for a foot pose.
Eigen::Vector3d SoleCentre(const LegGeometry& g, const FootPose& f);

struct IkResult {
  LegAngles q{};
  bool converged = false;   // within tolerance of the target
  bool within_limits = true;  // false: not converged with a joint at its range's end (the target needs it past)
  int iterations = 0;
  double position_error_m = 0, rotation_error_rad = 0;
};

struct IkOptions {
  int max_iterations = 40;
  double position_tolerance_m = 1e-9;
  double rotation_tolerance_rad = 1e-9;
  double damping = 1e-6;  // Levenberg-Marquardt damping, rad^2; ours
};

// Joints that put the foot at `target`, starting from `seed`; joints are
// kept within their ranges.
IkResult LegInverse(const LegGeometry& g, const FootPose& target, const LegAngles& seed, const IkOptions& opt = {});

// The foot pose with both legs straight and level (zero joints).
FootPose NeutralFoot(const LegGeometry& g);

}  // namespace ka::motion
