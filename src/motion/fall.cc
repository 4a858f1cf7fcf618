#include "motion/fall.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ka::motion {

Status FallParams::Validate() const {
  if (!(filter_tau_s >= 0 && confirm_s >= 0 && clear_s >= 0 && rest_s >= 0 && rest_gyro_dps > 0 && gravity_mps2 > 0))
    return Status::Error("fall parameters must be non-negative (rest_gyro_dps, gravity_mps2 positive)");
  if (!(upright_tilt_deg > 0 && upright_tilt_deg < fallen_tilt_deg && fallen_tilt_deg < 180))
    return Status::Error("fall.upright_tilt_deg must be positive and below fall.fallen_tilt_deg (< 180)");
  return Status::Ok();
}

void Describe(FallParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "fall");
  r.Add("filter_tau_s", &p.filter_tau_s, "s", "time constant of the accelerometer's low-pass", "ours", {0, 5});
  r.Add("fallen_tilt_deg", &p.fallen_tilt_deg, "deg", "filtered up axis this far from the torso's z is lying", "ours", {1, 179});
  r.Add("upright_tilt_deg", &p.upright_tilt_deg, "deg", "back within this tilt is upright again (hysteresis)", "ours", {1, 179});
  r.Add("confirm_s", &p.confirm_s, "s", "tilt held this long before a fall is called", "ours", {0, 5});
  r.Add("clear_s", &p.clear_s, "s", "upright this long before a fall is cleared", "ours", {0, 5});
  r.Add("rest_gyro_dps", &p.rest_gyro_dps, "deg/s", "every gyro axis below this is at rest",
        "ours (FC Portugal waits for < 10 deg/s, nao-motion-facts.md 2.2)", {0.1, 1000});
  r.Add("rest_s", &p.rest_s, "s", "at rest this long before a get-up may start", "ours", {0, 5});
  r.Add("gravity_mps2", &p.gravity_mps2, "m/s^2", "world gravity", "SimSpark spark.rb (nao-motion-facts.md 1.2)", {0.1, 100});
}

const char* LyingName(Lying l) {
  switch (l) {
    case Lying::kUpright: return "upright";
    case Lying::kFront: return "front";
    case Lying::kBack: return "back";
    case Lying::kLeftSide: return "left side";
    case Lying::kRightSide: return "right side";
  }
  return "?";
}

Lying Classify(const Eigen::Vector3d& up) {
  const double ax = std::abs(up.x()), ay = std::abs(up.y());
  if (up.z() >= ax && up.z() >= ay) return Lying::kUpright;
  if (ax >= ay) return up.x() < 0 ? Lying::kFront : Lying::kBack;
  return up.y() < 0 ? Lying::kLeftSide : Lying::kRightSide;
}

void FallDetector::Reset() {
  filtered_ = {0, 0, p_.gravity_mps2};
  fallen_ = false;
  tilted_s_ = upright_s_ = rest_time_s_ = 0;
  falls_ = 0;
}

double FallDetector::tilt_deg() const {
  const double n = filtered_.norm();
  if (n < 1e-9) return 90;
  return std::acos(std::clamp(filtered_.z() / n, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

void FallDetector::Update(const Eigen::Vector3d& acc, const Eigen::Vector3d& gyro) {
  // low-pass: a walking torso's accelerations average out, gravity stays
  LowPassAcc(acc, p_.filter_tau_s, cycle_s_, &filtered_);
  const double tilt = tilt_deg();
  // hysteresis: tilted past fallen_tilt_deg for confirm_s to fall, within upright_tilt_deg for clear_s to rise
  tilted_s_ = tilt > p_.fallen_tilt_deg ? tilted_s_ + cycle_s_ : 0;
  upright_s_ = tilt < p_.upright_tilt_deg ? upright_s_ + cycle_s_ : 0;
  constexpr double kEps = 1e-9;
  if (!fallen_ && tilted_s_ + kEps >= p_.confirm_s && tilted_s_ > 0) {
    fallen_ = true;
    ++falls_;
  } else if (fallen_ && upright_s_ + kEps >= p_.clear_s && upright_s_ > 0) {
    fallen_ = false;
  }
  const double rest = p_.rest_gyro_dps * std::numbers::pi / 180.0;
  rest_time_s_ = gyro.cwiseAbs().maxCoeff() < rest ? rest_time_s_ + cycle_s_ : 0;
}

}  // namespace ka::motion
