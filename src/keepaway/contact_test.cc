#include "keepaway/contact.h"

#include <gtest/gtest.h>

#include <vector>

namespace ka::keepaway {
namespace {

// Two robots a metre apart walk together, touch, and part or fall; 20 ms steps.
class Rig {
 public:
  explicit Rig(ContactParams p = {}) : meter(p) {}
  void Step(double gap_m, bool a_lies = false, bool b_lies = false) {
    const std::vector<Vec2> robots = {{0, 0}, {gap_m, 0}, {5, 5}};  // the third stands apart
    const std::vector<char> lying = {static_cast<char>(a_lies), static_cast<char>(b_lies), 0};
    meter.Update(t, robots, lying);
    t += 0.02;
  }
  void Steps(int n, double gap_m, bool a_lies = false, bool b_lies = false) {
    for (int i = 0; i < n; ++i) Step(gap_m, a_lies, b_lies);
  }
  ContactMeter meter;
  double t = 10;
};

TEST(ContactMeter, CountsRobotSecondsInContactAndSpells) {
  Rig r;
  r.Steps(10, 1.0);
  r.Steps(50, 0.22);  // 50 steps in contact (each counts the 20 ms up to it): 1 s for each of the two
  r.Steps(10, 1.0);
  const ContactCounts& c = r.meter.counts();
  EXPECT_EQ(c.spells, 2);
  EXPECT_NEAR(c.contact_robot_s, 2.0, 1e-9);
  EXPECT_NEAR(c.push_robot_s, 2 * (1.0 - 0.5), 1e-9);  // beyond each spell's first 0.5 s
  EXPECT_EQ(c.falls, 0);
}

TEST(ContactMeter, AFallSoonAfterTheTouchIsTheImpacts) {
  Rig r;
  r.Steps(5, 1.0);
  r.Steps(10, 0.2);         // 0.2 s of contact
  r.Steps(20, 0.6);         // parted, still standing for 0.4 s
  r.Steps(20, 0.6, true);   // then robot a reaches the ground
  const ContactCounts& c = r.meter.counts();
  EXPECT_EQ(c.falls, 1);
  EXPECT_EQ(c.impact_falls, 1);
  EXPECT_EQ(c.push_falls, 0);
  EXPECT_DOUBLE_EQ(c.impact_fall_share(), 0.5);  // one fall for two spells
}

TEST(ContactMeter, AFallInALongPushIsThePushsAndGivesARate) {
  Rig r;
  r.Steps(5, 1.0);
  r.Steps(100, 0.21);              // 2 s of pushing
  r.Steps(10, 0.21, false, true);  // robot b falls: a stands alone now
  const ContactCounts& c = r.meter.counts();
  EXPECT_EQ(c.falls, 1);
  EXPECT_EQ(c.push_falls, 1);
  EXPECT_EQ(c.impact_falls, 0);
  EXPECT_NEAR(c.push_robot_s, 2 * 1.5, 1e-9);
  EXPECT_NEAR(c.push_fall_rate_per_s(), 1 / 3.0, 1e-9);
}

TEST(ContactMeter, FallsAwayFromOthersAreNotContacts) {
  Rig r;
  r.Steps(5, 0.22);
  r.Steps(100, 2.0);        // parted 2 s ago
  r.Steps(5, 2.0, true);
  const ContactCounts& c = r.meter.counts();
  EXPECT_EQ(c.falls, 1);
  EXPECT_EQ(c.impact_falls + c.push_falls, 0);
}

TEST(ContactMeter, ARobotLyingAtTheStartIsNoFallAndALyingOneTouchesNobody) {
  Rig r;
  r.Steps(50, 0.2, true);  // a lies beside b from the start
  const ContactCounts& c = r.meter.counts();
  EXPECT_EQ(c.falls, 0);
  EXPECT_EQ(c.spells, 0);
  EXPECT_EQ(c.contact_robot_s, 0.0);
  r.meter.Reset();
  EXPECT_EQ(r.meter.counts().falls, 0);
}

TEST(ContactMeter, ParamsAreChecked) {
  ContactParams p;
  EXPECT_TRUE(p.Validate().ok());
  p.distance_m = 0;
  EXPECT_FALSE(p.Validate().ok());
}

}  // namespace
}  // namespace ka::keepaway
