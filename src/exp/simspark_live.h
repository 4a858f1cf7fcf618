// The live commands on a running rcssserver3d: `simspark agent` (one Nao
// that keeps its head on the ball and runs every tracker) and `simspark
// track` (standing Naos at known beams, the ball rolled by trainer commands
// through the monitor port, every tracker scored against the monitor's
// ground truth: Table I on the real server for a standing robot).
//
// One thread polls every socket; each server message is recorded (flushed
// line by line) before it is used, so an error loses nothing recorded.
// Errors are one line naming what happened (no server, closed connection,
// malformed frame, oversized length prefix, timeout).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"
#include "exp/config.h"
#include "exp/simspark_session.h"
#include "exp/track_experiment.h"

namespace ka::exp {

struct SimsparkServerOptions {
  std::string host = "127.0.0.1";
  int agent_port = 3100;    // rcssserver3d's agent port (simspark-facts.md §1.1)
  int monitor_port = 3200;  // its monitor port; 0: no monitor (no ground truth)
  double timeout_s = 10.0;  // s, the server silent this long is an error
  bool sync = false;        // agent sync mode: every reply ends with (syn)
  std::string record_dir;   // transcripts in the fixtures' format; empty: none
  std::string team = "KeepAway3D";
};

struct SimsparkAgentOptions {
  SimsparkServerOptions server;
  int unum = 1;               // 0: the server chooses
  double beam_x_m = -3.0;     // own team frame
  double beam_y_m = 0.0;
  double beam_rot_deg = 0.0;
  double seconds = 30.0;      // simulated seconds from the first message
};

struct SimsparkTrackOptions {
  SimsparkServerOptions server;
  int agents = 1;             // standing agents, unum 1..N
  double spacing_m = 2.0;     // agents beamed along y from (standing.robot_x_m, standing.robot_y_m)
  std::uint64_t seed = 1;
  double settle_s = 1.0;      // s, wait after the beams before kick-off
};

struct SimsparkLiveResult {
  std::vector<std::unique_ptr<SimsparkAgent>> agents;
  TruthTimeline truth;
  long long monitor_messages = 0;
  long long balls_rolled = 0;
  double sim_seconds = 0, wall_seconds = 0;
  std::optional<TrackResult> tracking;  // with ground truth: one run per agent
};

Result<SimsparkLiveResult> RunSimsparkAgent(const Config& config, const simspark::PerceptOptions& percept,
                                            const HeadControlParams& head, const SimsparkAgentOptions& opt);
Result<SimsparkLiveResult> RunSimsparkTrack(const Config& config, const simspark::PerceptOptions& percept,
                                            const HeadControlParams& head, const SimsparkTrackOptions& opt);

// summary.json of `simspark agent`: the counts per agent and, with a
// monitor, the trackers' errors in the `track` form.
nlohmann::json SimsparkAgentSummary(const SimsparkLiveResult& r, const SimsparkAgentOptions& opt,
                                    const std::vector<std::string>& overrides);

}  // namespace ka::exp
