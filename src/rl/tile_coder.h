// Tile coding (CMAC) of a continuous state into sparse binary features, one
// weight set per action.
//
// Every state variable is tiled on its own by `num_tilings` one-dimensional
// tilings; tiling t is shifted by t / num_tilings of a tile width, so a
// state activates exactly one tile per (variable, tiling): num_vars x
// num_tilings active features per action (15 x 32 = 480 in the paper,
// Section IV-B; keepaway-facts.md 1.7 for the 2D framework's same layout).
//
// Two index spaces:
//  - dense (table_size == 0): every (action, variable, tiling, tile) has its
//    own weight, no collisions; needs a finite range [lo, hi] per variable,
//    inputs outside it are clamped onto it;
//  - hashed (table_size > 0): the same tile coordinates mixed by a
//    documented deterministic hash (SplitMix64 finaliser, see
//    docs/learning.md) into a fixed table, as the 2D framework hashes into
//    2^20 weights; `hi` may then be infinite.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/status.h"

namespace ka::rl {

// One state variable's tiling.
struct TileVariable {
  double width = 1.0;  // variable's unit (m, rad, ...), tile width; the caller documents its choice
  double lo = 0.0;     // variable's unit, origin of the tiles and lower clamp
  double hi = std::numeric_limits<double>::infinity();  // variable's unit, upper clamp; finite for dense coding
};

struct TileCoderConfig {
  std::vector<TileVariable> vars;  // one entry per state variable, in state order
  int num_tilings = 32;            // tilings per variable, paper Section IV-B (32 tiles per variable)
  int num_actions = 3;             // weight sets; 3v1 keepaway: hold, pass to K2, pass to K3 (paper IV-B)
  int table_size = 0;              // weights, 0 = dense coding; > 0 hashes into this many (2D framework: 2^20)
  Status Validate() const;
};

// Half-open range of feature indices [begin, end).
struct FeatureBlock {
  int begin = 0;
  int end = 0;
};

// Invariant: the configuration is valid and the index layout derived from it
// (tiles per tiling, block offsets) is fixed at construction.
class TileCoder {
 public:
  // Checks the configuration; the constructor below aborts on an invalid one.
  static Result<TileCoder> Create(TileCoderConfig config);
  explicit TileCoder(TileCoderConfig config);

  int num_vars() const { return static_cast<int>(config_.vars.size()); }
  int num_tilings() const { return config_.num_tilings; }
  int num_actions() const { return config_.num_actions; }
  // Active features per (state, action): num_vars * num_tilings.
  int active_per_action() const { return num_vars() * config_.num_tilings; }
  // Length of the weight vector the indices address.
  int num_features() const { return num_features_; }
  bool hashed() const { return config_.table_size > 0; }
  const TileCoderConfig& config() const { return config_; }

  // Writes the active_per_action() feature indices of (state, action) into
  // `out`, variable-major: out[v * num_tilings + t] is variable v's tile in
  // tiling t. state.size() == num_vars(), every value finite. No allocation.
  void ActiveFeatures(std::span<const double> state, int action, std::span<int> out) const;
  // The same for every action at once, action-major (out has
  // num_actions() * active_per_action() entries).
  void AllActionFeatures(std::span<const double> state, std::span<int> out) const;

  // The fast form the learners use: the active features as runs of
  // run_length() consecutive indices. Dense coding lays each variable's
  // weights out so that its num_tilings active tiles are always adjacent
  // (tile k of tiling t sits at k * num_tilings + num_tilings - 1 - t), so a
  // variable is one run of num_tilings; hashed coding has runs of length 1.
  // `starts` gets num_actions() * runs_per_action() run starts, action-major.
  int run_length() const { return hashed() ? 1 : config_.num_tilings; }
  int runs_per_action() const { return hashed() ? active_per_action() : num_vars(); }
  void ActiveRuns(std::span<const double> state, std::span<int> starts) const;

  // Dense coding only: the indices variable `var` of `action` can take;
  // tiling t owns those at begin + (num_tilings - 1 - t) + k * num_tilings.
  FeatureBlock Block(int action, int var) const;

  // The quantised coordinate of a value in units of width / num_tilings
  // (floor), after clamping; neighbouring values share num_tilings - |ds|
  // tiles where ds is the difference of their coordinates.
  std::int64_t Quantize(int var, double value) const;

 private:
  int HashedIndex(int action, int var, int tiling, std::int64_t tile) const;

  TileCoderConfig config_;
  std::vector<int> var_size_;          // dense: weights of each variable within an action
  std::vector<int> var_offset_;        // dense: first index of each variable within an action
  std::vector<std::uint64_t> tiling_key_;  // hashed: Mix64 of each (action, variable, tiling) id
  int action_stride_ = 0;              // dense: indices per action
  int num_features_ = 0;
};

}  // namespace ka::rl
