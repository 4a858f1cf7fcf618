#include "viewer/replay.h"

#include <charconv>
#include <cmath>
#include <map>

#include "core/io.h"
#include "simspark/monitor.h"
#include "simspark/monitor_log.h"
#include "simspark/sexp.h"

namespace ka::viewer {

namespace {

constexpr double kLyingTorsoZ = 0.2;  // m, a torso centre lower than this is a robot on the ground, ours
constexpr double kLyingUpZ = 0.5;     // the torso's up axis this far from vertical (60 deg) is a robot on the ground, ours

// The field's size from a full frame's predicates.
void ReadFieldPredicates(std::string_view message, Replay* r) {
  simspark::SexpDoc doc;
  if (!doc.Parse(message).ok()) return;
  for (simspark::SexpView e = doc.root().first(); e.valid(); e = e.next()) {
    double v = 0;
    if (!e.is_list() || !simspark::AtomToDouble(e.at(1).atom(), &v)) continue;
    if (e.head() == "FieldLength") r->field_length_m = v;
    if (e.head() == "FieldWidth") r->field_width_m = v;
    if (e.head() == "GoalWidth") r->goal_width_m = v;
  }
}

}  // namespace

Result<Replay> DecodeMonitorLog(std::string_view text) {
  Replay r;
  r.digest = simspark::MonitorLogDigest(text);
  simspark::MonitorScene scene;
  const std::vector<std::string_view> lines = SplitFields(text, '\n');
  int n = 0;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const std::string_view line = lines[li];
    if (line.empty()) continue;
    const Status s = scene.Apply(line);
    const bool first = n == 0;
    if (first && (!s.ok() || scene.full_frames() != 1))
      return Status::Error("not a monitor log: its first message is not a full frame (header)(RSG 0 1)(scene)");
    if (!s.ok()) {
      const bool cut = li + 1 == lines.size() && text.back() != '\n';
      return Status::Error(std::string(cut ? "truncated monitor log" : "malformed monitor log") + ": line " +
                           std::to_string(li + 1) + ": " + s.message());
    }
    if (line.find("(RSG 0 1)") != std::string_view::npos) ReadFieldPredicates(line, &r);
    // the frame: time, ball, every robot
    r.time_s.push_back(scene.time_s());
    r.ball_m.push_back(scene.Ball().value_or(Vec3{0, 0, -1}));
    for (RobotTrack& t : r.robots) t.frames.emplace_back();
    for (const simspark::RobotTruth& rt : scene.Robots()) {
      RobotTrack* track = nullptr;
      for (RobotTrack& t : r.robots)
        if (t.side == rt.side && t.unum == rt.unum) track = &t;
      if (!track) {
        r.robots.push_back({rt.side, rt.unum, std::vector<RobotFrame>(static_cast<std::size_t>(n + 1))});
        track = &r.robots.back();
      }
      RobotFrame& f = track->frames.back();
      f.present = true;
      f.x = rt.torso_m.x;
      f.y = rt.torso_m.y;
      f.theta = rt.pose.theta;
      f.lying = rt.torso_m.z < kLyingTorsoZ || rt.up.z < kLyingUpZ;
      const bool head_level = rt.has_head && std::hypot(rt.head_forward.x, rt.head_forward.y) > 0.1;
      f.head_yaw = head_level ? std::atan2(rt.head_forward.y, rt.head_forward.x) : f.theta;
    }
    ++n;
  }
  if (n == 0) return Status::Error("not a monitor log: it is empty");
  r.team_left = scene.team_left();
  r.team_right = scene.team_right();
  return r;
}

namespace {

bool Number(std::string_view s, double* v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(*v);
}

}  // namespace

