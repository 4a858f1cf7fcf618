#include "simspark/rvdraw.h"

#include <gtest/gtest.h>

#include <string>

namespace ka::simspark {
namespace {

TEST(RvDraw, FloatsAreSixCharacters) {
  EXPECT_EQ(RvFloat(1.2345678), "1.2345");
  EXPECT_EQ(RvFloat(-0.5), "-0.500");
  EXPECT_EQ(RvFloat(12), "12.000");
  EXPECT_EQ(RvFloat(-123.456), "-123.4");
  EXPECT_EQ(RvFloat(0), "0.0000");
  EXPECT_EQ(RvFloat(1e9), "99999.");
  EXPECT_EQ(RvFloat(std::nan("")), "0.0000");
}

// The byte counts of the facts file (§6): type, subtype, fields, name and NUL.
TEST(RvDraw, CommandLayouts) {
  const std::string name = "a.b";
  const std::size_t len = name.size();
  const std::string swap = RvSwapBuffers(name);
  EXPECT_EQ(swap.size(), 3 + len);
  EXPECT_EQ(swap[0], 0);
  EXPECT_EQ(swap[1], 0);
  EXPECT_EQ(swap.back(), '\0');
  EXPECT_EQ(RvCircle({1, 2}, 0.5, 1, {}, name).size(), 30 + len);
  EXPECT_EQ(RvLine({0, 0, 0}, {1, 1, 1}, 2, {}, name).size(), 48 + len);
  EXPECT_EQ(RvPoint({0, 0, 0}, 3, {}, name).size(), 30 + len);
  EXPECT_EQ(RvSphere({0, 0, 0}, 0.1, {}, name).size(), 30 + len);
  EXPECT_EQ(RvPolygon({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, name).size(), 8 + 18 * 3 + len);
  EXPECT_EQ(RvAnnotation({0, 0, 0}, "hi", {}, name).size(), 25 + 2 + len);
  // a circle's fields in order: 01 00, x y radius thickness, r g b, the name
  const std::string c = RvCircle({1.5, -2}, 0.25, 3, {10, 20, 30, 255}, name);
  EXPECT_EQ(c.substr(0, 2), std::string("\x01\x00", 2));
  EXPECT_EQ(c.substr(2, 24), "1.5000-2.0000.25003.0000");
  EXPECT_EQ(static_cast<int>(c[26]), 10);
  EXPECT_EQ(static_cast<int>(c[28]), 30);
  EXPECT_EQ(c.substr(29), name + '\0');
}

TEST(RvDraw, PacksIntoDatagramsOfAtMost512Bytes) {
  std::vector<std::string> cmds(40, RvLine({0, 0, 0}, {1, 1, 1}, 1, {}, "keepaway3d.L1.cone"));
  const auto packets = RvPack(cmds);
  std::string all;
  for (const auto& p : packets) {
    EXPECT_LE(p.size(), kRvMaxDatagram);
    all += p;
  }
  EXPECT_EQ(all.size(), 40 * cmds[0].size());
  // whole commands only: 7 lines of 66 bytes to a datagram
  ASSERT_EQ(cmds[0].size(), 66u);
  EXPECT_EQ(packets.size(), 6u);
  EXPECT_EQ(packets[0].size(), 7 * 66u);
}

TEST(RvDraw, BeliefsEndWithTheirSetsSwap) {
  RvBeliefs b;
  b.agent = "L2";
  b.head_m = {1, 1, 0.5};
  b.self = {{1.02, 0.98}, 0.3};
  b.balls = {{"naive", {2, 1}, {255, 0, 0, 255}}, {"ekf", {2.1, 1.05}, {0, 255, 255, 255}}};
  const auto packets = RvDrawBeliefs(b);
  ASSERT_FALSE(packets.empty());
  for (const auto& p : packets) EXPECT_LE(p.size(), kRvMaxDatagram);
  const std::string swap = RvSwapBuffers("keepaway3d.L2");
  const std::string& last = packets.back();
  EXPECT_EQ(last.substr(last.size() - swap.size()), swap);
  std::string all;
  for (const auto& p : packets) all += p;
  EXPECT_NE(all.find("keepaway3d.L2.ball.ekf"), std::string::npos);
  EXPECT_NE(all.find("keepaway3d.L2.cone"), std::string::npos);
}

}  // namespace
}  // namespace ka::simspark
