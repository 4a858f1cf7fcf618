#include "viewer/replay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/io.h"
#include "simspark/monitor_log.h"
#include "viewer/test_logs_for_test.h"

namespace ka::viewer {
namespace {

TEST(Replay, DecodesARealServersLog) {
  auto text = ReadFile(std::string(KA_TESTDATA_DIR) + "/simspark/pair_monitor.txt");
  ASSERT_TRUE(text.ok());
  auto r = DecodeMonitorLog(*text);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->time_s.size(), 319u);
  EXPECT_EQ(r->field_length_m, 30);
  EXPECT_EQ(r->field_width_m, 20);
  EXPECT_EQ(r->team_left, "Alpha");
  EXPECT_EQ(r->team_right, "Beta");
  // Alpha 1 and Beta 1, both standing at their beams, heads on
  int numbered = 0;
  for (const RobotTrack& t : r->robots) {
    if (t.unum != 1) continue;
    ++numbered;
    int present = 0;
    for (const RobotFrame& f : t.frames) {
      if (!f.present) continue;
      if (present++ == 0) {
        EXPECT_NEAR(std::abs(f.x), 2.0, 0.1);  // beamed at x = -2 and 2
      }
      EXPECT_LT(std::abs(f.y), 1.0);
    }
    EXPECT_GT(present, 100);
  }
  EXPECT_EQ(numbered, 2);
}

TEST(Replay, DecodesAWrittenLogToItsPrintedPrecision) {
  const testing::TestLog log = testing::MakeTestLog(50);
  auto r = DecodeMonitorLog(log.text);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->time_s.size(), 50u);
  ASSERT_EQ(r->robots.size(), 2u);
  for (std::size_t i = 0; i < 50; ++i) {
    const auto& f = log.frames[i];
    EXPECT_NEAR(r->time_s[i], f.time_s, 1e-9);
    EXPECT_NEAR(r->ball_m[i].x, f.ball_m.x, 1e-5);
    EXPECT_NEAR(r->ball_m[i].y, f.ball_m.y, 1e-5);
    for (std::size_t k = 0; k < 2; ++k) {
      const RobotFrame& rf = r->robots[k].frames[i];
      EXPECT_NEAR(rf.x, f.robots[k].pose.p.x, 1e-5);
      EXPECT_NEAR(rf.y, f.robots[k].pose.p.y, 1e-5);
      EXPECT_NEAR(NormalizeAngle(rf.theta - f.robots[k].pose.theta), 0, 1e-4);
      EXPECT_NEAR(NormalizeAngle(rf.head_yaw - f.robots[k].pose.theta - f.robots[k].neck_yaw_rad), 0, 1e-4);
    }
  }
  EXPECT_EQ(r->robots[1].side, simspark::Side::kRight);
}

TEST(Replay, RefusesWhatIsNotAMonitorLog) {
  for (const char* text : {"", "hello\n", "(time 1)\n", "((time 0))(RDS 0 1)((nd))\n"}) {
    auto r = DecodeMonitorLog(text);
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_NE(r.status().message().find("not a monitor log"), std::string::npos) << r.status().message();
  }
  // an agent's messages are no monitor log either
  auto agent = ReadFile(std::string(KA_TESTDATA_DIR) + "/simspark/pair_alpha.txt");
  ASSERT_TRUE(agent.ok());
  EXPECT_FALSE(DecodeMonitorLog(*agent).ok());
}

TEST(Replay, ATruncatedLogNamesItsLine) {
  const testing::TestLog log = testing::MakeTestLog(20);
  const std::string cut = log.text.substr(0, log.text.size() - 100);
  auto r = DecodeMonitorLog(cut);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("truncated monitor log: line 20"), std::string::npos) << r.status().message();
}

TEST(Replay, BeliefsMustBelongToTheLog) {
  const testing::TestLog log = testing::MakeTestLog(30);
  auto r = DecodeMonitorLog(log.text);
  ASSERT_TRUE(r.ok());
  auto b = ReadBeliefs(log.beliefs, *r);
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(b->trackers, (std::vector<std::string>{"naive", "ekf"}));
  ASSERT_TRUE(b->region.has_value());
  EXPECT_EQ((*b->region)[2], 3);
  ASSERT_EQ(b->rows.size(), 60u);
  EXPECT_EQ(b->rows[3].frame, 1);
  EXPECT_EQ(b->rows[3].robot, 1);
  ASSERT_TRUE(b->rows[0].est[1].has_value());
  EXPECT_FALSE(b->rows[0].est[0].has_value());

  // another log's beliefs: named by the other log's digest
  const testing::TestLog other = testing::MakeTestLog(31);
  auto wrong = ReadBeliefs(other.beliefs, *r);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.status().message().find("belongs to another monitor log"), std::string::npos);
  // and no beliefs file at all
  EXPECT_FALSE(ReadBeliefs("time_s,team\n", *r).ok());
}

}  // namespace
}  // namespace ka::viewer
