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

// sin and cos of one angle together, to within a few units in the last place
// for |a| <= 1e6 (beyond, and for non-finite input, the standard library's),
// in plain double arithmetic and so the same on every IEEE-754 machine:
// reduction by a multiple of pi/2 in three parts (Cody and Waite; the first
// two have 27 significant bits, so their products with the multiple are
// exact), then the Taylor series of sin to r^15 and cos to r^16 on
// |r| <= pi/4, whose truncation errors are below 5e-17. About 1.4 times as
// fast as std::sin plus std::cos (ka_geometry_bench), which switch the
// rounding mode on every call.
inline void SinCos(double a, double* sin_out, double* cos_out) {
  double r = a;
  long long k = 0;
  if (!(std::abs(a) <= kPi / 4)) {
    if (!(std::abs(a) <= 1e6)) {
      *sin_out = std::sin(a);
      *cos_out = std::cos(a);
      return;
    }
    constexpr double kTwoOverPi = 0.6366197723675814;
    constexpr double kPio2Hi = 1.570796325802803;       // 27 bits of pi/2
    constexpr double kPio2Mid = 9.920935739593517e-10;  // the next 27 bits
    constexpr double kPio2Lo = 5.721188726109832e-18;   // the rest
    const double q = a * kTwoOverPi;
    k = static_cast<long long>(q + (q >= 0 ? 0.5 : -0.5));
    const double kd = static_cast<double>(k);
    r = ((a - kd * kPio2Hi) - kd * kPio2Mid) - kd * kPio2Lo;
  }
  const double r2 = r * r;
  const double s =
      r + r * r2 *
              (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 +
              r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000)))))));
  const double c =
      1.0 - 0.5 * r2 +
      r2 * r2 *
          (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 +
          r2 * (-1.0 / 87178291200 + r2 * (1.0 / 20922789888000)))))));
  switch (k & 3) {
    case 0: *sin_out = s, *cos_out = c; break;
    case 1: *sin_out = c, *cos_out = -s; break;
    case 2: *sin_out = -s, *cos_out = -c; break;
    default: *sin_out = -c, *cos_out = s; break;
  }
}
inline double Sin(double a) {
  double s, c;
  SinCos(a, &s, &c);
  return s;
}
inline double Cos(double a) {
  double s, c;
  SinCos(a, &s, &c);
  return c;
}

// atan2 to within a few units in the last place, in plain double arithmetic
// (zeros and non-finite input go to std::atan2): the octant reduces the
// ratio to t = min/max in [0, 1]; t is moved to u = tan(atan(t) - j pi/12)
// with |u| <= tan(7.5 deg) = 0.132 by the angle-difference identity, in one
// division; the Taylor series of atan(u) to u^17 truncates below 1e-17.
// About twice as fast as std::atan2 (ka_geometry_bench).
inline double Atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  if (!(ax > 0 || ay > 0) || !(ax + ay < 1e300)) return std::atan2(y, x);
  const bool swap = ay > ax;
  const double num = swap ? ax : ay, den = swap ? ay : ax;  // t = num / den
  // the segment j with |atan(t) - j pi/12| <= pi/24 and tan(j pi/12)
  constexpr double kTan[4] = {0.0, 0.2679491924311227, 0.5773502691896257, 1.0};
  constexpr double kAngle[4] = {0.0, 0.26179938779914946, 0.5235987755982989, 0.7853981633974483};
  int j = 0;
  if (num > 0.13165249758739586 * den) j = num > 0.7673269879789604 * den ? 3 : (num > 0.41421356237309503 * den ? 2 : 1);
  const double u = (num - kTan[j] * den) / (den + kTan[j] * num);
  const double u2 = u * u;
  const double poly =
      -1.0 / 3 + u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9 + u2 * (-1.0 / 11 + u2 * (1.0 / 13 + u2 * (-1.0 / 15 + u2 * (1.0 / 17)))))));
  const double at = kAngle[j] + (u + u * u2 * poly);
  double r = swap ? kPi / 2 - at : at;
  if (x < 0) r = kPi - r;
  return y < 0 || (y == 0 && std::signbit(y)) ? -r : r;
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
inline double Heading(Vec2 a) { return Atan2(a.y, a.x); }
inline Vec2 Rotate(Vec2 a, double angle) {
  double s, c;
  SinCos(angle, &s, &c);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}
inline Vec2 FromPolar(double r, double angle) {
  double s, c;
  SinCos(angle, &s, &c);
  return {r * c, r * s};
}
inline Vec2 Normalized(Vec2 a) {
  const double n = Norm(a);
  return n > 0 ? a / n : Vec2{1, 0};
}
// Unsigned angle at b between the rays b->a and b->c, in [0, pi].
inline double AngleAt(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 u = a - b, v = c - b;
  return std::abs(Atan2(Cross(u, v), Dot(u, v)));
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
  double s, c;
  SinCos(r, &s, &c);
  return {a.x, c * a.y - s * a.z, s * a.y + c * a.z};
}
inline Vec3 RotateY(Vec3 a, double r) {
  double s, c;
  SinCos(r, &s, &c);
  return {c * a.x + s * a.z, a.y, -s * a.x + c * a.z};
}
inline Vec3 RotateZ(Vec3 a, double r) {
  double s, c;
  SinCos(r, &s, &c);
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
  return {Norm(p), Atan2(p.y, p.x), Atan2(p.z, std::sqrt(p.x * p.x + p.y * p.y))};
}
inline Vec3 FromSpherical(Spherical s) {
  double sv, cv, sh, ch;
  SinCos(s.vertical, &sv, &cv);
  SinCos(s.horizontal, &sh, &ch);
  return {s.distance * cv * ch, s.distance * cv * sh, s.distance * sv};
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
  explicit Frame2(const Pose2& pose) : p(pose.p) { SinCos(pose.theta, &s, &c); }
  Vec2 ToGlobal(Vec2 local) const { return {p.x + c * local.x - s * local.y, p.y + s * local.x + c * local.y}; }
  Vec2 ToLocal(Vec2 global) const {
    const Vec2 d = global - p;
    return {c * d.x + s * d.y, -s * d.x + c * d.y};
  }
  Vec2 RotateToGlobal(Vec2 v) const { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
  Vec2 RotateToLocal(Vec2 v) const { return {c * v.x + s * v.y, -s * v.x + c * v.y}; }
};

}  // namespace ka
