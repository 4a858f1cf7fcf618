#include "motion/joint_controller.h"

#include <algorithm>

namespace ka::motion {

double JointController::Command(double target_rad, double reported_rad, const JointSpec& joint) {
  // never ask for an angle past the joint's range
  const double target = std::clamp(target_rad, joint.min_rad, joint.max_rad);
  const double speed = (target - Predicted(reported_rad)) / cycle_s_;
  last_rps_ = std::clamp(speed, -joint.max_speed_rps, joint.max_speed_rps);
  return last_rps_;
}

}  // namespace ka::motion
