#include "exp/simspark_live.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>

#include "core/io.h"
#include "core/rng.h"
#include "exp/track_output.h"
#include "live/body_link.h"
#include "live/session.h"
#include "motion/body.h"
#include "simspark/effectors.h"
#include "simspark/rvdraw_sender.h"
#include "motion/walk.h"
#include "sim/io/camera.h"

namespace ka::exp {

namespace {

using live::AgentLink;
using live::KickOffWhenSettled;
using live::kSettleCyclesPerAgent;
using live::LiveSession;
using live::PrepareRecordDir;
using live::WallNow;

// The result of a session: counts, truth, reports, scores.
SimsparkLiveResult Collect(LiveSession& s, double wall0, const std::string& scenario, std::uint64_t seed,
                           const EvaluationOptions& eval) {
  s.FinishReports();
  SimsparkLiveResult r;
  AgentLink& a0 = *s.agents()[0];
  r.sim_seconds = a0.first_now >= 0 ? a0.agent->last().now_s.value_or(0) - a0.first_now : 0;
  r.wall_seconds = WallNow() - wall0;
  r.monitor_messages = s.monitor_messages();
  r.monitor_errors = s.monitor_errors();
  r.full_state_requests = s.full_state_requests();
  r.placements_s = eval.placements_s;
  std::vector<const live::NaoAgent*> agents;
  for (auto& l : s.agents()) agents.push_back(l->agent.get());
  if (!s.has_monitor()) {
    r.not_scored_because = "no monitor port (--monitor-port 0), so no ground truth";
  } else if (s.truth().samples().empty()) {
    r.not_scored_because = "the game clock never ran while the monitor was connected";
  } else {
    r.tracking = ScoreLiveAgents(agents, s.truth(), scenario, seed, eval, r.sim_seconds);
    if (r.tracking) r.tracking->wall_seconds = r.wall_seconds;
  }
  r.truth = s.truth();
  for (auto& l : s.agents()) {
    r.reports.push_back(l->report);
    r.agents.push_back(std::move(l->agent));
  }
  return r;
}

// --draw: the sender, and each agent's cycle of its last frame. Drawing is
// a few kB of UDP per frame on a non-blocking socket, so it costs the loop
// next to nothing and a missing viewer only shows in `dropped`.
class LiveDraw {
 public:
  static Result<std::optional<LiveDraw>> Open(const LiveDrawOptions& o, const Config& config) {
    if (o.target.empty()) return std::optional<LiveDraw>();
    if (o.every_cycles < 1) return Status::Error("--draw: every_cycles must be at least 1");
    auto s = simspark::RvDrawSender::Open(o.target);
    if (!s.ok()) return s.status();
    LiveDraw d;
    d.sender_ = std::move(s).value();
    d.every_ = o.every_cycles;
    d.cone_half_rad_ = config.sim.vision.cone_horizontal_deg * kDegToRad / 2;
    return std::optional<LiveDraw>(std::move(d));
  }

  // After each Pump: a frame for every running agent `every_` cycles after its last one.
  void Step(LiveSession& s) {
    drawn_at_.resize(s.agents().size(), -1);
    for (std::size_t i = 0; i < s.agents().size(); ++i) {
      const AgentLink& l = *s.agents()[i];
      if (l.stage < 3 || l.replies == 0) continue;
      if (drawn_at_[i] >= 0 && l.replies - drawn_at_[i] < every_) continue;
      drawn_at_[i] = l.replies;
      const simspark::Side side = l.agent->side() != simspark::Side::kNone ? l.agent->side() : l.side;
      const int unum = l.agent->unum() > 0 ? l.agent->unum() : l.unum;
      const std::string name = std::string(side == simspark::Side::kRight ? "R" : "L") + std::to_string(unum);
      sender_.Send(simspark::RvDrawBeliefs(LiveBeliefs(*l.agent, name, cone_half_rad_)));
      ++frames_;
    }
  }

  LiveDrawCounts counts() const { return {sender_.peer(), frames_, sender_.sent(), sender_.dropped()}; }

 private:
  simspark::RvDrawSender sender_;
  int every_ = 3;
  double cone_half_rad_ = 0;
  std::vector<long long> drawn_at_;
  long long frames_ = 0;
};

}  // namespace

simspark::RvBeliefs LiveBeliefs(const live::NaoAgent& agent, const std::string& name, double cone_half_rad) {
  // one colour per tracker, in the order of tracker_names, so a tracker keeps its colour
  static constexpr simspark::RvColor kTrackerColors[] = {
      {0, 220, 255, 255}, {255, 140, 0, 255}, {120, 255, 80, 255}, {255, 60, 200, 255}, {255, 255, 255, 255}};
  const agent::WorldModel& wm = agent.world();
  const sim::Percepts& p = agent.percepts();
  simspark::RvBeliefs b;
  b.agent = name;
  b.self = wm.self();
  // the camera where the agent believes it is: its pose belief, its torso
  // estimate and the neck joints it feels, as the world model places percepts
  const sim::CameraPose cam =
      sim::ToField(sim::ComputeCameraPose(wm.config().camera, p.torso, p.neck_yaw_rad, p.neck_pitch_rad), b.self);
  b.head_m = cam.origin;
  b.cone_yaw_rad = std::atan2(cam.fwd.y, cam.fwd.x);
  b.cone_half_rad = cone_half_rad;
  for (int k = 0; k < wm.num_trackers(); ++k) {
    if (!wm.tracker(k).Estimate().valid) continue;
    b.balls.push_back({std::string(wm.tracker(k).name()), wm.ball_global(k),
                       kTrackerColors[std::min<std::size_t>(k, std::size(kTrackerColors) - 1)]});
  }
  return b;
}

std::optional<TrackResult> ScoreLiveAgents(const std::vector<const live::NaoAgent*>& agents, const TruthTimeline& truth,
                                           const std::string& scenario, std::uint64_t seed,
                                           const EvaluationOptions& eval, double sim_seconds) {
  if (truth.samples().empty() || agents.empty()) return std::nullopt;
  TrackResult tr;
  tr.options.scenario = scenario;
  tr.options.seed = seed;
  tr.options.runs = static_cast<int>(agents.size());
  tr.trackers = agents[0]->tracker_names();
  EvaluationOptions eo = eval;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    eo.keep_series = i == 0;
    tr.runs.push_back(Evaluate(*agents[i], truth, eo));
  }
  Summarize(tr);
  // the agents share one world: its time, not the sum of theirs
  tr.sim_seconds = sim_seconds;
  return tr;
}

