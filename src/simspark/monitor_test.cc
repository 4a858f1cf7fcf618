#include "simspark/monitor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "simspark/fixtures_for_test.h"
#include "simspark/transcript.h"

namespace ka::simspark {
namespace {

using testing::CountOccurrences;
using testing::ReadFixture;

constexpr const char* kFull =
    "((FieldLength 30)(time 1.5)(team_left A)(play_mode 3))(RSG 0 1)("
    "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -10 10 10 1)(nd Light (setDiffuse 1 1 1 1)))"
    "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 2 3 0.04 1)(nd StaticMesh (setVisible 1) (load models/soccerball.obj)))"
    "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)"
    " (nd TRF (SLT 0 -1 0 0 1 0 0 0 0 0 1 0 -3 1 0.38 1)"
    "  (nd TRF (SLT -1 0 0 0 0 0 1 0 0 1 0 0 0 0 0 1)"
    "   (nd StaticMesh (load models/naobody0.obj) (resetMaterials matNum4 matLeft naowhite))))))";

TEST(Monitor, FullFrameGivesBallAndRobot) {
  MonitorScene s;
  ASSERT_TRUE(s.Apply(kFull).ok());
  EXPECT_DOUBLE_EQ(s.time_s(), 1.5);
  EXPECT_EQ(s.play_mode(), 3);
  EXPECT_EQ(s.team_left(), "A");
  ASSERT_TRUE(s.Ball());
  EXPECT_EQ(*s.Ball(), (Vec3{2, 3, 0.04}));
  const auto robots = s.Robots();
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_EQ(robots[0].side, Side::kLeft);
  EXPECT_EQ(robots[0].unum, 4);
  EXPECT_DOUBLE_EQ(robots[0].pose.p.x, -3);
  EXPECT_DOUBLE_EQ(robots[0].pose.p.y, 1);
  // rotated -90 deg about z: the Nao's local +Y faces +x
  EXPECT_NEAR(robots[0].pose.theta, 0, 1e-12);
  EXPECT_TRUE(s.Robot(Side::kLeft, 4));
  EXPECT_FALSE(s.Robot(Side::kRight, 4));
}

TEST(Monitor, DeltaUpdatesOnlyTheNodesItCarries) {
  MonitorScene s;
  ASSERT_TRUE(s.Apply(kFull).ok());
  // the ball moves; the robot's parent transform turns by +90 deg
  ASSERT_TRUE(s.Apply("((time 1.54))(RDS 0 1)((nd(nd))(nd (SLT 1 0 0 0 0 1 0 0 0 0 1 0 2.5 3 0.04 1)(nd StaticMesh))"
                      "(nd (SLT 0 1 0 0 -1 0 0 0 0 0 1 0 0 0 0 1)(nd(nd(nd)))))")
                  .ok());
  EXPECT_DOUBLE_EQ(s.time_s(), 1.54);
  EXPECT_EQ(s.play_mode(), 3);  // not in the delta: kept
  EXPECT_EQ(*s.Ball(), (Vec3{2.5, 3, 0.04}));
  const auto r = s.Robots().at(0);
  EXPECT_NEAR(r.pose.p.x, -1, 1e-12);  // (-3, 1) turned by +90 deg
  EXPECT_NEAR(r.pose.p.y, -3, 1e-12);
  EXPECT_NEAR(r.pose.theta, kPi / 2, 1e-12);
  // a delta without SLTs changes nothing
  ASSERT_TRUE(s.Apply("((time 1.58))(RDS 0 1)((nd)(nd(nd))(nd(nd(nd(nd)))))").ok());
  EXPECT_EQ(*s.Ball(), (Vec3{2.5, 3, 0.04}));
  EXPECT_EQ(s.delta_frames(), 2);
}

TEST(Monitor, MismatchedOrEarlyDeltasAreErrors) {
  MonitorScene s;
  EXPECT_FALSE(s.Apply("((time 0))(RDS 0 1)((nd))").ok());
  ASSERT_TRUE(s.Apply(kFull).ok());
  // one node too many at the top level
  EXPECT_FALSE(s.Apply("((time 2))(RDS 0 1)((nd)(nd)(nd)(nd (SLT 1 0 0 0 0 1 0 0 0 0 1 0 9 9 9 1)))").ok());
  // a bad matrix
  EXPECT_FALSE(s.Apply("((time 2))(RDS 0 1)((nd)(nd (SLT 1 0 0)))").ok());
  EXPECT_FALSE(s.Apply("((time 2))(XYZ 0 1)((nd))").ok());
  EXPECT_FALSE(s.Apply("((time 2)").ok());
  // the failed messages changed nothing
  EXPECT_EQ(*s.Ball(), (Vec3{2, 3, 0.04}));
  EXPECT_DOUBLE_EQ(s.time_s(), 1.5);
}

TEST(Monitor, RecordedSessionGivesTheTrueBallTrajectory) {
  const std::string text = ReadFixture("pair_monitor.txt");
  const auto lines = TranscriptLines(text);
  ASSERT_EQ(lines.size(), 319u);
  MonitorScene s;
  int max_robots = 0;
  bool saw_placed = false;
  double roll_start_time = -1;
  Vec3 last_ball;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Status st = s.Apply(lines[i]);
    ASSERT_TRUE(st.ok()) << "line " << i + 1 << ": " << st.message();
    ASSERT_TRUE(s.Ball());
    const Vec3 b = *s.Ball();
    if (i == 0) {
      // before kick-off the ball rests at the centre, 1.7 mm into the ground
      EXPECT_NEAR(b.x, 0, 1e-9);
      EXPECT_NEAR(b.z, 0.0402764, 1e-9);
    }
    // the trainer put the ball at (-1, 0.5), then rolled it from the centre at (2, 1) m/s
    if (std::abs(b.x + 1) < 1e-3 && std::abs(b.y - 0.5) < 1e-3) saw_placed = true;
    if (saw_placed && roll_start_time < 0 && b.x > 0.01) roll_start_time = s.time_s();
    last_ball = b;
    int both = 0;
    for (const RobotTruth& r : s.Robots()) both += (r.side != Side::kNone && r.unum == 1);
    max_robots = std::max(max_robots, both);
  }
  EXPECT_EQ(s.full_frames(), CountOccurrences(text, "(RSG 0 1)"));
  EXPECT_EQ(s.delta_frames(), CountOccurrences(text, "(RDS 0 1)"));
  EXPECT_EQ(max_robots, 2);
  EXPECT_TRUE(saw_placed);
  EXPECT_GT(roll_start_time, 0);
  // it rolled along (2, 1) and stopped after the measured distance for its
  // speed: 0.677 m per m/s (simspark-measured.md), 1.51 m at 2.24 m/s
  EXPECT_NEAR(std::atan2(last_ball.y, last_ball.x), std::atan2(1.0, 2.0), 0.01);
  EXPECT_NEAR(std::hypot(last_ball.x, last_ball.y), 0.677 * std::hypot(2.0, 1.0), 0.05);
}

TEST(Monitor, RecordedRobotsAtTheirBeams) {
  const std::string text = ReadFixture("pair_monitor.txt");
  const auto lines = TranscriptLines(text);
  MonitorScene s;
  std::optional<RobotTruth> alpha, beta;
  for (std::string_view l : lines) {
    ASSERT_TRUE(s.Apply(l).ok());
    if (auto a = s.Robot(Side::kLeft, 1)) alpha = a;
    if (auto b = s.Robot(Side::kRight, 1)) beta = b;
  }
  ASSERT_TRUE(alpha && beta);
  EXPECT_EQ(s.team_left(), "Alpha");
  EXPECT_EQ(s.team_right(), "Beta");
  // Alpha was beamed to (-2, 0, 0 deg): beam noise is +-0.05 m, +-10 deg
  EXPECT_NEAR(alpha->pose.p.x, -2, 0.06);
  EXPECT_NEAR(alpha->pose.p.y, 0, 0.06);
  EXPECT_NEAR(alpha->pose.theta, 0, 10.5 * kDegToRad);
  // the torso of a standing Nao
  EXPECT_NEAR(alpha->torso_m.z, 0.385, 0.02);
  // the right team faces -x
  EXPECT_GT(std::abs(beta->pose.theta), kPi - 10.5 * kDegToRad);
}

TEST(Monitor, RecordedRobotHasItsLimbsBelowItsTorso) {
  const std::string text = ReadFixture("pair_monitor.txt");
  MonitorScene s;
  std::optional<RobotTruth> alpha;
  std::vector<BodyPartTruth> parts;
  for (std::string_view l : TranscriptLines(text)) {
    ASSERT_TRUE(s.Apply(l).ok());
    if (auto a = s.Robot(Side::kLeft, 1)) {
      alpha = a;
      parts = s.BodyParts(Side::kLeft, 1);
    }
  }
  ASSERT_TRUE(alpha);
  // standing: the torso's up axis is the field's
  EXPECT_GT(alpha->up.z, 0.95);
  auto find = [&](const std::string& name) -> const BodyPartTruth* {
    for (const BodyPartTruth& p : parts)
      if (p.name == name) return &p;
    return nullptr;
  };
  const BodyPartTruth* body = find("naobody0");
  const BodyPartTruth* lfoot = find("lfoot");
  const BodyPartTruth* rfoot = find("rfoot");
  const BodyPartTruth* head = find("naohead");
  ASSERT_TRUE(body && lfoot && rfoot && head);
  EXPECT_NEAR(body->position_m.z, alpha->torso_m.z, 0.1);
  // the feet on the ground, the head above the torso, the two robots' parts not mixed up
  EXPECT_LT(lfoot->position_m.z, 0.06);
  EXPECT_LT(rfoot->position_m.z, 0.06);
  EXPECT_GT(head->position_m.z, alpha->torso_m.z + 0.1);
  EXPECT_NEAR(lfoot->position_m.x, alpha->pose.p.x, 0.15);
  // body, head, and two each of upper arm, lower arm, thigh, shank, foot
  EXPECT_EQ(parts.size(), 12u);
  EXPECT_TRUE(s.BodyParts(Side::kLeft, 7).empty());
}

TEST(Monitor, MultiplyIsColumnMajor) {
  // a translation after a rotation: translate(1,0,0) * rotz(90)
  const Matrix4 t = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1};
  const Matrix4 r = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const Matrix4 tr = Multiply(t, r);
  EXPECT_EQ(Translation(tr), (Vec3{1, 0, 0}));
  const Matrix4 rt = Multiply(r, t);
  EXPECT_NEAR(Translation(rt).y, 1, 1e-15);
  EXPECT_EQ(Multiply(IdentityMatrix(), r), r);
}

