#include "exp/simspark_session.h"

#include <algorithm>
#include <cmath>

#include "agent/world_model.h"
#include "simspark/effectors.h"
#include "track/factory.h"

namespace ka::exp {

namespace {
constexpr double kCycleS = 0.02;          // s, SimSpark's cycle (simspark-facts.md §2.1)
constexpr double kFramePeriodS = 0.06;    // s, vision every 3 cycles (simspark-measured.md)
constexpr double kNeckYawLimit = 119.0 * kDegToRad;   // just inside the joint's +-120 deg (simspark-facts.md §5)
constexpr double kNeckPitchLimit = 44.0 * kDegToRad;  // just inside +-45 deg
}  // namespace

Status HeadControlParams::Validate() const {
  if (!(yaw_gain_per_s > 0 && pitch_gain_per_s >= 0)) return Status::Error("head gains must be positive");
  if (!(max_speed_rps > 0 && max_speed_rps <= simspark::kJointMaxSpeedRps))
    return Status::Error("head.max_speed_rps must be in (0, 6.1395]");
  if (!(lost_after_s > 0)) return Status::Error("head.lost_after_s must be positive");
  if (!(sweep_yaw_deg > 0 && sweep_yaw_deg <= 120)) return Status::Error("head.sweep_yaw_deg must be in (0, 120]");
  if (!(sweep_speed_rps > 0 && sweep_speed_rps <= simspark::kJointMaxSpeedRps))
    return Status::Error("head.sweep_speed_rps must be in (0, 6.1395]");
  if (std::abs(sweep_pitch_deg) > 45 || std::abs(target_vertical_deg) > 60)
    return Status::Error("head pitch targets outside the joint range or the view cone");
  return Status::Ok();
}

void Describe(HeadControlParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "head");
  r.Add("yaw_gain_per_s", &p.yaw_gain_per_s, "1/s", "neck yaw speed per radian of error", "ours", {1e-3, 50});
  r.Add("pitch_gain_per_s", &p.pitch_gain_per_s, "1/s", "neck pitch speed per radian of error", "ours", {0, 50});
  r.Add("max_speed_rps", &p.max_speed_rps, "rad/s", "commanded neck speed limit", "ours; server clamp 6.1395 (simspark-facts.md 5)", {1e-3, 6.1395});
  r.Add("target_vertical_deg", &p.target_vertical_deg, "deg", "vertical image angle the ball is held at", "ours", {-60, 60});
  r.Add("lost_after_s", &p.lost_after_s, "s", "ball unseen this long starts the search sweep", "ours", {0.02, 60});
  r.Add("sweep_yaw_deg", &p.sweep_yaw_deg, "deg", "search sweep amplitude", "ours; joint range 120 (simspark-facts.md 5)", {1, 120});
  r.Add("sweep_speed_rps", &p.sweep_speed_rps, "rad/s", "search sweep speed", "ours", {1e-3, 6.1395});
  r.Add("sweep_pitch_deg", &p.sweep_pitch_deg, "deg", "neck pitch while searching", "ours", {-45, 45});
}

Result<std::unique_ptr<SimsparkAgent>> SimsparkAgent::Make(const Config& config) {
  KA_RETURN_IF_ERROR(config.simspark.Validate());
  KA_RETURN_IF_ERROR(config.head.Validate());
  std::unique_ptr<SimsparkAgent> a(new SimsparkAgent());
  a->config_ = config;
  a->names_ = track::TrackerNames();
  for (const std::string& n : a->names_) {
    auto t = track::MakeTracker(n, config.track);
    if (!t.ok()) return t.status();
    a->trackers_.push_back(std::move(t).value());
  }
  return a;
}

