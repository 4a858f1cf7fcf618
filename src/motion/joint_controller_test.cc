#include "motion/joint_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ka::motion {
namespace {

// A hinge as SimSpark runs it: a command acts over the next cycle, and the
// angle reported with the next message does not yet show the last command.
struct DelayedHinge {
  double angle = 0, pending_rps = 0;
  double Report() const { return angle; }
  void Send(double rps, const JointSpec& j) {
    angle += pending_rps * 0.02;
    pending_rps = std::clamp(rps, -j.max_speed_rps, j.max_speed_rps);
    angle = std::clamp(angle, j.min_rad, j.max_rad);
  }
};

TEST(JointController, ReachesATargetUnderTheOneCycleDelayWithoutOvershoot) {
  const JointSpec j = NaoModel::ForType(0)->leg(Side::kLeft).joints[kKnee];  // -130 .. 1 deg
  DelayedHinge h;
  JointController c;
  const double target = -1.0;
  double prev = 0;
  int reached = -1;
  for (int k = 0; k < 60; ++k) {
    h.Send(c.Command(target, h.Report(), j), j);
    EXPECT_GE(h.angle, target - 1e-12) << k;         // never past the target
    EXPECT_LE(h.angle, prev + 1e-12) << k;           // monotone
    EXPECT_LE(std::abs(h.angle - prev), 6.1395 * 0.02 + 1e-12);  // within the speed cap
    prev = h.angle;
    if (reached < 0 && std::abs(h.angle - target) < 1e-9) reached = k;
  }
  // 1 rad at 0.1228 rad per cycle: 9 cycles of travel, one of delay
  ASSERT_GE(reached, 0);
  EXPECT_LE(reached, 11);
  EXPECT_NEAR(h.angle, target, 1e-9);
}

TEST(JointController, NeverAsksPastTheRangeOrTheSpeedCap) {
  const JointSpec j = NaoModel::ForType(2)->leg(Side::kLeft).joints[kAnkleRoll];  // the slow roll of type 2
  JointController c;
  const double rps = c.Command(5.0, 0.0, j);
  EXPECT_NEAR(rps, j.max_speed_rps, 1e-12);
  DelayedHinge h;
  for (int k = 0; k < 100; ++k) h.Send(c.Command(5.0, h.Report(), j), j);
  EXPECT_NEAR(h.angle, j.max_rad, 1e-9);  // stops at the range's end
}

}  // namespace
}  // namespace ka::motion