Result<SimsparkLiveResult> RunSimsparkAgent(const Config& config, const SimsparkAgentOptions& opt) {
  if (!(opt.seconds > 0)) return Status::Error("--seconds must be positive");
  // a bad --draw is bad input: refused before anything connects
  auto draw = LiveDraw::Open(opt.draw, config);
  if (!draw.ok()) return draw.status();
  KA_RETURN_IF_ERROR(PrepareRecordDir(opt.server));
  const double wall0 = WallNow();
  LiveSession s(opt.server);
  KA_RETURN_IF_ERROR(s.OpenMonitor());
  auto agent = MakeNaoAgent(config, opt.behavior, opt.robot_type,
                            {{opt.beam_x_m, opt.beam_y_m}, opt.beam_rot_deg * kDegToRad});
  if (!agent.ok()) return agent.status();
  KA_RETURN_IF_ERROR(s.AddAgent(opt.unum, {opt.beam_x_m, opt.beam_y_m, opt.beam_rot_deg}, opt.robot_type, std::move(agent).value()));
  // run until the simulated time is over (bounded by a wall-clock limit)
  const double wall_limit = 3 * opt.seconds + 60;
  AgentLink& a = *s.agents()[0];
  s.set_done([&a, &opt] { return a.first_now >= 0 && a.agent->last().now_s.value_or(0) - a.first_now >= opt.seconds; });
  bool kicked_off = false;
  for (;;) {
    KA_RETURN_IF_ERROR(s.Pump());
    if (*draw) (*draw)->Step(s);
    const double now = a.agent->last().now_s.value_or(0);
    // with a monitor: once the robot stands where it was beamed, start the
    // game clock (without it nothing can be placed in time and scored)
    if (s.has_monitor()) KA_RETURN_IF_ERROR(KickOffWhenSettled(s, *a.agent, &kicked_off));
    if (a.first_now >= 0 && now - a.first_now >= opt.seconds) break;
    if (WallNow() - wall0 > wall_limit) return Status::Error("the server did not advance the simulation in time");
  }
  if (const auto& gs = a.agent->last().game_state) s.CatchUpMonitor(gs->game_time_s, 2.0);
  SimsparkLiveResult r = Collect(s, wall0, "simspark-agent", 0, EvaluationOptions{});
  r.kicked_off = kicked_off;
  if (*draw) r.draw = (*draw)->counts();
  return r;
}

