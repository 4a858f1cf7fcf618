// `track --replay`: the trackers run offline on a `--log` file. The inputs
// are exactly those the live trackers got (odometry, the torso-frame
// measurement, the heard ball), so the errors come out the same.
#include <cmath>
#include <map>
#include <sstream>

#include "agent/world_model.h"
#include "core/io.h"
#include "core/params.h"
#include "exp/track_experiment.h"
#include "track/comm_fallback.h"
#include "track/factory.h"

namespace ka::exp {

namespace {

std::vector<std::string_view> SplitCsv(std::string_view line) { return SplitFields(line, ','); }
}  // namespace

Result<TrackResult> ReplayTrackLog(const Config& c, const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.empty()) return Status::Error(name + ": empty log");
  // the header's names are copied: `line` is reused for the rows
  std::vector<std::string> header;
  for (std::string_view h : SplitCsv(line)) header.emplace_back(h);
  std::map<std::string, int, std::less<>> col;
  for (int i = 0; i < static_cast<int>(header.size()); ++i) col[header[i]] = i;
  static const char* kNeed[] = {"run",    "cycle",  "time_s", "ball_x", "ball_y",     "agent_x",     "agent_y",
                                "agent_theta", "self_x", "self_y", "self_theta", "odo_dx", "odo_dy", "odo_dtheta",
                                "seen",   "meas_x", "meas_y", "heard",  "heard_x", "heard_y", "heard_vx",
                                "heard_vy", "heard_age_s", "in_view"};
  for (const char* k : kNeed)
    if (!col.count(k)) return Status::Error(name + ": not a track log (no column '" + std::string(k) + "')");
  // what the body did (logs since 0.6.3): the errors are then split by it, as in the live run
  const bool has_activity = col.count("fallen") > 0 && col.count("busy") > 0;
  std::vector<Vec2> est;

  TrackResult res;
  res.trackers = track::TrackerNames();
  res.replayed_from = name;
  const int nt = static_cast<int>(res.trackers.size());
  auto made = track::MakeTrackers(res.trackers, c.track);
  if (!made.ok()) return made.status();
  std::vector<std::unique_ptr<track::BallTracker>> trackers = std::move(made).value();
  const double dt = c.sim.timing.cycle_s;
  int current_run = -1;
  bool scoring = false;
  long long row_no = 1;
  RunOutcome* out = nullptr;
  std::vector<double> v(header.size());
  std::vector<bool> empty(header.size());
  while (std::getline(in, line)) {
    ++row_no;
    if (line.empty()) continue;
    const auto f = SplitCsv(line);
    if (f.size() != header.size())
      return Status::Error(name + ": row " + std::to_string(row_no) + " has " + std::to_string(f.size()) +
                           " fields, the header " + std::to_string(header.size()));
    for (std::size_t i = 0; i < f.size(); ++i) {
      empty[i] = f[i].empty();
      if (!empty[i] && !ParseDouble(f[i], &v[i]))
        return Status::Error(name + ": row " + std::to_string(row_no) + ", column " + header[i] +
                             ": '" + std::string(f[i]) + "' is not a number");
    }
    auto get = [&](const char* k) { return v[col.find(k)->second]; };
    auto has = [&](const char* k) { return !empty[col.find(k)->second]; };
    for (const char* k : {"run", "cycle", "time_s", "ball_x", "ball_y", "agent_x", "agent_y", "agent_theta", "self_x",
                          "self_y", "self_theta", "odo_dx", "odo_dy", "odo_dtheta", "seen", "heard", "in_view"})
      if (!has(k)) return Status::Error(name + ": row " + std::to_string(row_no) + ": column " + k + " is empty");
    const int run = static_cast<int>(get("run"));
    if (run != current_run) {
      // a new run: fresh trackers
      if (run < current_run) return Status::Error(name + ": row " + std::to_string(row_no) + ": runs out of order");
      current_run = run;
      res.runs.emplace_back();
      out = &res.runs.back();
      out->errors.assign(static_cast<std::size_t>(nt), {});
      out->series.est_x.assign(static_cast<std::size_t>(nt), {});
      out->series.est_y.assign(static_cast<std::size_t>(nt), {});
      for (auto& t : trackers) t->Reset();
      scoring = false;
    }
    // the same calls, in the same order, as the live world model
    const sim::Odometry odo{get("odo_dx"), get("odo_dy"), get("odo_dtheta")};
    const track::Motion motion{odo.dx_m, odo.dy_m, odo.dtheta_rad};
    for (auto& t : trackers) t->Predict(motion, dt);
    const Pose2 self{{get("self_x"), get("self_y")}, get("self_theta")};
    bool measured = false;
    if (get("seen") != 0) {
      if (!has("meas_x") || !has("meas_y"))
        return Status::Error(name + ": row " + std::to_string(row_no) + ": seen but no measurement");
      const auto z = agent::MakeBallMeasurement({get("meas_x"), get("meas_y")}, odo, c.perception, dt,
                                                has_activity && has("fallen") && get("fallen") != 0);
      for (auto& t : trackers) t->Update(z);
      measured = true;
    } else if (get("heard") != 0) {
      if (!has("heard_x") || !has("heard_y") || !has("heard_vx") || !has("heard_vy") || !has("heard_age_s"))
        return Status::Error(name + ": row " + std::to_string(row_no) + ": heard but no ball");
      track::CommBall b;
      b.valid = true;
      b.pos_m = {get("heard_x"), get("heard_y")};
      b.vel_mps = {get("heard_vx"), get("heard_vy")};
      const auto z = track::HeardToMeasurement(b, get("heard_age_s"), self, c.sim.ball.rolling_decay_per_s,
                                               c.track.comm.heard_sigma_m);
      for (auto& t : trackers) t->Update(z);
      measured = true;
    }
    if (measured) scoring = true;
    if (!scoring) continue;
    // score exactly as the live run does
    const Vec2 truth{get("ball_x"), get("ball_y")};
    const Pose2 truth_pose{{get("agent_x"), get("agent_y")}, get("agent_theta")};
    const bool in_view = get("in_view") != 0;
    est.clear();
    for (int k = 0; k < nt; ++k) {
      const auto e = trackers[k]->Estimate();
      est.push_back(e.valid ? e.pos_m : Vec2{});
    }
    std::optional<Activity> activity;
    if (has_activity) {
      if (!has("fallen") || !has("busy")) return Status::Error(name + ": row " + std::to_string(row_no) + ": column fallen or busy is empty");
      activity = ActivityOf(get("fallen") != 0, get("busy") != 0);
    }
    ScoreCycle(*out, activity, self, est, truth, truth_pose, in_view);
    ++out->cycles;
    out->sim_seconds = get("time_s") + dt;
  }
  if (res.runs.empty()) return Status::Error(name + ": log has no rows");
  Summarize(res);
  return res;
}

}  // namespace ka::exp
