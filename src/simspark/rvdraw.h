// RoboViz's drawing protocol (reference/nao-motion-facts.md §6): shapes sent
// to RoboViz over UDP (port 32769) appear in its 3D view, grouped in named
// sets that are double buffered (a set shows its new shapes once it is
// swapped). This file encodes the commands and packs them into datagrams of
// at most 512 bytes (RoboViz's receive buffer); sending them is the
// caller's (a UDP socket to HOST:32769).
//
// A float is 6 ASCII characters (printf "%6f" cut to 6: "1.2345",
// "-0.500", "12.000"), a colour channel one byte, a name NUL-terminated
// UTF-8. Coordinates are field coordinates in metres.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/geometry.h"

namespace ka::simspark {

struct RvColor {
  std::uint8_t r = 255, g = 255, b = 255, a = 255;
};

inline constexpr int kRvDrawPort = 32769;
inline constexpr std::size_t kRvMaxDatagram = 512;

// One command each, as its bytes.
std::string RvSwapBuffers(std::string_view set);  // every set whose name starts with `set`; "" swaps all
std::string RvCircle(Vec2 centre, double radius_m, double thickness, RvColor c, std::string_view set);
std::string RvLine(Vec3 from, Vec3 to, double thickness, RvColor c, std::string_view set);
std::string RvPoint(Vec3 p, double size, RvColor c, std::string_view set);
std::string RvSphere(Vec3 p, double radius_m, RvColor c, std::string_view set);
// At most 255 vertices (the count is one byte); more are dropped.
std::string RvPolygon(const std::vector<Vec3>& vertices, RvColor c, std::string_view set);
std::string RvAnnotation(Vec3 p, std::string_view text, RvColor c, std::string_view set);

// The 6-character float.
std::string RvFloat(double v);

// Packs commands into as few datagrams as fit 512 bytes each, in order (a
// command longer than a datagram gets one of its own, which RoboViz cuts).
std::vector<std::string> RvPack(const std::vector<std::string>& commands);

// What one agent believes, drawn in RoboViz: each tracker's ball as a
// sphere with a line from the agent, the vision cone as two lines and an
// arc of points, the believed pose as a circle; in the sets
// "<prefix>.<agent>.*", swapped at the end so the frame shows at once.
struct RvBeliefs {
  std::string agent;  // "L2"
  Vec3 head_m;        // where the cone starts (field frame)
  double cone_yaw_rad = 0, cone_half_rad = 1.0471975511965976;
  double cone_range_m = 4;
  Pose2 self;         // the agent's self-localization
  struct Ball {
    std::string tracker;
    Vec2 pos_m;
    RvColor color;
  };
  std::vector<Ball> balls;
};
std::vector<std::string> RvDrawBeliefs(const RvBeliefs& b, std::string_view prefix = "keepaway3d");

}  // namespace ka::simspark
