#include "keepaway/task.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ka::keepaway {

Status KeepawayParams::Validate() const {
  if (keepers < 2 || keepers > kMaxKeepers)
    return Status::Error("keepaway.keepers must be 2.." + std::to_string(kMaxKeepers) + " (got " +
                         std::to_string(keepers) + ")");
  if (takers < 1 || takers > kMaxTakers)
    return Status::Error("keepaway.takers must be 1.." + std::to_string(kMaxTakers) + " (got " + std::to_string(takers) +
                         ")");
  if (control_distance_m < touch_distance_m)
    return Status::Error("keepaway.control_distance_m must not be below keepaway.touch_distance_m");
  if (hold_duration_s <= 0) return Status::Error("keepaway.hold_duration_s must be positive");
  KA_RETURN_IF_ERROR(contact.Validate());
  return skill.Validate();
}

Status ValidateRegion(const KeepawayParams& p, double robot_radius_m) {
  // every start position must lie inside the region with room for the robots
  const double need = 2 * (p.start_inset_m + p.start_jitter_m) + 4 * robot_radius_m;
  const double side = std::min(p.region_length_m, p.region_width_m);
  if (side < need)
    return Status::Error("keepaway region " + FormatDouble(p.region_length_m) + " m x " +
                         FormatDouble(p.region_width_m) + " m is too small for the robots (needs at least " +
                         FormatDouble(need) + " m per side)");
  if (p.start_inset_m < robot_radius_m)
    return Status::Error("keepaway.start_inset_m must be at least the robot's body radius (" +
                         FormatDouble(robot_radius_m) + " m)");
  return Status::Ok();
}

void Describe(KeepawayParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "keepaway");
  const Range dist{0, 100};
  r.Add("keepers", &p.keepers, "1", "number of keepers", "the paper: 3 vs 1", {2, kMaxKeepers});
  r.Add("takers", &p.takers, "1", "number of takers", "the paper: one taker", {1, kMaxTakers});
  r.Add("region_length_m", &p.region_length_m, "m", "length (x) of the keepaway region at the field centre", "the paper: 6 m x 6 m", {0.01, 100});
  r.Add("region_width_m", &p.region_width_m, "m", "width (y) of the region", "the paper: 6 m x 6 m", {0.01, 100});
  r.Add("start_inset_m", &p.start_inset_m, "m", "least distance of a start position from its corner per axis", "ours", dist);
  r.Add("start_jitter_m", &p.start_jitter_m, "m", "uniform extra inward start offset per axis", "ours (2D keepaway: [0, 3] m of 20 m)", dist);
  r.Add("ball_offset_m", &p.ball_offset_m, "m", "ball start distance from keeper 1 towards the centre", "ours", dist);
  r.Add("ball_jitter_m", &p.ball_jitter_m, "m", "uniform jitter of the ball start per axis", "ours", dist);
  r.Add("touch_distance_m", &p.touch_distance_m, "m", "ball centre this near a taker's centre is a touch: the episode ends", "ours: body 0.10 + ball 0.042 + contact (rcssserver3d ends on a taker touch)", dist);
  r.Add("control_distance_m", &p.control_distance_m, "m", "ball this near a taker counts towards its control", "ours: the foot's reach, kick zone 0.24 m + ball radius 0.042 m (robot.kick_zone_max_x_m, ball.radius_m); changed from 0.35 after looking at always-hold episodes (docs/keepaway.md)", dist);
  r.Add("control_time_s", &p.control_time_s, "s", "taker control time that ends the episode", "ours (2D keepaway: 4 cycles of 100 ms)", {0, 100});
  r.Add("max_episode_s", &p.max_episode_s, "s", "an episode is cut (truncated) here", "ours", {1, 1e6});
  r.Add("hold_duration_s", &p.hold_duration_s, "s", "duration of HOLD-BALL", "the paper: 200 ms", {0.02, 100});
  Describe(p.skill, r);
  Describe(p.contact, r);
}

