#include "motion/leg_kinematics.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace ka::motion {

namespace {

// The joint origins (torso frame) of the chain; the hip's three meet at one point.
std::array<Eigen::Vector3d, kNumLegJoints> Origins(const LegGeometry& g) {
  const Eigen::Vector3d knee = g.hip + Eigen::Vector3d(g.knee_forward_m, 0, -g.thigh_m);
  const Eigen::Vector3d ankle = knee + Eigen::Vector3d(0, 0, -g.shank_m);
  return {g.hip, g.hip, g.hip, knee, ankle, ankle};
}

// Forward kinematics that also hands out each joint's world axis and origin.
FootPose Chain(const LegGeometry& g, const LegAngles& q, std::array<Eigen::Vector3d, kNumLegJoints>* axes,
               std::array<Eigen::Vector3d, kNumLegJoints>* origins) {
  const auto o0 = Origins(g);
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();  // the accumulated transform maps zero-pose points to posed points
  for (int j = 0; j < kNumLegJoints; ++j) {
    // the joint's axis and origin moved by the joints above it
    const Eigen::Vector3d axis = r * g.axes[j];
    const Eigen::Vector3d origin = r * o0[j] + t;
    if (axes) (*axes)[j] = axis;
    if (origins) (*origins)[j] = origin;
    const Eigen::Matrix3d rj = Eigen::AngleAxisd(q[j], axis).toRotationMatrix();
    // rotate what lies below about this joint: x -> rj (x - origin) + origin
    t = rj * (t - origin) + origin;
    r = rj * r;
  }
  FootPose f;
  f.ankle = r * o0[kAnkleRoll] + t;
  f.rotation = r;
  return f;
}

// Orientation error as a rotation vector taking `from` to `to`.
Eigen::Vector3d RotationError(const Eigen::Matrix3d& from, const Eigen::Matrix3d& to) {
  const Eigen::AngleAxisd aa(to * from.transpose());
  return aa.axis() * aa.angle();
}

}  // namespace

FootPose LegForward(const LegGeometry& g, const LegAngles& q) { return Chain(g, q, nullptr, nullptr); }

Eigen::Vector3d SoleCentre(const LegGeometry& g, const FootPose& f) { return f.ankle + f.rotation * g.ankle_to_sole; }

FootPose NeutralFoot(const LegGeometry& g) { return LegForward(g, LegAngles{}); }

IkResult LegInverse(const LegGeometry& g, const FootPose& target, const LegAngles& seed, const IkOptions& opt) {
  IkResult res;
  res.q = seed;
  for (int j = 0; j < kNumLegJoints; ++j) res.q[j] = std::clamp(res.q[j], g.joints[j].min_rad, g.joints[j].max_rad);
  std::array<Eigen::Vector3d, kNumLegJoints> axes, origins;
  for (int it = 0; it <= opt.max_iterations; ++it) {
    const FootPose f = Chain(g, res.q, &axes, &origins);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = target.ankle - f.ankle;
    e.tail<3>() = RotationError(f.rotation, target.rotation);
    res.position_error_m = e.head<3>().norm();
    res.rotation_error_rad = e.tail<3>().norm();
    res.iterations = it;
    if (res.position_error_m <= opt.position_tolerance_m && res.rotation_error_rad <= opt.rotation_tolerance_rad) {
      res.converged = true;
      break;
    }
    if (it == opt.max_iterations) break;
    // the exact Jacobian of a revolute chain: [a x (p - o); a] per joint
    Eigen::Matrix<double, 6, 6> jac;
    for (int j = 0; j < kNumLegJoints; ++j) {
      jac.block<3, 1>(0, j) = axes[j].cross(f.ankle - origins[j]);
      jac.block<3, 1>(3, j) = axes[j];
    }
    const Eigen::Matrix<double, 6, 6> a = jac.transpose() * jac + opt.damping * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::Matrix<double, 6, 1> dq = a.ldlt().solve(jac.transpose() * e);
    // a projected step: the joints stay within their ranges
    for (int j = 0; j < kNumLegJoints; ++j)
      res.q[j] = std::clamp(res.q[j] + dq[j], g.joints[j].min_rad, g.joints[j].max_rad);
  }
  // a target outside the ranges leaves a joint pressed against its limit
  if (!res.converged)
    for (int j = 0; j < kNumLegJoints; ++j)
      if (res.q[j] <= g.joints[j].min_rad || res.q[j] >= g.joints[j].max_rad) res.within_limits = false;
  return res;
}

}  // namespace ka::motion
