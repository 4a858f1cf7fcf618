#include "track/params.h"

#include <gtest/gtest.h>

#include <set>

namespace ka::track {
namespace {

TEST(TrackParams, DefaultsAreThePapersAndValid) {
  TrackParams p;
  EXPECT_TRUE(p.Validate().ok()) << p.Validate().message();
  EXPECT_EQ(p.ekf.p0, 1e-4);
  EXPECT_EQ(p.ekf.process_noise_pos, 0.01);
  EXPECT_EQ(p.ekf.process_noise_vel, 0.01);
  EXPECT_EQ(p.ekf.measurement_noise, 0.001);
  EXPECT_EQ(p.comm.fallback_timeout_s, 3.0);
  EXPECT_EQ(p.rolling.decay_per_s, 1.0616);
}

TEST(TrackParams, DescribeRegistersEveryKeyWithMetadata) {
  TrackParams p;
  ParamRegistry r;
  Describe(p, r);
  for (const char* key : {"ekf.process_noise_pos", "ekf.process_noise_vel", "ekf.measurement_noise", "ekf.p0",
                          "comm.fallback_timeout_s", "rolling.decay_per_s", "rolling.gate_chi2",
                          "rolling.jump_confirm", "divergence.max_position_m"})
    EXPECT_NE(r.Find(key), nullptr) << key;
  std::set<std::string> keys;
  for (const ParamInfo& e : r.entries()) {
    EXPECT_FALSE(e.unit.empty()) << e.key;
    EXPECT_FALSE(e.help.empty()) << e.key;
    EXPECT_FALSE(e.source.empty()) << e.key;
    const std::string prefix = e.key.substr(0, e.key.find('.'));
    EXPECT_TRUE(prefix == "ekf" || prefix == "rolling" || prefix == "comm" || prefix == "divergence") << e.key;
    keys.insert(e.key);
  }
  EXPECT_EQ(keys.size(), r.entries().size());
  EXPECT_GE(keys.size(), 20u);
}

TEST(TrackParams, SetWritesThroughToTheStruct) {
  TrackParams p;
  ParamRegistry r;
  Describe(p, r);
  ASSERT_TRUE(r.Set("ekf.measurement_noise", "0.002").ok());
  ASSERT_TRUE(r.Set("rolling.jump_confirm", "3").ok());
  ASSERT_TRUE(r.Set("comm.fallback_timeout_s", "1.5").ok());
  EXPECT_EQ(p.ekf.measurement_noise, 0.002);
  EXPECT_EQ(p.rolling.jump_confirm, 3);
  EXPECT_EQ(p.comm.fallback_timeout_s, 1.5);
  EXPECT_FALSE(r.Set("rolling.jump_confirm", "0").ok());
}

TEST(TrackParams, ValidateNamesTheBadField) {
  TrackParams p;
  p.ekf.measurement_noise = 0;
  Status s = p.Validate();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("ekf.measurement_noise"), std::string::npos);

  TrackParams q;
  q.rolling.decay_per_s = -1;
  EXPECT_NE(q.Validate().message().find("rolling.decay_per_s"), std::string::npos);
  TrackParams n;
  n.divergence.max_position_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(n.Validate().ok());
  TrackParams c;
  c.comm.fallback_timeout_s = -0.1;
  EXPECT_NE(c.Validate().message().find("comm.fallback_timeout_s"), std::string::npos);
}

}  // namespace
}  // namespace ka::track
