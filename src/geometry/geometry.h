// Plain value types for the plane and space, with free functions.
// SI units and radians throughout.
#pragma once

#include <cmath>
#include <numbers>

namespace ka {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

// Wraps an angle into (-pi, pi].
inline double NormalizeAngle(double a) {
  if (a > -kPi && a <= kPi) return a;
  a = std::remainder(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// atan2 to within 1.2e-5 rad (7e-4 deg), several times faster than std::atan2:
// the polynomial of Abramowitz and Stegun 4.4.49 (|error| <= 1e-5 on [-1, 1])
// after reducing to |t| <= 1 by octant. For sensor models whose output is
// rounded far more coarsely (SimSpark prints 0.01 deg).
inline double FastAtan2(double y, double x) {
  auto poly = [](double t) {
    const double t2 = t * t;
    return t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
  };
  if (x == 0 && y == 0) return 0.0;
  if (std::abs(y) <= std::abs(x)) {
    const double r = poly(y / x);
    if (x > 0) return r;
    return y >= 0 ? r + kPi : r - kPi;
  }
  const double r = poly(x / y);
  return y > 0 ? kPi / 2 - r : -kPi / 2 - r;
}

struct Vec2 {
  double x = 0;
  double y = 0;
  Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  Vec2& operator*=(double s) { x *= s; y *= s; return *this; }
  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
  friend Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
  friend Vec2 operator*(double s, Vec2 a) { return {a.x * s, a.y * s}; }
  friend Vec2 operator/(Vec2 a, double s) { return {a.x / s, a.y / s}; }
  friend bool operator==(Vec2 a, Vec2 b) = default;
};

inline double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
// plain sqrt: positions and speeds here are far from overflow, and std::hypot is several times slower
inline double Norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
inline double SquaredNorm(Vec2 a) { return a.x * a.x + a.y * a.y; }
inline double Distance(Vec2 a, Vec2 b) { return Norm(a - b); }
inline double Heading(Vec2 a) { return std::atan2(a.y, a.x); }
inline Vec2 Rotate(Vec2 a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}
inline Vec2 FromPolar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }
inline Vec2 Normalized(Vec2 a) {
  const double n = Norm(a);
  return n > 0 ? a / n : Vec2{1, 0};
}
// Unsigned angle at b between the rays b->a and b->c, in [0, pi].
inline double AngleAt(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 u = a - b, v = c - b;
  return std::abs(std::atan2(Cross(u, v), Dot(u, v)));
}

struct Vec3 {
  double x = 0;
  double y = 0;
  double z = 0;
  Vec3& operator+=(Vec3 o) { x += o.x; y += o.y; z += o.z; return *this; }
  Vec3& operator-=(Vec3 o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  friend Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
  friend Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
  friend Vec3 operator*(double s, Vec3 a) { return {a.x * s, a.y * s, a.z * s}; }
  friend bool operator==(Vec3 a, Vec3 b) = default;
};

inline double Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double Norm(Vec3 a) { return std::sqrt(Dot(a, a)); }
inline Vec2 XY(Vec3 a) { return {a.x, a.y}; }

// Rotations about the x (roll), y (pitch) and z (yaw) axes.
inline Vec3 RotateX(Vec3 a, double r) {
  const double c = std::cos(r), s = std::sin(r);
  return {a.x, c * a.y - s * a.z, s * a.y + c * a.z};
}
inline Vec3 RotateY(Vec3 a, double r) {
  const double c = std::cos(r), s = std::sin(r);
  return {c * a.x + s * a.z, a.y, -s * a.x + c * a.z};
}
inline Vec3 RotateZ(Vec3 a, double r) {
  const double c = std::cos(r), s = std::sin(r);
  return {c * a.x - s * a.y, s * a.x + c * a.y, a.z};
}

// Spherical coordinates as SimSpark reports them, in radians: horizontal
// angle positive to the left (counter-clockwise from above), vertical
// positive up, distance from the origin.
struct Spherical {
  double distance = 0;
  double horizontal = 0;
  double vertical = 0;
};
inline Spherical ToSpherical(Vec3 p) {
  return {Norm(p), std::atan2(p.y, p.x), std::atan2(p.z, std::sqrt(p.x * p.x + p.y * p.y))};
}
inline Vec3 FromSpherical(Spherical s) {
  const double c = std::cos(s.vertical);
  return {s.distance * c * std::cos(s.horizontal), s.distance * c * std::sin(s.horizontal),
          s.distance * std::sin(s.vertical)};
}

// A pose in the plane: position and heading (radians, CCW from +x).
struct Pose2 {
  Vec2 p;
  double theta = 0;
};

// Point given in `pose`'s local frame, expressed in the parent frame.
inline Vec2 ToGlobal(const Pose2& pose, Vec2 local) { return pose.p + Rotate(local, pose.theta); }
// Point given in the parent frame, expressed in `pose`'s local frame.
inline Vec2 ToLocal(const Pose2& pose, Vec2 global) { return Rotate(global - pose.p, -pose.theta); }
// a then b, with b expressed in a's frame.
inline Pose2 Compose(const Pose2& a, const Pose2& b) {
  return {ToGlobal(a, b.p), NormalizeAngle(a.theta + b.theta)};
}
inline Pose2 Inverse(const Pose2& a) { return {Rotate(-a.p, -a.theta), NormalizeAngle(-a.theta)}; }
// The motion from a to b expressed in a's frame: Compose(a, Between(a, b)) == b.
inline Pose2 Between(const Pose2& a, const Pose2& b) { return Compose(Inverse(a), b); }

// A pose with its rotation precomputed, for transforming many points.
struct Frame2 {
  Vec2 p;
  double c = 1, s = 0;
  Frame2() = default;
  explicit Frame2(const Pose2& pose) : p(pose.p), c(std::cos(pose.theta)), s(std::sin(pose.theta)) {}
  Vec2 ToGlobal(Vec2 local) const { return {p.x + c * local.x - s * local.y, p.y + s * local.x + c * local.y}; }
  Vec2 ToLocal(Vec2 global) const {
    const Vec2 d = global - p;
    return {c * d.x + s * d.y, -s * d.x + c * d.y};
  }
  Vec2 RotateToGlobal(Vec2 v) const { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
  Vec2 RotateToLocal(Vec2 v) const { return {c * v.x + s * v.y, -s * v.x + c * v.y}; }
};

}  // namespace ka