Result<SimsparkLiveResult> RunSimsparkTrack(const Config& config, const SimsparkTrackOptions& opt) {
  if (opt.agents < 1 || opt.agents > 11) return Status::Error("--agents must be 1..11");
  if (opt.server.monitor_port == 0) return Status::Error("simspark track needs the monitor port for the trainer and the truth");
  KA_RETURN_IF_ERROR(config.Validate());
  auto draw = LiveDraw::Open(opt.draw, config);
  if (!draw.ok()) return draw.status();
  KA_RETURN_IF_ERROR(PrepareRecordDir(opt.server));
  const StandingScenarioParams& st = config.standing;
  const double wall0 = WallNow();
  LiveSession s(opt.server);
  KA_RETURN_IF_ERROR(s.OpenMonitor());
  // the robots one at a time: each beamed and standing before the next is made
  auto beam = [&](int i) { return Vec3{st.robot_x_m, st.robot_y_m + opt.spacing_m * i, 0}; };
  auto add = [&](int i) -> Status {
    const Vec3 b = beam(i);
    auto agent = MakeNaoAgent(config, live::Behavior::kStand, 0, {{b.x, b.y}, 0});
    if (!agent.ok()) return agent.status();
    return s.AddAgent(i + 1, b, 0, std::move(agent).value());
  };
  KA_RETURN_IF_ERROR(add(0));

  // the balls: seeded positions, directions and speeds like passes
  Rng rng = Rng(opt.seed).Split(0x5153);
  bool kicked_off = false;
  double settle_until = -1, next_ball = 0;
  // the game time at kick-off: a server that has run before keeps its clock
  std::optional<double> game_t0;
  long long rolled = 0;
  EvaluationOptions eval;
  eval.exclude_after_placement_s = st.exclude_after_placement_s;
  const double wall_limit = 3 * st.duration_s + 60 + 10.0 * opt.agents;
  live::NaoAgent& first = *s.agents()[0]->agent;
  // over: duration_s of game time since the kick-off
  auto over = [&first, &st, &game_t0] {
    const auto& gs = first.last().game_state;
    return game_t0 && gs && gs->game_time_s >= *game_t0 + st.duration_s;
  };
  s.set_done(over);
  // the trainer, at the first agent's messages
  s.set_on_clock([&]() -> Status {
    const bool all_made = static_cast<int>(s.agents().size()) == opt.agents;
    bool all_running = all_made;
    for (auto& a : s.agents()) all_running = all_running && a->stage == 3;
    const double now = first.last().now_s.value_or(0);
    if (all_running && settle_until < 0) settle_until = now + opt.settle_s;
    const auto& gs = first.last().game_state;
    const double game_t = gs ? gs->game_time_s : 0;
    // kick-off, so that the game clock runs, then play on
    if (!kicked_off && settle_until >= 0 && now >= settle_until) {
      KA_RETURN_IF_ERROR(s.StartGameClock());
      kicked_off = true;
      game_t0 = game_t;
      next_ball = game_t;
    }
    // a new ball every interval, relative to the first robot's true pose (once the monitor shows it)
    const auto robot = s.scene().Robot(simspark::Side::kLeft, 1);
    if (kicked_off && robot && game_t > 0 && game_t >= next_ball && game_t < *game_t0 + st.duration_s) {
      const Pose2 base = robot->pose;
      const double d = rng.Uniform(st.min_distance_m, st.max_distance_m),
                   ang = rng.Uniform(-st.max_bearing_rad, st.max_bearing_rad);
      const Vec2 p = ToGlobal(base, FromPolar(d, ang));
      const Vec2 v = FromPolar(rng.Uniform(st.min_speed_mps, st.max_speed_mps), rng.Uniform(-kPi, kPi));
      KA_RETURN_IF_ERROR(s.SendMonitor(simspark::TrainerBall({p.x, p.y, config.sim.ball.radius_m}, {v.x, v.y, 0})));
      eval.placements_s.push_back(game_t);
      ++rolled;
      next_ball = game_t + st.interval_s;
    }
    return Status::Ok();
  });
  for (;;) {
    KA_RETURN_IF_ERROR(s.Pump());
    if (*draw) (*draw)->Step(s);
    // the next robot, once the last one stands where it was beamed
    if (static_cast<int>(s.agents().size()) < opt.agents && s.LastAgentSettled(kSettleCyclesPerAgent)) {
      KA_RETURN_IF_ERROR(add(static_cast<int>(s.agents().size())));
    }
    if (over()) break;
    if (WallNow() - wall0 > wall_limit) return Status::Error("the server did not advance the game clock in time");
  }
  s.CatchUpMonitor(*game_t0 + st.duration_s, 2.0);
  SimsparkLiveResult r = Collect(s, wall0, "simspark-standing", opt.seed, eval);
  r.balls_rolled = rolled;
  r.kicked_off = kicked_off;
  if (*draw) r.draw = (*draw)->counts();
  if (!r.tracking) return Status::Error("the monitor gave no ground truth while the game clock ran");
  return r;
}