Status SimsparkAgent::OnMessage(std::string_view message) {
  ++counts_.messages;
  // decode into a scratch message first: a bad one changes nothing
  const Status s = simspark::DecodeAgentMessage(message, &doc_, &scratch_);
  if (!s.ok()) {
    ++counts_.parse_errors;
    return s;
  }
  std::swap(scratch_, msg_);
  const double now = msg_.now_s.value_or(last_now_.value_or(0) + kCycleS);

  // counts and identity
  counts_.see_messages += msg_.has_see ? 1 : 0;
  counts_.ball_percepts += msg_.see.ball ? 1 : 0;
  counts_.hear_messages += msg_.num_hear;
  counts_.unknown_predicates += msg_.unknown_predicates;
  counts_.bad_see_objects += msg_.see.bad_objects;
  if (msg_.game_state && msg_.game_state->unum) {
    unum_ = *msg_.game_state->unum;
    side_ = msg_.game_state->side;
  }
  if (msg_.see.ball) {
    const auto& r = msg_.see.ball_raw;
    ball_rows_.push_back({msg_.now_s ? std::string(msg_.now_raw) : simspark::FormatNumber(now, 6), std::string(r[0]), std::string(r[1]), std::string(r[2])});
  }

  // percepts; the trackers move with zero odometry (a standing robot)
  const bool was_fallen = percepts_.fallen;
  simspark::ToPercepts(msg_, team_, config_.simspark, &percepts_);
  if (percepts_.fallen) {
    ++counts_.fallen_cycles;
    if (!was_fallen) ++counts_.falls;
  }
  double dt = last_now_ ? now - *last_now_ : kCycleS;
  if (!(dt > 0 && dt <= 1.0)) dt = kCycleS;
  last_now_ = now;
  for (auto& t : trackers_) t->Predict(track::Motion{}, dt);

  // in view: the latest camera frame, at most one frame period old, saw the ball
  if (percepts_.has_vision) {
    last_frame_s_ = now;
    in_view_ = percepts_.vision.ball.has_value();
  } else if (now - last_frame_s_ > kFramePeriodS + 1e-6) {
    in_view_ = false;
  }

  // a ball percept: into the torso frame, then to every tracker
  CycleRecord rec;
  rec.now_s = now;
  rec.game_time_s = msg_.game_state ? msg_.game_state->game_time_s : 0;
  if (percepts_.has_vision && percepts_.vision.ball) {
    const sim::Polar& b = *percepts_.vision.ball;
    const Vec3 p =
        simspark::HeadPolarToTorso(b, percepts_.neck_yaw_rad, percepts_.neck_pitch_rad, percepts_.torso, config_.sim.camera);
    const track::BallMeasurement z = agent::MakeBallMeasurement(XY(p), sim::Odometry{}, config_.perception, dt);
    for (auto& t : trackers_) t->Update(z);
    rec.seen = true;
    rec.meas_m = z.pos_m;
    scoring_ = true;
    last_seen_s_ = now;
    seen_yaw_rad_ = percepts_.neck_yaw_rad + b.horizontal_rad;
    seen_pitch_rad_ = percepts_.neck_pitch_rad + b.vertical_rad - config_.head.target_vertical_deg * kDegToRad;
  }
  rec.in_view = in_view_;
  rec.scoring = scoring_;
  rec.est_m.reserve(trackers_.size());
  for (const auto& t : trackers_) {
    const track::BallEstimate e = t->Estimate();
    rec.est_m.push_back(e.valid ? e.pos_m : Vec2{});
  }
  cycles_.push_back(std::move(rec));
  return Status::Ok();
}

std::string SimsparkAgent::Reply(bool sync) const {
  const double yaw = percepts_.neck_yaw_rad, pitch = percepts_.neck_pitch_rad;
  const double now = last_now_.value_or(0);
  auto clamp = [](double v, double lim) { return std::clamp(v, -lim, lim); };
  sim::Command c;
  if (now - last_seen_s_ <= config_.head.lost_after_s) {
    // follow the ball's direction at the last sighting
    const double yaw_target = clamp(NormalizeAngle(seen_yaw_rad_), kNeckYawLimit);
    const double pitch_target = clamp(seen_pitch_rad_, kNeckPitchLimit);
    c.neck_yaw_speed_rps = clamp(config_.head.yaw_gain_per_s * (yaw_target - yaw), config_.head.max_speed_rps);
    c.neck_pitch_speed_rps = clamp(config_.head.pitch_gain_per_s * (pitch_target - pitch), config_.head.max_speed_rps);
  } else {
    // search: a triangle sweep of the yaw, the direction set by the time
    // lost so that it needs no state; pitch held looking down
    const double amp = config_.head.sweep_yaw_deg * kDegToRad;
    const double period = 4.0 * amp / config_.head.sweep_speed_rps;
    const double phase = std::fmod(std::max(0.0, now - last_seen_s_ - config_.head.lost_after_s), period) / period;
    const double target = phase < 0.25 ? 4 * phase * amp : phase < 0.75 ? (2 - 4 * phase) * amp : (4 * phase - 4) * amp;
    c.neck_yaw_speed_rps = clamp(config_.head.yaw_gain_per_s * (target - yaw), std::max(config_.head.sweep_speed_rps * 1.5, 0.1));
    c.neck_pitch_speed_rps =
        clamp(config_.head.pitch_gain_per_s * (config_.head.sweep_pitch_deg * kDegToRad - pitch), config_.head.max_speed_rps);
  }
  auto msg = simspark::EncodeCommand(c, sync);
  return msg.ok() ? *msg : (sync ? simspark::SyncMessage() : std::string());
}

