// The experiment side of a SimSpark session, shared by replay and the live
// commands: the live agent built from the configuration, and the
// evaluation of its trackers against the monitor's ground truth in the
// `track` form.
//
// Frames: the trackers live in the agent's torso (walking) frame. A
// standing robot's estimates are taken to the field frame with its TRUE
// pose from the monitor, so the errors are the trackers' own; a soccer
// robot's with its own belief of its pose (its self-localisation), as in
// the embedded soccer scenario.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/params.h"
#include "core/status.h"
#include "exp/config.h"
#include "exp/track_experiment.h"
#include "live/nao_agent.h"
#include "live/records.h"
#include "simspark/monitor.h"
#include "simspark/perceptors.h"
#include "simspark/sim_percepts.h"
#include "track/tracker.h"

namespace ka::exp {


using live::CycleRecord;
using live::SessionCounts;
using live::TruthTimeline;

// The live agent the configuration describes: every tracker of
// track::TrackerNames() (the behaviour acting on `control_tracker`), the
// percept conversion (simspark.*), the world model, the skills (skill.*),
// the walk and the motion engine (walk.*, motion.*), beamed at `start`
// (field frame). The soccer behaviour kicks at the right-hand goal, lining
// up for the real kick's zone (kick.ball_*, kick.zone_half_*) rather than the
// embedded robot's (skill.kick_behind_m, kick_foot_y_m, kick_tol_x_m/y_m).
// A keeper or taker plays the configuration's keepaway (keepaway.*) as
// keeper or taker `keepaway_index`.
Result<std::unique_ptr<live::NaoAgent>> MakeNaoAgent(const Config& config, live::Behavior behavior = live::Behavior::kStand,
                                                     int robot_type = 0, Pose2 start = {},
                                                     const std::string& control_tracker = "ekf", int keepaway_index = 0);

struct EvaluationOptions {
  // s, added to an agent's game time to find the monitor sample describing
  // the same instant; measured on the fixtures (docs/simspark.md)
  double truth_time_offset_s = 0.0;
  bool keep_series = true;
  // Game times at which the trainer placed the ball (ascending); the cycles
  // in [t, t + exclude_after_placement_s) are not scored: the truth there
  // is interpolated across the jump and no camera frame has seen the new
  // ball yet (standing.exclude_after_placement_s).
  std::vector<double> placements_s;
  double exclude_after_placement_s = 0.0;
  // The agent's cycles scored: [first_cycle, end_cycle) (one run of several).
  std::size_t first_cycle = 0, end_cycle = static_cast<std::size_t>(-1);
};

// True when game time `t` falls in a window after one of the ascending
// `placements` (half-open, `window_s` long).
bool InPlacementWindow(const std::vector<double>& placements, double window_s, double t);

// How long the agent took to see each placed ball: from the placement to
// its first sighting of the new ball (a measurement, placed with the true
// robot pose, within 0.3 m of the true ball), before the next placement.
struct BallSearchStats {
  long long placed = 0, found = 0;
  double mean_s = 0, median_s = 0, max_s = 0;  // over the balls found
};
BallSearchStats SearchStats(const live::NaoAgent& agent, const TruthTimeline& truth, const std::vector<double>& placements_s);

// Scores every tracker of `agent` against the truth: one RunOutcome in the
// form of `track` (global errors with the true robot pose; in-view errors).
RunOutcome Evaluate(const live::NaoAgent& agent, const TruthTimeline& truth, const EvaluationOptions& opt);

}  // namespace ka::exp
