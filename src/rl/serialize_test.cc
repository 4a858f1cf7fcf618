#include "rl/serialize.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/io.h"
#include "rl/test_smdps.h"
#include "rl/true_online_sarsa.h"

namespace ka::rl {
namespace {

bool SameBits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A run of random episodes that can stop after any decision and go on later:
// the whole of its state is the learner, the two Rngs and the loop position.
struct ResumableRun {
  std::unique_ptr<TileCodedLearner> learner;
  Rng lrng{0}, erng{0};
  int episode = 0, step = 0, steps = 0;
  std::vector<int> actions;

  // Advances by one call on the learner; false when all episodes are done.
  bool Advance(int episodes) {
    std::vector<double> s(15);
    if (episode == episodes) return false;
    if (step == 0) {
      testing::RandomState(erng, s);
      actions.push_back(learner->StartEpisode(s, lrng));
      steps = 1 + static_cast<int>(erng.UniformInt(6));
    } else if (step <= steps) {
      testing::RandomState(erng, s);
      actions.push_back(learner->Step(erng.Uniform(0.2, 2.0), s, lrng));
    } else {
      learner->EndEpisode(erng.Uniform(0.2, 2.0));
      ++episode;
      step = 0;
      return true;
    }
    ++step;
    return true;
  }
  std::string Extra() const {
    ByteWriter w;
    w.I32(episode);
    w.I32(step);
    w.I32(steps);
    return w.Take();
  }
  void SetExtra(const std::string& e) {
    ByteReader r(e);
    episode = r.I32();
    step = r.I32();
    steps = r.I32();
    KA_CHECK(r.ok() && r.at_end());
  }
};

ResumableRun NewRun(std::string_view kind, const SarsaParams& p) {
  ResumableRun r;
  r.learner = testing::MakeTestLearner(kind, p);
  r.lrng = Rng(99).Split(1);
  r.erng = Rng(99).Split(2);
  return r;
}

TEST(Fnv1a64, KnownVectors) {
  // published FNV-1a 64 test values
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(ByteReader, RunningOutIsStickyAndSaysWhere) {
  ByteWriter w;
  w.U32(7);
  w.F64(-0.0);
  ByteReader r(w.bytes());
  EXPECT_EQ(r.U32(), 7u);
  EXPECT_TRUE(std::signbit(r.F64()));
  EXPECT_TRUE(r.at_end());
  EXPECT_EQ(r.U64(), 0u);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().find("byte 12"), std::string::npos);
  ByteWriter big;
  big.U64(1ULL << 40);  // a count far beyond the data
  ByteReader rb(big.bytes());
  EXPECT_TRUE(rb.F64s().empty());
  EXPECT_FALSE(rb.ok());
}

class Formats : public ::testing::TestWithParam<std::string_view> {};

TEST_P(Formats, PolicyRoundTripIsBitExact) {
  ResumableRun run = NewRun(GetParam(), SarsaParams{.epsilon = 0.1, .lambda = 0.6});
  while (run.Advance(40)) {
  }
  const std::string file = EncodePolicy(*run.learner);
  auto loaded = DecodePolicy(file, "policy.bin");
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  const TileCodedLearner& l = **loaded;
  EXPECT_EQ(l.kind(), GetParam());
  EXPECT_TRUE(SameBits(l.weights(), run.learner->weights()));
  EXPECT_EQ(l.params().lambda, 0.6);
  EXPECT_FALSE(l.in_episode());
  // the same values, so the same greedy decisions
  Rng rng(3);
  std::vector<double> s(15), q1(3), q2(3);
  for (int i = 0; i < 50; ++i) {
    testing::RandomState(rng, s);
    run.learner->ActionValues(s, q1);
    l.ActionValues(s, q2);
    EXPECT_TRUE(SameBits(q1, q2));
  }
  // encoding again gives the same bytes
  EXPECT_EQ(EncodePolicy(l), file);
}

TEST_P(Formats, CheckpointResumeContinuesBitForBit) {
  const SarsaParams p{.epsilon = 0.1, .lambda = 0.7};
  const int episodes = 60;
  // the uninterrupted run
  ResumableRun whole = NewRun(GetParam(), p);
  while (whole.Advance(episodes)) {
  }
  // interrupted after several decisions, mid-episode, saved through a file
  // one file per test instance and process: ctest runs instances in parallel
  const std::string path = ::testing::TempDir() + "/rl_checkpoint_test_" + std::string(GetParam()) + "_" + std::to_string(::getpid()) + ".bin";
  for (int stop : {1, 37, 150}) {
    ResumableRun first = NewRun(GetParam(), p);
    for (int i = 0; i < stop; ++i) ASSERT_TRUE(first.Advance(episodes));
    const TileCodedLearner* ls[1] = {first.learner.get()};
    const Rng::State rs[2] = {first.lrng.state(), first.erng.state()};
    ASSERT_TRUE(SaveCheckpoint(path, ls, rs, first.Extra()).ok());
    auto c = LoadCheckpoint(path);
    ASSERT_TRUE(c.ok()) << c.status().message();
    ASSERT_EQ(c->learners.size(), 1u);
    ASSERT_EQ(c->rngs.size(), 2u);
    ResumableRun second;
    second.learner = std::move(c->learners[0]);
    second.lrng.set_state(c->rngs[0]);
    second.erng.set_state(c->rngs[1]);
    second.SetExtra(c->extra);
    second.actions = first.actions;
    while (second.Advance(episodes)) {
    }
    EXPECT_TRUE(SameBits(second.learner->weights(), whole.learner->weights())) << "stop " << stop;
    EXPECT_EQ(second.actions, whole.actions) << "stop " << stop;
    EXPECT_EQ(second.learner->decisions(), whole.learner->decisions());
    EXPECT_EQ(second.learner->episodes(), episodes);
  }
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Rl, Formats, ::testing::Values(SarsaLambda::kKind, TrueOnlineSarsaLambda::kKind),
                         [](const auto& info) { return info.param == SarsaLambda::kKind ? "Sarsa" : "TrueOnline"; });

// A small checkpoint, mid-episode with traces, to damage.
std::string SmallCheckpoint() {
  auto l = testing::MakeTestLearner("sarsa", SarsaParams{.lambda = 0.5, .max_traces = 128},
                {{.width = 1.0, .lo = 0.0, .hi = 2.0}, {.width = 0.5, .lo = -1.0, .hi = 1.0}});
  Rng rng(1);
  const double s1[2] = {0.3, 0.2}, s2[2] = {1.1, -0.4};
  l->StartEpisode(s1, rng);
  l->Step(0.4, s2, rng);
  const TileCodedLearner* ls[1] = {l.get()};
  const Rng::State rs[1] = {rng.state()};
  return EncodeCheckpoint(ls, rs, "extra");
}

TEST(Checkpoint, EveryTruncationIsRefusedWithOneLine) {
  const std::string file = SmallCheckpoint();
  ASSERT_TRUE(DecodeCheckpoint(file, "ck.bin").ok());
  for (std::size_t n = 0; n < file.size(); ++n) {
    auto c = DecodeCheckpoint(std::string_view(file).substr(0, n), "ck.bin");
    ASSERT_FALSE(c.ok()) << n;
    const std::string m = c.status().message();
    EXPECT_EQ(m.rfind("ck.bin: ", 0), 0u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    if (n >= 32) {
      EXPECT_NE(m.find("truncated"), std::string::npos) << m;
    }
  }
}

TEST(Checkpoint, EverySingleByteCorruptionIsRefused) {
  const std::string file = SmallCheckpoint();
  for (std::size_t i = 0; i < file.size(); ++i) {
    for (unsigned char flip : {0x01, 0x80, 0xff}) {
      std::string bad = file;
      bad[i] = static_cast<char>(static_cast<unsigned char>(bad[i]) ^ flip);
      auto c = DecodeCheckpoint(bad, "ck.bin");
      ASSERT_FALSE(c.ok()) << "byte " << i;
      EXPECT_EQ(c.status().message().find('\n'), std::string::npos);
    }
  }
  // and extra bytes at the end
  EXPECT_FALSE(DecodeCheckpoint(file + "x", "ck.bin").ok());
}

TEST(Policy, HashedLearnerRoundTrips) {
  auto l = testing::MakeTestLearner("sarsa", SarsaParams{.lambda = 0.5, .table_size = 1 << 12});
  Rng rng(4);
  std::vector<double> s(15);
  testing::RandomState(rng, s);
  l->StartEpisode(s, rng);
  testing::RandomState(rng, s);
  l->Step(0.3, s, rng);
  l->EndEpisode(1.0);
  auto back = DecodePolicy(EncodePolicy(*l), "h.bin");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ((*back)->coder().num_features(), 1 << 12);
  EXPECT_TRUE(SameBits((*back)->weights(), l->weights()));
}

TEST(Checkpoint, RefusesOtherKindsOfFilesByName) {
  auto l = testing::MakeTestLearner("sarsa", SarsaParams{});
  const std::string policy = EncodePolicy(*l);
  auto c = DecodeCheckpoint(policy, "p.bin");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("is a policy, expected a checkpoint"), std::string::npos);
  auto p = DecodePolicy(SmallCheckpoint(), "c.bin");
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.status().message().find("expected a policy"), std::string::npos);
  auto junk = DecodePolicy(std::string(100, 'x'), "junk.txt");
  ASSERT_FALSE(junk.ok());
  EXPECT_NE(junk.status().message().find("bad magic"), std::string::npos);
  auto missing = LoadCheckpoint(::testing::TempDir() + "/does_not_exist.bin");
  EXPECT_FALSE(missing.ok());
}

TEST(Checkpoint, ANewerVersionIsRefused) {
  std::string file = SmallCheckpoint();
  file[8] = 2;  // version field
  auto c = DecodeCheckpoint(file, "ck.bin");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("version 2"), std::string::npos);
}

TEST(Policy, SavedFileLoadsAndIsReplacedAtomically) {
  const std::string path = ::testing::TempDir() + "/rl_policy_test_" + std::to_string(::getpid()) + ".bin";
  auto l = testing::MakeTestLearner("true-online-sarsa", SarsaParams{.initial_weight = 0.25});
  ASSERT_TRUE(SavePolicy(path, *l).ok());
  auto back = LoadPolicy(path);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_TRUE(SameBits((*back)->weights(), l->weights()));
  // a truncated file on disk is refused
  auto bytes = ReadFile(path);
  ASSERT_TRUE(bytes.ok());
  ASSERT_TRUE(WriteFileAtomic(path, std::string_view(*bytes).substr(0, bytes->size() / 2)).ok());
  auto cut = LoadPolicy(path);
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.status().message().find("truncated"), std::string::npos);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ka::rl
