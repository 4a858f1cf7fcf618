#include "motion/imu.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ka::motion {

Status ImuParams::Validate() const {
  if (!(gravity_mps2 > 0 && accel_gate_mps2 > 0 && accel_gain_per_s >= 0 && fallen_tilt_rad > 0))
    return Status::Error("imu parameters must be positive");
  return Status::Ok();
}

void TorsoEstimator::Reset(double yaw_rad) { q_ = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()); }

void TorsoEstimator::Update(const Eigen::Vector3d& gyr_dps_server, const Eigen::Vector3d& acc_server, double dt) {
  UpdateOurFrame(FromServerTorso(gyr_dps_server) * (std::numbers::pi / 180.0), FromServerTorso(acc_server), dt);
}

void TorsoEstimator::ResetFromAcc(const Eigen::Vector3d& a) {
  // the rotation taking the up ACC reads (torso frame) to the world's up
  q_ = a.norm() > 0 ? Eigen::Quaterniond::FromTwoVectors(a.normalized(), Eigen::Vector3d::UnitZ()) : Eigen::Quaterniond::Identity();
}

void TorsoEstimator::LevelFromAcc(const Eigen::Vector3d& a) {
  if (!(a.norm() > 0)) return;
  const Eigen::Quaterniond level = Eigen::Quaterniond::FromTwoVectors(a.normalized(), Eigen::Vector3d::UnitZ());
  q_ = Eigen::Quaterniond(Eigen::AngleAxisd(Heading(q_) - Heading(level), Eigen::Vector3d::UnitZ())) * level;
  q_.normalize();
}

void TorsoEstimator::UpdateOurFrame(const Eigen::Vector3d& w, const Eigen::Vector3d& a, double dt) {
  // the gyro: rotate by the body rate over the cycle
  const double angle = w.norm() * dt;
  if (angle > 0) q_ = q_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized()));
  // gravity: at rest ACC reads the world's up direction in the torso frame
  const double n = a.norm();
  if (std::abs(n - p_.gravity_mps2) < p_.accel_gate_mps2 && n > 0) {
    const Eigen::Vector3d measured_up = q_ * (a / n);  // where ACC says up is, in the world
    // the small rotation taking the measured up to the world's up, a share of it per cycle
    const Eigen::Vector3d axis = measured_up.cross(Eigen::Vector3d::UnitZ());
    const double s = axis.norm();
    if (s > 1e-12) {
      const double err = std::atan2(s, measured_up.dot(Eigen::Vector3d::UnitZ()));
      const double step = std::min(1.0, p_.accel_gain_per_s * dt) * err;
      q_ = Eigen::Quaterniond(Eigen::AngleAxisd(step, axis / s)) * q_;
    }
  }
  q_.normalize();
}

TorsoAttitude TorsoEstimator::attitude() const {
  // roll about x, pitch about y, yaw about z: R = Rz(yaw) Ry(pitch) Rx(roll)
  const Eigen::Matrix3d r = q_.toRotationMatrix();
  TorsoAttitude t;
  t.pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  t.roll_rad = std::atan2(r(2, 1), r(2, 2));
  t.yaw_rad = std::atan2(r(1, 0), r(0, 0));
  return t;
}

bool TorsoEstimator::fallen() const { return up().z() < std::cos(p_.fallen_tilt_rad); }

}  // namespace ka::motion
