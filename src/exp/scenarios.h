// The scenarios' parameters live with the environment that plays them
// (env/scenarios.h); exp's Config and commands name them as before.
#pragma once

#include "env/scenarios.h"

namespace ka::exp {

using env::SoccerScenarioParams;
using env::StandingScenarioParams;

}  // namespace ka::exp
