#include "simspark/rvdraw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ka::simspark {

namespace {

constexpr double kRvFloatMax = 99999;  // the largest magnitude 6 characters hold ("99999." cut)

void Byte(std::string* out, int b) { out->push_back(static_cast<char>(static_cast<std::uint8_t>(b))); }
void Floats(std::string* out, std::initializer_list<double> v) {
  for (double x : v) *out += RvFloat(x);
}
void Rgb(std::string* out, RvColor c) {
  Byte(out, c.r);
  Byte(out, c.g);
  Byte(out, c.b);
}
void Name(std::string* out, std::string_view s) {
  *out += s;
  out->push_back('\0');
}
std::string Head(int type, int subtype) {
  std::string s;
  Byte(&s, type);
  Byte(&s, subtype);
  return s;
}

}  // namespace

std::string RvFloat(double v) {
  if (!std::isfinite(v)) v = 0;
  v = std::clamp(v, -kRvFloatMax, kRvFloatMax);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%6f", v);
  std::string s(buf);
  s.resize(6, '0');  // "99999." stays: Java's Float.parseFloat reads it
  return s;
}

std::string RvSwapBuffers(std::string_view set) {
  std::string s = Head(0, 0);
  Name(&s, set);
  return s;
}

namespace {
// a shape of four floats: circle (x y radius thickness), point (x y z size), sphere (x y z radius)
std::string Shape4(int subtype, double a, double b, double c, double d, RvColor col, std::string_view set) {
  std::string s = Head(1, subtype);
  Floats(&s, {a, b, c, d});
  Rgb(&s, col);
  Name(&s, set);
  return s;
}
}  // namespace

std::string RvCircle(Vec2 c, double radius_m, double thickness, RvColor col, std::string_view set) {
  return Shape4(0, c.x, c.y, radius_m, thickness, col, set);
}

std::string RvLine(Vec3 a, Vec3 b, double thickness, RvColor col, std::string_view set) {
  std::string s = Head(1, 1);
  Floats(&s, {a.x, a.y, a.z, b.x, b.y, b.z, thickness});
  Rgb(&s, col);
  Name(&s, set);
  return s;
}

std::string RvPoint(Vec3 p, double size, RvColor col, std::string_view set) {
  return Shape4(2, p.x, p.y, p.z, size, col, set);
}

std::string RvSphere(Vec3 p, double radius_m, RvColor col, std::string_view set) {
  return Shape4(3, p.x, p.y, p.z, radius_m, col, set);
}

std::string RvPolygon(const std::vector<Vec3>& v, RvColor col, std::string_view set) {
  const std::size_t n = std::min<std::size_t>(v.size(), 255);
  std::string s = Head(1, 4);
  Byte(&s, static_cast<int>(n));
  Rgb(&s, col);
  Byte(&s, col.a);
  for (std::size_t i = 0; i < n; ++i) Floats(&s, {v[i].x, v[i].y, v[i].z});
  Name(&s, set);
  return s;
}

std::string RvAnnotation(Vec3 p, std::string_view text, RvColor col, std::string_view set) {
  std::string s = Head(2, 0);
  Floats(&s, {p.x, p.y, p.z});
  Rgb(&s, col);
  Name(&s, text);
  Name(&s, set);
  return s;
}

std::vector<std::string> RvPack(const std::vector<std::string>& commands) {
  std::vector<std::string> out;
  for (const std::string& c : commands) {
    if (out.empty() || out.back().size() + c.size() > kRvMaxDatagram) out.emplace_back();
    out.back() += c;
  }
  return out;
}

std::vector<std::string> RvDrawBeliefs(const RvBeliefs& b, std::string_view prefix) {
  const std::string set = std::string(prefix) + "." + b.agent;
  std::vector<std::string> cmds;
  // the vision cone: its two edges on the ground and an arc of points
  const RvColor cone{255, 255, 160, 255};
  const Vec3 h{b.head_m.x, b.head_m.y, 0.01};
  const auto edge = [&](double a) {
    return Vec3{h.x + b.cone_range_m * std::cos(a), h.y + b.cone_range_m * std::sin(a), 0.01};
  };
  cmds.push_back(RvLine(h, edge(b.cone_yaw_rad - b.cone_half_rad), 1, cone, set + ".cone"));
  cmds.push_back(RvLine(h, edge(b.cone_yaw_rad + b.cone_half_rad), 1, cone, set + ".cone"));
  constexpr int kArcPoints = 12;
  for (int i = 0; i <= kArcPoints; ++i)
    cmds.push_back(RvPoint(edge(b.cone_yaw_rad - b.cone_half_rad + 2 * b.cone_half_rad * i / kArcPoints), 3, cone,
                           set + ".cone"));
  // the believed pose
  cmds.push_back(RvCircle(b.self.p, 0.12, 2, {200, 200, 200, 255}, set + ".self"));
  cmds.push_back(RvLine({b.self.p.x, b.self.p.y, 0.01},
                        {b.self.p.x + 0.3 * std::cos(b.self.theta), b.self.p.y + 0.3 * std::sin(b.self.theta), 0.01}, 2,
                        {200, 200, 200, 255}, set + ".self"));
  // every tracker's ball, and a line to it from the agent
  for (const auto& ball : b.balls) {
    const std::string s = set + ".ball." + ball.tracker;
    cmds.push_back(RvSphere({ball.pos_m.x, ball.pos_m.y, 0.042}, 0.05, ball.color, s));
    cmds.push_back(RvLine(h, {ball.pos_m.x, ball.pos_m.y, 0.042}, 1, ball.color, s));
  }
  cmds.push_back(RvSwapBuffers(set));
  return RvPack(cmds);
}

}  // namespace ka::simspark
