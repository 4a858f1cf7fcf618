#include "exp/track_experiment.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "agent/skills.h"
#include "agent/soccer_agent.h"
#include "agent/world_model.h"
#include "core/io.h"
#include "core/rng.h"
#include "exp/parallel.h"
#include "sim/simulator.h"
#include "track/factory.h"

namespace ka::exp {

namespace {

// Random streams of a run, fixed numbers (see docs/design.md).
constexpr std::uint64_t kStreamScenario = 11;
constexpr std::uint64_t kStreamWorld = 12;

Result<std::vector<std::unique_ptr<track::BallTracker>>> MakeTrackers(const Config& c,
                                                                     const std::vector<std::string>& names) {
  std::vector<std::unique_ptr<track::BallTracker>> out;
  for (const auto& n : names) {
    auto t = track::MakeTracker(n, c.track);
    if (!t.ok()) return t.status();
    out.push_back(std::move(t).value());
  }
  return out;
}

// One log row, in TrackLogHeader's column order.
void LogRow(CsvBuilder& csv, int run, const sim::Percepts& per, Vec3 ball, const Pose2& truth_pose,
            const agent::WorldModel& wm, bool in_view) {
  csv.Field(run).Field(static_cast<long long>(per.cycle)).Field(per.time_s);
  csv.Field(ball.x).Field(ball.y);
  csv.Field(truth_pose.p.x).Field(truth_pose.p.y).Field(truth_pose.theta);
  csv.Field(wm.self().p.x).Field(wm.self().p.y).Field(wm.self().theta);
  csv.Field(per.odometry.dx_m).Field(per.odometry.dy_m).Field(per.odometry.dtheta_rad);
  const auto& z = wm.measurement();
  const bool seen = z && !z->from_teammate;
  csv.Field(seen ? 1 : 0);
  if (seen) csv.Field(z->pos_m.x).Field(z->pos_m.y);
  else csv.Empty().Empty();
  const auto& h = wm.heard();
  csv.Field(h ? 1 : 0);
  if (h) {
    csv.Field(h->ball.pos_m.x).Field(h->ball.pos_m.y).Field(h->ball.vel_mps.x).Field(h->ball.vel_mps.y).Field(h->age_s);
  } else {
    csv.Empty().Empty().Empty().Empty().Empty();
  }
  csv.Field(per.has_vision ? 1 : 0).Field(in_view ? 1 : 0);
  for (int k = 0; k < wm.num_trackers(); ++k) {
    if (wm.tracker(k).Estimate().valid) {
      const Vec2 g = wm.ball_global(k);
      csv.Field(g.x).Field(g.y);
    } else {
      csv.Empty().Empty();
    }
  }
  csv.EndRow();
}

// Scores every tracker at this cycle against the true ball.
void Score(RunOutcome& out, const agent::WorldModel& wm, Vec3 ball, const Pose2& truth_pose, bool in_view, bool record,
           double t) {
  const Vec2 truth{ball.x, ball.y};
  const Frame2 self(wm.self()), truth_frame(truth_pose);
  for (int k = 0; k < wm.num_trackers(); ++k) {
    const auto e = wm.tracker(k).Estimate();
    // a tracker without an estimate (after a reset) is scored at the robot's feet
    const Vec2 local = e.valid ? e.pos_m : Vec2{};
    ScoreEstimate(out.errors[k], self, local, truth, truth_frame, in_view);
    if (record) {
      const Vec2 g = self.ToGlobal(local);
      out.series.est_x[k].push_back(g.x);
      out.series.est_y[k].push_back(g.y);
    }
  }
  if (record) {
    out.series.t.push_back(t);
    out.series.true_x.push_back(ball.x);
    out.series.true_y.push_back(ball.y);
  }
  out.self_loc_abs_x += std::abs(wm.self().p.x - truth_pose.p.x);
  out.self_loc_abs_y += std::abs(wm.self().p.y - truth_pose.p.y);
}

struct RunSetup {
  Pose2 robot;
  Vec3 ball;
};

Status RunOne(const Config& c, const TrackOptions& o, const std::vector<std::string>& names, int control, int index,
              RunOutcome* out, EpisodeRecording* recording) {
  // run r of seed s: the stream of root seed o.seed + s, split by r
  const int run = index % o.runs;
  const Rng root = Rng(o.seed + static_cast<std::uint64_t>(index / o.runs)).Split(static_cast<std::uint64_t>(run));
  Rng scen = root.Split(kStreamScenario);
  sim::Simulator sim(c.sim, root.Split(kStreamWorld).NextU64());
  const bool soccer = o.scenario == "soccer";
  const double r = c.sim.ball.radius_m, z0 = c.sim.ball.rest_height_m;
  const double hx = c.sim.field.length_m / 2, hy = c.sim.field.width_m / 2;

  // start: the robot in its half, the ball near the centre (soccer); or a standing robot (standing)
  Pose2 start;
  if (soccer) {
    const auto& s = c.soccer;
    start = {{scen.Uniform(s.robot_x_min_m, s.robot_x_max_m), scen.Uniform(-s.robot_y_abs_m, s.robot_y_abs_m)},
             scen.Uniform(-kPi / 2, kPi / 2)};
    sim.PlaceBall({scen.Uniform(s.ball_x_min_m, s.ball_x_max_m), scen.Uniform(-s.ball_y_abs_m, s.ball_y_abs_m), z0});
  } else {
    start = {{c.standing.robot_x_m, c.standing.robot_y_m}, 0};
  }
  // the soccer robot is beamed as SimSpark beams, with noise its belief does
  // not know; the standing one is scored, as on the real server, where the
  // monitor's true pose places its estimates, so it stands exactly at its beam
  if (soccer) sim.BeamRobot(sim::Team::kLeft, 1, start);
  else sim.AddRobot(sim::Team::kLeft, 1, start);

  auto trackers = MakeTrackers(c, names);
  if (!trackers.ok()) return trackers.status();
  // the standing robot knows its beam pose, as in the real-server measurement
  agent::WorldModel::Config wmc = MakeWorldModelConfig(c);
  wmc.localize = soccer;
  agent::WorldModel wm(wmc, std::move(trackers).value(), control);
  wm.Reset(start, 0);
  agent::SoccerAgent soccer_agent(c.skill, {hx, 0}, c.soccer.kick_distance_m);

  const int nt = static_cast<int>(names.size());
  out->errors.assign(static_cast<std::size_t>(nt), {});
  out->series.est_x.assign(static_cast<std::size_t>(nt), {});
  out->series.est_y.assign(static_cast<std::size_t>(nt), {});
  CsvBuilder log;
  sim::Percepts per;
  bool in_view = false, scoring = false, placed = false;
  std::int64_t last_frame_cycle = 0;
  const double dt = c.sim.timing.cycle_s;
  const double end_s = soccer ? c.soccer.max_time_s : c.standing.duration_s;
  double next_ball_s = 0, placed_at_s = -1e9;
  while (true) {
    // the standing setup: the trainer puts the ball 1-5 m away and rolls it, every few seconds
    if (!soccer && sim.truth().time_s >= next_ball_s - 1e-9) {
      const auto& s = c.standing;
      const double d = scen.Uniform(s.min_distance_m, s.max_distance_m),
                   a = scen.Uniform(-s.max_bearing_rad, s.max_bearing_rad);
      const Vec2 p = ToGlobal(start, FromPolar(d, a));
      const Vec2 v = FromPolar(scen.Uniform(s.min_speed_mps, s.max_speed_mps), scen.Uniform(-kPi, kPi));
      sim.PlaceBall({p.x, p.y, z0}, {v.x, v.y, 0});
      placed_at_s = sim.truth().time_s;
      next_ball_s += s.interval_s;
      // the new ball is in view only once a camera frame has seen it
      in_view = false;
      placed = true;
    }
    sim.Sense(0, &per);
    wm.Update(per);
    // in view: the latest camera frame, at most one frame period old, saw the ball
    if (per.has_vision) {
      ++out->frames;
      in_view = per.vision.ball.has_value();
      placed = false;
      last_frame_cycle = per.cycle;
      if (in_view) ++out->frames_with_ball;
    } else if (placed || per.cycle - last_frame_cycle > c.sim.vision.interval_cycles) {
      in_view = false;
    }
    if (wm.heard()) ++out->heard_used;
    // score from the first sighting on: before it no tracker has anything to say
    if (wm.measurement()) scoring = true;
    const auto& truth = sim.truth();
    // a placement is not a thing a tracker meets in a game: its first cycles are not scored
    const bool settling = !soccer && truth.time_s < placed_at_s + c.standing.exclude_after_placement_s - 1e-9;
    if (scoring && !settling) {
      Score(*out, wm, truth.ball.pos, truth.robots[0].state.pose, in_view, index == 0, per.time_s);
      ++out->cycles;
    }
    if (o.keep_log) LogRow(log, index, per, truth.ball.pos, truth.robots[0].state.pose, wm, in_view);
    // act
    sim::Command cmd;
    if (soccer) cmd = soccer_agent.Decide(wm, per);
    else agent::TrackBallWithHead(wm, c.skill, per, &cmd);
    sim.Act(0, cmd);
    if (recording) {
      const RecordedAgent agent{&wm, o.scenario, -1};
      recording->Cycle(sim.truth(), {&agent, 1});
    }
    sim.Step();
    // referee: a goal ends the run; a ball out of the field is put back in
    const Vec3 b = sim.truth().ball.pos;
    if (soccer && b.x > hx + r && std::abs(b.y) < c.sim.field.goal_width_m / 2 && b.z < c.sim.field.goal_height_m) {
      out->goal = true;
      break;
    }
    if (soccer && (std::abs(b.x) > hx + r || std::abs(b.y) > hy + r)) {
      const double in = c.soccer.out_inset_m;
      sim.PlaceBall({std::clamp(b.x, -hx + in, hx - in), std::clamp(b.y, -hy + in, hy - in), z0});
    }
    if (sim.truth().time_s >= end_s - 1e-9) break;
  }
  out->sim_seconds = static_cast<double>(sim.truth().cycle) * dt;
  out->kicks = sim.truth().kicks;
  out->falls = sim.truth().falls;
  for (int k = 0; k < nt; ++k) {
    const auto& st = wm.tracker(k).stats();
    out->resets.push_back(st.divergence_resets);
    out->jumps.push_back(st.jump_resets);
    out->rejected.push_back(st.rejected);
  }
  out->log_csv = std::move(log.mutable_text());
  return Status::Ok();
}

}  // namespace

void ScoreEstimate(ErrorSums& e, const Frame2& self, Vec2 local, Vec2 truth, const Frame2& truth_pose, bool in_view) {
  const Vec2 est = self.ToGlobal(local);
  const Vec2 ego_truth = truth_pose.ToLocal(truth);
  const double dx = est.x - truth.x, dy = est.y - truth.y;
  e.abs_x += std::abs(dx);
  e.abs_y += std::abs(dy);
  e.sq += dx * dx + dy * dy;
  ++e.n;
  if (in_view) {
    e.in_abs_x += std::abs(dx);
    e.in_abs_y += std::abs(dy);
    e.in_sq += dx * dx + dy * dy;
    ++e.in_n;
  }
  e.ego_abs_x += std::abs(local.x - ego_truth.x);
  e.ego_abs_y += std::abs(local.y - ego_truth.y);
}

void ErrorSums::Add(const ErrorSums& o) {
  abs_x += o.abs_x;
  abs_y += o.abs_y;
  sq += o.sq;
  n += o.n;
  in_abs_x += o.in_abs_x;
  in_abs_y += o.in_abs_y;
  in_sq += o.in_sq;
  in_n += o.in_n;
  ego_abs_x += o.ego_abs_x;
  ego_abs_y += o.ego_abs_y;
}

std::string TrackLogHeader(const std::vector<std::string>& trackers) {
  std::string h =
      "run,cycle,time_s,ball_x,ball_y,agent_x,agent_y,agent_theta,self_x,self_y,self_theta,odo_dx,odo_dy,odo_dtheta,"
      "seen,meas_x,meas_y,heard,heard_x,heard_y,heard_vx,heard_vy,heard_age_s,frame,in_view";
  for (const auto& t : trackers) h += ",est_" + t + "_x,est_" + t + "_y";
  return h + "\n";
}

namespace {

// The summary of every tracker over runs [first, last).
std::vector<TrackerSummary> SummarizeRuns(const std::vector<std::string>& trackers,
                                          std::vector<RunOutcome>::const_iterator first,
                                          std::vector<RunOutcome>::const_iterator last) {
  const int nt = static_cast<int>(trackers.size());
  std::vector<TrackerSummary> out;
  for (int k = 0; k < nt; ++k) {
    ErrorSums e;
    TrackerSummary s;
    s.name = trackers[k];
    for (auto r = first; r != last; ++r) {
      e.Add(r->errors[k]);
      if (k < static_cast<int>(r->resets.size())) {
        s.divergence_resets += r->resets[k];
        s.jump_resets += r->jumps[k];
        s.rejected += r->rejected[k];
      }
    }
    s.cycles = e.n;
    s.inview_cycles = e.in_n;
    const double n = std::max<double>(1, static_cast<double>(e.n));
    const double in = std::max<double>(1, static_cast<double>(e.in_n));
    s.mae_x_m = e.abs_x / n;
    s.mae_y_m = e.abs_y / n;
    s.rmse_m = std::sqrt(e.sq / n);
    s.inview_mae_x_m = e.in_abs_x / in;
    s.inview_mae_y_m = e.in_abs_y / in;
    const double out_n = std::max<double>(1, static_cast<double>(e.n - e.in_n));
    s.outview_mae_x_m = (e.abs_x - e.in_abs_x) / out_n;
    s.outview_mae_y_m = (e.abs_y - e.in_abs_y) / out_n;
    s.inview_fraction = static_cast<double>(e.in_n) / n;
    s.outview_sq_share = e.sq > 0 ? (e.sq - e.in_sq) / e.sq : 0.0;
    s.ego_mae_x_m = e.ego_abs_x / n;
    s.ego_mae_y_m = e.ego_abs_y / n;
    out.push_back(s);
  }
  return out;
}

}  // namespace

void Summarize(TrackResult& res) {
  res.sim_seconds = 0;
  for (const auto& r : res.runs) res.sim_seconds += r.sim_seconds;
  res.summary = SummarizeRuns(res.trackers, res.runs.begin(), res.runs.end());
}

Result<TrackResult> RunTrackExperiment(const Config& c, const TrackOptions& o) {
  if (o.runs < 1) return Status::Error("--runs must be at least 1");
  if (o.seeds < 1) return Status::Error("--seeds must be at least 1");
  if (o.threads < 1) return Status::Error("--threads must be at least 1");
  if (o.scenario != "soccer" && o.scenario != "standing")
    return Status::Error("unknown scenario '" + o.scenario + "' (soccer, standing)");
  TrackResult res;
  res.options = o;
  res.trackers = track::TrackerNames();
  int control = -1;
  for (int k = 0; k < static_cast<int>(res.trackers.size()); ++k)
    if (res.trackers[k] == o.control_tracker) control = k;
  if (control < 0) return Status::Error("unknown control tracker '" + o.control_tracker + "'");
  KA_RETURN_IF_ERROR(c.Validate());

  const auto t0 = std::chrono::steady_clock::now();
  const int total = o.runs * o.seeds;
  // the recorded runs, one slot each
  std::vector<EpisodeRecording*> recording(static_cast<std::size_t>(total), nullptr);
  for (int i : o.runs_to_log) {
    if (i < 0 || i >= total)
      return Status::Error("--runs-to-log: run " + std::to_string(i) + " is not run (--runs x --seeds = " +
                           std::to_string(total) + ")");
    res.recordings.emplace_back(c, o.scenario + " run " + std::to_string(i % o.runs) + ", seed " +
                                       std::to_string(o.seed + static_cast<std::uint64_t>(i / o.runs)));
  }
  for (std::size_t k = 0; k < o.runs_to_log.size(); ++k)
    recording[static_cast<std::size_t>(o.runs_to_log[k])] = &res.recordings[k];
  res.runs.resize(static_cast<std::size_t>(total));
  std::vector<Status> status(static_cast<std::size_t>(total));
  ParallelFor(total, o.threads,
              [&](int i) { status[i] = RunOne(c, o, res.trackers, control, i, &res.runs[i], recording[i]); });
  for (const auto& s : status) KA_RETURN_IF_ERROR(s);
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Summarize(res);
  // each seed's numbers on its own, for the spread
  for (int sd = 0; sd < o.seeds; ++sd)
    res.seed_summaries.push_back(
        SummarizeRuns(res.trackers, res.runs.begin() + sd * o.runs, res.runs.begin() + (sd + 1) * o.runs));
  return res;
}

}  // namespace ka::exp
