// The parameters of `keepaway3d learn` (learn.* and the learner's sarsa.*),
// apart from learn.h so that exp::Config can hold them.
#pragma once

#include <vector>

#include "core/params.h"
#include "core/status.h"
#include "keepaway/task.h"
#include "rl/sarsa.h"
#include "rl/tile_coder.h"

namespace ka::exp {

struct LearnParams {
  int window_episodes = 200;   // episodes, moving-average window of the curve, ours (the 2D tools use 1000 of 13,749 episodes, keepaway-facts.md)
  int curve_points = 100;      // 1, points of the curve over the run's hours, ours
  int eval_episodes = 100;     // episodes, greedy evaluation of each final policy (learning and exploration off), ours
  rl::SarsaParams sarsa;       // the learner (sarsa.*): alpha 0.125, epsilon 0.01, lambda 0, 32 tilings, paper IV-B
  // tile widths of the state variables for the paper's 6 m region (the 2D framework's x 0.3, docs/learning.md),
  // scaled by the region's longer side / 6 m
  double tile_centre_m = 0.6;  // m, distances to the centre and from K1 to the centre (docs/learning.md)
  double tile_k1_m = 0.9;      // m, distances from K1 to the other players (docs/learning.md)
  double tile_taker_m = 1.2;   // m, a receiver's nearest taker (docs/learning.md)
  double tile_angle_deg = 10;  // deg, the angles (the 2D framework, keepaway-facts.md)
  Status Validate() const;
};
// Registers the learn.* fields and the learner's sarsa.* fields.
void Describe(LearnParams& p, ParamRegistry& r);

// Tile widths and ranges of the keepaway state variables, in
// keepaway/state.h order: docs/learning.md's widths for the paper's 6 m
// region (the 2D framework's widths x 0.3), scaled by the region's longer
// side / 6 m; angles 10 degrees over [0, pi].
std::vector<rl::TileVariable> KeepawayTileVariables(const keepaway::KeepawayParams& p, const LearnParams& l = {});

}  // namespace ka::exp
