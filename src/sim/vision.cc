#include "sim/vision.h"

#include <cmath>
#include <string>

namespace ka::sim {
namespace {

// rounds to a multiple of q; for q = 1/n (n whole, as 0.01) the result is
// the double nearest to k/n, i.e. what parsing the server's text gives
double RoundTo(double x, double q, double inv_q, bool inv_whole) {
  if (q <= 0) return x;
  const double k = std::nearbyint(x * inv_q);
  return inv_whole ? k / inv_q : k * q;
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
  // true distance; too close points (the own head) are dropped
  const Vec3 rel = point_in_field - camera_in_field.origin;
  double dist = Norm(rel);
  if (dist <= p.min_distance_m) return std::nullopt;
  // the calibration offset moves the direction only, then the camera axes
  const Vec3 d = p.noise ? rel + calibration_offset : rel;
  const double x = Dot(d, camera_in_field.fwd);
  const double y = Dot(d, camera_in_field.left);
  const double z = Dot(d, camera_in_field.up);
  double h_deg = std::atan2(y, x) * kRadToDeg;
  double v_deg = std::atan2(z, std::sqrt(x * x + y * y)) * kRadToDeg;
  // the view cone, before noise (noisy angles may exceed it slightly)
  if (std::abs(h_deg) > 0.5 * p.cone_horizontal_deg || std::abs(v_deg) > 0.5 * p.cone_vertical_deg)
    return std::nullopt;
  // Gaussian noise: distance in percent of itself, then the two angles
  if (p.noise) {
    dist += rng.Normal(0.0, p.sigma_distance_pct) * dist / 100.0;
    h_deg += rng.Normal(0.0, p.sigma_horizontal_deg);
    v_deg += rng.Normal(0.0, p.sigma_vertical_deg);
  }
  // rounding as the server prints, in metres and degrees
  const double inv_q = p.rounding > 0 ? 1.0 / p.rounding : 0.0;
  const bool inv_whole = p.rounding > 0 && std::abs(inv_q - std::nearbyint(inv_q)) < 1e-9 * inv_q;
  const double inv = inv_whole ? std::nearbyint(inv_q) : inv_q;
  Polar out;
  out.distance_m = RoundTo(dist, p.rounding, inv, inv_whole);
  out.horizontal_rad = RoundTo(h_deg, p.rounding, inv, inv_whole) * kDegToRad;
  out.vertical_rad = RoundTo(v_deg, p.rounding, inv, inv_whole) * kDegToRad;
  return out;
}

}  // namespace ka::sim
