#include "exp/monitor_recording.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/gzip.h"
#include "core/version.h"
#include "env/keepaway_env.h"
#include "simspark/effectors.h"

namespace ka::exp {

namespace {
constexpr int kCyclesPerFrame = 2;          // the monitor step, 0.04 s (rcssserver3d, RoboViz)
std::string Fixed4(double v) { return simspark::FormatNumber(v, 4); }
}  // namespace

EpisodeRecording::EpisodeRecording(const Config& c, std::string label)
    : label_(std::move(label)), torso_height_m_(c.sim.camera.torso_height_m), cycle_s_(c.sim.timing.cycle_s) {}

void EpisodeRecording::Decision(int robot, int action) {
  if (robot < 0) return;
  if (static_cast<std::size_t>(robot) >= pending_decision_.size()) pending_decision_.resize(static_cast<std::size_t>(robot) + 1);
  pending_decision_[static_cast<std::size_t>(robot)] = action == 0 ? "hold" : "pass" + std::to_string(action);
}

void EpisodeRecording::Cycle(const sim::WorldTruth& truth, std::span<const RecordedAgent> agents) {
  if (truth.cycle % kCyclesPerFrame != 0) return;
  // the true scene
  simspark::MonitorFrame f;
  f.time_s = truth.time_s;
  f.ball_m = truth.ball.pos;
  std::vector<Belief> beliefs;
  pending_decision_.resize(truth.robots.size());
  for (std::size_t i = 0; i < truth.robots.size(); ++i) {
    const sim::RobotTruth& r = truth.robots[i];
    simspark::MonitorRobotState m;
    m.side = r.team == sim::Team::kLeft ? simspark::Side::kLeft : simspark::Side::kRight;
    m.unum = r.unum;
    m.pose = r.state.pose;
    m.torso_height_m = torso_height_m_;
    m.torso = r.state.sway;
    m.neck_yaw_rad = r.state.neck_yaw;
    m.neck_pitch_rad = r.state.neck_pitch;
    m.lying = r.state.fallen_timer >= 0;
    f.robots.push_back(m);
    // what the agent believes
    Belief b;
    b.cone_yaw = NormalizeAngle(r.state.pose.theta + r.state.sway.yaw_rad + r.state.neck_yaw);
    b.decision = std::move(pending_decision_[i]);
    pending_decision_[i].clear();
    if (i < agents.size() && agents[i].wm) {
      const agent::WorldModel& wm = *agents[i].wm;
      b.self = wm.self();
      b.seen = wm.time_since_ball_seen() < env::kBallUnseenS;
      b.role = agents[i].role;
      b.target = agents[i].target;
      for (int k = 0; k < wm.num_trackers(); ++k) {
        std::optional<Vec2> e;
        if (wm.tracker(k).Estimate().valid) e = wm.ball_global(k);
        b.estimates.emplace_back(std::string(wm.tracker(k).name()), e);
      }
      b.control = std::string(wm.tracker(wm.control_index()).name());
    }
    beliefs.push_back(std::move(b));
  }
  frames_.push_back(std::move(f));
  beliefs_.push_back(std::move(beliefs));
}

// Formats the episodes' frames and beliefs (a friend of EpisodeRecording).
struct RecordingWriter {
  static Status Write(const std::string& log_path, const Config& c, const std::vector<EpisodeRecording>& eps,
                      bool keepaway) {
    if (eps.empty()) return Status::Error("--monitor-log: no episode was selected for the log");
    simspark::MonitorLogParams mp;
    mp.field_length_m = c.sim.field.length_m;
    mp.field_width_m = c.sim.field.width_m;
    mp.goal_width_m = c.sim.field.goal_width_m;
    mp.goal_height_m = c.sim.field.goal_height_m;
    mp.ball_radius_m = c.sim.ball.radius_m;
    mp.team_left = keepaway ? "Keepers" : "KeepAway3D";
    mp.team_right = keepaway ? "Takers" : "Opponents";
    simspark::MonitorLogWriter writer(mp);

    // the trackers of every agent, in order of appearance: the beliefs' columns
    std::vector<std::string> trackers;
    for (const EpisodeRecording& e : eps)
      for (const auto& frame : e.beliefs_)
        for (const auto& b : frame)
          for (const auto& [name, est] : b.estimates)
            if (std::find(trackers.begin(), trackers.end(), name) == trackers.end()) trackers.push_back(name);

    std::string log, rows, episodes;
    double offset = 0;  // the log's clock runs on from one episode to the next
    const double step = kCyclesPerFrame * eps.front().cycle_s_;
    for (const EpisodeRecording& ep : eps) {
      const EpisodeRecording* e = &ep;
      if (e->frames_.empty()) continue;
      offset -= e->frames_.front().time_s;
      episodes += "# episode " + Fixed4(e->frames_.front().time_s + offset) + " " + e->label_ + "\n";
      writer.Restart();
      for (std::size_t fi = 0; fi < e->frames_.size(); ++fi) {
        simspark::MonitorFrame f = e->frames_[fi];
        f.time_s += offset;
        log += writer.Message(f);
        log += '\n';
        const std::string t = Fixed4(f.time_s);
        for (std::size_t i = 0; i < f.robots.size(); ++i) {
          const auto& b = e->beliefs_[fi][i];
          rows += t + (f.robots[i].side == simspark::Side::kLeft ? ",L," : ",R,") + std::to_string(f.robots[i].unum);
          rows += "," + Fixed4(b.self.p.x) + "," + Fixed4(b.self.p.y) + "," + Fixed4(b.self.theta) + "," + Fixed4(b.cone_yaw);
          rows += std::string(b.seen ? ",1," : ",0,") + b.role + "," + (b.target >= 0 ? std::to_string(b.target) : "");
          rows += "," + b.decision + "," + b.control;
          for (const auto& name : trackers) {
            std::optional<Vec2> est;
            for (const auto& [n, v] : b.estimates)
              if (n == name) est = v;
            rows += est ? "," + Fixed4(est->x) + "," + Fixed4(est->y) : std::string(",,");
          }
          rows += '\n';
        }
      }
      offset = e->frames_.back().time_s + offset + step;
    }
    // the beliefs: a header naming the log, the episodes, then one row per agent and frame
    std::string beliefs = "# keepaway3d beliefs 1\n# log " + simspark::MonitorLogDigest(log) + "\n";
    beliefs += "# written by keepaway3d " + std::string(kVersion) + "\n";
    beliefs += "# cone_half_angle_rad " + Fixed4(c.sim.vision.cone_horizontal_deg * kDegToRad / 2) + "\n";
    if (keepaway) {
      const double hx = c.keepaway.region_length_m / 2, hy = c.keepaway.region_width_m / 2;
      beliefs += "# region " + Fixed4(-hx) + " " + Fixed4(-hy) + " " + Fixed4(hx) + " " + Fixed4(hy) + "\n";
    }
    beliefs += episodes;
    beliefs += "time_s,team,unum,self_x,self_y,self_theta,cone_yaw,seen,role,target,decision,control";
    for (const auto& t : trackers) beliefs += ",est_" + t + "_x,est_" + t + "_y";
    beliefs += "\n" + rows;
    KA_RETURN_IF_ERROR(WriteFileAtomicMaybeGzip(log_path, log));
    return WriteFileAtomicMaybeGzip(simspark::BeliefsPath(log_path), beliefs);
  }
};

Status WriteMonitorRecordings(const std::string& log_path, const Config& c,
                              const std::vector<EpisodeRecording>& episodes, bool keepaway_region) {
  return RecordingWriter::Write(log_path, c, episodes, keepaway_region);
}

Result<std::vector<int>> ParseEpisodeSelection(const std::string& text) {
  std::vector<int> out;
  const auto bad = [&] {
    return Status::Error("bad episode selection '" + text + "' (indices and ranges from 0, e.g. 0,3,5-7)");
  };
  const auto number = [](std::string_view s, int* v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), *v);
    return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && *v >= 0;
  };
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view item(text.data() + start, comma - start);
    const std::size_t dash = item.find('-');
    int a = 0, b = 0;
    if (dash == std::string_view::npos) {
      if (!number(item, &a)) return bad();
      b = a;
    } else if (!number(item.substr(0, dash), &a) || !number(item.substr(dash + 1), &b) || b < a || b - a > 1000000) {
      return bad();
    }
    for (int i = a; i <= b; ++i) out.push_back(i);
    start = comma + 1;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace ka::exp