TEST(Monitor, FoulsFromTheHeaderEachOnce) {
  MonitorScene s;
  // header-only messages, as the server's referee adds (foul INDEX TYPE TEAM UNUM)
  ASSERT_TRUE(s.Apply("((time 1.5)(foul 1 1 1 2)(foul 2 4 2 1))").ok());
  ASSERT_EQ(s.fouls().size(), 2u);
  EXPECT_EQ(s.fouls()[0].type, 1);
  EXPECT_EQ(s.fouls()[0].side, Side::kLeft);
  EXPECT_EQ(s.fouls()[0].unum, 2);
  EXPECT_EQ(s.fouls()[1].side, Side::kRight);
  EXPECT_EQ(FoulTypeName(s.fouls()[1].type), "incapable");
  // a repeated foul (a full state sent again) is not counted twice; a new one is
  ASSERT_TRUE(s.Apply("((time 1.6)(foul 2 4 2 1)(foul 3 6 1 3))").ok());
  ASSERT_EQ(s.fouls().size(), 3u);
  EXPECT_EQ(FoulTypeName(s.fouls()[2].type), "charging");
  // a foul survives a message whose scene does not fit
  EXPECT_FALSE(s.Apply("((time 1.7)(foul 4 1 2 1))(RDS 0 1)((nd))").ok());
  EXPECT_EQ(s.fouls().size(), 4u);
  EXPECT_EQ(FoulTypeName(42), "type_42");
  EXPECT_FALSE(s.fouls()[2].repeat);
}