namespace {

// One line of `simspark track --trace` on stderr (scripts/trace-stats.py reads it): the command,
// the motion, the torso estimate, the monitor's torso, the belief, the odometry, the monitor's ball,
// in view and the naive estimate, the monitor's head in the torso's heading frame and the believed
// camera, the neck's yaw in the percept and the monitor's, and this cycle's landmarks as the
// localiser placed them (their number, mean error along the true line of sight, mean distance),
// the monitor's head axes (forward, up; field frame), the neck's pitch in the percept and this
// cycle's ball percept's distance (-1: none).
void PrintTraceLine(double t, int run, int stage, const live::NaoAgent& agent, const simspark::MonitorScene& scene) {
  const sim::Command& c = agent.command();
  const simspark::RobotTruth robot = scene.Robot(simspark::Side::kLeft, 1).value_or(simspark::RobotTruth{});
  const motion::TorsoAttitude att = agent.motion().torso().attitude();
  const Pose2 self = agent.world().self();
  const Vec3 ball = scene.Ball().value_or(Vec3{});
  const Frame2 torso(robot.pose);
  const Vec2 hxy = torso.ToLocal({robot.head_m.x, robot.head_m.y});
  const Vec3 head{hxy.x, hxy.y, robot.head_m.z - robot.torso_m.z};
  const Vec3 cam = agent.world().camera().origin;
  const live::CycleRecord* last = agent.cycles().empty() ? nullptr : &agent.cycles().back();
  LandmarkErrorSums lm;
  double lm_dist = 0;
  if (last)
    for (const auto& [id, z] : last->landmarks_m) {
      const Vec3 L = agent.world().field().landmarks[id];
      const Vec2 truth = torso.ToLocal({L.x, L.y});
      lm.Add(z, truth);
      lm_dist += Norm(truth);
    }
  long long lm_n = 0;
  double lm_range = 0;
  for (int i = 0; i < LandmarkErrorSums::kBins; ++i) lm_n += lm.n[i], lm_range += lm.range[i];
  const Vec2 est = last && !last->est_m.empty() ? ToGlobal(self, last->est_m[0]) : Vec2{};
  const sim::Odometry& odo = agent.percepts().odometry;
  std::fprintf(stderr,
               "t %.2f run %d stage %d walk %.2f %.2f %.2f kick %d motion %d fallen %d est_roll %.1f est_pitch %.1f z %.3f up %.2f %.2f %.2f"
               " self %.2f %.2f %.2f true %.2f %.2f %.2f odo %.5f %.5f %.5f ball %.2f %.2f view %d est %.2f %.2f"
               " head %.3f %.3f %.3f cam %.3f %.3f %.3f neck %.4f hyaw %.4f lm %lld %.4f %.4f"
               " hfwd %.3f %.3f %.3f hup %.3f %.3f %.3f pitch %.4f pd %.4f eyaw %.4f\n",
               t, run, stage, c.walk.vx_mps, c.walk.vy_mps, c.walk.omega_rps, c.kick ? 1 : 0,
               static_cast<int>(agent.motion().state()), agent.motion().fallen() ? 1 : 0, att.roll_rad / kDegToRad,
               att.pitch_rad / kDegToRad, robot.torso_m.z, robot.up.x, robot.up.y, robot.up.z, self.p.x, self.p.y, self.theta,
               robot.pose.p.x, robot.pose.p.y, robot.pose.theta, odo.dx_m, odo.dy_m, odo.dtheta_rad, ball.x, ball.y,
               last && last->in_view ? 1 : 0, est.x, est.y, head.x, head.y, head.z, cam.x, cam.y, cam.z,
               agent.percepts().neck_yaw_rad,
               NormalizeAngle(Atan2(robot.head_forward.y, robot.head_forward.x) - Atan2(robot.forward.y, robot.forward.x)),
               lm_n, lm_n ? lm_range / static_cast<double>(lm_n) : 0.0, lm_n ? lm_dist / static_cast<double>(lm_n) : 0.0,
               robot.head_forward.x, robot.head_forward.y, robot.head_forward.z, robot.head_up.x, robot.head_up.y,
               robot.head_up.z, agent.percepts().neck_pitch_rad,
               agent.percepts().has_vision && agent.percepts().vision.ball ? agent.percepts().vision.ball->distance_m : -1.0,
               agent.percepts().torso.yaw_rad);
}

}  // namespace

