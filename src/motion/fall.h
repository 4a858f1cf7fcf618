// Fall detection from the torso's accelerometer and gyro: lying on the
// front, on the back or on a side, with hysteresis.
//
// At rest ACC reads the world's up direction in the torso frame, g long
// (body.h: our frame x forward, y left, z up). Lying face down it points
// along -x, on the back along +x, on the left side along -y, on the right
// side along +y (after UT Austin Villa's and FC Portugal's tests,
// nao-motion-facts.md 2.1-2.2). A walking torso accelerates for a few
// cycles at a time; ACC is low-passed and the tilt must last before a fall
// is called, and the torso must come back near upright for a while before
// it is cleared.
#pragma once

#include <Eigen/Core>

#include "core/params.h"
#include "core/status.h"
#include "motion/body.h"

namespace ka::motion {

struct FallParams {
  double filter_tau_s = 0.1;        // s, time constant of ACC's low-pass; ours
  double fallen_tilt_deg = 55;      // deg, filtered up axis this far from the torso's z: lying; ours
  double upright_tilt_deg = 30;     // deg, back within this: up again (hysteresis); ours
  double confirm_s = 0.1;           // s, the tilt held this long before a fall is called; ours
  double clear_s = 0.3;             // s, upright this long before the fall is cleared; ours
  double rest_gyro_dps = 20;        // deg/s, every gyro axis below this: at rest; ours (FC Portugal waits for < 10, nao-motion-facts.md 2.2)
  double rest_s = 0.1;              // s, at rest this long before at_rest(); ours
  double gravity_mps2 = 9.81;       // m/s^2, SimSpark's world gravity (nao-motion-facts.md 1.2)
  Status Validate() const;
};
void Describe(FallParams& p, ParamRegistry& r);  // keys "fall.<field>"

enum class Lying { kUpright = 0, kFront, kBack, kLeftSide, kRightSide };
const char* LyingName(Lying l);

// How the torso lies for a gravity direction in the torso frame (ACC at
// rest): the axis nearest to down among -x (front), +x (back), -y (left
// side), +y (right side), or upright when z is the most up.
Lying Classify(const Eigen::Vector3d& up_in_torso);

// One step of the first-order low-pass FallDetector filters ACC with: `filtered` moves towards
// `acc` by dt_s / (tau_s + dt_s) (tau_s 0: onto it).
inline void LowPassAcc(const Eigen::Vector3d& acc, double tau_s, double dt_s, Eigen::Vector3d* filtered) {
  const double k = tau_s > 0 ? dt_s / (tau_s + dt_s) : 1.0;
  *filtered += k * (acc - *filtered);
}

class FallDetector {
 public:
  explicit FallDetector(const FallParams& p = {}, double cycle_s = 0.02) : p_(p), cycle_s_(cycle_s) {}
  void Reset();
  // One cycle of sensors (acc_mps2 and gyro_rps of BodySensors).
  void Update(const Eigen::Vector3d& acc_mps2, const Eigen::Vector3d& gyro_rps);
  void Update(const BodySensors& s) { Update(s.acc_mps2, s.gyro_rps); }

  bool fallen() const { return fallen_; }
  // How it lies now (kUpright unless fallen()).
  Lying lying() const { return fallen_ ? Classify(filtered_) : Lying::kUpright; }
  // The gyro has been quiet for rest_s.
  bool at_rest() const { return rest_time_s_ + 1e-9 >= p_.rest_s; }
  // deg, the filtered up direction's angle from the torso's z axis.
  double tilt_deg() const;
  const Eigen::Vector3d& filtered_acc() const { return filtered_; }
  long long falls() const { return falls_; }  // upright -> fallen transitions since Reset

 private:
  FallParams p_;
  double cycle_s_;
  Eigen::Vector3d filtered_{0, 0, 9.81};
  bool fallen_ = false;
  double tilted_s_ = 0, upright_s_ = 0, rest_time_s_ = 0;
  long long falls_ = 0;
};

}  // namespace ka::motion
