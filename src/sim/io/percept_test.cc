#include "sim/io/percept.h"

#include <gtest/gtest.h>

namespace ka::sim {
namespace {

TEST(BodyParts, KeepsOneOfEachKindInArrivalOrder) {
  BodyParts parts;
  EXPECT_TRUE(parts.empty());
  parts.push_back({BodyPart::kRightFoot, {1.0, 0.1, -0.2}});
  parts.push_back({BodyPart::kHead, {1.1, 0.1, 0.1}});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].part, BodyPart::kRightFoot);
  EXPECT_EQ(parts[1].part, BodyPart::kHead);
  // a second percept of a kind replaces the first, in place
  parts.push_back({BodyPart::kRightFoot, {2.0, 0.2, -0.3}});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_DOUBLE_EQ(parts[0].polar.distance_m, 2.0);
  // all five kinds fit; iteration sees exactly them
  parts.push_back({BodyPart::kLeftFoot, {}});
  parts.push_back({BodyPart::kLeftLowerArm, {}});
  parts.push_back({BodyPart::kRightLowerArm, {}});
  ASSERT_EQ(parts.size(), static_cast<std::size_t>(kNumBodyParts));
  int n = 0;
  for (const auto& p : parts) n += p.part == BodyPart::kHead;
  EXPECT_EQ(n, 1);
  parts.clear();
  EXPECT_TRUE(parts.empty());
  EXPECT_EQ(parts.begin(), parts.end());
}

}  // namespace
}  // namespace ka::sim