Result<SimsparkLiveResult> RunSimsparkSoccer(const Config& config, const SimsparkSoccerOptions& opt,
                                             std::vector<SimsparkSoccerRun>* runs) {
  if (opt.runs < 1) return Status::Error("--runs must be at least 1");
  if (opt.server.monitor_port == 0) return Status::Error("simspark track needs the monitor port for the trainer and the truth");
  KA_RETURN_IF_ERROR(config.Validate());
  auto model = motion::NaoModel::ForType(opt.robot_type);
  if (!model.ok()) return model.status();
  auto draw = LiveDraw::Open(opt.draw, config);
  if (!draw.ok()) return draw.status();
  KA_RETURN_IF_ERROR(PrepareRecordDir(opt.server));
  const SoccerScenarioParams& sc = config.soccer;
  const double hx = config.sim.field.length_m / 2, hy = config.sim.field.width_m / 2, r = config.sim.ball.radius_m;
  const double wall0 = WallNow();
  LiveSession s(opt.server);
  KA_RETURN_IF_ERROR(s.OpenMonitor());
  const Vec3 first_beam{sc.robot_x_min_m, 0, 0};
  auto made = MakeNaoAgent(config, live::Behavior::kSoccer, opt.robot_type, {{first_beam.x, first_beam.y}, 0});
  if (!made.ok()) return made.status();
  KA_RETURN_IF_ERROR(s.AddAgent(1, first_beam, opt.robot_type, std::move(made).value()));
  AgentLink& a = *s.agents()[0];
  live::NaoAgent& agent = *a.agent;

  // a run's stages: the pause between runs (live::TrainerPause), the placement made, playing
  enum class Stage { kPause, kSettle, kPlay, kDone } stage = Stage::kPause;
  live::TrainerPause pause;
  pause.Begin(false);
  int run = 0;
  bool kicked_off = false;
  double stage_since = 0, run_t0 = 0;
  Vec3 placed_ball{0, 0, 0};
  Pose2 placed_start;
  std::size_t run_first_cycle = 0;
  long long kicks0 = 0, falls0 = 0, get_ups0 = 0, back0 = 0, falls_back0 = 0;
  std::vector<RunOutcome> outcomes;
  std::vector<EvaluationOptions> evals;
  EvaluationOptions eval;
  eval.exclude_after_placement_s = config.standing.exclude_after_placement_s;
  runs->clear();
  auto game_time = [&] { return agent.last().game_state ? agent.last().game_state->game_time_s : 0.0; };
  auto end_run = [&](bool goal) {
    EvaluationOptions e = eval;
    e.first_cycle = run_first_cycle;
    e.end_cycle = agent.cycles().size();
    RunOutcome o = Evaluate(agent, s.truth(), e);
    o.goal = goal;
    o.kicks = agent.motion().kicks() - kicks0;
    o.falls = agent.motion().falls() - falls0;
    outcomes.push_back(std::move(o));
    runs->push_back({goal, game_time() - run_t0, agent.motion().kicks() - kicks0, agent.motion().falls() - falls0,
                     agent.motion().get_ups() - get_ups0, agent.motion().get_ups_back() - back0,
                     agent.motion().falls_back() - falls_back0});
    ++run;
    // before the next placement the robot stops and stands (a robot moved mid-stride lands on one foot)
    agent.set_paused(true);
    stage = run < opt.runs ? Stage::kPause : Stage::kDone;
    pause.Begin(true);
  };
  s.set_done([&] { return stage == Stage::kDone; });
  s.set_on_clock([&]() -> Status {
    if (!kicked_off) return Status::Ok();
    const double now = agent.last().now_s.value_or(0), t = game_time();
    if (opt.trace) PrintTraceLine(t, run, static_cast<int>(stage), agent, s.scene());
    switch (stage) {
      case Stage::kPause: {
        auto ready = pause.Step(s, now, t, agent.motion().busy());
        if (!ready.ok()) return ready.status();
        if (*ready) {
          Rng root = Rng(opt.seed).Split(static_cast<std::uint64_t>(run));
          Rng scen = root.Split(1);
          const Pose2 start{{scen.Uniform(sc.robot_x_min_m, sc.robot_x_max_m), scen.Uniform(-sc.robot_y_abs_m, sc.robot_y_abs_m)},
                            scen.Uniform(-kPi / 2, kPi / 2)};
          const Vec3 ball{scen.Uniform(sc.ball_x_min_m, sc.ball_x_max_m), scen.Uniform(-sc.ball_y_abs_m, sc.ball_y_abs_m), r};
          auto move = simspark::TrainerAgentHeading(simspark::Side::kLeft, 1, {start.p.x, start.p.y, model->torso_height_m + 0.02},
                                                    start.theta);
          if (!move.ok()) return move.status();
          KA_RETURN_IF_ERROR(s.SendMonitor(*move));
          KA_RETURN_IF_ERROR(s.SendMonitor(simspark::TrainerBall(ball, {0, 0, 0})));
          KA_RETURN_IF_ERROR(s.SendMonitor(*simspark::TrainerPlayMode(simspark::ServerPlayMode::kPlayOn)));
          placed_ball = ball;
          placed_start = start;
          agent.set_paused(true);  // it stands until the run starts
          stage = Stage::kSettle;
          stage_since = now;
        }
        break;
      }
      case Stage::kSettle: {
        // the run starts once the monitor shows the robot and the ball where they were put (after
        // a goal its stream still has the ball in the goal for a few cycles), at most 2 s later:
        // the frames the agent got before were seen from where the last run left it
        const auto b = s.scene().Ball();
        const auto me = s.scene().Robot(simspark::Side::kLeft, 1);
        const bool ball_there = b && std::hypot(b->x - placed_ball.x, b->y - placed_ball.y) < 0.1;
        const bool robot_there = me && Norm(me->pose.p - placed_start.p) < 0.2;
        if ((ball_there && robot_there) || now - stage_since > 2.0) {
          s.ResetTruth();
          agent.StartRun(placed_start);
          agent.set_paused(false);
          eval.placements_s = {t};
          run_first_cycle = agent.cycles().size();
          kicks0 = agent.motion().kicks();
          falls0 = agent.motion().falls();
          get_ups0 = agent.motion().get_ups();
          back0 = agent.motion().get_ups_back();
          falls_back0 = agent.motion().falls_back();
          run_t0 = t;
          stage = Stage::kPlay;
        }
        break;
      }
      case Stage::kPlay: {
        const auto b = s.scene().Ball();
        // the referee: a goal ends the run; a ball out is put back in; the clock's end ends it too
        if (b && b->x > hx + r && std::abs(b->y) < config.sim.field.goal_width_m / 2 && b->z < config.sim.field.goal_height_m) {
          end_run(true);
          stage_since = 0;
        } else if (t - run_t0 >= sc.max_time_s) {
          end_run(false);
          stage_since = 0;
        } else if (b && (std::abs(b->x) > hx + r || std::abs(b->y) > hy + r)) {
          const double in = sc.out_inset_m;
          KA_RETURN_IF_ERROR(s.SendMonitor(simspark::TrainerBall(
              {std::clamp(b->x, -hx + in, hx - in), std::clamp(b->y, -hy + in, hy - in), r}, {0, 0, 0})));
          KA_RETURN_IF_ERROR(s.SendMonitor(*simspark::TrainerPlayMode(simspark::ServerPlayMode::kPlayOn)));
          eval.placements_s.push_back(t);
        } else if (agent.last().game_state && agent.last().game_state->play_mode != simspark::ServerPlayMode::kPlayOn &&
                   agent.last().game_state->play_mode != simspark::ServerPlayMode::kUnknown) {
          // the server's own rules stopped play (its referee saw the ball out first): play on
          KA_RETURN_IF_ERROR(s.SendMonitor(*simspark::TrainerPlayMode(simspark::ServerPlayMode::kPlayOn)));
        }
        break;
      }
      case Stage::kDone:
        break;
    }
    return Status::Ok();
  });
  const double wall_limit = 3 * opt.runs * sc.max_time_s + 60;
  while (stage != Stage::kDone) {
    KA_RETURN_IF_ERROR(s.Pump());
    if (*draw) (*draw)->Step(s);
    KA_RETURN_IF_ERROR(KickOffWhenSettled(s, agent, &kicked_off));
    if (WallNow() - wall0 > wall_limit) return Status::Error("the server did not advance the game clock in time");
  }
  s.FinishReports();
  SimsparkLiveResult res;
  res.sim_seconds = a.first_now >= 0 ? agent.last().now_s.value_or(0) - a.first_now : 0;
  res.wall_seconds = WallNow() - wall0;
  res.monitor_messages = s.monitor_messages();
  res.monitor_errors = s.monitor_errors();
  res.full_state_requests = s.full_state_requests();
  res.kicked_off = kicked_off;
  if (*draw) res.draw = (*draw)->counts();
  TrackResult tr;
  tr.options.scenario = "simspark-soccer";
  tr.options.seed = opt.seed;
  tr.options.runs = opt.runs;
  tr.trackers = agent.tracker_names();
  tr.runs = std::move(outcomes);
  Summarize(tr);
  tr.sim_seconds = res.sim_seconds;
  tr.wall_seconds = res.wall_seconds;
  res.tracking = std::move(tr);
  res.truth = s.truth();
  res.reports.push_back(a.report);
  res.agents.push_back(std::move(a.agent));
  return res;
}

