#include "simspark/perceptors.h"

#include <gtest/gtest.h>

#include <string>

#include "core/rng.h"
#include "simspark/fixtures_for_test.h"
#include "simspark/transcript.h"

namespace ka::simspark {
namespace {

using testing::CountOccurrences;
using testing::ReadFixture;

// the manual's example Nao cycle (robots.tex), pre-0.6.8 GS and hear forms
constexpr const char* kManualExample =
    "(time (now 93.60))(GS (t 0.00) (pm BeforeKickOff))(hear 0.00 self 1000-501)"
    "(GYR (n torso) (rt -0.35 -0.36 -0.01))(ACC (n torso) (a 0.20 -0.20 9.79))"
    "(HJ (n hj1) (ax 0.33))(HJ (n hj2) (ax -3.31))"
    "(See (G2R (pol 17.55 -3.33 4.31)) (G1R (pol 17.52 3.27 4.07)) (F1R (pol 18.52 18.94 1.54)) "
    "(F2R (pol 18.52 -18.91 1.52)) (B (pol 8.51 -0.21 -0.17)) "
    "(P (team teamRed) (id 1) (head (pol 16.98 -0.21 3.19)) (rlowerarm (pol 16.83 -0.06 2.80)) "
    "(llowerarm (pol 16.86 -0.36 3.10)) (rfoot (pol 17.00 0.29 1.68)) (lfoot (pol 16.95 -0.51 1.32))) "
    "(P (team teamBlue) (id 1) (rlowerarm (pol 0.18 -33.55 -20.16)) (llowerarm (pol 0.18 34.29 -19.80))))"
    "(HJ (n raj1) (ax 31.72))(HJ (n rlj5) (ax 0.04))(FRP (n rf) (c 0.01 -0.01 -0.02) (f -0.21 0.21 19.77))"
    "(HJ (n rlj6) (ax 0.21))(HJ (n llj1) (ax -0.01))(FRP (n lf) (c 0.01 -0.01 -0.02) (f -0.21 0.20 25.45))"
    "(HJ (n llj6) (ax -0.16))";

TEST(Perceptors, ManualExampleEveryPredicate) {
  SexpDoc doc;
  AgentMessage m;
  ASSERT_TRUE(DecodeAgentMessage(kManualExample, &doc, &m).ok());
  ASSERT_TRUE(m.now_s);
  EXPECT_DOUBLE_EQ(*m.now_s, 93.6);
  EXPECT_EQ(m.now_raw, "93.60");
  // game state, 0.6.5 form
  ASSERT_TRUE(m.game_state);
  EXPECT_EQ(m.game_state->play_mode, ServerPlayMode::kBeforeKickOff);
  EXPECT_FALSE(m.game_state->score_left);
  EXPECT_FALSE(m.game_state->unum);
  // hear, 0.6.5 form
  ASSERT_EQ(m.num_hear, 1);
  EXPECT_TRUE(m.hear[0].team.empty());
  EXPECT_TRUE(m.hear[0].self);
  EXPECT_EQ(m.hear[0].text, "1000-501");
  // inertial sensors
  ASSERT_TRUE(m.gyro_dps && m.acc_mps2);
  EXPECT_DOUBLE_EQ(m.gyro_dps->x, -0.35);
  EXPECT_DOUBLE_EQ(m.acc_mps2->z, 9.79);
  // joints
  EXPECT_TRUE(m.has_joint(kNeckYaw));
  EXPECT_DOUBLE_EQ(m.joint_deg[kNeckPitch], -3.31);
  EXPECT_DOUBLE_EQ(m.joint_deg[static_cast<std::size_t>(JointIndex("raj1"))], 31.72);
  EXPECT_FALSE(m.has_joint(JointIndex("laj1")));
  // feet
  EXPECT_TRUE(m.feet[0].present);
  EXPECT_DOUBLE_EQ(m.feet[0].force_n.z, 25.45);  // lf
  EXPECT_DOUBLE_EQ(m.feet[1].force_n.z, 19.77);  // rf
  EXPECT_FALSE(m.feet[2].present);
  // vision
  ASSERT_TRUE(m.has_see);
  ASSERT_TRUE(m.see.ball);
  EXPECT_DOUBLE_EQ(m.see.ball->distance_m, 8.51);
  EXPECT_NEAR(m.see.ball->horizontal_rad, -0.21 * kDegToRad, 1e-15);
  EXPECT_EQ(m.see.ball_raw[2], "-0.17");
  ASSERT_EQ(m.see.landmarks.size(), 4u);
  EXPECT_EQ(m.see.landmarks[0].id, sim::Landmark::kG2R);
  EXPECT_EQ(m.see.landmarks[1].id, sim::Landmark::kG1R);
  EXPECT_EQ(m.see.landmarks[2].id, sim::Landmark::kF1R);
  EXPECT_EQ(m.see.landmarks[3].id, sim::Landmark::kF2R);
  ASSERT_EQ(m.see.num_players, 2);
  EXPECT_EQ(m.see.players[0].team, "teamRed");
  ASSERT_EQ(m.see.players[0].parts.size(), 5u);
  EXPECT_EQ(m.see.players[0].parts[4].part, sim::BodyPart::kLeftFoot);
  EXPECT_EQ(m.see.players[1].parts.size(), 2u);
  EXPECT_EQ(m.unknown_predicates, 0);
}

TEST(Perceptors, GameStateForms) {
  SexpDoc doc;
  AgentMessage m;
  // 0.6.8+: first GS after the team is known
  ASSERT_TRUE(DecodeAgentMessage("(GS (unum 8) (team left) (sl 1) (sr 2) (t 0.00) (pm BeforeKickOff))", &doc, &m).ok());
  EXPECT_EQ(m.game_state->unum, 8);
  EXPECT_EQ(m.game_state->side, Side::kLeft);
  EXPECT_EQ(m.game_state->score_left, 1);
  EXPECT_EQ(m.game_state->score_right, 2);
  // 0.6.5 with team
  ASSERT_TRUE(DecodeAgentMessage("(GS (unum 1) (team right) (t 12.50) (pm corner_kick_left))", &doc, &m).ok());
  EXPECT_EQ(m.game_state->side, Side::kRight);
  EXPECT_DOUBLE_EQ(m.game_state->game_time_s, 12.5);
  EXPECT_EQ(m.game_state->play_mode, ServerPlayMode::kCornerKickLeft);
  // every play mode name round-trips
  for (int i = 0; i < kNumServerPlayModes; ++i) {
    const auto pm = static_cast<ServerPlayMode>(i);
    EXPECT_EQ(ParsePlayMode(PlayModeName(pm)), pm);
  }
  // an unknown mode name is kept as unknown, not an error (newer servers)
  ASSERT_TRUE(DecodeAgentMessage("(GS (t 1.00) (pm some_new_mode))", &doc, &m).ok());
  EXPECT_EQ(m.game_state->play_mode, ServerPlayMode::kUnknown);
  // broken forms are errors
  EXPECT_FALSE(DecodeAgentMessage("(GS (t x) (pm PlayOn))", &doc, &m).ok());
  EXPECT_FALSE(DecodeAgentMessage("(GS (pm PlayOn))", &doc, &m).ok());
  EXPECT_FALSE(DecodeAgentMessage("(GS (t 1.00) (pm PlayOn) (team middle))", &doc, &m).ok());
}

TEST(Perceptors, HearForms) {
  SexpDoc doc;
  AgentMessage m;
  ASSERT_TRUE(DecodeAgentMessage("(hear Beta 0.26 0.54 hello456)(hear Alpha 0.66 self hello123)", &doc, &m).ok());
  ASSERT_EQ(m.num_hear, 2);
  EXPECT_EQ(m.hear[0].team, "Beta");
  EXPECT_FALSE(m.hear[0].self);
  EXPECT_DOUBLE_EQ(m.hear[0].direction_deg, 0.54);
  EXPECT_DOUBLE_EQ(m.hear[0].time_s, 0.26);
  EXPECT_TRUE(m.hear[1].self);
  EXPECT_EQ(m.hear[1].text, "hello123");
  // 0.6.5: no team label
  ASSERT_TRUE(DecodeAgentMessage("(hear 12.30 -45.5 helloworld)", &doc, &m).ok());
  EXPECT_TRUE(m.hear[0].team.empty());
  EXPECT_DOUBLE_EQ(m.hear[0].direction_deg, -45.5);
  // wrong shapes
  EXPECT_FALSE(DecodeAgentMessage("(hear 1.00 self)", &doc, &m).ok());
  EXPECT_FALSE(DecodeAgentMessage("(hear T x y z w)", &doc, &m).ok());
  EXPECT_FALSE(DecodeAgentMessage("(hear Beta 1.00 left msg)", &doc, &m).ok());
}

TEST(Perceptors, BrokenPredicatesAreErrorsUnknownOnesAreSkipped) {
  SexpDoc doc;
  AgentMessage m;
  EXPECT_FALSE(DecodeAgentMessage("(time (now abc))", &doc, &m).ok());
  EXPECT_FALSE(DecodeAgentMessage("(HJ (n hj1))", &doc, &m).ok());
  EXPECT_FALSE(DecodeAgentMessage("(GYR (n torso) (rt 1 2))", &doc, &m).ok());
  EXPECT_FALSE(DecodeAgentMessage("((time (now 1)))", &doc, &m).ok());
  ASSERT_TRUE(DecodeAgentMessage("(foul 8)(time (now 1.00))(See (mypos 1 2 3) (B (pol 1 2 3)))", &doc, &m).ok());
  EXPECT_EQ(m.unknown_predicates, 1);
  EXPECT_EQ(m.see.unknown_objects, 1);
  EXPECT_TRUE(m.see.ball);
}

TEST(Perceptors, ABrokenSeeObjectIsCountedAndTheRestKept) {
  SexpDoc doc;
  AgentMessage m;
  ASSERT_TRUE(DecodeAgentMessage("(time (now 1.00))(See (B (pol 1 2)) (F1L (pol 3 4 5)))", &doc, &m).ok());
  EXPECT_FALSE(m.see.ball);
  EXPECT_EQ(m.see.bad_objects, 1);
  EXPECT_EQ(m.see.landmarks.size(), 1u);
  ASSERT_TRUE(DecodeAgentMessage("(See (L (pol 1 2 3)) (B (pol 1 2 3)) (P (team A) (id x)))", &doc, &m).ok());
  EXPECT_EQ(m.see.bad_objects, 2);
  EXPECT_TRUE(m.see.ball);
  EXPECT_EQ(m.see.num_players, 0);
  EXPECT_TRUE(m.see.lines.empty());
}

// The real server's `(L (pol nan nan nan) ...)`: recorded in a live session
// that it ended before objects were decoded one by one.
TEST(Perceptors, TheServersNanLineLeavesTheFrameDecoded) {
  std::string line = testing::ReadFixture("see_nan_line.txt");
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  ASSERT_NE(line.find("(L (pol nan nan nan)"), std::string::npos);
  SexpDoc doc;
  AgentMessage m;
  ASSERT_TRUE(DecodeAgentMessage(line, &doc, &m).ok());
  EXPECT_TRUE(m.has_see);
  EXPECT_EQ(m.see.bad_objects, testing::CountOccurrences(line, "nan nan nan"));
  EXPECT_EQ(static_cast<int>(m.see.lines.size()) + m.see.bad_objects, testing::CountOccurrences(line, "(L "));
  EXPECT_EQ(static_cast<int>(m.see.landmarks.size()),
            testing::CountOccurrences(line, "(F1") + testing::CountOccurrences(line, "(F2") +
                testing::CountOccurrences(line, "(G1") + testing::CountOccurrences(line, "(G2"));
}

TEST(Perceptors, ReusedMessageForgetsThePreviousOne) {
  SexpDoc doc;
  AgentMessage m;
  ASSERT_TRUE(DecodeAgentMessage(kManualExample, &doc, &m).ok());
  ASSERT_TRUE(DecodeAgentMessage("(time (now 1.00))", &doc, &m).ok());
  EXPECT_FALSE(m.has_see);
  EXPECT_FALSE(m.see.ball);
  EXPECT_EQ(m.see.num_players, 0);
  EXPECT_EQ(m.num_hear, 0);
  EXPECT_EQ(m.joints_present, 0u);
  EXPECT_FALSE(m.game_state);
}

TEST(Perceptors, JointNamesAndIndices) {
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(JointIndex(JointName(j)), j) << j;
  for (const char* bad : {"", "hj3", "hj0", "raj5", "rlj8", "xaj1", "raj", "rajj1", "llj10"}) EXPECT_EQ(JointIndex(bad), -1) << bad;
}

// every line of the recorded traffic decodes, and the decoded counts equal
// a plain text count of the same predicates
void CheckFixture(const std::string& name, int expected_lines) {
  const std::string text = ReadFixture(name);
  ASSERT_FALSE(text.empty()) << name;
  const auto lines = TranscriptLines(text);
  EXPECT_EQ(static_cast<int>(lines.size()), expected_lines);
  SexpDoc doc;
  AgentMessage m;
  int see = 0, balls = 0, hear = 0, players = 0, parts = 0, landmarks = 0, lines_seen = 0, gs = 0, frp = 0;
  double last_now = -1;
  for (std::string_view line : lines) {
    const Status s = DecodeAgentMessage(line, &doc, &m);
    ASSERT_TRUE(s.ok()) << s.message() << " in " << line.substr(0, 80);
    // every message has a time, a game state, inertial sensors and the neck joints
    ASSERT_TRUE(m.now_s && m.game_state && m.gyro_dps && m.acc_mps2);
    EXPECT_TRUE(m.has_joint(kNeckYaw) && m.has_joint(kNeckPitch));
    EXPECT_GT(*m.now_s, last_now);
    last_now = *m.now_s;
    EXPECT_EQ(m.unknown_predicates, 0);
    see += m.has_see;
    balls += m.see.ball.has_value();
    hear += m.num_hear;
    players += m.see.num_players;
    for (int i = 0; i < m.see.num_players; ++i) parts += static_cast<int>(m.see.players[static_cast<std::size_t>(i)].parts.size());
    landmarks += static_cast<int>(m.see.landmarks.size());
    lines_seen += static_cast<int>(m.see.lines.size());
    gs += m.game_state.has_value();
    frp += m.feet[0].present + m.feet[1].present;
  }
  EXPECT_EQ(see, CountOccurrences(text, "(See "));
  EXPECT_EQ(balls, CountOccurrences(text, "(B (pol "));
  EXPECT_EQ(hear, CountOccurrences(text, "(hear "));
  EXPECT_EQ(players, CountOccurrences(text, "(P (team "));
  EXPECT_EQ(parts, CountOccurrences(text, "head (pol ") + CountOccurrences(text, "lowerarm (pol ") +
                       CountOccurrences(text, "foot (pol "));
  EXPECT_EQ(landmarks, CountOccurrences(text, "(F1") + CountOccurrences(text, "(F2") + CountOccurrences(text, "(G1") +
                           CountOccurrences(text, "(G2"));
  EXPECT_EQ(lines_seen, CountOccurrences(text, "(L (pol "));
  EXPECT_EQ(gs, static_cast<int>(lines.size()));
  EXPECT_EQ(frp, CountOccurrences(text, "(FRP "));
}

TEST(Perceptors, PairFixture) { CheckFixture("pair_alpha.txt", 497); }
TEST(Perceptors, SoloFixture) { CheckFixture("agent_solo_alpha.txt", 496); }

TEST(Perceptors, PairFixtureSpecifics) {
  // the README's counts and the forms it names
  const std::string text = ReadFixture("pair_alpha.txt");
  const auto lines = TranscriptLines(text);
  SexpDoc doc;
  AgentMessage m;
  int see = 0, beta_heard = 0, self_heard = 0, team_gs = 0, beta_seen = 0;
  for (std::string_view line : lines) {
    ASSERT_TRUE(DecodeAgentMessage(line, &doc, &m).ok());
    see += m.has_see;
    for (int i = 0; i < m.num_hear; ++i) {
      const HearMsg& h = m.hear[static_cast<std::size_t>(i)];
      if (h.team == "Beta" && !h.self && h.text == "hello456") ++beta_heard;
      if (h.team == "Alpha" && h.self && h.text == "hello123") ++self_heard;
    }
    if (m.game_state->unum) {
      ++team_gs;
      EXPECT_EQ(*m.game_state->unum, 1);
      EXPECT_EQ(m.game_state->side, Side::kLeft);
    }
    for (int i = 0; i < m.see.num_players; ++i)
      if (m.see.players[static_cast<std::size_t>(i)].team == "Beta") ++beta_seen;
  }
  EXPECT_EQ(see, 166);
  EXPECT_GT(beta_heard, 0);
  EXPECT_GT(self_heard, 0);
  EXPECT_EQ(beta_heard + self_heard, CountOccurrences(text, "(hear "));
  EXPECT_EQ(team_gs, 1);  // unum/team only in the first GS after the team is known
  EXPECT_EQ(beta_seen, CountOccurrences(text, "(P (team Beta)"));
}

TEST(Perceptors, MutatedFixtureLinesNeverCrash) {
  // corrupting real messages gives errors or clean decodes, never a crash
  const auto text = ReadFixture("pair_alpha.txt");
  const auto lines = TranscriptLines(text);
  ASSERT_FALSE(lines.empty());
  Rng rng(5);
  SexpDoc doc;
  AgentMessage m;
  int errors = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string s(lines[rng.UniformInt(lines.size())]);
    for (int e = 0; e < 3; ++e) {
      const std::size_t at = rng.UniformInt(s.size());
      s[at] = "()x 9.-"[rng.UniformInt(7)];
    }
    errors += !DecodeAgentMessage(s, &doc, &m).ok();
  }
  EXPECT_GT(errors, 0);
}

}  // namespace
}  // namespace ka::simspark
