#include "core/params.h"

#include <gtest/gtest.h>

namespace ka {
namespace {

TEST(Params, SetAndGetThroughRegistry) {
  double sigma = 0.1480;
  int n = 3;
  bool on = false;
  ParamRegistry r;
  {
    ParamRegistry::Scope s(r, "vision");
    r.Add("sigma_deg", &sigma, "deg", "noise", "SimSpark", {0, 10});
    r.Add("interval", &n, "cycles", "period", "SimSpark", {1, 100});
    r.Add("noise", &on, "noise on", "SimSpark");
  }
  EXPECT_TRUE(r.Set("vision.sigma_deg", "0.2").ok());
  EXPECT_DOUBLE_EQ(sigma, 0.2);
  EXPECT_TRUE(r.SetAssignment("vision.interval=4").ok());
  EXPECT_EQ(n, 4);
  EXPECT_TRUE(r.Set("vision.noise", "true").ok());
  EXPECT_TRUE(on);
  EXPECT_EQ(r.Get(*r.Find("vision.sigma_deg")), "0.2");
}

TEST(Params, BadInputIsRefusedWithTheKeyNamed) {
  double v = 1;
  ParamRegistry r;
  r.Add("a.b", &v, "m", "x", "ours", {0, 2});
  Status s = r.Set("a.c", "1");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("a.c"), std::string::npos);
  EXPECT_FALSE(r.Set("a.b", "abc").ok());
  EXPECT_FALSE(r.Set("a.b", "1.0x").ok());
  EXPECT_FALSE(r.Set("a.b", "nan").ok());
  EXPECT_FALSE(r.Set("a.b", "3").ok());
  EXPECT_FALSE(r.SetAssignment("novalue").ok());
  EXPECT_DOUBLE_EQ(v, 1);
}

TEST(Params, FormatDoubleRoundTrips) {
  for (double x : {0.1, 1.0 / 3.0, 1e-300, 123456.789}) {
    double y;
    ASSERT_TRUE(ParseDouble(FormatDouble(x), &y));
    EXPECT_EQ(x, y);
  }
}

}  // namespace
}  // namespace ka
