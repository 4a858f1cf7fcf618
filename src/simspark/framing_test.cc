#include "simspark/framing.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/rng.h"

namespace ka::simspark {
namespace {

std::vector<std::string> DrainAll(FrameDecoder& d) {
  std::vector<std::string> out;
  std::string_view m;
  while (d.Next(&m) == FrameResult::kFrame) out.emplace_back(m);
  return out;
}

TEST(Framing, PrefixIsBigEndianLength) {
  const std::string f = EncodeFrame("(syn)");
  ASSERT_EQ(f.size(), 9u);
  EXPECT_EQ(f[0], 0);
  EXPECT_EQ(f[1], 0);
  EXPECT_EQ(f[2], 0);
  EXPECT_EQ(f[3], 5);
  EXPECT_EQ(f.substr(4), "(syn)");
  // a length above 255 uses the higher bytes
  const std::string big = EncodeFrame(std::string(0x0102, 'x'));
  EXPECT_EQ(static_cast<unsigned char>(big[2]), 0x01);
  EXPECT_EQ(static_cast<unsigned char>(big[3]), 0x02);
}

TEST(Framing, SeveralMessagesInOneRead) {
  std::string bytes;
  AppendFrame("(time (now 1.00))", &bytes);
  AppendFrame("", &bytes);
  AppendFrame("(GS (t 0.00) (pm PlayOn))", &bytes);
  FrameDecoder d;
  d.Append(bytes);
  const auto msgs = DrainAll(d);
  ASSERT_EQ(msgs.size(), 3u);
  EXPECT_EQ(msgs[0], "(time (now 1.00))");
  EXPECT_EQ(msgs[1], "");
  EXPECT_EQ(msgs[2], "(GS (t 0.00) (pm PlayOn))");
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(Framing, SplitAtEveryBytePosition) {
  const std::vector<std::string> payloads = {"(a 1)", "(bb (c 2.50))", "(See (B (pol 1.00 2.00 3.00)))"};
  std::string bytes;
  for (const auto& p : payloads) AppendFrame(p, &bytes);
  for (std::size_t cut = 0; cut <= bytes.size(); ++cut) {
    FrameDecoder d;
    d.Append(std::string_view(bytes).substr(0, cut));
    auto got = DrainAll(d);
    d.Append(std::string_view(bytes).substr(cut));
    for (auto& m : DrainAll(d)) got.push_back(m);
    EXPECT_EQ(got, payloads) << "cut at byte " << cut;
  }
}

TEST(Framing, RandomChunksProperty) {
  // random messages cut into random chunks arrive whole and in order
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::string> payloads;
    std::string bytes;
    const int n = 1 + static_cast<int>(rng.UniformInt(20));
    for (int i = 0; i < n; ++i) {
      std::string p(rng.UniformInt(300), ' ');
      for (char& c : p) c = static_cast<char>(rng.UniformInt(256));
      AppendFrame(p, &bytes);
      payloads.push_back(p);
    }
    FrameDecoder d;
    std::vector<std::string> got;
    std::size_t pos = 0;
    while (pos < bytes.size()) {
      const std::size_t len = std::min<std::size_t>(bytes.size() - pos, 1 + rng.UniformInt(64));
      d.Append(std::string_view(bytes).substr(pos, len));
      pos += len;
      for (auto& m : DrainAll(d)) got.push_back(m);
    }
    ASSERT_EQ(got, payloads) << "trial " << trial;
  }
}

TEST(Framing, OversizedPrefixBreaksTheStream) {
  FrameDecoder d(1000);
  std::string bytes;
  AppendFrame("(ok)", &bytes);
  bytes += std::string("\xff\xff\xff\xf0", 4);
  d.Append(bytes);
  std::string_view m;
  ASSERT_EQ(d.Next(&m), FrameResult::kFrame);
  EXPECT_EQ(m, "(ok)");
  EXPECT_EQ(d.Next(&m), FrameResult::kOversized);
  EXPECT_EQ(d.refused_length(), 0xfffffff0u);
  // and stays broken, even if valid frames follow
  d.Append(EncodeFrame("(more)"));
  EXPECT_EQ(d.Next(&m), FrameResult::kOversized);
}

TEST(Framing, LimitIsInclusive) {
  FrameDecoder d(5);
  d.Append(EncodeFrame("12345"));
  std::string_view m;
  EXPECT_EQ(d.Next(&m), FrameResult::kFrame);
  d.Append(EncodeFrame("123456"));
  EXPECT_EQ(d.Next(&m), FrameResult::kOversized);
}

TEST(Framing, IncompletePrefixWaits) {
  FrameDecoder d;
  d.Append(std::string("\0\0", 2));
  std::string_view m;
  EXPECT_EQ(d.Next(&m), FrameResult::kNeedMore);
  EXPECT_EQ(d.buffered(), 2u);
}

}  // namespace
}  // namespace ka::simspark
