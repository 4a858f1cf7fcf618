// Test and benchmark helper: the default keepaway setup, its world model
// configured from the simulator's field, camera and timing as exp's
// MakeWorldModelConfig does for the defaults' essentials.
#pragma once

#include "env/keepaway_env.h"

namespace ka::env::testing {

inline KeepawaySetup DefaultTestSetup() {
  KeepawaySetup s;
  const auto& f = s.sim.field;
  s.world_model.field = agent::MakeFieldKnowledge(f.length_m, f.width_m, f.goal_width_m, f.goal_height_m);
  s.world_model.camera = s.sim.camera;
  s.world_model.cycle_s = s.sim.timing.cycle_s;
  s.world_model.comm = s.track.comm;
  return s;
}

}  // namespace ka::env::testing
