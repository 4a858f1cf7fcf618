#include "exp/track_experiment.h"

#include <chrono>
#include <cmath>
#include <utility>

#include "agent/world_model.h"
#include "core/io.h"
#include "exp/parallel.h"
#include "track/factory.h"

namespace ka::exp {

namespace {

// One log row, in TrackLogHeader's column order.
void LogRow(CsvBuilder& csv, int run, const sim::Percepts& per, Vec3 ball, const Pose2& truth_pose,
            const agent::WorldModel& wm, bool in_view) {
  csv.Field(run).Field(static_cast<long long>(per.cycle)).Field(per.time_s);
  csv.Field(ball.x).Field(ball.y);
  csv.Field(truth_pose.p.x).Field(truth_pose.p.y).Field(truth_pose.theta);
  csv.Field(wm.self().p.x).Field(wm.self().p.y).Field(wm.self().theta);
  csv.Field(wm.odometry().dx_m).Field(wm.odometry().dy_m).Field(wm.odometry().dtheta_rad);  // as the world model took it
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
  csv.Field(per.fallen ? 1 : 0).Field(per.motion_busy ? 1 : 0);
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

// Scores every tracker at this cycle against the true ball (`est` is the cycle's scratch).
void Score(RunOutcome& out, const agent::WorldModel& wm, Activity activity, Vec3 ball, const Pose2& truth_pose,
           bool in_view, bool record, double t, std::vector<Vec2>& est) {
  est.clear();
  for (int k = 0; k < wm.num_trackers(); ++k) {
    const auto e = wm.tracker(k).Estimate();
    // a tracker without an estimate (after a reset) is scored at the robot's feet
    est.push_back(e.valid ? e.pos_m : Vec2{});
  }
  ScoreCycle(out, activity, wm.self(), est, {ball.x, ball.y}, truth_pose, in_view);
  if (record) {
    const Frame2 self(wm.self());
    for (std::size_t k = 0; k < est.size(); ++k) {
      const Vec2 g = self.ToGlobal(est[k]);
      out.series.est_x[k].push_back(g.x);
      out.series.est_y[k].push_back(g.y);
    }
    out.series.t.push_back(t);
    out.series.true_x.push_back(ball.x);
    out.series.true_y.push_back(ball.y);
  }
}

// Hands every cycle of a run to a monitor recording.
class RecordingListener final : public env::SoccerListener {
 public:
  RecordingListener(EpisodeRecording* recording, std::string role) : recording_(recording), role_(std::move(role)) {}
  void OnCycle(const env::SoccerEpisode& e) override {
    const RecordedAgent agent{&e.world_model(), role_, -1};
    recording_->Cycle(e.truth(), {&agent, 1});
  }

 private:
  EpisodeRecording* recording_;
  std::string role_;
};

// Run `index` (seed-major) played to its end on the environment, scored cycle by cycle.
Status RunOne(const env::SoccerGame& game, const TrackOptions& o, int index, RunOutcome* out,
              EpisodeRecording* recording) {
  // run r of seed s: the game of root seed o.seed + s, its run r
  RecordingListener listener(recording, o.scenario);
  auto made = env::SoccerEpisode::Create(game, index % o.runs, recording ? &listener : nullptr);
  if (!made.ok()) return made.status();
  env::SoccerEpisode& e = made.value();
  const agent::WorldModel& wm = e.world_model();
  const int nt = static_cast<int>(game.trackers().size());
  out->errors.assign(static_cast<std::size_t>(nt), {});
  out->series.est_x.assign(static_cast<std::size_t>(nt), {});
  out->series.est_y.assign(static_cast<std::size_t>(nt), {});
  CsvBuilder log;
  std::vector<Vec2> est;
  while (!e.done()) {
    KA_RETURN_IF_ERROR(e.Step());
    const sim::Percepts& per = e.percepts();
    if (per.has_vision) {
      ++out->frames;
      if (e.in_view()) ++out->frames_with_ball;
      if (!per.fallen && !per.motion_busy) {
        const Frame2 truth(e.true_pose());
        for (const sim::LandmarkPercept& lm : per.vision.landmarks) {
          const Vec3 L = wm.config().field.landmarks[static_cast<int>(lm.id)];
          out->landmarks.Add(wm.PlaceLandmark(lm), truth.ToLocal({L.x, L.y}));
        }
      }
    }
    if (wm.heard()) ++out->heard_used;
    if (e.scored()) {
      Score(*out, wm, ActivityOf(per.fallen, per.motion_busy), e.true_ball(), e.true_pose(), e.in_view(), index == 0,
            per.time_s, est);
      ++out->cycles;
    }
    if (o.keep_log) LogRow(log, index, per, e.true_ball(), e.true_pose(), wm, e.in_view());
  }
  out->goal = e.end() == env::SoccerEnd::kGoal;
  out->sim_seconds = static_cast<double>(e.truth().cycle) * game.setup().sim.timing.cycle_s;
  out->kicks = e.truth().kicks;
  out->falls = e.truth().falls;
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

env::SoccerSetup MakeSoccerSetup(const Config& c) {
  return {c.sim, c.skill, c.track, MakeWorldModelConfig(c), c.soccer, c.standing};
}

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

void ScoreCycle(RunOutcome& out, std::optional<Activity> activity, const Pose2& self, const std::vector<Vec2>& est_m,
                Vec2 ball, const Pose2& truth_pose, bool in_view) {
  if (out.errors.size() != est_m.size()) out.errors.assign(est_m.size(), {});
  const Frame2 self_frame(self), truth_frame(truth_pose);
  for (std::size_t k = 0; k < est_m.size(); ++k) ScoreEstimate(out.errors[k], self_frame, est_m[k], ball, truth_frame, in_view);
  const double ex = std::abs(self.p.x - truth_pose.p.x), ey = std::abs(self.p.y - truth_pose.p.y);
  out.self_loc_abs_x += ex;
  out.self_loc_abs_y += ey;
  if (!activity) return;
  ActivitySums& a = out.by_activity[static_cast<int>(*activity)];
  if (a.errors.size() != est_m.size()) a.errors.assign(est_m.size(), {});
  for (std::size_t k = 0; k < est_m.size(); ++k) ScoreEstimate(a.errors[k], self_frame, est_m[k], ball, truth_frame, in_view);
  ++a.cycles;
  a.self_abs_x += ex;
  a.self_abs_y += ey;
  a.self_abs_theta += std::abs(NormalizeAngle(self.theta - truth_pose.theta));
}

Activity ActivityOf(bool fallen, bool motion_busy) {
  return fallen ? Activity::kLying : (motion_busy ? Activity::kSkill : Activity::kWalking);
}

const char* ActivityName(Activity a) {
  switch (a) {
    case Activity::kWalking: return "walking";
    case Activity::kSkill: return "skill";
    case Activity::kLying: return "lying";
  }
  return "?";
}

void ActivitySums::Add(const ActivitySums& o) {
  cycles += o.cycles;
  self_abs_x += o.self_abs_x;
  self_abs_y += o.self_abs_y;
  self_abs_theta += o.self_abs_theta;
  if (errors.size() < o.errors.size()) errors.resize(o.errors.size());
  for (std::size_t k = 0; k < o.errors.size(); ++k) errors[k].Add(o.errors[k]);
}

void LandmarkErrorSums::Add(Vec2 z, Vec2 truth) {
  const double d = Norm(truth);
  if (!(d > 0)) return;
  int b = 0;
  while (b < kBins - 1 && d > kBinEdgesM[b]) ++b;
  const Vec2 u = truth * (1.0 / d), e = z - truth;
  const double along = e.x * u.x + e.y * u.y, across = u.x * e.y - u.y * e.x;  // across: > 0 to the left
  ++n[b];
  abs_range[b] += std::abs(along);
  abs_cross[b] += std::abs(across);
  range[b] += along;
  cross[b] += across;
}

void LandmarkErrorSums::Add(const LandmarkErrorSums& o) {
  for (int b = 0; b < kBins; ++b) {
    n[b] += o.n[b];
    abs_range[b] += o.abs_range[b];
    abs_cross[b] += o.abs_cross[b];
    range[b] += o.range[b];
    cross[b] += o.cross[b];
  }
}

TrackerSummary SummarizeErrors(const std::string& name, const ErrorSums& e) {
  TrackerSummary s;
  s.name = name;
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
  return s;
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
      "seen,meas_x,meas_y,heard,heard_x,heard_y,heard_vx,heard_vy,heard_age_s,frame,in_view,fallen,busy";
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
    long long resets = 0, jumps = 0, rejected = 0;
    for (auto r = first; r != last; ++r) {
      e.Add(r->errors[k]);
      if (k < static_cast<int>(r->resets.size())) {
        resets += r->resets[k];
        jumps += r->jumps[k];
        rejected += r->rejected[k];
      }
    }
    TrackerSummary s = SummarizeErrors(trackers[k], e);
    s.divergence_resets = resets;
    s.jump_resets = jumps;
    s.rejected = rejected;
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
  auto scenario = env::ParseSoccerScenario(o.scenario);
  if (!scenario.ok()) return scenario.status();
  TrackResult res;
  res.options = o;
  res.trackers = track::TrackerNames();
  KA_RETURN_IF_ERROR(c.Validate());
  // one game per root seed (it checks the control tracker)
  const env::SoccerSetup setup = MakeSoccerSetup(c);
  std::vector<env::SoccerGame> games;
  for (int sd = 0; sd < o.seeds; ++sd) {
    auto g = env::SoccerGame::Create(setup, *scenario, o.seed + static_cast<std::uint64_t>(sd), o.control_tracker);
    if (!g.ok()) return g.status();
    games.push_back(std::move(g).value());
  }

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
              [&](int i) { status[i] = RunOne(games[i / o.runs], o, i, &res.runs[i], recording[i]); });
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
