#include "exp/simspark_session.h"

#include <algorithm>
#include <cmath>

#include "agent/world_model.h"
#include "exp/stats.h"
#include "simspark/effectors.h"
#include "track/factory.h"

namespace ka::exp {

namespace {
constexpr double kCycleS = 0.02;          // s, SimSpark's cycle (simspark-facts.md §2.1)
}  // namespace

Result<std::unique_ptr<live::NaoAgent>> MakeNaoAgent(const Config& config, live::Behavior behavior, int robot_type,
                                                     Pose2 start, const std::string& control_tracker, int keepaway_index) {
  live::NaoAgentSetup s;
  s.behavior = behavior;
  s.robot_type = robot_type;
  s.walk = config.walk;
  s.engine = config.motion;
  s.fall = config.fall;
  s.get_up = config.getup;
  s.kick = config.kick;
  s.percepts = config.simspark;
  s.world = MakeWorldModelConfig(config);
  // the agent knows the real server's field: its landmarks are there, not on the embedded field
  const simspark::PerceptOptions& sf = config.simspark;
  s.world.field = agent::MakeFieldKnowledge(sf.field_length_m, sf.field_width_m, sf.goal_width_m, sf.goal_height_m);
  s.world.localizer.max_landmark_distance_m = sf.max_landmark_distance_m;
  s.world.localizer.fall_sd_xy_m = sf.fall_sd_xy_m;
  s.world.localizer.fall_sd_theta_rad = sf.fall_sd_theta_rad;
  s.world.localizer.landmarks_while_fallen = sf.landmarks_while_fallen;
  s.world.localizer.landmarks_while_busy = sf.landmarks_while_busy;
  s.world.localizer.relocalize = sf.relocalize;
  s.world.perception.ball_while_fallen = sf.ball_while_fallen;
  s.skills = config.skill;
  // on the real server the agent lines up for the real kick: its zone (kick.*), not the embedded robot's
  s.skills.kick_behind_m = config.kick.ball_x_m;
  s.skills.kick_foot_y_m = config.kick.ball_y_m;
  s.skills.kick_tol_x_m = config.kick.zone_half_x_m;
  s.skills.kick_tol_y_m = config.kick.zone_half_y_m;
  s.goal_centre = {config.sim.field.length_m / 2, 0};
  s.kick_distance_m = config.soccer.kick_distance_m;
  s.start_pose = start;
  s.keepaway = config.keepaway;
  s.keepaway_index = keepaway_index;
  s.tracker_names = track::TrackerNames();
  auto trackers = track::MakeTrackers(s.tracker_names, config.track);
  if (!trackers.ok()) return trackers.status();
  const auto control = std::find(s.tracker_names.begin(), s.tracker_names.end(), control_tracker);
  if (control == s.tracker_names.end()) return Status::Error("unknown control tracker '" + control_tracker + "'");
  s.control_tracker = static_cast<int>(control - s.tracker_names.begin());
  return live::NaoAgent::Make(s, std::move(trackers).value());
}

bool InPlacementWindow(const std::vector<double>& placements, double window_s, double t) {
  if (!(window_s > 0) || placements.empty()) return false;
  // the last placement at or before t
  const auto it = std::upper_bound(placements.begin(), placements.end(), t);
  return it != placements.begin() && t < *(it - 1) + window_s;
}

BallSearchStats SearchStats(const live::NaoAgent& agent, const TruthTimeline& truth, const std::vector<double>& placements_s) {
  constexpr double kSameBallM = 0.3;  // m, a sighting this close to the true ball is of the new ball; ours
  BallSearchStats st;
  std::vector<double> times;
  const auto& cycles = agent.cycles();
  std::size_t c = 0;
  for (std::size_t i = 0; i < placements_s.size(); ++i) {
    const double p = placements_s[i];
    const double next = i + 1 < placements_s.size() ? placements_s[i + 1] : 1e300;
    ++st.placed;
    while (c < cycles.size() && cycles[c].game_time_s < p) ++c;
    for (std::size_t k = c; k < cycles.size() && cycles[k].game_time_s < next; ++k) {
      if (!cycles[k].seen) continue;
      const auto ball = truth.BallAt(cycles[k].game_time_s);
      const auto pose = truth.RobotAt(agent.side(), agent.unum(), cycles[k].game_time_s);
      if (!ball || !pose || Norm(ToGlobal(*pose, cycles[k].meas_m) - XY(*ball)) > kSameBallM) continue;
      times.push_back(cycles[k].game_time_s - p);
      break;
    }
  }
  st.found = static_cast<long long>(times.size());
  if (!times.empty()) {
    double sum = 0;
    for (double t : times) sum += t;
    st.mean_s = sum / static_cast<double>(times.size());
    st.median_s = Median(times);
    st.max_s = *std::max_element(times.begin(), times.end());
  }
  return st;
}

RunOutcome Evaluate(const live::NaoAgent& agent, const TruthTimeline& truth, const EvaluationOptions& opt) {
  RunOutcome out;
  const std::size_t nt = agent.tracker_names().size();
  out.errors.assign(nt, {});
  out.series.est_x.assign(nt, {});
  out.series.est_y.assign(nt, {});
  const auto& all = agent.cycles();
  const std::size_t end = std::min(opt.end_cycle, all.size()), first = std::min(opt.first_cycle, end);
  if (end > first) out.sim_seconds = all[end - 1].now_s - all[first].now_s + kCycleS;
  for (std::size_t i = first; i < end; ++i) {
    const CycleRecord& c = all[i];
    // only cycles with a running game clock can be placed on the monitor's time line
    if (!(c.game_time_s > 0)) continue;
    if (InPlacementWindow(opt.placements_s, opt.exclude_after_placement_s, c.game_time_s)) continue;
    const double t = c.game_time_s + opt.truth_time_offset_s;
    const auto pose = truth.RobotAt(agent.side(), agent.unum(), t);
    if (!pose) continue;
    // the landmarks the localiser could take, against the field's seen from the monitor's pose
    if (!c.landmarks_m.empty()) {
      const Frame2 f(*pose);
      for (const auto& [id, z] : c.landmarks_m) {
        const Vec3 L = agent.world().field().landmarks[id];
        out.landmarks.Add(z, f.ToLocal({L.x, L.y}));
      }
    }
    if (!c.scoring) continue;
    const auto ball = truth.BallAt(t);
    if (!ball) continue;
    ++out.cycles;
    const Vec2 b = XY(*ball);
    // the estimates placed with the agent's own pose when it localises (soccer), else with the true one
    const Pose2 placed = c.self ? *c.self : *pose;
    // and the agent's self-localisation against the monitor's pose (zero when it does not localise)
    ScoreCycle(out, ActivityOf(c.fallen, c.motion_busy), placed, c.est_m, b, *pose, c.in_view);
    if (opt.keep_series) {
      out.series.t.push_back(c.game_time_s);
      out.series.true_x.push_back(b.x);
      out.series.true_y.push_back(b.y);
      for (std::size_t k = 0; k < nt; ++k) {
        const Vec2 g = ToGlobal(placed, c.est_m[k]);
        out.series.est_x[k].push_back(g.x);
        out.series.est_y[k].push_back(g.y);
      }
    }
  }
  out.frames = agent.counts().see_messages;
  out.frames_with_ball = agent.counts().ball_percepts;
  out.resets = agent.divergence_resets();
  out.jumps = agent.jump_resets();
  out.rejected = agent.rejected();
  return out;
}

}  // namespace ka::exp
