// Learner files: policies (weights and configuration) and checkpoints (the
// whole learning state of several learners, the Rng states driving them,
// and the caller's own bytes), in one versioned, checksummed binary format.
//
// Layout (docs/learning.md has the details), all integers little-endian:
//   0  8 bytes  magic "KA3D-RL\n"
//   8  u32      format version (kFormatVersion)
//  12  u32      file kind (1 policy, 2 checkpoint)
//  16  u64      payload length in bytes
//  24  u64      FNV-1a 64 of the payload
//  32  payload
// Doubles are stored as their raw IEEE-754 bits, so a round trip is
// bit-exact. A truncated, corrupted, foreign or newer file is refused with a
// Status of one line naming the file and what is wrong.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/rng.h"
#include "core/status.h"
#include "rl/sarsa.h"

namespace ka::rl {

inline constexpr std::uint32_t kFormatVersion = 1;
enum class FileKind : std::uint32_t { kPolicy = 1, kCheckpoint = 2 };

// FNV-1a, 64 bits (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t Fnv1a64(std::string_view bytes);

// Appends little-endian values to a byte string.
class ByteWriter {
 public:
  void U8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void U32(std::uint32_t v);
  void U64(std::uint64_t v);
  void I32(std::int32_t v) { U32(static_cast<std::uint32_t>(v)); }
  void I64(std::int64_t v) { U64(static_cast<std::uint64_t>(v)); }
  void F64(double v);
  void Bool(bool v) { U8(v ? 1 : 0); }
  void Str(std::string_view s);
  void F64s(std::span<const double> v);
  void I32s(std::span<const int> v);
  void RngState(const ka::Rng::State& s);
  const std::string& bytes() const { return out_; }
  std::string Take() { return std::move(out_); }

 private:
  std::string out_;
};

// Reads what ByteWriter wrote. The first failure (running out of bytes, a
// bad boolean, a count larger than what is left) is sticky: later reads
// return zeros and error() says where it happened.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : in_(bytes) {}
  std::uint8_t U8();
  std::uint32_t U32();
  std::uint64_t U64();
  std::int32_t I32() { return static_cast<std::int32_t>(U32()); }
  std::int64_t I64() { return static_cast<std::int64_t>(U64()); }
  double F64();
  bool Bool();
  std::string Str();
  std::vector<double> F64s();
  std::vector<int> I32s();
  ka::Rng::State RngState();

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  bool at_end() const { return pos_ == in_.size(); }
  void Fail(std::string what);

 private:
  bool Need(std::size_t n, const char* what);
  std::string_view in_;
  std::size_t pos_ = 0;
  std::string error_;
};

// Wraps a payload in the header; Unseal checks it and returns the payload
// (a view into `file`). `name` (a path) starts every error message.
std::string Seal(FileKind kind, std::string_view payload);
Result<std::string_view> Unseal(std::string_view file, FileKind expected, std::string_view name);

// One learner: kind, tile variables, actions, parameters, weights and, when
// `full`, the rest of its LearnerData (traces, episode state, counters).
void WriteLearner(ByteWriter& w, const TileCodedLearner& learner, bool full);
Result<std::unique_ptr<TileCodedLearner>> ReadLearner(ByteReader& r, bool full);

// Policies: the learned weights and what is needed to use them. A loaded
// policy starts outside an episode, learning on, epsilon from its params;
// evaluation turns both off (SetLearning(false), SetEpsilon(0)).
std::string EncodePolicy(const TileCodedLearner& learner);
Result<std::unique_ptr<TileCodedLearner>> DecodePolicy(std::string_view file, std::string_view name);
Status SavePolicy(const std::string& path, const TileCodedLearner& learner);
Result<std::unique_ptr<TileCodedLearner>> LoadPolicy(const std::string& path);

// Checkpoints: everything needed to continue a run bit for bit.
struct Checkpoint {
  std::vector<std::unique_ptr<TileCodedLearner>> learners;
  std::vector<ka::Rng::State> rngs;  // the caller's streams, in its order
  std::string extra;                 // the caller's own state, opaque here
};
std::string EncodeCheckpoint(std::span<const TileCodedLearner* const> learners, std::span<const ka::Rng::State> rngs,
                             std::string_view extra);
Result<Checkpoint> DecodeCheckpoint(std::string_view file, std::string_view name);
// Written atomically (core/io.h WriteFileAtomic).
Status SaveCheckpoint(const std::string& path, std::span<const TileCodedLearner* const> learners,
                      std::span<const ka::Rng::State> rngs, std::string_view extra);
Result<Checkpoint> LoadCheckpoint(const std::string& path);

}  // namespace ka::rl
