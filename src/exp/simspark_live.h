// The live commands on a running rcssserver3d, on the live runtime
// (live/session.h, live/nao_agent.h): `simspark agent` (one Nao running the
// soccer behaviour or standing and following the ball with its head, every
// tracker on its percepts) and `simspark track` (Table I on the real server:
// standing Naos at known beams with the ball rolled by the trainer, or the
// soccer behaviour until a goal, every tracker scored against the
// monitor's ground truth); and the motion probes (`simspark walk`, ...).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"
#include "exp/config.h"
#include "exp/simspark_session.h"
#include "live/session.h"
#include "exp/track_experiment.h"
#include "exp/walk_optimize.h"
#include "motion/body.h"
#include "motion/walk.h"
#include "simspark/monitor.h"
#include "simspark/rvdraw.h"

namespace ka::exp {

// `--draw HOST[:PORT]`: every agent's beliefs drawn live in RoboViz
// (simspark/rvdraw.h) over UDP, from the agent's own perception only.
struct LiveDrawOptions {
  std::string target;        // HOST[:PORT] of RoboViz (port 32769 by default); empty: no drawing
  int every_cycles = 3;      // one frame per agent this many of its cycles (3: each camera frame, 60 ms)
};
struct LiveDrawCounts {
  std::string peer;          // the resolved address drawn to
  long long frames = 0;      // RvDrawBeliefs frames, all agents
  long long datagrams = 0;   // sent
  long long dropped = 0;     // not sent (no viewer, a full socket buffer): never an error
};

struct SimsparkAgentOptions {
  live::ServerOptions server;
  live::Behavior behavior = live::Behavior::kStand;
  int robot_type = 0;         // heterogeneous type 0-4
  int unum = 1;               // 0: the server chooses
  double beam_x_m = -3.0;     // own team frame
  double beam_y_m = 0.0;
  double beam_rot_deg = 0.0;
  double seconds = 30.0;      // simulated seconds from the first message
  LiveDrawOptions draw;
};

struct SimsparkTrackOptions {
  live::ServerOptions server;
  int agents = 1;             // standing agents, unum 1..N
  double spacing_m = 2.0;     // agents beamed along y from (standing.robot_x_m, standing.robot_y_m)
  std::uint64_t seed = 1;
  double settle_s = 1.0;      // s, wait after the beams before kick-off
  LiveDrawOptions draw;
};

struct SimsparkLiveResult {
  std::vector<std::unique_ptr<live::NaoAgent>> agents;
  std::vector<live::LiveAgentReport> reports;  // per agent
  TruthTimeline truth;
  long long monitor_messages = 0;
  long long monitor_errors = 0;          // monitor messages that did not fit the scene (skipped)
  long long full_state_requests = 0;     // (reqfullstate) sent to recover the scene
  long long balls_rolled = 0;
  std::vector<double> placements_s;      // game time of each placement
  bool kicked_off = false;               // the trainer started the game clock
  double sim_seconds = 0, wall_seconds = 0;  // simulated seconds of the one world, not per agent
  std::optional<TrackResult> tracking;   // with ground truth: one run per agent
  std::string not_scored_because;        // when tracking is empty
  std::optional<LiveDrawCounts> draw;    // with --draw
};

// What `agent` believes now, for RoboViz: its self-localisation, each
// tracker's ball that has an estimate (field frame, placed with the believed
// pose), and its camera's cone from the believed pose, the IMU's torso
// estimate and the neck joints. `name` is the agent's set ("L1");
// `cone_half_rad` half the horizontal field of view. Never ground truth.
simspark::RvBeliefs LiveBeliefs(const live::NaoAgent& agent, const std::string& name, double cone_half_rad);

// The agents' errors against the monitor's truth, one run per agent, the
// cycles after each placement left out; the result's simulated time is the
// world's (`sim_seconds`), not a sum over agents.
std::optional<TrackResult> ScoreLiveAgents(const std::vector<const live::NaoAgent*>& agents, const TruthTimeline& truth,
                                           const std::string& scenario, std::uint64_t seed,
                                           const EvaluationOptions& eval, double sim_seconds);

// The SimSpark-side parameters (simspark.*, head.*) are the configuration's.
Result<SimsparkLiveResult> RunSimsparkAgent(const Config& config, const SimsparkAgentOptions& opt);
Result<SimsparkLiveResult> RunSimsparkTrack(const Config& config, const SimsparkTrackOptions& opt);

// `simspark track --scenario soccer`: Table I's soccer setup on the real
// server. One Nao runs the soccer behaviour until a goal (or
// soccer.max_time_s), `runs` times: each run the trainer sets the game
// clock to 0, puts the robot (upright, at rest) and the ball at seeded
// places drawn as the embedded soccer scenario draws them, and the agent
// starts afresh from that pose, as after a beam. Every tracker is scored
// against the monitor's truth with the agent's own pose belief (its
// self-localisation), as embedded; one RunOutcome per run.
struct SimsparkSoccerOptions {
  live::ServerOptions server;
  int runs = 15;
  int robot_type = 0;
  std::uint64_t seed = 1;
  bool trace = false;         // one line a cycle on stderr: the command, the motion, the monitor's torso
  LiveDrawOptions draw;
};
struct SimsparkSoccerRun {
  bool goal = false;
  double seconds = 0;         // game seconds played
  long long kicks = 0, falls = 0, get_ups = 0;
  long long get_ups_back = 0;  // of the get-ups, those from lying on the back (the rest: front or side)
  long long falls_back = 0;    // of the falls, those whose first get-up began on the back
};
Result<SimsparkLiveResult> RunSimsparkSoccer(const Config& config, const SimsparkSoccerOptions& opt,
                                             std::vector<SimsparkSoccerRun>* runs);

// `simspark walk`: one Nao standing `stand_s`, then walking for `seconds`
// at a fixed command, or with `random_s` > 0 for that long under random
// commands (exp/walk_optimize.h RandomWalkCommand, seeded), a new one every
// `hold_min_s`..`hold_max_s`. Every hinge is driven through motion::Walk
// (walk.* parameters from the configuration, the gyro fed back unless
// `no_feedback`) and the joint controller. The monitor's truth stands beside
// the walk's odometry. A robot that falls, or leaves the field, is put back
// upright by the trainer where it was (the field's centre when it left it),
// stands `stand_s` and walks on; a fall is counted, the standing is not
// walking time.
struct SimsparkWalkOptions {
  live::ServerOptions server;
  int robot_type = 0;
  double vx_mps = 0, vy_mps = 0, omega_rps = 0;
  double seconds = 10, stand_s = 1.0;
  double beam_x_m = -4, beam_y_m = 0;
  double random_s = 0;  // > 0: random commands for this long instead of the fixed one
  std::uint64_t seed = 1;
  double hold_min_s = 2, hold_max_s = 5;
  bool no_feedback = false;
};
struct SimsparkWalkResult {
  double true_dx_m = 0, true_dy_m = 0, true_dtheta_rad = 0;  // first segment, in its start frame, from the monitor
  double odometry_x_m = 0, odometry_y_m = 0, odometry_theta_rad = 0;  // the same, composed odometry
  double min_torso_z_m = 1e9;
  long long falls = 0, accelerometer_falls = 0, ik_failures = 0, replacements = 0;
  double walk_seconds = 0;  // walking time scored (standing after a fall left out)
  double mean_vx_mps = 0, mean_vy_mps = 0, mean_omega_rps = 0;  // true, over all segments
  double mean_speed_mps = 0, mean_turn_rps = 0;  // true path speed and |turn rate|, over all segments
  double asked_speed_mps = 0, asked_turn_rps = 0;  // what the commands asked, the same way
  double odometry_error_m = 0, odometry_error_per_m = 0, odometry_yaw_error_rad = 0;  // per segment
  std::vector<WalkSegment> segments;
  double sim_seconds = 0, wall_seconds = 0;
};
Result<SimsparkWalkResult> RunSimsparkWalk(const Config& config, const SimsparkWalkOptions& opt);

// One robot on the real server driven hinge by hinge: the harness of the
// motion probes (walk, get-up, kick). Each cycle `control` gets the body's
// sensors (live::ReadBody) and the probe context and writes every hinge's
// target; it returns false to end the run. The robot is made, beamed and
// the game clock started as for `simspark agent`; the monitor is required.
struct BodyProbeOptions {
  live::ServerOptions server;
  int robot_type = 0;
  double beam_x_m = -4, beam_y_m = 0, beam_rot_deg = 0;  // own team frame
  double max_seconds = 60;  // simulated seconds from the first message
};
class BodyProbeContext {
 public:
  virtual ~BodyProbeContext() = default;
  virtual const simspark::MonitorScene& scene() const = 0;  // the monitor's truth now
  virtual Status SendTrainer(const std::string& command) = 0;  // a trainer command on the monitor port
  virtual const simspark::AgentMessage& last() const = 0;   // the agent's latest server message
  virtual bool all_robots_in() const = 0;  // every robot made and standing, the game clock started
};
using BodyControl = std::function<bool(const motion::BodySensors&, BodyProbeContext&, motion::BodyPose*)>;
struct BodyProbeResult {
  double sim_seconds = 0, wall_seconds = 0;
  long long monitor_falls = 0, accelerometer_falls = 0;
};
Result<BodyProbeResult> RunSimsparkBody(const Config& config, const BodyProbeOptions& opt, const BodyControl& control);
// The same for several robots of the left team, unum 1.., made one after
// the other at `beams` (x, y in the own team's frame, m; rot, deg; the
// options' beam is not used); `control` gets the robot's index and is
// called for each of its replies, as for one robot. A server that has
// played already is put back to before the kick-off first, so that the
// beams hold; the clock starts once every robot stands
// (BodyProbeContext::all_robots_in). The run ends when a control returns
// false.
using BodiesControl = std::function<bool(int robot, const motion::BodySensors&, BodyProbeContext&, motion::BodyPose*)>;
Result<BodyProbeResult> RunSimsparkBodies(const Config& config, const BodyProbeOptions& opt, const std::vector<Vec3>& beams,
                                          const BodiesControl& control);

// What a live session did, for summary.json: per agent its counts (parse
// errors, bad See objects, falls by the monitor and by its accelerometer),
// the monitor's recoveries, whether anything was scored and why not.
nlohmann::json LiveSessionJson(const SimsparkLiveResult& r);
// One line each for what a user must know: falls, nothing scored.
std::vector<std::string> LiveWarnings(const SimsparkLiveResult& r);

// summary.json of `simspark agent`: the counts per agent and, with a
// monitor, the trackers' errors in the `track` form.
nlohmann::json SimsparkAgentSummary(const SimsparkLiveResult& r, const SimsparkAgentOptions& opt,
                                    const std::vector<std::string>& overrides);

}  // namespace ka::exp
