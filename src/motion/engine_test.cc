#include "motion/engine.h"

#include <gtest/gtest.h>

namespace ka::motion {
namespace {

// A skill that runs a fixed number of cycles, bending the right knee.
class CountingSkill : public Skill {
 public:
  CountingSkill(int cycles, int* started) : left_(cycles), started_(started) {}
  void Start(const BodySensors&, const BodyPose&) override { ++*started_; }
  bool Step(const BodySensors&, BodyPose* t) override {
    t->leg(Side::kRight, kKnee) = -1.0;
    return --left_ > 0;
  }

 private:
  int left_;
  int* started_;
};

BodySensors Upright() {
  BodySensors s;
  s.acc_mps2 = {0, 0, 9.81};
  return s;
}

BodySensors LyingOnTheBack() {
  BodySensors s;
  s.acc_mps2 = {9.81, 0, 0};  // gravity along the torso's forward axis: face up
  return s;
}

BodySensors LyingOnTheFront() {
  BodySensors s;
  s.acc_mps2 = {-9.81, 0, 0};  // face down
  return s;
}

EngineParams NoSettling() {
  EngineParams p;
  p.settle_s = 0;
  return p;
}

MotionEngine Engine(int* kicks, int* get_ups, const EngineParams& p = NoSettling()) {
  auto model = NaoModel::ForType(0);
  MotionEngine e(*model, WalkParams{}, ImuParams{}, FallParams{}, p);
  e.set_kick([kicks](const KickRequest&) { return std::unique_ptr<Skill>(std::make_unique<CountingSkill>(10, kicks)); });
  e.set_get_up([get_ups] { return std::unique_ptr<Skill>(std::make_unique<CountingSkill>(20, get_ups)); });
  return e;
}

TEST(MotionEngine, AKickRunsToItsEndThenTheWalkResumes) {
  int kicks = 0, get_ups = 0;
  MotionEngine e = Engine(&kicks, &get_ups);
  MotionRequest walk;
  walk.walk.vx_mps = 0.2;
  for (int i = 0; i < 20; ++i) e.Step(Upright(), walk, 0.02);
  EXPECT_FALSE(e.busy());
  MotionRequest kick = walk;
  kick.kick = KickRequest{};
  e.Step(Upright(), kick, 0.02);
  EXPECT_EQ(kicks, 1);
  EXPECT_TRUE(e.busy());
  EXPECT_DOUBLE_EQ(e.targets().leg(Side::kRight, kKnee), -1.0);
  // while it runs, walk commands and further kicks are not followed, and nothing is odometry
  for (int i = 0; i < 8; ++i) {
    e.Step(Upright(), kick, 0.02);
    EXPECT_EQ(e.odometry().dx_m, 0.0);
  }
  EXPECT_EQ(kicks, 1);
  e.Step(Upright(), walk, 0.02);  // its last cycle
  EXPECT_FALSE(e.busy());
  for (int i = 0; i < 30; ++i) e.Step(Upright(), walk, 0.02);
  EXPECT_EQ(e.state(), MotionEngine::State::kWalk);
  EXPECT_EQ(e.kicks(), 1);
}

TEST(MotionEngine, AFallWaitsForRestThenGetsUpAndRetries) {
  int kicks = 0, get_ups = 0;
  MotionEngine e = Engine(&kicks, &get_ups);
  for (int i = 0; i < 10; ++i) e.Step(Upright(), {}, 0.02);
  for (int i = 0; i < 20; ++i) e.Step(LyingOnTheBack(), {}, 0.02);
  EXPECT_TRUE(e.fallen());
  EXPECT_EQ(e.falls(), 1);
  EXPECT_TRUE(e.busy());
  // a lying robot at rest starts its get-up, which still lying does not end
  EXPECT_EQ(get_ups, 1);
  EXPECT_EQ(e.state(), MotionEngine::State::kSkill);
  // the get-up (20 cycles) ended lying: the engine tries once more
  for (int i = 0; i < 25; ++i) e.Step(LyingOnTheBack(), {}, 0.02);
  EXPECT_EQ(get_ups, 2);
  EXPECT_EQ(e.falls(), 1);  // one fall, two tries
  EXPECT_EQ(e.get_ups(), 2);
  EXPECT_EQ(e.get_ups_back(), 2);  // both from lying on the back
  EXPECT_EQ(e.falls_back(), 1);    // but one fall
  // upright again: the fall clears and the walk resumes after the get-up ends
  for (int i = 0; i < 60; ++i) e.Step(Upright(), {}, 0.02);
  EXPECT_FALSE(e.fallen());
  EXPECT_EQ(e.state(), MotionEngine::State::kWalk);
}

// The get-ups are counted by how the robot lay when each began.
TEST(MotionEngine, GetUpsFromTheBackAreCountedApart) {
  int kicks = 0, get_ups = 0;
  MotionEngine e = Engine(&kicks, &get_ups);
  for (int i = 0; i < 10; ++i) e.Step(Upright(), {}, 0.02);
  for (int i = 0; i < 20; ++i) e.Step(LyingOnTheFront(), {}, 0.02);
  ASSERT_EQ(e.get_ups(), 1);
  EXPECT_EQ(e.get_ups_back(), 0);
  EXPECT_EQ(e.falls_back(), 0);
  for (int i = 0; i < 60; ++i) e.Step(Upright(), {}, 0.02);
  for (int i = 0; i < 20; ++i) e.Step(LyingOnTheBack(), {}, 0.02);
  EXPECT_EQ(e.falls(), 2);
  const long long front = e.get_ups() - e.get_ups_back();
  EXPECT_EQ(e.get_ups_back(), 1);
  EXPECT_EQ(e.falls_back(), 1);
  EXPECT_GE(front, 1);  // the front fall's (a try that ends before the fall clears is tried again)
}

TEST(MotionEngine, AtTheStartItOnlyEasesIntoTheStance) {
  int kicks = 0, get_ups = 0;
  EngineParams p;
  p.settle_s = 0.6;
  MotionEngine e = Engine(&kicks, &get_ups, p);
  MotionRequest kick;
  kick.walk.vx_mps = 0.3;
  kick.kick = KickRequest{};
  BodySensors straight = LyingOnTheBack();  // a robot being made reads anything
  e.Step(straight, kick, 0.02);
  // the first target is where the body is (straight legs), not the stance's crouch
  EXPECT_NEAR(e.targets().leg(Side::kLeft, kKnee), 0.0, 0.05);
  for (int i = 0; i < 28; ++i) e.Step(straight, kick, 0.02);
  EXPECT_EQ(kicks, 0);
  EXPECT_EQ(get_ups, 0);
  EXPECT_FALSE(e.busy());
  EXPECT_EQ(e.odometry().dx_m, 0.0);
  // by its end the legs are in the stance
  MotionEngine ref = Engine(&kicks, &get_ups);
  ref.Step(Upright(), {}, 0.02);
  EXPECT_NEAR(e.targets().leg(Side::kLeft, kKnee), ref.targets().leg(Side::kLeft, kKnee), 0.05);
}

TEST(MotionEngine, ARestartDropsTheKickAndTheFallAndEasesIntoTheStance) {
  int kicks = 0, get_ups = 0;
  EngineParams p;
  p.settle_s = 0.2;
  MotionEngine e = Engine(&kicks, &get_ups, p);
  MotionRequest walk;
  walk.walk.vx_mps = 0.3;
  for (int i = 0; i < 40; ++i) e.Step(Upright(), walk, 0.02);
  MotionRequest kick = walk;
  kick.kick = KickRequest{};
  e.Step(Upright(), kick, 0.02);
  ASSERT_TRUE(e.busy());
  // moved by the trainer mid-kick: a jolt as it drops, then upright on bent legs
  e.Restart();
  EXPECT_FALSE(e.busy());
  BodySensors jolt = LyingOnTheBack(), bent = Upright();
  jolt.joints.leg(Side::kLeft, kKnee) = bent.joints.leg(Side::kLeft, kKnee) = -1.2;
  e.Step(jolt, walk, 0.02);
  EXPECT_NEAR(e.targets().leg(Side::kLeft, kKnee), -1.2, 0.05);  // from where the body is
  EXPECT_EQ(e.odometry().dx_m, 0.0);
  for (int i = 0; i < 9; ++i) e.Step(bent, walk, 0.02);
  EXPECT_EQ(get_ups, 0);
  EXPECT_EQ(e.falls(), 0);
  EXPECT_EQ(e.kicks(), 1);  // the counts are kept
  // after the settling the walk starts again from standing: the first cycles walk slowly
  for (int i = 0; i < 5; ++i) e.Step(Upright(), walk, 0.02);
  EXPECT_EQ(e.state(), MotionEngine::State::kWalk);
  EXPECT_LT(e.odometry().dx_m, 0.3 * 0.02);
}

TEST(MotionEngine, ARestartSetsTheTorsoEstimateFromAccOnceTheBodyIsStill) {
  int kicks = 0, get_ups = 0;
  MotionEngine e = Engine(&kicks, &get_ups);
  MotionRequest stand;
  // lying on its back long enough for the estimate to know it
  for (int i = 0; i < 200; ++i) e.Step(LyingOnTheBack(), stand, 0.02);
  ASSERT_LT(e.torso().attitude().pitch_rad, -1.2);
  // placed upright by the trainer: the gyro saw no turn; one jolted reading, then still
  e.Restart();
  BodySensors jolt = Upright();
  jolt.acc_mps2 = {3, 0, 14};
  e.Step(jolt, stand, 0.02);
  // still: each reading within 5 deg of the one before, the first upright one is not
  for (int i = 0; i < MotionEngine::kRelevelCycles; ++i) e.Step(Upright(), stand, 0.02);
  EXPECT_LT(e.torso().attitude().pitch_rad, -0.8);  // not yet
  e.Step(Upright(), stand, 0.02);
  EXPECT_NEAR(e.torso().attitude().pitch_rad, 0.0, 1e-9);
  EXPECT_NEAR(e.torso().attitude().roll_rad, 0.0, 1e-9);
  // without a restart the estimate comes round only slowly
  MotionEngine slow = Engine(&kicks, &get_ups);
  for (int i = 0; i < 200; ++i) slow.Step(LyingOnTheBack(), stand, 0.02);
  for (int i = 0; i < 3; ++i) slow.Step(Upright(), stand, 0.02);
  EXPECT_LT(slow.torso().attitude().pitch_rad, -0.8);
}

TEST(MotionEngine, WithoutSkillsAKickIsIgnored) {
  auto model = NaoModel::ForType(0);
  MotionEngine e(*model, WalkParams{}, ImuParams{}, FallParams{}, NoSettling());
  MotionRequest kick;
  kick.kick = KickRequest{};
  e.Step(Upright(), kick, 0.02);
  EXPECT_FALSE(e.busy());
  EXPECT_EQ(e.kicks(), 0);
}

// While a skill runs the walk's odometry is zero; back in the walk, the first cycle reports the
// turn the gyro saw meanwhile (a kick or a get-up can leave the body turned), once.
TEST(MotionEngine, TheTurnDuringASkillComesBackAsOdometry) {
  for (bool report : {true, false}) {
    int kicks = 0, get_ups = 0;
    EngineParams p = NoSettling();
    p.skill_turn_odometry = report;
    MotionEngine e = Engine(&kicks, &get_ups, p);
    for (int i = 0; i < 20; ++i) e.Step(Upright(), {}, 0.02);
    MotionRequest kick;
    kick.kick = KickRequest{};
    BodySensors turning = Upright();
    turning.gyro_rps = {0, 0, 0.5};  // rad/s about the torso's (upright: the world's) vertical
    double odo = 0;
    int turned = 0;
    e.Step(turning, kick, 0.02);  // starts the kick: this cycle's turn is the skill's
    ++turned;
    while (e.busy()) {
      odo += e.odometry().dtheta_rad;
      e.Step(turning, kick, 0.02);
      ++turned;
    }
    // the walk's first cycle: still, and the turn reported
    odo += e.odometry().dtheta_rad;
    for (int i = 0; i < 10; ++i) {
      e.Step(Upright(), {}, 0.02);
      odo += e.odometry().dtheta_rad;
    }
    EXPECT_EQ(kicks, 1);
    // the last busy cycle's gyro turn ends the skill in the same cycle: every turned cycle counts
    EXPECT_NEAR(odo, report ? 0.5 * 0.02 * turned : 0.0, 1e-9) << report;
  }
}

// Away from the walk the turn the odometry has not reported yet grows with the gyro's turn; the
// walk's first cycle reports it and it is 0 again; walking it is 0 however the torso turns.
TEST(MotionEngine, TheUnreportedTurnIsTheGyrosSinceTheWalkWasLeft) {
  int kicks = 0, get_ups = 0;
  MotionEngine e = Engine(&kicks, &get_ups, NoSettling());
  BodySensors turning = Upright();
  turning.gyro_rps = {0, 0, 0.5};
  for (int i = 0; i < 20; ++i) {
    e.Step(turning, {}, 0.02);
    EXPECT_EQ(e.unreported_turn_rad(), 0.0);
  }
  MotionRequest kick;
  kick.kick = KickRequest{};
  e.Step(turning, kick, 0.02);
  ASSERT_TRUE(e.busy());
  int turned = 1;
  double reported = 0;
  while (e.busy()) {
    EXPECT_NEAR(e.unreported_turn_rad(), 0.5 * 0.02 * turned, 1e-9);
    reported += e.odometry().dtheta_rad;
    e.Step(turning, kick, 0.02);
    ++turned;
  }
  // the skill ended: the turn still unreported until the walk's first cycle reports it
  EXPECT_NEAR(e.unreported_turn_rad(), 0.5 * 0.02 * turned, 1e-9);
  reported += e.odometry().dtheta_rad;
  e.Step(Upright(), {}, 0.02);
  reported += e.odometry().dtheta_rad;
  EXPECT_EQ(e.unreported_turn_rad(), 0.0);
  EXPECT_NEAR(reported, 0.5 * 0.02 * turned, 1e-9);
}

// A get-up's swings leave the gyro's tilt estimate off; when it ends the estimate is levelled
// from the filtered ACC.
TEST(MotionEngine, AGetUpEndsWithTheTorsoEstimateLevelled) {
  for (bool level : {true, false}) {
    int kicks = 0, get_ups = 0;
    EngineParams p = NoSettling();
    p.level_after_get_up = level;
    MotionEngine e = Engine(&kicks, &get_ups, p);
    // a get-up that ends standing still for long enough to settle the filtered ACC
    e.set_get_up([&get_ups] { return std::unique_ptr<Skill>(std::make_unique<CountingSkill>(60, &get_ups)); });
    for (int i = 0; i < 10; ++i) e.Step(Upright(), {}, 0.02);
    for (int i = 0; i < 20; ++i) e.Step(LyingOnTheBack(), {}, 0.02);
    ASSERT_EQ(e.state(), MotionEngine::State::kSkill);
    // standing again, the gyro rolls the estimate while ACC reads more than g (not gravity alone)
    BodySensors rising = Upright();
    rising.acc_mps2 = {0, 0, 14};
    rising.gyro_rps = {2.0, 0, 0};
    while (e.state() == MotionEngine::State::kSkill) e.Step(rising, {}, 0.02);
    const TorsoAttitude a = e.torso().attitude();
    const double tilt = std::hypot(a.roll_rad, a.pitch_rad);
    if (level) EXPECT_LT(tilt, 0.05);
    else EXPECT_GT(tilt, 0.3);
  }
}

}  // namespace
}  // namespace ka::motion
