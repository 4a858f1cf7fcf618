#include "viewer/page.h"

#include <gtest/gtest.h>

#include <string>

#include "viewer/test_logs_for_test.h"

namespace ka::viewer {
namespace {

TEST(Page, IsSelfContainedAndCarriesTheData) {
  const testing::TestLog log = testing::MakeTestLog(40);
  auto r = DecodeMonitorLog(log.text);
  ASSERT_TRUE(r.ok());
  auto b = ReadBeliefs(log.beliefs, *r);
  ASSERT_TRUE(b.ok());
  const std::string page = MakeReplayPage(*r, &*b, "test <log>");
  // offline: nothing loaded from anywhere
  for (const char* net : {"http://", "https://", "src=\"", "href=\"", "@import", "//cdn"})
    EXPECT_EQ(page.find(net), std::string::npos) << net;
  EXPECT_EQ(page.find("/*KA_REPLAY_DATA*/"), std::string::npos);
  EXPECT_NE(page.find("\"title\":\"test \\u003clog>\""), std::string::npos);
  EXPECT_NE(page.find("\"trackers\":[\"naive\",\"ekf\"]"), std::string::npos);
  // the same input, the same bytes
  EXPECT_EQ(page, MakeReplayPage(*r, &*b, "test <log>"));
}

TEST(Page, WithoutBeliefsAndInThousandths) {
  const testing::TestLog log = testing::MakeTestLog(3);
  auto r = DecodeMonitorLog(log.text);
  ASSERT_TRUE(r.ok());
  const std::string data = ReplayDataJson(*r, nullptr, "a \"quoted\" title");
  EXPECT_NE(data.find("\"beliefs\":null}"), std::string::npos);
  EXPECT_NE(data.find("\"title\":\"a \\\"quoted\\\" title\""), std::string::npos) << data.substr(0, 80);
  // times in ms, the ball in mm: frame 1 at 40 ms, the ball at (-1.98, -0.996)
  EXPECT_NE(data.find("\"t\":[0,40,80]"), std::string::npos);
  EXPECT_NE(data.find("\"ball\":[-2000,-1000,42,-1980,-996,42,"), std::string::npos) << data;
}

}  // namespace
}  // namespace ka::viewer