// A penalised robot held up 0.5 s is recorded every cycle: one penalty, its
// records after the first repeats; the same robot fouled again later is a new one.
TEST(Monitor, AHeldRobotsFoulRecordsAreRepeats) {
  MonitorScene s;
  int index = 0;
  for (int c = 0; c < 26; ++c) {
    const std::string t = std::to_string(10 + 0.02 * c);
    ASSERT_TRUE(s.Apply("((time " + t + ")(foul " + std::to_string(++index) + " 6 2 1))").ok());
  }
  ASSERT_TRUE(s.Apply("((time 10.6)(foul " + std::to_string(++index) + " 1 1 2))").ok());  // another robot
  ASSERT_TRUE(s.Apply("((time 20)(foul " + std::to_string(++index) + " 6 2 1))").ok());    // the same, later
  ASSERT_EQ(s.fouls().size(), 28u);
  int penalties = 0;
  for (const auto& f : s.fouls()) penalties += f.repeat ? 0 : 1;
  EXPECT_EQ(penalties, 3);
  EXPECT_FALSE(s.fouls()[0].repeat);
  EXPECT_TRUE(s.fouls()[25].repeat);
  EXPECT_DOUBLE_EQ(s.fouls()[27].time_s, 20);
}

}  // namespace
}  // namespace ka::simspark