Vec2 Region::Clamp(Vec2 p, double margin_m) const {
  const double lx = std::max(0.0, half_length_m - margin_m), ly = std::max(0.0, half_width_m - margin_m);
  return {std::clamp(p.x, -lx, lx), std::clamp(p.y, -ly, ly)};
}

Region MakeRegion(const KeepawayParams& p) { return {p.region_length_m / 2, p.region_width_m / 2}; }

EpisodeStart DrawStart(const KeepawayParams& p, Rng& rng) {
  const Region reg = MakeRegion(p);
  // corners counter-clockwise from (-x, -y); a random rotation assigns them
  const Vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const int rot = static_cast<int>(rng.UniformInt(4));
  auto near_corner = [&](int c) {
    const Vec2 s = corners[(rot + c) % 4];
    const double ix = p.start_inset_m + rng.Uniform(0, p.start_jitter_m);
    const double iy = p.start_inset_m + rng.Uniform(0, p.start_jitter_m);
    return Vec2{s.x * (reg.half_length_m - ix), s.y * (reg.half_width_m - iy)};
  };
  auto facing_centre = [&](Vec2 at) { return Pose2{at, Heading(reg.centre() - at)}; };
  EpisodeStart st;
  // keepers: three corners, the rest near the centre
  for (int k = 0; k < p.keepers; ++k) {
    Vec2 at;
    if (k < 3) {
      at = near_corner(k);
    } else {
      at = {rng.Uniform(-0.2, 0.2) * reg.half_length_m, rng.Uniform(-0.2, 0.2) * reg.half_width_m};
    }
    st.keepers.push_back(facing_centre(at));
  }
  // takers: the remaining corner
  for (int t = 0; t < p.takers; ++t) st.takers.push_back(facing_centre(near_corner(3)));
  // ball: in front of keeper 1, on its way to the centre
  const Vec2 k1 = st.keepers[0].p;
  st.ball = k1 + Normalized(reg.centre() - k1) * p.ball_offset_m +
            Vec2{rng.Uniform(-p.ball_jitter_m, p.ball_jitter_m), rng.Uniform(-p.ball_jitter_m, p.ball_jitter_m)};
  return st;
}

std::string_view EndReasonName(EndReason r) {
  switch (r) {
    case EndReason::kNone: return "none";
    case EndReason::kOut: return "out";
    case EndReason::kTaken: return "taken";
    case EndReason::kTimeLimit: return "time";
  }
  return "none";
}

void Referee::Reset(double start_s) {
  start_s_ = end_s_ = last_s_ = start_s;
  control_s_ = 0;
  reason_ = EndReason::kNone;
}

EndReason Referee::Update(const RefereeInput& in) {
  // the end is absorbing
  if (ended()) return reason_;
  const double dt = std::max(0.0, in.time_s - last_s_);
  last_s_ = end_s_ = in.time_s;

  // the ball left the region
  EndReason r = EndReason::kNone;
  if (!region_.Contains(in.ball)) r = EndReason::kOut;

  // a taker touched the ball, or controlled it long enough (the 2D referee's counter)
  bool taker_near = false, keeper_near = false;
  for (const Vec2& t : in.takers) {
    const double d = Distance(t, in.ball);
    if (d <= p_.touch_distance_m && r == EndReason::kNone) r = EndReason::kTaken;
    taker_near = taker_near || d <= p_.control_distance_m;
  }
  for (const Vec2& k : in.keepers) keeper_near = keeper_near || Distance(k, in.ball) <= p_.control_distance_m;
  if (taker_near) control_s_ += dt;
  else if (keeper_near) control_s_ = 0;
  if (r == EndReason::kNone && taker_near && control_s_ >= p_.control_time_s - 1e-9) r = EndReason::kTaken;

  // the time limit
  if (r == EndReason::kNone && in.time_s - start_s_ >= p_.max_episode_s - 1e-9) r = EndReason::kTimeLimit;
  reason_ = r;
  return r;
}

}  // namespace ka::keepaway
