// Monitor full frames for the tests of the live keepaway: the ball and each
// robot's torso at given places, as rcssserver3d's monitor sends them.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "geometry/geometry.h"

namespace ka::exp::testing {

inline std::string FrameNum(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  return b;
}

// A monitor full frame at game time `t`: the ball and each robot's torso at
// the given places (a robot: its body mesh with the team and number
// materials), `header` added to the header (fouls); `torso_z` (keepers then
// takers; missing ones stand) the torsos' heights.
inline std::string Frame(double t, Vec2 ball, const std::vector<Vec2>& keepers, const std::vector<Vec2>& takers,
                         const std::string& header = "", const std::vector<double>& torso_z = {}) {
  std::string s = "((time " + FrameNum(t) + ")(play_mode 3)" + header + ")(RSG 0 1)(";
  s += "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 " + FrameNum(ball.x) + " " + FrameNum(ball.y) +
       " 0.042 1)(nd StaticMesh (setVisible 1) (load models/soccerball.obj)))";
  std::size_t index = 0;
  auto robot = [&](Vec2 p, int unum, const char* side) {
    const double z = index < torso_z.size() ? torso_z[index] : 0.38;
    ++index;
    s += "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 " + FrameNum(p.x) + " " + FrameNum(p.y) + " " + FrameNum(z) +
         " 1)(nd StaticMesh (load models/naobody0.obj) (resetMaterials matNum" + std::to_string(unum) + " " + side +
         " naowhite)))";
  };
  for (std::size_t k = 0; k < keepers.size(); ++k) robot(keepers[k], static_cast<int>(k) + 1, "matLeft");
  for (std::size_t j = 0; j < takers.size(); ++j) robot(takers[j], static_cast<int>(j) + 1, "matRight");
  return s + ")";
}

}  // namespace ka::exp::testing
