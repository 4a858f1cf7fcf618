#include "sim/vision.h"

#include <cmath>
#include <cstdint>
#include <string>

namespace ka::sim {
namespace {

// the nearest whole number (ties away from zero) by truncation, which
// compiles to one instruction where std::nearbyint is a library call
double RoundWhole(double x) {
  if (!(std::abs(x) < 1e15)) return std::nearbyint(x);
  return static_cast<double>(static_cast<std::int64_t>(x + (x >= 0 ? 0.5 : -0.5)));
}

// true when the direction (a, b) lies within `half_deg` of the a axis, i.e.
// |atan2(b, a)| <= half_deg, tested without the arctangent given
// tan_half = tan(half_deg) (for half_deg < 90) or tan(180 - half_deg)
bool WithinHalfCone(double a, double b, double half_deg, double tan_half) {
  if (half_deg >= 180) return true;
  if (half_deg >= 90) return a >= 0 || std::abs(b) >= tan_half * -a;
  return a > 0 && std::abs(b) <= tan_half * a;
}

// what Observe derives from the parameters, cached per thread because the
// parameters rarely change: the tangents WithinHalfCone needs for the two
// half cones, and the rounding step as a divisor (for q = 1/n, n whole,
// k / n is the double nearest to the decimal, i.e. what parsing the
// server's text gives)
struct Derived {
  double h_half = -1, v_half = -1, rounding = -1;
  double tan_h = 0, tan_v = 0;
  double inv_q = 0;        // 1 / rounding, made whole when it nearly is
  bool divide = false;     // round as k / inv_q (else k * rounding)
};
const Derived& Derive(const VisionParams& p) {
  thread_local Derived c;
  const double h = 0.5 * p.cone_horizontal_deg, v = 0.5 * p.cone_vertical_deg;
  if (h != c.h_half || v != c.v_half || p.rounding != c.rounding) {
    auto tan_of = [](double half) { return std::tan((half < 90 ? half : 180 - half) * kDegToRad); };
    c.h_half = h, c.v_half = v, c.rounding = p.rounding;
    c.tan_h = tan_of(h), c.tan_v = tan_of(v);
    c.inv_q = p.rounding > 0 ? 1.0 / p.rounding : 0.0;
    c.divide = p.rounding > 0 && std::abs(c.inv_q - std::nearbyint(c.inv_q)) < 1e-9 * c.inv_q;
    if (c.divide) c.inv_q = std::nearbyint(c.inv_q);
  }
  return c;
}

// x rounded to a multiple of the rounding step
double RoundTo(double x, const Derived& c) {
  if (c.rounding <= 0) return x;
  const double k = RoundWhole(x * c.inv_q);
  return c.divide ? k / c.inv_q : k * c.rounding;
}

Status CheckNonNegative(double v, const char* key) {
  if (std::isfinite(v) && v >= 0) return Status::Ok();
  return Status::Error(std::string("vision.") + key + " must be a finite number >= 0");
}

}  // namespace

Status Validate(const VisionParams& p) {
  if (p.interval_cycles < 1) return Status::Error("vision.interval_cycles must be >= 1");
  if (!(p.cone_horizontal_deg > 0 && p.cone_horizontal_deg <= 360))
    return Status::Error("vision.cone_horizontal_deg must be in (0, 360]");
  if (!(p.cone_vertical_deg > 0 && p.cone_vertical_deg <= 180))
    return Status::Error("vision.cone_vertical_deg must be in (0, 180]");
  KA_RETURN_IF_ERROR(CheckNonNegative(p.sigma_distance_pct, "sigma_distance_pct"));
  KA_RETURN_IF_ERROR(CheckNonNegative(p.sigma_horizontal_deg, "sigma_horizontal_deg"));
  KA_RETURN_IF_ERROR(CheckNonNegative(p.sigma_vertical_deg, "sigma_vertical_deg"));
  KA_RETURN_IF_ERROR(CheckNonNegative(p.calibration_max_m, "calibration_max_m"));
  KA_RETURN_IF_ERROR(CheckNonNegative(p.rounding, "rounding"));
  KA_RETURN_IF_ERROR(CheckNonNegative(p.min_distance_m, "min_distance_m"));
  return Status::Ok();
}

void Describe(VisionParams& p, ParamRegistry& r) {
  ParamRegistry::Scope scope(r, "vision");
  r.Add("interval_cycles", &p.interval_cycles, "cycles", "a camera frame every this many cycles",
        "SimSpark naoneckhead.rsg setInterval 3; simspark-measured.md", {1, 1000});
  r.Add("cone_horizontal_deg", &p.cone_horizontal_deg, "deg", "full horizontal view cone",
        "SimSpark naoneckhead.rsg setViewCones (simspark-facts.md 3)", {1, 360});
  r.Add("cone_vertical_deg", &p.cone_vertical_deg, "deg", "full vertical view cone",
        "SimSpark naoneckhead.rsg setViewCones (simspark-facts.md 3)", {1, 180});
  r.Add("sigma_distance_pct", &p.sigma_distance_pct, "% of distance", "sd of the distance noise",
        "SimSpark RestrictedVisionPerceptor (simspark-facts.md 3); measured 0.101 (simspark-measured.md)", {0, 100});
  r.Add("sigma_horizontal_deg", &p.sigma_horizontal_deg, "deg", "sd of the horizontal angle noise",
        "SimSpark RestrictedVisionPerceptor (simspark-facts.md 3); measured 0.150 (simspark-measured.md)", {0, 90});
  r.Add("sigma_vertical_deg", &p.sigma_vertical_deg, "deg", "sd of the vertical angle noise",
        "SimSpark RestrictedVisionPerceptor (simspark-facts.md 3); measured 0.125 (simspark-measured.md)", {0, 90});
  r.Add("calibration_max_m", &p.calibration_max_m, "m", "per-axis bound of the fixed calibration offset",
        "SimSpark RestrictedVisionPerceptor (simspark-facts.md 3)", {0, 1});
  r.Add("rounding", &p.rounding, "m and deg", "output resolution (0: none)", "SimSpark prints 2 decimals (simspark-facts.md 1.2)",
        {0, 10});
  r.Add("min_distance_m", &p.min_distance_m, "m", "closer points are not reported",
        "SimSpark RestrictedVisionPerceptor (simspark-facts.md 3)", {0, 10});
  r.Add("noise", &p.noise, "Gaussian noise and calibration offset on", "SimSpark naoneckhead.rsg addNoise true");
}

Vec3 DrawCalibrationOffset(const VisionParams& p, Rng& rng) {
  // three draws whatever the settings, so the stream does not shift
  const double m = p.calibration_max_m;
  const Vec3 c{rng.Uniform(-m, m), rng.Uniform(-m, m), rng.Uniform(-m, m)};
  return p.noise ? c : Vec3{};
}

std::optional<Polar> Observe(const VisionParams& p, const CameraPose& camera_in_field, Vec3 point_in_field,
                             Vec3 calibration_offset, Rng& rng) {
  // too close points (the own head) are dropped, tested on squares: the
  // square roots wait until the point is known to be seen
  const Vec3 rel = point_in_field - camera_in_field.origin;
  const double dist2 = Dot(rel, rel);
  if (!(dist2 > p.min_distance_m * p.min_distance_m)) return std::nullopt;
  // the calibration offset moves the direction only, then the camera axes
  const Vec3 d = p.noise ? rel + calibration_offset : rel;
  const double x = Dot(d, camera_in_field.fwd);
  const double y = Dot(d, camera_in_field.left);
  const double z = Dot(d, camera_in_field.up);
  // the view cone, before noise (noisy angles may exceed it slightly)
  const Derived& c = Derive(p);
  if (!WithinHalfCone(x, y, c.h_half, c.tan_h)) return std::nullopt;
  const double rho2 = x * x + y * y;
  if (c.v_half < 90 ? !(z * z <= c.tan_v * c.tan_v * rho2) : !WithinHalfCone(std::sqrt(rho2), z, c.v_half, c.tan_v))
    return std::nullopt;
  const double rho = std::sqrt(rho2);
  double dist = std::sqrt(dist2);
  // angles to 1e-5 rad (6e-4 deg), far below the 0.01 deg the server prints
  double h_deg = FastAtan2(y, x) * kRadToDeg;
  double v_deg = FastAtan2(z, rho) * kRadToDeg;
  // Gaussian noise: distance in percent of itself, then the two angles
  if (p.noise) {
    dist += rng.Normal() * p.sigma_distance_pct * dist / 100.0;
    h_deg += rng.Normal() * p.sigma_horizontal_deg;
    v_deg += rng.Normal() * p.sigma_vertical_deg;
  }
  // rounding as the server prints, in metres and degrees
  Polar out;
  out.distance_m = RoundTo(dist, c);
  out.horizontal_rad = RoundTo(h_deg, c) * kDegToRad;
  out.vertical_rad = RoundTo(v_deg, c) * kDegToRad;
  return out;
}

}  // namespace ka::sim
