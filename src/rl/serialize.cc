#include "rl/serialize.h"

#include <bit>
#include <cstring>

#include "core/io.h"

namespace ka::rl {
namespace {

constexpr char kMagic[8] = {'K', 'A', '3', 'D', '-', 'R', 'L', '\n'};
constexpr std::size_t kHeaderBytes = 32;

const char* KindName(FileKind k) { return k == FileKind::kPolicy ? "policy" : "checkpoint"; }

std::uint32_t LoadU32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}
std::uint64_t LoadU64(const char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

}  // namespace

std::uint64_t Fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

// ---- ByteWriter

void ByteWriter::U32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void ByteWriter::U64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void ByteWriter::F64(double v) { U64(std::bit_cast<std::uint64_t>(v)); }
void ByteWriter::Str(std::string_view s) {
  U32(static_cast<std::uint32_t>(s.size()));
  out_.append(s);
}
void ByteWriter::F64s(std::span<const double> v) {
  U64(v.size());
  for (double x : v) F64(x);
}
void ByteWriter::I32s(std::span<const int> v) {
  U64(v.size());
  for (int x : v) I32(x);
}
void ByteWriter::RngState(const ka::Rng::State& s) {
  U64(s.seed);
  for (std::uint64_t w : s.s) U64(w);
}

// ---- ByteReader

void ByteReader::Fail(std::string what) {
  if (error_.empty()) error_ = std::move(what);
}

bool ByteReader::Need(std::size_t n, const char* what) {
  if (!ok()) return false;
  if (in_.size() - pos_ < n) {
    Fail(std::string("ends inside ") + what + " at byte " + std::to_string(pos_));
    return false;
  }
  return true;
}

std::uint8_t ByteReader::U8() {
  if (!Need(1, "a byte")) return 0;
  return static_cast<std::uint8_t>(in_[pos_++]);
}
std::uint32_t ByteReader::U32() {
  if (!Need(4, "an integer")) return 0;
  const std::uint32_t v = LoadU32(in_.data() + pos_);
  pos_ += 4;
  return v;
}
std::uint64_t ByteReader::U64() {
  if (!Need(8, "an integer")) return 0;
  const std::uint64_t v = LoadU64(in_.data() + pos_);
  pos_ += 8;
  return v;
}
double ByteReader::F64() { return std::bit_cast<double>(U64()); }
bool ByteReader::Bool() {
  const std::uint8_t b = U8();
  if (b > 1) Fail("bad boolean at byte " + std::to_string(pos_ - 1));
  return b == 1;
}
std::string ByteReader::Str() {
  const std::uint32_t n = U32();
  if (!Need(n, "a string")) return {};
  std::string s(in_.substr(pos_, n));
  pos_ += n;
  return s;
}
std::vector<double> ByteReader::F64s() {
  const std::uint64_t n = U64();
  // the count must fit in what is left before anything is allocated
  if (!ok() || n > (in_.size() - pos_) / 8) {
    Fail("array of " + std::to_string(n) + " numbers runs past the end");
    return {};
  }
  std::vector<double> v(static_cast<std::size_t>(n));
  for (double& x : v) x = F64();
  return v;
}
std::vector<int> ByteReader::I32s() {
  const std::uint64_t n = U64();
  if (!ok() || n > (in_.size() - pos_) / 4) {
    Fail("array of " + std::to_string(n) + " integers runs past the end");
    return {};
  }
  std::vector<int> v(static_cast<std::size_t>(n));
  for (int& x : v) x = I32();
  return v;
}
ka::Rng::State ByteReader::RngState() {
  ka::Rng::State s;
  s.seed = U64();
  for (std::uint64_t& w : s.s) w = U64();
  return s;
}

// ---- container

std::string Seal(FileKind kind, std::string_view payload) {
  ByteWriter h;
  for (char c : kMagic) h.U8(static_cast<std::uint8_t>(c));
  h.U32(kFormatVersion);
  h.U32(static_cast<std::uint32_t>(kind));
  h.U64(payload.size());
  h.U64(Fnv1a64(payload));
  std::string out = h.Take();
  out.append(payload);
  return out;
}

Result<std::string_view> Unseal(std::string_view file, FileKind expected, std::string_view name) {
  const std::string who(name);
  // the header: magic, version, kind, length, checksum
  if (file.size() < kHeaderBytes) {
    if (file.size() >= 8 && std::memcmp(file.data(), kMagic, 8) != 0)
      return Status::Error(who + ": not a keepaway3d learner file (bad magic)");
    return Status::Error(who + ": truncated (" + std::to_string(file.size()) + " bytes, shorter than the " +
                         std::to_string(kHeaderBytes) + "-byte header)");
  }
  if (std::memcmp(file.data(), kMagic, 8) != 0)
    return Status::Error(who + ": not a keepaway3d learner file (bad magic)");
  const std::uint32_t version = LoadU32(file.data() + 8);
  if (version != kFormatVersion)
    return Status::Error(who + ": format version " + std::to_string(version) + ", this build reads version " +
                         std::to_string(kFormatVersion));
  const std::uint32_t kind = LoadU32(file.data() + 12);
  if (kind != static_cast<std::uint32_t>(expected)) {
    const bool known = kind == 1 || kind == 2;
    return Status::Error(who + ": is " +
                         (known ? std::string("a ") + KindName(static_cast<FileKind>(kind)) : "an unknown kind of file") +
                         ", expected a " + KindName(expected));
  }
  const std::uint64_t length = LoadU64(file.data() + 16);
  const std::uint64_t have = file.size() - kHeaderBytes;
  if (length > have)
    return Status::Error(who + ": truncated (header announces " + std::to_string(length) + " payload bytes, file has " +
                         std::to_string(have) + ")");
  if (length < have)
    return Status::Error(who + ": corrupted (" + std::to_string(have - length) + " bytes after the payload)");
  // the payload must match its checksum
  const std::string_view payload = file.substr(kHeaderBytes);
  if (Fnv1a64(payload) != LoadU64(file.data() + 24))
    return Status::Error(who + ": corrupted (checksum mismatch)");
  return payload;
}

// ---- learners

void WriteLearner(ByteWriter& w, const TileCodedLearner& learner, bool full) {
  // what the learner is: kind, tiling, actions, parameters
  w.Str(learner.kind());
  const TileCoderConfig& c = learner.coder().config();
  w.U32(static_cast<std::uint32_t>(c.vars.size()));
  for (const TileVariable& v : c.vars) {
    w.F64(v.width);
    w.F64(v.lo);
    w.F64(v.hi);
  }
  w.I32(c.num_actions);
  const SarsaParams& p = learner.params();
  w.F64(p.alpha);
  w.F64(p.epsilon);
  w.F64(p.lambda);
  w.F64(p.gamma);
  w.Bool(p.discount_per_second);
  w.I32(p.tilings);
  w.I32(p.table_size);
  w.F64(p.min_trace);
  w.I32(p.max_traces);
  w.F64(p.initial_weight);
  // what it has learned, and when full how far it is in its run
  const LearnerData d = learner.Snapshot();
  w.F64s(d.weights);
  w.Bool(full);
  if (!full) return;
  w.I32s(d.trace_index);
  w.F64s(d.trace_value);
  w.F64(d.min_trace);
  w.Bool(d.learning);
  w.F64(d.epsilon);
  w.Bool(d.in_episode);
  w.I32(d.last_action);
  w.I32s(d.last_runs);
  w.F64(d.last_q);
  w.F64(d.q_old);
  w.F64(d.last_discount);
  w.I64(d.episodes);
  w.I64(d.decisions);
}

Result<std::unique_ptr<TileCodedLearner>> ReadLearner(ByteReader& r, bool full) {
  // configuration
  const std::string kind = r.Str();
  const std::uint32_t nvars = r.U32();
  if (r.ok() && nvars > 4096) r.Fail("implausible number of state variables");
  std::vector<TileVariable> vars;
  for (std::uint32_t i = 0; i < nvars && r.ok(); ++i) {
    TileVariable v;
    v.width = r.F64();
    v.lo = r.F64();
    v.hi = r.F64();
    vars.push_back(v);
  }
  const int num_actions = r.I32();
  SarsaParams p;
  p.alpha = r.F64();
  p.epsilon = r.F64();
  p.lambda = r.F64();
  p.gamma = r.F64();
  p.discount_per_second = r.Bool();
  p.tilings = r.I32();
  p.table_size = r.I32();
  p.min_trace = r.F64();
  p.max_traces = r.I32();
  p.initial_weight = r.F64();
  LearnerData d;
  d.weights = r.F64s();
  const bool has_full = r.Bool();
  if (!r.ok()) return Status::Error(r.error());
  if (full && !has_full) return Status::Error("holds weights only, not a learner's full state");
  Result<std::unique_ptr<TileCodedLearner>> made = MakeLearner(kind, p, std::move(vars), num_actions);
  if (!made.ok()) return made.status();
  std::unique_ptr<TileCodedLearner> learner = std::move(*made);
  // state: the full record, or weights on a fresh learner
  if (has_full) {
    d.trace_index = r.I32s();
    d.trace_value = r.F64s();
    d.min_trace = r.F64();
    d.learning = r.Bool();
    d.epsilon = r.F64();
    d.in_episode = r.Bool();
    d.last_action = r.I32();
    d.last_runs = r.I32s();
    d.last_q = r.F64();
    d.q_old = r.F64();
    d.last_discount = r.F64();
    d.episodes = r.I64();
    d.decisions = r.I64();
    if (!r.ok()) return Status::Error(r.error());
  }
  if (!full) {
    LearnerData fresh = learner->Snapshot();
    fresh.weights = std::move(d.weights);
    d = std::move(fresh);
  }
  KA_RETURN_IF_ERROR(learner->Restore(d));
  return learner;
}

// ---- policies

std::string EncodePolicy(const TileCodedLearner& learner) {
  ByteWriter w;
  WriteLearner(w, learner, /*full=*/false);
  return Seal(FileKind::kPolicy, w.bytes());
}

Result<std::unique_ptr<TileCodedLearner>> DecodePolicy(std::string_view file, std::string_view name) {
  Result<std::string_view> payload = Unseal(file, FileKind::kPolicy, name);
  if (!payload.ok()) return payload.status();
  ByteReader r(*payload);
  Result<std::unique_ptr<TileCodedLearner>> l = ReadLearner(r, /*full=*/false);
  if (!l.ok()) return Status::Error(std::string(name) + ": malformed: " + l.status().message());
  if (!r.at_end()) return Status::Error(std::string(name) + ": malformed: bytes after the policy");
  return l;
}

Status SavePolicy(const std::string& path, const TileCodedLearner& learner) {
  return WriteFileAtomic(path, EncodePolicy(learner));
}

Result<std::unique_ptr<TileCodedLearner>> LoadPolicy(const std::string& path) {
  Result<std::string> bytes = ReadFile(path);
  if (!bytes.ok()) return bytes.status();
  return DecodePolicy(*bytes, path);
}

// ---- checkpoints

std::string EncodeCheckpoint(std::span<const TileCodedLearner* const> learners, std::span<const ka::Rng::State> rngs,
                             std::string_view extra) {
  ByteWriter w;
  w.U32(static_cast<std::uint32_t>(learners.size()));
  for (const TileCodedLearner* l : learners) WriteLearner(w, *l, /*full=*/true);
  w.U32(static_cast<std::uint32_t>(rngs.size()));
  for (const ka::Rng::State& s : rngs) w.RngState(s);
  w.Str(extra);
  return Seal(FileKind::kCheckpoint, w.bytes());
}

Result<Checkpoint> DecodeCheckpoint(std::string_view file, std::string_view name) {
  Result<std::string_view> payload = Unseal(file, FileKind::kCheckpoint, name);
  if (!payload.ok()) return payload.status();
  const std::string bad = std::string(name) + ": malformed: ";
  ByteReader r(*payload);
  Checkpoint c;
  // learners, then Rng states, then the caller's bytes
  const std::uint32_t n = r.U32();
  for (std::uint32_t i = 0; i < n && r.ok(); ++i) {
    Result<std::unique_ptr<TileCodedLearner>> l = ReadLearner(r, /*full=*/true);
    if (!l.ok()) return Status::Error(bad + "learner " + std::to_string(i) + ": " + l.status().message());
    c.learners.push_back(std::move(*l));
  }
  const std::uint32_t nr = r.U32();
  if (r.ok() && nr > (1u << 20)) r.Fail("implausible number of random streams");
  for (std::uint32_t i = 0; i < nr && r.ok(); ++i) c.rngs.push_back(r.RngState());
  c.extra = r.Str();
  if (!r.ok()) return Status::Error(bad + r.error());
  if (!r.at_end()) return Status::Error(bad + "bytes after the checkpoint");
  return c;
}

Status SaveCheckpoint(const std::string& path, std::span<const TileCodedLearner* const> learners,
                      std::span<const ka::Rng::State> rngs, std::string_view extra) {
  return WriteFileAtomic(path, EncodeCheckpoint(learners, rngs, extra));
}

Result<Checkpoint> LoadCheckpoint(const std::string& path) {
  Result<std::string> bytes = ReadFile(path);
  if (!bytes.ok()) return bytes.status();
  return DecodeCheckpoint(*bytes, path);
}

}  // namespace ka::rl
