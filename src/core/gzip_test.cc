#include "core/gzip.h"

#include <gtest/gtest.h>

#include <string>

namespace ka {
namespace {

TEST(Gzip, RoundTripIsDeterministic) {
  std::string text;
  for (int i = 0; i < 5000; ++i) text += "((time " + std::to_string(i) + "))(RDS 0 1)((nd)(nd))\n";
  const std::string a = GzipCompress(text), b = GzipCompress(text);
  EXPECT_EQ(a, b);
  EXPECT_LT(a.size(), text.size() / 5);
  auto back = GzipDecompress(a);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(*back, text);
}

TEST(Gzip, TruncatedOrCorruptStreamIsAnError) {
  const std::string z = GzipCompress(std::string(100000, 'x') + "end");
  auto cut = GzipDecompress(z.substr(0, z.size() / 2));
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.status().message().find("truncated"), std::string::npos);
  std::string bad = z;
  bad[12] ^= 0x55;
  EXPECT_FALSE(GzipDecompress(bad).ok());
}

TEST(Gzip, SuffixDecides) {
  EXPECT_TRUE(HasGzipSuffix("game.log.gz"));
  EXPECT_FALSE(HasGzipSuffix("game.log"));
  EXPECT_FALSE(HasGzipSuffix(".gz"));
}

}  // namespace
}  // namespace ka