namespace {
class ProbeContext : public BodyProbeContext {
 public:
  ProbeContext(LiveSession& s, const bool& all_in) : s_(s), all_in_(all_in) {}
  const simspark::MonitorScene& scene() const override { return s_.scene(); }
  bool all_robots_in() const override { return all_in_; }
  Status SendTrainer(const std::string& command) override { return s_.SendMonitor(command); }
  const simspark::AgentMessage& last() const override { return s_.agents()[0]->agent->last(); }

 private:
  LiveSession& s_;
  const bool& all_in_;
};
}  // namespace

Result<BodyProbeResult> RunSimsparkBody(const Config& config, const BodyProbeOptions& opt, const BodyControl& control) {
  return RunSimsparkBodies(config, opt, {{opt.beam_x_m, opt.beam_y_m, opt.beam_rot_deg}},
                           [&](int, const motion::BodySensors& b, BodyProbeContext& ctx, motion::BodyPose* t) {
                             return control(b, ctx, t);
                           });
}

Result<BodyProbeResult> RunSimsparkBodies(const Config& config, const BodyProbeOptions& opt, const std::vector<Vec3>& beams,
                                          const BodiesControl& control) {
  if (opt.server.monitor_port == 0) return Status::Error("a motion probe needs the monitor port for the truth");
  if (beams.empty() || beams.size() > 11) return Status::Error("a motion probe drives 1 to 11 robots");
  auto model = motion::NaoModel::ForType(opt.robot_type);
  if (!model.ok()) return model.status();
  KA_RETURN_IF_ERROR(PrepareRecordDir(opt.server));
  const double wall0 = WallNow();
  LiveSession s(opt.server);
  KA_RETURN_IF_ERROR(s.OpenMonitor());
  // a server that has played already ignores beams: back to before the kick-off first
  KA_RETURN_IF_ERROR(s.SendMonitor(*simspark::TrainerPlayMode(simspark::ServerPlayMode::kBeforeKickOff)));
  bool running = true, kicked_off = false;
  ProbeContext ctx(s, kicked_off);
  // each body in place: a controller points into its own model, so it must not move
  struct Body {
    Body(const motion::NaoModel& m, double cycle_s) : controller(m, cycle_s) {}
    motion::BodyController controller;
    motion::BodySensors sensed;
    motion::BodyPose target;
  };
  std::vector<std::unique_ptr<Body>> bodies;
  for (std::size_t i = 0; i < beams.size(); ++i) bodies.push_back(std::make_unique<Body>(*model, config.walk.cycle_s));
  s.set_reply([&](const live::NaoAgent& agent) {
    int i = 0;
    while (s.agents()[i]->agent.get() != &agent) ++i;
    Body& b = *bodies[i];
    live::ReadBody(agent.last(), &b.sensed);
    if (running) running = control(i, b.sensed, ctx, &b.target);
    return live::HingeSpeedsMessage(b.controller.hinges(), b.controller.Command(b.target, b.sensed.joints));
  });
  s.set_done([&] { return !running; });
  auto add = [&](std::size_t i) -> Status {
    const Vec3& beam = beams[i];
    auto agent = MakeNaoAgent(config, live::Behavior::kStand, opt.robot_type, {{beam.x, beam.y}, beam.z * kDegToRad});
    if (!agent.ok()) return agent.status();
    return s.AddAgent(static_cast<int>(i) + 1, beam, opt.robot_type, std::move(agent).value());
  };
  KA_RETURN_IF_ERROR(add(0));
  AgentLink& first = *s.agents()[0];
  const double wall_limit = 3 * opt.max_seconds + 60 + 10.0 * static_cast<double>(beams.size());
  while (running) {
    KA_RETURN_IF_ERROR(s.Pump());
    if (s.agents().size() < beams.size() && s.LastAgentSettled(live::kSettleCyclesPerAgent)) {
      KA_RETURN_IF_ERROR(add(s.agents().size()));
    } else if (!kicked_off && s.agents().size() == beams.size() && s.LastAgentSettled(live::kSettleCyclesPerAgent)) {
      // the game clock starts (again) once every robot stands where it was beamed
      KA_RETURN_IF_ERROR(s.StartGameClock());
      kicked_off = true;
    }
    if (first.first_now >= 0 && first.agent->last().now_s.value_or(0) - first.first_now >= opt.max_seconds) break;
    if (WallNow() - wall0 > wall_limit) return Status::Error("the server did not advance the simulation in time");
  }
  s.FinishReports();
  BodyProbeResult r;
  r.sim_seconds = first.first_now >= 0 ? first.agent->last().now_s.value_or(0) - first.first_now : 0;
  r.wall_seconds = WallNow() - wall0;
  for (const auto& a : s.agents()) {
    r.monitor_falls += a->report.monitor_falls;
    r.accelerometer_falls += a->agent->counts().falls;
  }
  return r;
}

