// SimSpark's RestrictedVisionPerceptor (rcssserver3d 0.7.2) as the embedded
// simulator's camera: what an agent's camera reports of one point.
//
// Order of operations, as in the server (reference/simspark-facts.md §3) and
// as measured on it (reference/simspark-measured.md):
//  1. the distance from the camera centre to the true point; points at or
//     closer than min_distance_m are dropped;
//  2. the agent's fixed calibration offset is added to the relative position
//     (in the field frame, as 0.7.2 does) before the angles are computed, so
//     it moves only the angles: the measurement finds the distance unbiased;
//  3. the angles in the camera frame (horizontal positive left, vertical
//     positive up); outside the cone (|h| > cone/2 or |v| > cone/2) nothing
//     is seen; no range limit, no occlusion;
//  4. Gaussian noise: distance += N(0, sigma_distance_pct) * d / 100,
//     horizontal += N(0, sigma_horizontal_deg), vertical += N(0,
//     sigma_vertical_deg), drawn only for points in the cone;
//  5. rounding to `rounding` in metres and degrees (the server prints two
//     decimals), then conversion to radians.
#pragma once

#include <optional>

#include "core/params.h"
#include "core/rng.h"
#include "core/status.h"
#include "geometry/geometry.h"
#include "sim/io/camera.h"
#include "sim/io/percept.h"

namespace ka::sim {

struct VisionParams {
  int interval_cycles = 3;              // cycles, a camera frame every 3 cycles (SimSpark naoneckhead.rsg setInterval 3; simspark-measured.md)
  double cone_horizontal_deg = 120;     // deg, full horizontal view cone (SimSpark naoneckhead.rsg setViewCones 120 120)
  double cone_vertical_deg = 120;       // deg, full vertical view cone (SimSpark naoneckhead.rsg)
  double sigma_distance_pct = 0.0965;   // % of the distance, sd of the distance noise (SimSpark RestrictedVisionPerceptor; measured 0.101, simspark-measured.md)
  double sigma_horizontal_deg = 0.1480; // deg, sd of the horizontal angle noise (SimSpark code; measured 0.150, simspark-measured.md)
  double sigma_vertical_deg = 0.1225;   // deg, sd of the vertical angle noise (SimSpark code; measured 0.125, simspark-measured.md)
  double calibration_max_m = 0.005;     // m, per-axis bound of the fixed calibration offset, uniform (SimSpark RestrictedVisionPerceptor)
  double rounding = 0.01;               // m and deg, output resolution (SimSpark prints 2 decimals); 0 = no rounding
  double min_distance_m = 0.1;          // m, points at or closer than this are not reported (SimSpark RestrictedVisionPerceptor)
  bool noise = true;                    // SimSpark addNoise: Gaussian noise and calibration offset (naoneckhead.rsg addNoise true)
};

Status Validate(const VisionParams& p);
// Registers every field under "vision.<field>".
void Describe(VisionParams& p, ParamRegistry& r);

// Fixed per-agent calibration offset, uniform in +-calibration_max_m per axis
// (drawn once per agent, in the field frame). Always takes three draws from
// `rng`, so switching noise off does not shift the stream; zero when
// `p.noise` is false.
Vec3 DrawCalibrationOffset(const VisionParams& p, Rng& rng);

// What the camera reports of a point: nullopt outside the cone or too close;
// else polar in the camera frame, noisy and rounded as described above,
// radians in the result. Draws from `rng` only when the point is seen and
// noise is on (three normals from Rng::Normal). No allocation.
std::optional<Polar> Observe(const VisionParams& p, const CameraPose& camera_in_field, Vec3 point_in_field,
                             Vec3 calibration_offset, Rng& rng);

}  // namespace ka::sim