std::vector<long long> SimsparkAgent::divergence_resets() const {
  std::vector<long long> v;
  for (const auto& t : trackers_) v.push_back(t->stats().divergence_resets);
  return v;
}
std::vector<long long> SimsparkAgent::jump_resets() const {
  std::vector<long long> v;
  for (const auto& t : trackers_) v.push_back(t->stats().jump_resets);
  return v;
}
std::vector<long long> SimsparkAgent::rejected() const {
  std::vector<long long> v;
  for (const auto& t : trackers_) v.push_back(t->stats().rejected);
  return v;
}

void TruthTimeline::Add(const simspark::MonitorScene& scene, std::vector<simspark::RobotTruth> robots) {
  const double t = scene.time_s();
  const auto ball = scene.Ball();
  if (!(t > 0) || !ball) return;
  Sample s{t, *ball, std::move(robots)};
  if (!samples_.empty()) {
    const double last = samples_.back().time_s;
    if (std::abs(t - last) < 1e-6) {
      samples_.back() = std::move(s);
      return;
    }
    if (t < last) return;  // the clock went back (a new half): keep the first stretch
  }
  samples_.push_back(std::move(s));
}

std::optional<Vec3> TruthTimeline::BallAt(double t, double max_gap_s) const {
  if (samples_.empty()) return std::nullopt;
  // the first sample at or after t
  const auto it = std::lower_bound(samples_.begin(), samples_.end(), t,
                                   [](const Sample& s, double v) { return s.time_s < v; });
  if (it != samples_.end() && std::abs(it->time_s - t) < 1e-6) return it->ball;
  if (it == samples_.begin() || it == samples_.end()) {
    if (it == samples_.end() && std::abs(samples_.back().time_s - t) < 1e-6) return samples_.back().ball;
    return std::nullopt;
  }
  const Sample& a = *(it - 1);
  const Sample& b = *it;
  if (b.time_s - a.time_s > max_gap_s) return std::nullopt;
  const double w = (t - a.time_s) / (b.time_s - a.time_s);
  return a.ball + (b.ball - a.ball) * w;
}

std::optional<Pose2> TruthTimeline::RobotAt(simspark::Side side, int unum, double t, double max_gap_s) const {
  if (samples_.empty()) return std::nullopt;
  const auto it = std::lower_bound(samples_.begin(), samples_.end(), t,
                                   [](const Sample& s, double v) { return s.time_s < v; });
  // the nearest of the two neighbours
  const Sample* best = nullptr;
  if (it != samples_.end()) best = &*it;
  if (it != samples_.begin() && (best == nullptr || t - (it - 1)->time_s < best->time_s - t)) best = &*(it - 1);
  if (best == nullptr || std::abs(best->time_s - t) > max_gap_s) return std::nullopt;
  for (const auto& r : best->robots)
    if (r.side == side && r.unum == unum) return r.pose;
  return std::nullopt;
}

bool InPlacementWindow(const std::vector<double>& placements, double window_s, double t) {
  if (!(window_s > 0) || placements.empty()) return false;
  // the last placement at or before t
  const auto it = std::upper_bound(placements.begin(), placements.end(), t);
  return it != placements.begin() && t < *(it - 1) + window_s;
}

BallSearchStats SearchStats(const SimsparkAgent& agent, const TruthTimeline& truth, const std::vector<double>& placements_s) {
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
    std::sort(times.begin(), times.end());
    st.median_s = times[times.size() / 2];
    st.max_s = times.back();
  }
  return st;
}

RunOutcome Evaluate(const SimsparkAgent& agent, const TruthTimeline& truth, const EvaluationOptions& opt) {
  RunOutcome out;
  const std::size_t nt = agent.tracker_names().size();
  out.errors.assign(nt, {});
  out.series.est_x.assign(nt, {});
  out.series.est_y.assign(nt, {});
  const auto& cycles = agent.cycles();
  if (!cycles.empty()) out.sim_seconds = cycles.back().now_s - cycles.front().now_s + kCycleS;
  for (const CycleRecord& c : cycles) {
    // only cycles with a running game clock can be placed on the monitor's time line
    if (!c.scoring || !(c.game_time_s > 0)) continue;
    if (InPlacementWindow(opt.placements_s, opt.exclude_after_placement_s, c.game_time_s)) continue;
    const double t = c.game_time_s + opt.truth_time_offset_s;
    const auto ball = truth.BallAt(t);
    const auto pose = truth.RobotAt(agent.side(), agent.unum(), t);
    if (!ball || !pose) continue;
    ++out.cycles;
    const Vec2 b = XY(*ball);
    for (std::size_t k = 0; k < nt; ++k) ScoreEstimate(out.errors[k], *pose, c.est_m[k], b, *pose, c.in_view);
    if (opt.keep_series) {
      out.series.t.push_back(c.game_time_s);
      out.series.true_x.push_back(b.x);
      out.series.true_y.push_back(b.y);
      for (std::size_t k = 0; k < nt; ++k) {
        const Vec2 g = ToGlobal(*pose, c.est_m[k]);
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