Result<SimsparkWalkResult> RunSimsparkWalk(const Config& config, const SimsparkWalkOptions& opt) {
  if (!(opt.seconds > 0) || opt.random_s < 0) return Status::Error("--seconds and --random must be positive");
  if (!(opt.hold_min_s > 0 && opt.hold_max_s >= opt.hold_min_s)) return Status::Error("bad command hold times");
  auto model = motion::NaoModel::ForType(opt.robot_type);
  if (!model.ok()) return model.status();
  KA_RETURN_IF_ERROR(config.walk.Validate());
  const motion::WalkParams& wp = config.walk;
  motion::Walk walk(*model, wp);
  const bool random = opt.random_s > 0;
  const double duration = random ? opt.random_s : opt.seconds;
  Rng rng = Rng(opt.seed).Split(0x57414c4b);
  motion::WalkRequest command{opt.vx_mps, opt.vy_mps, opt.omega_rps};
  SimsparkWalkResult res;
  WalkTally tally;
  double t0 = -1, walked = 0, next_command = 0, settle_until = opt.stand_s;
  bool in_segment = false;
  BodyProbeOptions po;
  po.server = opt.server;
  po.robot_type = opt.robot_type;
  po.beam_x_m = opt.beam_x_m;
  po.beam_y_m = opt.beam_y_m;
  po.max_seconds = opt.stand_s + 2 * duration + 60;  // standing again after falls is not walking time
  Status trainer = Status::Ok();
  auto probe = RunSimsparkBody(config, po, [&](const motion::BodySensors& b, BodyProbeContext& ctx, motion::BodyPose* target) {
    if (t0 < 0) t0 = b.time_s;
    const double t = b.time_s - t0;
    const auto robot = ctx.scene().Robot(simspark::Side::kLeft, 1);
    if (t >= settle_until && robot) {
      if (random && walked >= next_command) {
        command = RandomWalkCommand(rng, wp);
        next_command = walked + rng.Uniform(opt.hold_min_s, opt.hold_max_s);
        in_segment = false;
      }
      if (!in_segment) tally.Begin(command, robot->pose);
      in_segment = true;
      walk.Step(command, opt.no_feedback ? nullptr : &b);
      walked += wp.cycle_s;
      tally.Add(robot->pose, walk.odometry(), wp.cycle_s);
      res.ik_failures += walk.ik_ok() ? 0 : 1;
      res.min_torso_z_m = std::min(res.min_torso_z_m, robot->torso_m.z);
      // fallen or off the field: the trainer puts it back upright and it stands again
      const bool fell = robot->torso_m.z < live::kFallenTorsoHeightM;
      const bool away = std::abs(robot->torso_m.x) > 12 || std::abs(robot->torso_m.y) > 8;  // the field is 30 x 20 m
      if (fell || away) {
        res.falls += fell ? 1 : 0;
        ++res.replacements;
        tally.End();
        in_segment = false;
        const Vec2 at = away ? Vec2{0, 0} : robot->pose.p;
        auto move = simspark::TrainerAgentHeading(simspark::Side::kLeft, 1, {at.x, at.y, 0.4}, robot->pose.theta);
        trainer = move.ok() ? ctx.SendTrainer(*move) : move.status();
        walk = motion::Walk(*model, wp);
        settle_until = t + opt.stand_s + 0.5;  // 0.5 s to land; ours
      }
    }
    target->legs = walk.legs();
    // arms down (UT Austin Villa's -90 degree shoulder pitch, nao-motion-facts.md 1.5), a little
    // away from the body, the head looking a little down; ours
    target->up(motion::kLeftShoulderPitch) = target->up(motion::kRightShoulderPitch) = -1.5708;
    target->up(motion::kLeftShoulderRoll) = 0.15;
    target->up(motion::kRightShoulderRoll) = -0.15;
    target->up(motion::kNeckPitch) = -0.3;
    return trainer.ok() && walked < duration - 1e-9;
  });
  if (!probe.ok()) return probe.status();
  KA_RETURN_IF_ERROR(trainer);
  tally.End();
  res.wall_seconds = probe->wall_seconds;
  res.sim_seconds = probe->sim_seconds;
  res.walk_seconds = tally.seconds();
  res.segments = tally.segments();
  if (!res.segments.empty()) {
    const WalkSegment& s = res.segments.front();
    res.true_dx_m = s.truth.p.x;
    res.true_dy_m = s.truth.p.y;
    res.true_dtheta_rad = s.truth.theta;
    res.odometry_x_m = s.odometry.p.x;
    res.odometry_y_m = s.odometry.p.y;
    res.odometry_theta_rad = s.odometry.theta;
  }
  const Pose2 v = tally.MeanTrueVelocity();
  res.mean_vx_mps = v.p.x;
  res.mean_vy_mps = v.p.y;
  res.mean_omega_rps = v.theta;
  res.mean_speed_mps = tally.MeanTrueSpeed();
  res.mean_turn_rps = tally.MeanTrueTurnRate();
  res.asked_speed_mps = tally.MeanAskedSpeed();
  res.asked_turn_rps = tally.MeanAskedTurnRate();
  res.odometry_error_m = tally.MeanOdometryErrorM();
  res.odometry_error_per_m = tally.OdometryErrorPerMetre();
  res.odometry_yaw_error_rad = tally.MeanOdometryYawErrorRad();
  res.accelerometer_falls = probe->accelerometer_falls;
  return res;
}

