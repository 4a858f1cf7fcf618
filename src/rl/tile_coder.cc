#include "rl/tile_coder.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/rng.h"

namespace ka::rl {
namespace {

// Coordinates beyond this (in units of width / tilings) are clamped so the
// integer conversion stays defined even for an unbounded hashed variable.
constexpr double kMaxCoordinate = 0x1.0p52;
// Dense coding must address its weights with an int.
constexpr std::int64_t kMaxDenseFeatures = std::int64_t{1} << 30;
// Salt of the hash, so the hashed index space is not the identity of small keys.
constexpr std::uint64_t kHashSalt = 0x6b65657061776179ULL;  // "keepaway"

std::int64_t FloorDiv(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

// High 64 bits of a 64 x 64-bit product: maps a uniform hash onto [0, n).
std::uint64_t MulHi(std::uint64_t a, std::uint64_t b) {
  __extension__ using U128 = unsigned __int128;
  return static_cast<std::uint64_t>((static_cast<U128>(a) * b) >> 64);
}

}  // namespace

Status TileCoderConfig::Validate() const {
  if (vars.empty()) return Status::Error("tile coder: no state variables");
  if (num_tilings < 1 || num_tilings > 1024)
    return Status::Error("tile coder: num_tilings " + std::to_string(num_tilings) + " not in [1, 1024]");
  if (num_actions < 1 || num_actions > 64)
    return Status::Error("tile coder: num_actions " + std::to_string(num_actions) + " not in [1, 64]");
  if (table_size < 0) return Status::Error("tile coder: table_size must be >= 0");
  if (vars.size() * static_cast<std::size_t>(num_tilings) > (std::size_t{1} << 16))
    return Status::Error("tile coder: more than 65536 active features per action");
  std::int64_t total = 0;
  for (std::size_t v = 0; v < vars.size(); ++v) {
    const TileVariable& tv = vars[v];
    const std::string name = "tile coder: variable " + std::to_string(v);
    if (!(tv.width > 0) || !std::isfinite(tv.width)) return Status::Error(name + ": width must be finite and > 0");
    if (!std::isfinite(tv.lo)) return Status::Error(name + ": lo must be finite");
    if (!(tv.hi > tv.lo)) return Status::Error(name + ": hi must be > lo");
    if (table_size == 0) {
      if (!std::isfinite(tv.hi)) return Status::Error(name + ": dense coding needs a finite hi");
      const double span = (tv.hi - tv.lo) / tv.width * num_tilings;
      if (span > static_cast<double>(kMaxDenseFeatures))
        return Status::Error(name + ": range / width too large for dense coding");
      total += static_cast<std::int64_t>(std::floor(span)) + num_tilings;
    }
  }
  if (table_size == 0 && total * num_actions > kMaxDenseFeatures)
    return Status::Error("tile coder: dense coding needs more than 2^30 weights; hash it (table_size)");
  return Status::Ok();
}

Result<TileCoder> TileCoder::Create(TileCoderConfig config) {
  Status s = config.Validate();
  if (!s.ok()) return s;
  return TileCoder(std::move(config));
}

TileCoder::TileCoder(TileCoderConfig config) : config_(std::move(config)) {
  const Status s = config_.Validate();
  KA_CHECK_MSG(s.ok(), s.message().c_str());
  const int nt = config_.num_tilings;
  if (hashed()) {
    // hashed: one key per (action, variable, tiling), id = (a * vars + v) * tilings + t
    const int ids = config_.num_actions * num_vars() * nt;
    for (int id = 0; id < ids; ++id) tiling_key_.push_back(Mix64(static_cast<std::uint64_t>(id) + kHashSalt));
    num_features_ = config_.table_size;
    return;
  }
  // dense layout: per action, per variable, coordinates 0 .. s_max plus one run
  int offset = 0;
  for (int v = 0; v < num_vars(); ++v) {
    const std::int64_t s_max = Quantize(v, config_.vars[static_cast<std::size_t>(v)].hi);
    const int size = static_cast<int>(s_max) + nt;
    var_size_.push_back(size);
    var_offset_.push_back(offset);
    offset += size;
  }
  action_stride_ = offset;
  num_features_ = offset * config_.num_actions;
}

std::int64_t TileCoder::Quantize(int var, double value) const {
  const TileVariable& tv = config_.vars[static_cast<std::size_t>(var)];
  KA_CHECK_MSG(std::isfinite(value), "tile coder: non-finite state value");
  // clamp into the range, then scale to units of one tiling offset
  const double x = std::min(std::max(value, tv.lo), tv.hi);
  double u = (x - tv.lo) / tv.width * config_.num_tilings;
  u = std::min(std::max(u, -kMaxCoordinate), kMaxCoordinate);
  return static_cast<std::int64_t>(std::floor(u));
}

int TileCoder::HashedIndex(int action, int var, int tiling, std::int64_t tile) const {
  // the tiling's key mixed with the tile coordinate through SplitMix64
  const std::size_t id = static_cast<std::size_t>((action * num_vars() + var) * config_.num_tilings + tiling);
  const std::uint64_t h = Mix64(tiling_key_[id] ^ static_cast<std::uint64_t>(tile));
  return static_cast<int>(MulHi(h, static_cast<std::uint64_t>(config_.table_size)));
}

void TileCoder::ActiveFeatures(std::span<const double> state, int action, std::span<int> out) const {
  KA_CHECK(state.size() == static_cast<std::size_t>(num_vars()));
  KA_CHECK(out.size() == static_cast<std::size_t>(active_per_action()));
  KA_CHECK(action >= 0 && action < num_actions());
  const int nt = config_.num_tilings;
  for (int v = 0; v < num_vars(); ++v) {
    // tiling t's tile is floor((s + t) / nt); with rho = (s + t) mod nt
    const std::int64_t s = Quantize(v, state[static_cast<std::size_t>(v)]);
    const std::int64_t q = FloorDiv(s, nt);
    const int r = static_cast<int>(s - q * nt);
    int* o = out.data() + static_cast<std::ptrdiff_t>(v) * nt;
    if (!hashed()) {
      // dense: tile * nt + nt - 1 - t = s + nt - 1 - rho, inside the run at s
      const int run = action * action_stride_ + var_offset_[static_cast<std::size_t>(v)] + static_cast<int>(s);
      for (int t = 0; t < nt; ++t) {
        const int rho = r + t < nt ? r + t : r + t - nt;
        o[t] = run + nt - 1 - rho;
      }
      continue;
    }
    // hashed: one hash per (variable, tiling)
    for (int t = 0; t < nt; ++t) o[t] = HashedIndex(action, v, t, q + (t + r >= nt ? 1 : 0));
  }
}

void TileCoder::AllActionFeatures(std::span<const double> state, std::span<int> out) const {
  const std::size_t m = static_cast<std::size_t>(active_per_action());
  KA_CHECK(out.size() == m * static_cast<std::size_t>(num_actions()));
  for (int a = 0; a < num_actions(); ++a) ActiveFeatures(state, a, out.subspan(static_cast<std::size_t>(a) * m, m));
}

void TileCoder::ActiveRuns(std::span<const double> state, std::span<int> starts) const {
  KA_CHECK(state.size() == static_cast<std::size_t>(num_vars()));
  const std::size_t per = static_cast<std::size_t>(runs_per_action());
  KA_CHECK(starts.size() == per * static_cast<std::size_t>(num_actions()));
  if (hashed()) {
    // runs of one: the features themselves
    AllActionFeatures(state, starts);
    return;
  }
  // dense: each variable's run starts at its coordinate; actions are shifts
  for (int v = 0; v < num_vars(); ++v)
    starts[static_cast<std::size_t>(v)] =
        var_offset_[static_cast<std::size_t>(v)] + static_cast<int>(Quantize(v, state[static_cast<std::size_t>(v)]));
  for (int a = 1; a < num_actions(); ++a)
    for (std::size_t v = 0; v < per; ++v) starts[static_cast<std::size_t>(a) * per + v] = starts[v] + a * action_stride_;
}

FeatureBlock TileCoder::Block(int action, int var) const {
  KA_CHECK(!hashed());
  KA_CHECK(action >= 0 && action < num_actions() && var >= 0 && var < num_vars());
  const std::size_t v = static_cast<std::size_t>(var);
  const int begin = action * action_stride_ + var_offset_[v];
  return {begin, begin + var_size_[v]};
}

}  // namespace ka::rl