Result<Beliefs> ReadBeliefs(std::string_view text, const Replay& replay) {
  Beliefs b;
  const std::vector<std::string_view> lines = SplitFields(text, '\n');
  if (lines.empty() || lines[0] != "# keepaway3d beliefs 1") return Status::Error("not a keepaway3d beliefs file");
  const auto bad = [](std::size_t line, const std::string& what) {
    return Status::Error("beliefs file, line " + std::to_string(line + 1) + ": " + what);
  };
  // the header: the log it belongs to, the cone, the region, the episodes
  std::size_t li = 1;
  bool digest_seen = false;
  for (; li < lines.size() && !lines[li].empty() && lines[li][0] == '#'; ++li) {
    const std::string_view l = lines[li];
    if (l.rfind("# log ", 0) == 0) {
      digest_seen = true;
      if (l.substr(6) != replay.digest)
        return Status::Error("the beliefs file belongs to another monitor log (its log " + std::string(l.substr(6)) +
                             ", this log " + replay.digest + ")");
    } else if (l.rfind("# cone_half_angle_rad ", 0) == 0) {
      if (!Number(l.substr(22), &b.cone_half_angle_rad)) return bad(li, "bad cone angle");
    } else if (l.rfind("# region ", 0) == 0) {
      std::array<double, 4> reg{};
      std::string_view rest = l.substr(9);
      for (double& v : reg) {
        const std::size_t sp = rest.find(' ');
        if (!Number(rest.substr(0, sp), &v)) return bad(li, "bad region");
        rest = sp == std::string_view::npos ? std::string_view() : rest.substr(sp + 1);
      }
      b.region = reg;
    } else if (l.rfind("# episode ", 0) == 0) {
      const std::string_view rest = l.substr(10);
      double t = 0;
      if (!Number(rest.substr(0, rest.find(' ')), &t)) return bad(li, "bad episode start");
      b.episodes.emplace_back(t, std::string(rest.substr(rest.find(' ') + 1)));
    }
  }
  if (!digest_seen) return bad(li, "no '# log' line naming its monitor log");
  if (li >= lines.size()) return bad(li, "no column header");
  const std::vector<std::string_view> head = SplitFields(lines[li]);
  constexpr std::size_t kFixed = 12;  // time_s .. control
  if (head.size() < kFixed || head[0] != "time_s" || (head.size() - kFixed) % 2 != 0) return bad(li, "bad column header");
  for (std::size_t c = kFixed; c < head.size(); c += 2) {
    const std::string_view h = head[c];
    if (h.size() < 7 || h.substr(0, 4) != "est_") return bad(li, "bad column " + std::string(h));
    b.trackers.emplace_back(h.substr(4, h.size() - 6));
  }
  // the rows, each at one of the log's frames and robots
  std::map<std::pair<char, int>, int> robot_index;
  for (std::size_t i = 0; i < replay.robots.size(); ++i)
    robot_index[{replay.robots[i].side == simspark::Side::kRight ? 'R' : 'L', replay.robots[i].unum}] =
        static_cast<int>(i);
  std::size_t frame = 0;
  for (++li; li < lines.size(); ++li) {
    if (lines[li].empty()) continue;
    const std::vector<std::string_view> f = SplitFields(lines[li]);
    if (f.size() != head.size()) return bad(li, "expected " + std::to_string(head.size()) + " fields");
    BeliefRow row;
    double t = 0, unum = 0, seen = 0;
    if (!Number(f[0], &t) || !Number(f[2], &unum) || !Number(f[3], &row.self_x) || !Number(f[4], &row.self_y) ||
        !Number(f[5], &row.self_theta) || !Number(f[6], &row.cone_yaw) || !Number(f[7], &seen))
      return bad(li, "bad number");
    while (frame < replay.time_s.size() && replay.time_s[frame] < t - 1e-3) ++frame;
    if (frame >= replay.time_s.size() || std::abs(replay.time_s[frame] - t) > 1e-3)
      return Status::Error("the beliefs file does not fit this monitor log: no frame at time " + std::string(f[0]));
    if (unum < 0 || unum > 99) return bad(li, "bad uniform number");
    const auto it = robot_index.find({f[1].empty() ? '?' : f[1][0], static_cast<int>(unum)});
    if (it == robot_index.end())
      return Status::Error("the beliefs file does not fit this monitor log: no robot " + std::string(f[1]) +
                           std::string(f[2]));
    row.frame = static_cast<int>(frame);
    row.robot = it->second;
    row.seen = seen != 0;
    row.role = f[8];
    double target = -1;
    if (!f[9].empty() && (!Number(f[9], &target) || target < 0 || target > 99)) return bad(li, "bad target");
    row.target = static_cast<int>(target);
    row.decision = f[10];
    row.control = f[11];
    for (std::size_t c = kFixed; c < f.size(); c += 2) {
      Vec2 e;
      if (f[c].empty() && f[c + 1].empty()) row.est.emplace_back();
      else if (Number(f[c], &e.x) && Number(f[c + 1], &e.y)) row.est.emplace_back(e);
      else return bad(li, "bad estimate");
    }
    b.rows.push_back(std::move(row));
  }
  return b;
}

}  // namespace ka::viewer
