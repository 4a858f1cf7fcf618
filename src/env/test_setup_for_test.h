// Test and benchmark helper: the default keepaway and soccer setups, their
// world model configured from the simulator's field, camera and timing as
// exp's MakeWorldModelConfig does for the defaults' essentials.
#pragma once

#include "env/keepaway_env.h"
#include "env/soccer_env.h"

namespace ka::env::testing {

inline agent::WorldModel::Config DefaultTestWorldModel(const sim::SimParams& sim, const track::TrackParams& track) {
  agent::WorldModel::Config w;
  const auto& f = sim.field;
  w.field = agent::MakeFieldKnowledge(f.length_m, f.width_m, f.goal_width_m, f.goal_height_m);
  w.camera = sim.camera;
  w.cycle_s = sim.timing.cycle_s;
  w.comm = track.comm;
  return w;
}

inline KeepawaySetup DefaultTestSetup() {
  KeepawaySetup s;
  s.world_model = DefaultTestWorldModel(s.sim, s.track);
  return s;
}

inline SoccerSetup DefaultSoccerTestSetup() {
  SoccerSetup s;
  s.world_model = DefaultTestWorldModel(s.sim, s.track);
  return s;
}

}  // namespace ka::env::testing
