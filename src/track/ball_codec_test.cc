#include "track/ball_codec.h"

#include <gtest/gtest.h>

#include "core/rng.h"

namespace ka::track {
namespace {

// SimSpark's say characters less the three its parser cuts a message at
TEST(BallCodec, AlphabetIsWhatTheServerPassesIntact) {
  int n = 0;
  for (int c = 0; c < 256; ++c) {
    const bool legal = c >= 0x21 && c <= 0x7E && c != '(' && c != ')' && c != '"' && c != '\'' && c != '\\';
    EXPECT_EQ(IsSayChar(static_cast<char>(c)), legal) << c;
    n += legal;
  }
  EXPECT_EQ(n, 89);
}

TEST(BallCodec, RandomStatesRoundTripWithinTheQuantisation) {
  Rng rng(99);
  for (int i = 0; i < 20000; ++i) {
    CommBall b{true,
               {rng.Uniform(-16, 16), rng.Uniform(-16, 16)},
               {rng.Uniform(-10, 10), rng.Uniform(-10, 10)},
               static_cast<std::int64_t>(rng.UniformInt(10'000'000))};
    Result<std::string> m = EncodeBall(b);
    ASSERT_TRUE(m.ok());
    ASSERT_LE(m->size(), 20u);
    for (char c : *m) ASSERT_TRUE(IsSayChar(c)) << *m;
    Result<CommBall> d = DecodeBall(*m);
    ASSERT_TRUE(d.ok()) << d.status().message();
    EXPECT_TRUE(d->valid);
    EXPECT_LE(std::abs(d->pos_m.x - b.pos_m.x), kCommPosStepM / 2 + 1e-12);
    EXPECT_LE(std::abs(d->pos_m.y - b.pos_m.y), kCommPosStepM / 2 + 1e-12);
    EXPECT_LE(std::abs(d->vel_mps.x - b.vel_mps.x), kCommVelStepMps / 2 + 1e-12);
    EXPECT_LE(std::abs(d->vel_mps.y - b.vel_mps.y), kCommVelStepMps / 2 + 1e-12);
    EXPECT_EQ(d->cycle, b.cycle % kCycleModulus);
  }
}

TEST(BallCodec, ExtremesAndClamping) {
  CommBall b{true, {16, -16}, {10, -10}, kCycleModulus - 1};
  Result<CommBall> d = DecodeBall(*EncodeBall(b));
  ASSERT_TRUE(d.ok());
  EXPECT_NEAR(d->pos_m.x, 16, 1e-9);
  EXPECT_NEAR(d->pos_m.y, -16, 1e-9);
  EXPECT_NEAR(d->vel_mps.y, -10, 1e-9);
  EXPECT_EQ(d->cycle, kCycleModulus - 1);
  // beyond the range: clamped to it
  Result<CommBall> c = DecodeBall(*EncodeBall(CommBall{true, {40, 0}, {0, 25}, 0}));
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c->pos_m.x, 16, 1e-9);
  EXPECT_NEAR(c->vel_mps.y, 10, 1e-9);
  EXPECT_EQ(c->pos_m.y, 0.0);  // the zero level is exact
}

TEST(BallCodec, NoBallMessage) {
  Result<std::string> m = EncodeBall(CommBall{false, {3, 4}, {1, 1}, 1234});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ((*m)[0], 'N');
  Result<CommBall> d = DecodeBall(*m);
  ASSERT_TRUE(d.ok());
  EXPECT_FALSE(d->valid);
  EXPECT_EQ(d->cycle, 1234);
  EXPECT_EQ(d->pos_m, (Vec2{0, 0}));
}

TEST(BallCodec, NonFiniteStateIsRefused) {
  EXPECT_FALSE(EncodeBall(CommBall{true, {std::nan(""), 0}, {}, 0}).ok());
  EXPECT_FALSE(EncodeBall(CommBall{true, {}, {0, INFINITY}, 0}).ok());
}

TEST(BallCodec, MalformedMessagesAreRefused) {
  const std::string good = *EncodeBall(CommBall{true, {1.2345, -3.21}, {0.5, -0.25}, 4321});
  ASSERT_TRUE(DecodeBall(good).ok());
  EXPECT_FALSE(DecodeBall("").ok());
  EXPECT_FALSE(DecodeBall(good.substr(1)).ok());
  EXPECT_FALSE(DecodeBall(good + "x").ok());
  std::string tag = good;
  tag[0] = 'Q';
  EXPECT_FALSE(DecodeBall(tag).ok());
  std::string paren = good;
  paren[5] = '(';
  EXPECT_FALSE(DecodeBall(paren).ok());
  std::string space = good;
  space[7] = ' ';
  EXPECT_FALSE(DecodeBall(space).ok());
  // every single-character corruption is caught
  for (std::size_t i = 1; i < good.size(); ++i) {
    std::string bad = good;
    bad[i] = bad[i] == '!' ? '"' : '!';
    EXPECT_FALSE(DecodeBall(bad).ok()) << i;
  }
  // swapping two different neighbours is caught too
  for (std::size_t i = 1; i + 2 < good.size(); ++i) {
    if (good[i] == good[i + 1]) continue;
    std::string bad = good;
    std::swap(bad[i], bad[i + 1]);
    EXPECT_FALSE(DecodeBall(bad).ok()) << i;
  }
  // the top digit out of range with a correct checksum: a field beyond its levels
  std::string big = good;
  big[1] = '~';
  int sum = 0;
  for (std::size_t i = 0; i + 1 < big.size(); ++i) {
    int v = 0;
    for (int c = 0x21; c < big[i]; ++c) v += IsSayChar(static_cast<char>(c));
    sum = (sum + v * static_cast<int>(i + 1)) % 89;
  }
  int c = 0x21, n = 0;
  for (; c <= 0x7E; ++c) {
    if (!IsSayChar(static_cast<char>(c))) continue;
    if (n++ == sum) break;
  }
  big.back() = static_cast<char>(c);
  Result<CommBall> r = DecodeBall(big);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("range"), std::string::npos);
}

TEST(BallCodec, CyclesSinceWrapsAround) {
  EXPECT_EQ(CyclesSince(100, 103), 3);
  EXPECT_EQ(CyclesSince(kCycleModulus - 2, kCycleModulus + 1), 3);
  EXPECT_EQ(CyclesSince(5 % kCycleModulus, 5 + 7 * kCycleModulus), 0);
}

}  // namespace
}  // namespace ka::track
