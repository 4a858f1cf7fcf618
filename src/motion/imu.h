// The torso's orientation from SimSpark's GYR and ACC, and falls.
//
// GYR is the torso's angular velocity in deg/s and ACC its acceleration
// minus gravity in m/s^2 (reading +9.81 up at rest), both in SimSpark's torso
// frame (x right, y forward, z up; nao-motion-facts.md 1.2). Neither is noisy
// on the server, but a walking torso accelerates, so ACC shows gravity only
// on average. The estimate integrates the gyro and pulls roll and pitch
// towards gravity's direction when ACC reads about g (a complementary
// filter); yaw is the gyro's alone.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/status.h"

namespace ka::motion {

// SimSpark's torso frame (x right, y forward, z up) into ours (x forward, y left, z up).
inline Eigen::Vector3d FromServerTorso(const Eigen::Vector3d& v) { return {v.y(), -v.x(), v.z()}; }

struct ImuParams {
  double gravity_mps2 = 9.81;        // m/s^2, SimSpark's world gravity (simspark-facts.md 2.1)
  double accel_gate_mps2 = 1.0;      // m/s^2, ACC pulls the estimate only when |a| is this close to g; ours
  double accel_gain_per_s = 2.0;     // 1/s, how fast roll and pitch follow gravity's direction; ours
  double fallen_tilt_rad = 1.0472;   // rad, the torso's up axis more than 60 degrees from vertical is a fall; ours
  Status Validate() const;
};

struct TorsoAttitude {
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;  // ours: pitch + tips forward (nose down)
};

class TorsoEstimator {
 public:
  explicit TorsoEstimator(const ImuParams& p = {}) : p_(p) {}
  void Reset(double yaw_rad = 0);
  // At rest, from ACC alone: roll and pitch from gravity's direction, yaw 0.
  void ResetFromAcc(const Eigen::Vector3d& acc_mps2);
  // Roll and pitch from gravity's direction as ACC reads it, the heading of the torso's forward
  // axis kept (for a body standing again after motions that left the estimate tilted).
  void LevelFromAcc(const Eigen::Vector3d& acc_mps2);
  // One cycle: GYR (deg/s) and ACC (m/s^2) as the server sends them, over dt.
  void Update(const Eigen::Vector3d& gyr_dps_server, const Eigen::Vector3d& acc_server, double dt);
  // The same in our frame and units: GYR in rad/s and ACC in m/s^2, as BodySensors holds them.
  void UpdateOurFrame(const Eigen::Vector3d& gyro_rps, const Eigen::Vector3d& acc_mps2, double dt);
  TorsoAttitude attitude() const;
  const ImuParams& params() const { return p_; }
  // The torso's up axis, in the world frame.
  Eigen::Vector3d up() const { return q_ * Eigen::Vector3d::UnitZ(); }
  const Eigen::Quaterniond& rotation() const { return q_; }
  // rad, the heading of the torso's forward axis on the ground (meaningful near upright)
  double heading() const { return Heading(q_); }

  // Lying: the torso's up axis more than fallen_tilt_rad from vertical.
  bool fallen() const;
  // Lying face down (to get up from the front) rather than on the back.
  bool face_down() const { return (q_ * Eigen::Vector3d::UnitX()).z() < 0; }

 private:
  static double Heading(const Eigen::Quaterniond& q) {
    const Eigen::Vector3d f = q * Eigen::Vector3d::UnitX();
    return std::atan2(f.y(), f.x());
  }
  ImuParams p_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();  // torso to world
};

}  // namespace ka::motion
