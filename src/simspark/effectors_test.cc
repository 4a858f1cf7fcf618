#include "simspark/effectors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "simspark/fixtures_for_test.h"
#include "simspark/monitor.h"
#include "simspark/sexp.h"
#include "simspark/transcript.h"

namespace ka::simspark {
namespace {

// the messages the real server accepted in the recorded session
std::set<std::string> SentMessages(const std::string& name) {
  std::set<std::string> out;
  const std::string text = testing::ReadFixture(name);
  for (std::string_view line : TranscriptLines(text)) out.emplace(StripWallTime(line));
  return out;
}

TEST(Effectors, ReproduceTheRecordedAgentMessages) {
  const auto sent = SentMessages("pair_alpha_sent.txt");
  ASSERT_FALSE(sent.empty());
  EXPECT_TRUE(sent.count(*SceneMessage(0)));
  EXPECT_TRUE(sent.count(*InitMessage(1, "Alpha")));
  EXPECT_TRUE(sent.count(BeamMessage(-2, 0, 0)));
  EXPECT_TRUE(sent.count(*JointVelocityMessage("he1", 0.5)));
  EXPECT_TRUE(sent.count(*JointVelocityMessage("hj1", -0.5)));
  EXPECT_TRUE(sent.count(*JointVelocityMessage("he1", 0.5) + *SayMessage("hello123")));
}

TEST(Effectors, ReproduceTheRecordedTrainerMessages) {
  const auto sent = SentMessages("pair_monitor_sent.txt");
  ASSERT_EQ(sent.size(), 3u);
  EXPECT_TRUE(sent.count(TrainerKickOff(Side::kLeft)));
  EXPECT_TRUE(sent.count(TrainerBall({-1, 0.5, 0.042}, {0, 0, 0})));
  EXPECT_TRUE(sent.count(TrainerBall({0, 0, 0.042}, {2, 1, 0})));
}

TEST(Effectors, EveryMessageIsOneWellFormedExpression) {
  SexpDoc d;
  for (const std::string& s :
       {*SceneMessage(4), *InitMessage(0, "NaoRobot"), BeamMessage(-14.25, 3.5, -90), *JointVelocityMessage("lle3", 1),
        *SayMessage("a~!{}|"), SyncMessage(), *TrainerPlayMode(ServerPlayMode::kPlayOn), TrainerDropBall(),
        *TrainerAgent(Side::kRight, 3, {1, 2, 0.4}, 90), TrainerRequestFullState()}) {
    ASSERT_TRUE(d.Parse(s).ok()) << s;
    EXPECT_EQ(d.top_level_count(), 1) << s;
  }
}

TEST(Effectors, NumbersAreFixedPoint) {
  EXPECT_EQ(FormatNumber(0.5), "0.5");
  EXPECT_EQ(FormatNumber(-2), "-2");
  EXPECT_EQ(FormatNumber(1e-5), "0.00001");
  EXPECT_EQ(FormatNumber(1e-9), "0");
  EXPECT_EQ(FormatNumber(-1e-9), "0");
  EXPECT_EQ(FormatNumber(123456.25, 1), "123456.2");
}

TEST(Effectors, JointSpeedsAreClampedAndNamesChecked) {
  EXPECT_EQ(*JointVelocityMessage("he2", 100), "(he2 6.1395)");
  EXPECT_EQ(*JointVelocityMessage("rae4", -100), "(rae4 -6.1395)");
  EXPECT_EQ(*JointVelocityMessage("llj7", 0.25), "(lle7 0.25)");
  EXPECT_FALSE(JointVelocityMessage("he3", 1).ok());
  EXPECT_FALSE(JointVelocityMessage("neck", 1).ok());
  EXPECT_FALSE(JointVelocityMessage("1", 1).ok());
  EXPECT_FALSE(JointVelocityMessage("he1", std::nan("")).ok());
}

TEST(Effectors, SayFollowsTheServerRules) {
  EXPECT_TRUE(ValidateSay("hello123").ok());
  EXPECT_TRUE(ValidateSay(std::string(20, '~')).ok());
  EXPECT_TRUE(ValidateSay("!").ok());
  // refusals, each naming its reason
  const Status too_long = ValidateSay(std::string(21, 'a'));
  EXPECT_FALSE(too_long.ok());
  EXPECT_NE(too_long.message().find("21 characters"), std::string::npos);
  EXPECT_FALSE(ValidateSay("").ok());
  const Status space = ValidateSay("a b");
  EXPECT_NE(space.message().find("0x20"), std::string::npos);
  EXPECT_NE(ValidateSay("a(b").message().find("parenthesis"), std::string::npos);
  EXPECT_NE(ValidateSay("ab)").message().find("parenthesis"), std::string::npos);
  EXPECT_FALSE(ValidateSay("tab\there").ok());
  EXPECT_FALSE(ValidateSay("\x7f").ok());
  EXPECT_FALSE(ValidateSay("caf\xc3\xa9").ok());
  EXPECT_FALSE(SayMessage("a b").ok());
  // what the server's parser would cut: a quote anywhere, a comment's ';' first (a later one is an atom's)
  EXPECT_NE(ValidateSay("ab\"c").message().find("parser"), std::string::npos);
  EXPECT_FALSE(ValidateSay("a'b").ok());
  EXPECT_FALSE(ValidateSay("ab\\").ok());
  EXPECT_FALSE(ValidateSay(";ab").ok());
  EXPECT_TRUE(ValidateSay("a;b").ok());
  // every single character: allowed iff 0x21..0x7E and not a parenthesis
  for (int c = 0; c < 256; ++c) {
    const std::string s(1, static_cast<char>(c));
    const bool allowed = c >= 0x21 && c <= 0x7e && c != '(' && c != ')' && c != '"' && c != '\'' && c != '\\' && c != ';';
    EXPECT_EQ(ValidateSay(s).ok(), allowed) << c;
  }
}

TEST(Effectors, InitAndSceneRefuseBadInput) {
  EXPECT_FALSE(InitMessage(12, "A").ok());
  EXPECT_FALSE(InitMessage(-1, "A").ok());
  EXPECT_FALSE(InitMessage(1, "").ok());
  EXPECT_FALSE(InitMessage(1, "two words").ok());
  EXPECT_FALSE(InitMessage(1, "a(b").ok());
  EXPECT_FALSE(SceneMessage(5).ok());
  EXPECT_EQ(*SceneMessage(2, "rsg/agent/nao/nao.rsg"), "(scene rsg/agent/nao/nao.rsg 2)");
}

TEST(Effectors, EncodeCommandDrivesTheNeckAndSays) {
  sim::Command c;
  c.neck_yaw_speed_rps = 0.5;
  c.neck_pitch_speed_rps = -0.25;
  c.say = "ball1";
  EXPECT_EQ(*EncodeCommand(c, true), "(he1 0.5)(he2 -0.25)(say ball1)(syn)");
  c.say = "no spaces";
  EXPECT_FALSE(EncodeCommand(c, false).ok());
  c.say.reset();
  c.walk.vx_mps = 0.3;
  EXPECT_FALSE(EncodeCommand(c, false).ok());
}

TEST(Effectors, TrainerCommandsRefuseBadInput) {
  EXPECT_FALSE(TrainerPlayMode(ServerPlayMode::kUnknown).ok());
  EXPECT_FALSE(TrainerAgent(Side::kNone, 1, {}, 0).ok());
  EXPECT_FALSE(TrainerAgent(Side::kLeft, 0, {}, 0).ok());
  EXPECT_EQ(*TrainerAgent(Side::kLeft, 2, {-3, 0.5, 0.4}, 0), "(agent (team Left)(unum 2)(move -3 0.5 0.4 0))");
  EXPECT_EQ(TrainerKickOff(Side::kRight), "(kickOff Right)");
}

}  // namespace
}  // namespace ka::simspark