nlohmann::json LiveSessionJson(const SimsparkLiveResult& r) {
  nlohmann::json j;
  j["agents"] = nlohmann::json::array();
  long long falls = 0;
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    const SessionCounts& c = r.agents[i]->counts();
    const live::LiveAgentReport rep = i < r.reports.size() ? r.reports[i] : live::LiveAgentReport{};
    nlohmann::json search = nullptr;
    if (!r.placements_s.empty()) {
      const BallSearchStats b = SearchStats(*r.agents[i], r.truth, r.placements_s);
      search = {{"placed", b.placed}, {"found", b.found}, {"never_found", b.placed - b.found}};
      if (b.found > 0) {
        search["mean_s"] = b.mean_s;
        search["median_s"] = b.median_s;
        search["max_s"] = b.max_s;
      }
    }
    j["agents"].push_back({{"unum", r.agents[i]->unum()},
                           {"ball_search", search},
                           {"messages", c.messages},
                           {"see_messages", c.see_messages},
                           {"ball_percepts", c.ball_percepts},
                           {"hear_messages", c.hear_messages},
                           {"parse_errors", c.parse_errors},
                           {"bad_see_objects", c.bad_see_objects},
                           {"falls_accelerometer", c.falls},
                           {"falls_monitor", rep.monitor_falls},
                           {"fallen_s_monitor", rep.monitor_fallen_s}});
    falls += std::max(c.falls, rep.monitor_falls);
  }
  j["falls"] = falls;
  j["monitor_messages"] = r.monitor_messages;
  j["monitor_errors"] = r.monitor_errors;
  j["full_state_requests"] = r.full_state_requests;
  j["kicked_off"] = r.kicked_off;
  j["scored"] = r.tracking.has_value();
  if (!r.tracking) j["not_scored_because"] = r.not_scored_because;
  if (r.draw)
    j["draw"] = {{"to", r.draw->peer}, {"frames", r.draw->frames}, {"datagrams", r.draw->datagrams},
                 {"dropped", r.draw->dropped}};
  return j;
}

std::vector<std::string> LiveWarnings(const SimsparkLiveResult& r) {
  std::vector<std::string> w;
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    const long long acc = r.agents[i]->counts().falls;
    const long long mon = i < r.reports.size() ? r.reports[i].monitor_falls : 0;
    if (acc > 0 || mon > 0)
      w.push_back("warning: robot " + std::to_string(i + 1) + " fell (" + std::to_string(mon) + " times by the monitor, " +
                  std::to_string(acc) + " by its accelerometer); its errors include the time it lay");
  }
  if (!r.tracking) w.push_back("nothing scored: " + r.not_scored_because);
  return w;
}

nlohmann::json SimsparkAgentSummary(const SimsparkLiveResult& r, const SimsparkAgentOptions& opt,
                                    const std::vector<std::string>& overrides) {
  nlohmann::json j = RunMetadata("simspark agent", 0, overrides);
  j.erase("seed");
  j["server"] = {{"host", opt.server.host}, {"agent_port", opt.server.agent_port},
                 {"monitor_port", opt.server.monitor_port}, {"sync", opt.server.sync}};
  j["team"] = opt.server.team;
  j["sim_seconds"] = r.sim_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["speed_x_realtime"] = OrNull(r.wall_seconds > 0, r.sim_seconds / r.wall_seconds);
  if (!r.agents.empty()) {
    const SessionCounts& c = r.agents[0]->counts();
    j["unum"] = r.agents[0]->unum();
    j["messages"] = c.messages;
    j["see_messages"] = c.see_messages;
    j["ball_percepts"] = c.ball_percepts;
    j["hear_messages"] = c.hear_messages;
    j["parse_errors"] = c.parse_errors;
    j["bad_see_objects"] = c.bad_see_objects;
  }
  const nlohmann::json session = LiveSessionJson(r);  // kept alive: items() refers into it
  for (auto& [k, v] : session.items()) j[k] = v;
  if (r.tracking) {
    j["scored_cycles"] = r.tracking->runs.empty() ? 0 : r.tracking->runs[0].cycles;
    for (const TrackerSummary& s : r.tracking->summary)
      j["trackers"][s.name] = {{"mae_x_m", s.mae_x_m},           {"mae_y_m", s.mae_y_m},
                               {"rmse_m", s.rmse_m},             {"inview_mae_x_m", s.inview_mae_x_m},
                               {"inview_mae_y_m", s.inview_mae_y_m}};
  }
  return j;
}

}  // namespace ka::exp
