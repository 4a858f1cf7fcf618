// Every parameter of every experiment, in one struct, bound by key to the
// registry that `keepaway3d params`, `--config` and `--set` use.
#pragma once

#include <string>
#include <vector>

#include "agent/localizer.h"
#include "agent/skills.h"
#include "agent/world_model.h"
#include "core/params.h"
#include "exp/learn_params.h"
#include "exp/scenarios.h"
#include "keepaway/task.h"
#include "motion/engine.h"
#include "motion/fall.h"
#include "motion/getup.h"
#include "motion/kick.h"
#include "motion/walk.h"
#include "sim/simulator.h"
#include "simspark/sim_percepts.h"
#include "track/params.h"

namespace ka::exp {

struct Config {
  sim::SimParams sim;
  track::TrackParams track;
  agent::PerceptionParams perception;
  agent::LocalizerParams localizer;
  agent::SkillParams skill;
  SoccerScenarioParams soccer;
  StandingScenarioParams standing;
  keepaway::KeepawayParams keepaway;
  LearnParams learn;
  simspark::PerceptOptions simspark;  // the SimSpark client's percept conversion
  motion::EngineParams motion;        // the real-server Nao's motion engine (motion/engine.h)
  motion::WalkParams walk;            // the real-server Nao's walk (motion/walk.h)
  motion::FallParams fall;            // its fall detection (motion/fall.h)
  motion::GetUpParams getup;          // its get-ups (motion/getup.h)
  motion::KickParams kick;            // its kick (motion/kick.h)
  Status Validate() const;
};

// Registers every field of `c` (the registry keeps pointers into `c`).
void Describe(Config& c, ParamRegistry& r);

// Applies a TOML file (tables or dotted keys, as `params` prints them) and
// then the key=value overrides; returns the overrides applied, for the
// record in the outputs.
Result<std::vector<std::string>> ApplyOverrides(Config& c, const std::string& toml_file,
                                                const std::vector<std::string>& sets);

// Agent-side knowledge built from the configuration (the agent knows its
// body and the field, not the world state).
agent::WorldModel::Config MakeWorldModelConfig(const Config& c);

}  // namespace ka::exp
