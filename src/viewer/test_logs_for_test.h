// Test helper: a small monitor log written by MonitorLogWriter (one keeper,
// one taker, the ball rolling) and a beliefs file that belongs to it.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "simspark/effectors.h"
#include "simspark/monitor_log.h"

namespace ka::viewer::testing {

struct TestLog {
  std::vector<simspark::MonitorFrame> frames;
  std::string text, beliefs;
};

// Frame i at 0.04 i s: the ball rolls from (-2, -1) towards +x, L1 turns on the spot at (-1, 1), R1 walks.
inline simspark::MonitorFrame TestFrame(int i) {
  const double t = 0.04 * i;
  simspark::MonitorFrame f;
  f.time_s = t;
  f.ball_m = {-2 + 0.5 * t, -1 + 0.1 * t, 0.042};
  simspark::MonitorRobotState a, b;
  a.side = simspark::Side::kLeft;
  a.unum = 1;
  a.pose = {{-1, 1}, NormalizeAngle(0.3 * t)};
  a.neck_yaw_rad = 0.5 * std::sin(t);
  b.side = simspark::Side::kRight;
  b.unum = 1;
  b.pose = {{1.5 - 0.2 * t, -0.5}, kPi};
  f.robots = {a, b};
  return f;
}

inline TestLog MakeTestLog(int frames) {
  TestLog log;
  simspark::MonitorLogWriter w({});
  for (int i = 0; i < frames; ++i) {
    log.frames.push_back(TestFrame(i));
    log.text += w.Message(log.frames.back()) + "\n";
  }
  const auto n = [](double v) { return simspark::FormatNumber(v, 4); };
  log.beliefs = "# keepaway3d beliefs 1\n# log " + simspark::MonitorLogDigest(log.text) +
                "\n# cone_half_angle_rad 1.0472\n# region -3 -3 3 3\n# episode 0 test episode 0\n"
                "time_s,team,unum,self_x,self_y,self_theta,cone_yaw,seen,role,target,decision,control,"
                "est_naive_x,est_naive_y,est_ekf_x,est_ekf_y\n";
  for (const auto& f : log.frames)
    for (const auto& r : f.robots) {
      const bool left = r.side == simspark::Side::kLeft;
      log.beliefs += n(f.time_s) + (left ? ",L,1," : ",R,1,") + n(r.pose.p.x + 0.05) + "," + n(r.pose.p.y) + "," +
                     n(r.pose.theta) + "," + n(r.pose.theta + r.neck_yaw_rad) + ",1," + (left ? "hold,," : "taker,,") +
                     (left && f.time_s == 0 ? "hold" : "") + ",ekf," + (f.time_s > 0.5 ? n(f.ball_m.x + 0.3) : "") + "," +
                     (f.time_s > 0.5 ? n(f.ball_m.y) : "") + "," + n(f.ball_m.x + 0.1) + "," + n(f.ball_m.y - 0.1) + "\n";
    }
  return log;
}

}  // namespace ka::viewer::testing
