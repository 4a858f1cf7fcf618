// Target angles to SimSpark hinge speeds. The server takes a joint velocity
// (rad/s, clipped at the joint's maximum speed) and reports the angle one
// cycle behind the last command (nao-motion-facts.md 1.6, after FC
// Portugal's controller): the angle the joint has by now is the reported one
// plus the last command's travel; the command is the speed that closes the
// rest in one cycle, within the speed limit.
#pragma once

#include <array>

#include "motion/nao_model.h"

namespace ka::motion {

class JointController {
 public:
  explicit JointController(double cycle_s = 0.02) : cycle_s_(cycle_s) {}  // SimSpark's step (simspark-facts.md 2.1)

  // The speed for one hinge this cycle.
  double Command(double target_rad, double reported_rad, const JointSpec& joint);
  // The angle it predicts the joint has now (reported + the last command's travel).
  double Predicted(double reported_rad) const { return reported_rad + last_rps_ * cycle_s_; }
  double last_command_rps() const { return last_rps_; }
  void Reset() { last_rps_ = 0; }

 private:
  double cycle_s_;
  double last_rps_ = 0;
};

}  // namespace ka::motion
