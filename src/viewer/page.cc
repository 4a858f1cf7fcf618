#include "viewer/page.h"

#include <cmath>
#include <map>

namespace ka::viewer {

extern const char* const kPageHtml;  // page.html, embedded (CMakeLists.txt)

namespace {

// Integers in thousandths: millimetres, milliradians, milliseconds.
void Milli(std::string* out, double v) {
  *out += std::to_string(std::llround(v * 1000));
  *out += ',';
}

// A JSON string, with '<' escaped so that nothing closes the page's script.
std::string Quote(const std::string& s) {
  std::string o = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (c == '<') o += "\\u003c";
    else if (static_cast<unsigned char>(c) < 0x20) o += ' ';
    else o += c;
  }
  return o + "\"";
}

void CloseArray(std::string* out) {
  if (out->back() == ',') out->back() = ']';
  else *out += ']';
}

}  // namespace

std::string ReplayDataJson(const Replay& r, const Beliefs* b, const std::string& title) {
  std::string j = "{\"title\":" + Quote(title);
  j += ",\"field\":[" + std::to_string(r.field_length_m) + "," + std::to_string(r.field_width_m) + "," +
       std::to_string(r.goal_width_m) + "]";
  j += ",\"teams\":[" + Quote(r.team_left) + "," + Quote(r.team_right) + "]";
  // the frames: time, ball, robots (x, y, heading, head yaw, flags: 1 present, 2 lying)
  j += ",\"t\":[";
  for (double t : r.time_s) Milli(&j, t);
  CloseArray(&j);
  j += ",\"ball\":[";
  for (const Vec3& p : r.ball_m) Milli(&j, p.x), Milli(&j, p.y), Milli(&j, p.z);
  CloseArray(&j);
  j += ",\"robots\":[";
  for (const RobotTrack& t : r.robots) {
    j += "{\"side\":\"" + std::string(t.side == simspark::Side::kRight ? "R" : "L") +
         "\",\"unum\":" + std::to_string(t.unum) + ",\"f\":[";
    for (const RobotFrame& f : t.frames) {
      Milli(&j, f.x), Milli(&j, f.y), Milli(&j, f.theta), Milli(&j, f.head_yaw);
      j += std::to_string((f.present ? 1 : 0) | (f.lying ? 2 : 0)) + ",";
    }
    CloseArray(&j);
    j += "},";
  }
  CloseArray(&j);
  if (!b) return j + ",\"beliefs\":null}";

  // the beliefs: per robot one record per frame (stride 7 + 2 per tracker):
  // self x, y, heading, cone yaw, flags (1 a row, 2 ball seen), role, target, estimates
  std::map<std::string, int> roles;
  std::vector<std::string> role_names;
  const std::size_t nf = r.time_s.size(), nt = b->trackers.size(), stride = 7 + 2 * nt;
  std::vector<std::vector<const BeliefRow*>> at(r.robots.size(), std::vector<const BeliefRow*>(nf, nullptr));
  for (const BeliefRow& row : b->rows) {
    at[static_cast<std::size_t>(row.robot)][static_cast<std::size_t>(row.frame)] = &row;
    if (roles.emplace(row.role, static_cast<int>(role_names.size())).second) role_names.push_back(row.role);
  }
  j += ",\"beliefs\":{\"trackers\":[";
  for (const auto& t : b->trackers) j += Quote(t) + ",";
  CloseArray(&j);
  j += ",\"stride\":" + std::to_string(stride) + ",\"cone\":" + std::to_string(b->cone_half_angle_rad);
  j += ",\"region\":";
  if (b->region) {
    j += "[";
    for (double v : *b->region) j += std::to_string(v) + ",";
    CloseArray(&j);
  } else {
    j += "null";
  }
  j += ",\"episodes\":[";
  for (const auto& [t, label] : b->episodes) j += "[" + std::to_string(std::llround(t * 1000)) + "," + Quote(label) + "],";
  CloseArray(&j);
  j += ",\"roles\":[";
  for (const auto& n : role_names) j += Quote(n) + ",";
  CloseArray(&j);
  j += ",\"agents\":[";
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    j += "[";
    for (std::size_t f = 0; f < nf; ++f) {
      const BeliefRow* row = at[i][f];
      if (!row) {
        for (std::size_t k = 0; k < stride; ++k) j += k == 4 ? "0," : "null,";
        continue;
      }
      Milli(&j, row->self_x), Milli(&j, row->self_y), Milli(&j, row->self_theta), Milli(&j, row->cone_yaw);
      j += std::to_string(1 | (row->seen ? 2 : 0)) + "," + std::to_string(roles[row->role]) + "," +
           std::to_string(row->target) + ",";
      for (const auto& e : row->est) {
        if (e) Milli(&j, e->x), Milli(&j, e->y);
        else j += "null,null,";
      }
    }
    CloseArray(&j);
    j += ",";
  }
  CloseArray(&j);
  j += ",\"decisions\":[";
  for (const BeliefRow& row : b->rows)
    if (!row.decision.empty())
      j += "[" + std::to_string(row.frame) + "," + std::to_string(row.robot) + "," + Quote(row.decision) + "],";
  CloseArray(&j);
  return j + "}}";
}

std::string MakeReplayPage(const Replay& replay, const Beliefs* beliefs, const std::string& title) {
  std::string page = kPageHtml;
  const std::string data_mark = "/*KA_REPLAY_DATA*/null";
  const std::size_t at = page.find(data_mark);
  if (at != std::string::npos) page.replace(at, data_mark.size(), ReplayDataJson(replay, beliefs, title));
  return page;
}

}  // namespace ka::viewer
