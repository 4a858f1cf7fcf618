#include "agent/world_model.h"

#include <algorithm>
#include <cmath>

#include "track/ball_codec.h"
#include "track/comm_fallback.h"

namespace ka::agent {

Status PerceptionParams::Validate() const { return Status::Ok(); }

void Describe(PerceptionParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "perception");
  r.Add("sigma_range_rel", &p.sigma_range_rel, "1", "believed ball range sd relative to distance", "ours", {0, 1});
  r.Add("sigma_range_floor_m", &p.sigma_range_floor_m, "m", "believed range sd floor (rounding, calibration)", "simspark-facts.md 3", {1e-4, 1});
  r.Add("sigma_cross_standing_rad", &p.sigma_cross_standing_rad, "rad", "believed cross-range angle sd, standing", "ours: 0.148 deg noise + IMU", {1e-5, 1});
  r.Add("sigma_cross_walking_rad", &p.sigma_cross_walking_rad, "rad", "believed cross-range angle sd, walking", "ours: sway the IMU misses", {1e-5, 1});
  r.Add("walking_speed_mps", &p.walking_speed_mps, "m/s", "own speed above which the walking sd applies", "ours", {0, 10});
  r.Add("sigma_fallen_m", &p.sigma_fallen_m, "m", "down (fallen flag), added in quadrature to the ball measurement's believed sds",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace, seeds 1-10 twice (0.6.7 agent): 3571 ball percepts while fallen, median miss 0.153 m, a Rayleigh per-axis sd of 0.13 m (docs/calibration.md, 0.6.7); 0 until 0.6.7", {0, 10});
  r.Add("player_timeout_s", &p.player_timeout_s, "s", "a player unseen this long is forgotten", "ours", {0, 1e3});
  r.Add("say_max_age_s", &p.say_max_age_s, "s", "only balls seen this recently are broadcast", "ours", {0, 100});
  r.Add("ball_by_distance", &p.ball_by_distance,
        "the ball placed at its measured distance and known height, on the percept's horizontal bearing, instead of along the believed camera's ray",
        "ours; measured better in both worlds (docs/calibration.md, 0.6.3); was off");
  r.Add("lying_camera", &p.lying_camera, "fallen, the believed camera is on a lying torso (on its back or front) instead of a standing one",
        "ours; measured better on rcssserver3d 0.7.2, type 0 (seeds 1-10, naive in view while lying 0.22 / 0.15 m against 0.36 / 0.25 without it) and in the embedded same-agent track (docs/calibration.md, 0.6.5); was off");
  const char* lying_src = "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace: the monitor's torso against where it last stood upright (tilted under 10 deg), seeds 1-10 (docs/calibration.md, 0.6.5)";
  r.Add("lying_back_offset_m", &p.lying_back_offset_m, "m", "lying_camera: on its back, the torso centre this far along its up axis from where it stood",
        lying_src, {0, 1});
  r.Add("lying_back_height_m", &p.lying_back_height_m, "m", "lying_camera: on its back, the torso centre's height", lying_src, {0, 1});
  r.Add("lying_front_offset_m", &p.lying_front_offset_m, "m", "lying_camera: on its front, the torso centre this far along its up axis from where it stood",
        lying_src, {0, 1});
  r.Add("lying_front_height_m", &p.lying_front_height_m, "m", "lying_camera: on its front, the torso centre's height", lying_src, {0, 1});
  r.Add("feet_camera", &p.feet_camera,
        "lying_camera, fallen or in the get-up's busy tail, on its feet (tilted under feet_camera_max_tilt_deg, a foot on the ground): the believed camera on a torso as high as the legs hold it (the percept's torso_height_m), straight above the believed body",
        "ours");
  r.Add("feet_camera_max_tilt_deg", &p.feet_camera_max_tilt_deg, "deg", "feet_camera: the torso's largest tilt from upright (IMU estimate) for it", "ours", {0, 90});
  r.Add("feet_camera_back_shift_m", &p.feet_camera_back_shift_m, "m",
        "feet_camera after a back fall (the torso's estimated pitch below 0 when the fall was noticed): the first cycle on its feet moves the believed body this far back along its heading (added to that cycle's odometry)",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace, seeds 1-10 (0.6.5 agent): 74 back falls, the monitor's torso along the heading it stood with while over its feet, median -0.173 m (docs/calibration.md, 0.6.6)",
        {0, 1});
  r.Add("by_distance_max_steep", &p.by_distance_max_steep, "1",
        "ball_by_distance and localizer.landmarks_by_distance: a point seen steeper than this (height difference over horizontal distance) is placed along the ray",
        "ours", {0, 100});
}

track::BallMeasurement MakeBallMeasurement(Vec2 pos, const sim::Odometry& odo, const PerceptionParams& pp,
                                           double cycle_s, bool fallen) {
  track::BallMeasurement z;
  z.pos_m = pos;
  z.range_m = Norm(pos);
  z.bearing_rad = Heading(pos);
  // walking or turning shakes the camera more than the IMU can follow
  const double speed = Norm(Vec2{odo.dx_m, odo.dy_m}) / cycle_s;
  const bool moving = speed > pp.walking_speed_mps || std::abs(odo.dtheta_rad) / cycle_s > 0.25;
  const double cross = moving ? pp.sigma_cross_walking_rad : pp.sigma_cross_standing_rad;
  z.sigma_range_m = pp.sigma_range_floor_m + pp.sigma_range_rel * z.range_m;
  z.sigma_cross_m = pp.sigma_range_floor_m + cross * z.range_m;
  // down, the camera's pose is barely known
  if (fallen && pp.sigma_fallen_m > 0) {
    z.sigma_range_m = std::hypot(z.sigma_range_m, pp.sigma_fallen_m);
    z.sigma_cross_m = std::hypot(z.sigma_cross_m, pp.sigma_fallen_m);
  }
  return z;
}

WorldModel::WorldModel(const WorldModel& o)
    : config_(o.config_), localizer_(o.localizer_), was_fallen_(o.was_fallen_), fell_back_(o.fell_back_), getting_up_(o.getting_up_),
      back_shifted_(o.back_shifted_), fallback_(o.fallback_),
      control_(o.control_), time_s_(o.time_s_), last_seen_s_(o.last_seen_s_), last_heard_s_(o.last_heard_s_),
      cycle_(o.cycle_), camera_(o.camera_), self_frame_(o.self_frame_), odometry_(o.odometry_),
      measurement_(o.measurement_), heard_(o.heard_), players_(o.players_) {
  trackers_.reserve(o.trackers_.size());
  for (const auto& t : o.trackers_) trackers_.push_back(t->Copy());
}

WorldModel& WorldModel::operator=(const WorldModel& o) {
  if (this != &o) *this = WorldModel(o);
  return *this;
}

namespace {

// The localiser's parameters with the placement's steepness limit, which the ball and the
// landmarks share (perception.by_distance_max_steep).
LocalizerParams LocalizerFor(const WorldModel::Config& c) {
  LocalizerParams p = c.localizer;
  p.by_distance_max_steep = c.perception.by_distance_max_steep;
  return p;
}

}  // namespace

WorldModel::WorldModel(const Config& config, std::vector<std::unique_ptr<track::BallTracker>> trackers, int control)
    : config_(config), localizer_(LocalizerFor(config), config.field), trackers_(std::move(trackers)), fallback_(config.comm), control_(control) {
  KA_CHECK(!trackers_.empty());
  KA_CHECK(control_ >= 0 && control_ < num_trackers());
}

void WorldModel::Reset(const Pose2& start, double time_s) {
  camera_ = sim::ComputeCameraPose(config_.camera, {}, 0, 0);
  localizer_.Reset(start, config_.start_sd_xy_m, config_.start_sd_theta_rad);
  was_fallen_ = false;
  fell_back_ = false;
  getting_up_ = false;
  back_shifted_ = false;
  self_frame_ = Frame2(localizer_.pose());
  for (auto& t : trackers_) t->Reset();
  time_s_ = time_s;
  last_seen_s_ = -1e9;
  last_heard_s_ = -1e9;
  players_.clear();
  measurement_.reset();
  heard_.reset();
}

void WorldModel::Update(const sim::Percepts& p) {
  time_s_ = p.time_s;
  cycle_ = p.cycle;
  measurement_.reset();
  heard_.reset();

  // a fall and the motion that follows it (its get-up, busy past the fallen flag)
  if (p.fallen && !was_fallen_) {
    fell_back_ = p.torso.pitch_rad < 0;
    getting_up_ = true;
    back_shifted_ = false;
  }
  if (!p.fallen && !p.motion_busy) getting_up_ = false;
  const PerceptionParams& pp = config_.perception;
  // on its feet while getting up: the legs' height under the torso known, and the torso tilted from
  // upright (by the IMU estimate; its cosine is cos roll cos pitch) less than the limit
  const bool on_feet = getting_up_ && pp.lying_camera && pp.feet_camera && p.torso_height_m >= 0 &&
                       std::cos(p.torso.roll_rad) * std::cos(p.torso.pitch_rad) > std::cos(pp.feet_camera_max_tilt_deg * kDegToRad);
  // the back get-up's feet land behind where it stood: the body's belief moves back once, the
  // first cycle on its feet, with the trackers' frame
  sim::Odometry odo = p.odometry;
  if (on_feet && fell_back_ && !back_shifted_) {
    odo.dx_m -= pp.feet_camera_back_shift_m;
    back_shifted_ = true;
  }
  odometry_ = odo;

  // self: odometry, then landmarks seen with the camera pose the agent believes
  // the believed camera pose, needed to place what the camera saw (head control
  // between frames uses the last one's height)
  if (p.has_vision) {
    if (on_feet) {
      camera_ = sim::ComputeLyingCameraPose(config_.camera, p.torso, p.neck_yaw_rad, p.neck_pitch_rad, 0.0, p.torso_height_m);
    } else if (p.fallen && pp.lying_camera) {
      const bool back = p.torso.pitch_rad < 0;
      camera_ = sim::ComputeLyingCameraPose(config_.camera, p.torso, p.neck_yaw_rad, p.neck_pitch_rad,
                                            back ? pp.lying_back_offset_m : pp.lying_front_offset_m,
                                            back ? pp.lying_back_height_m : pp.lying_front_height_m);
    } else {
      camera_ = sim::ComputeCameraPose(config_.camera, p.torso, p.neck_yaw_rad, p.neck_pitch_rad);
    }
  }
  if (config_.localize) {
    // up again after a fall: where it now is and faces is less certain than odometry says
    const LocalizerParams& lp = config_.localizer;
    if (was_fallen_ && !p.fallen && (lp.fall_sd_xy_m > 0 || lp.fall_sd_theta_rad > 0))
      localizer_.Inflate(lp.fall_sd_xy_m, lp.fall_sd_theta_rad);
    localizer_.Predict(odo);
    if (p.has_vision && (lp.landmarks_while_fallen || !p.fallen) && (lp.landmarks_while_busy || !p.motion_busy))
      localizer_.Correct(p.vision, camera_);
  }
  was_fallen_ = p.fallen;
  self_frame_ = Frame2(localizer_.pose());

  // trackers move with the torso frame every cycle
  const track::Motion motion{odo.dx_m, odo.dy_m, odo.dtheta_rad};
  for (auto& t : trackers_) t->Predict(motion, config_.cycle_s);

  // the ball percept, turned into the torso frame with the believed camera pose
  if (p.has_vision && p.vision.ball && (pp.ball_while_fallen || !p.fallen)) {
    const Spherical sph = sim::ToSpherical(*p.vision.ball);
    const Vec3 w = pp.ball_by_distance ? sim::CameraToWalkAtHeight(camera_, sph, config_.ball_radius_m, pp.by_distance_max_steep)
                                       : sim::CameraToWalk(camera_, sph);
    const track::BallMeasurement z = MakeBallMeasurement({w.x, w.y}, odo, config_.perception, config_.cycle_s, p.fallen);
    measurement_ = z;
    last_seen_s_ = time_s_;
    for (auto& t : trackers_) t->Update(z);
  } else {
    UseHeard(p);
  }
  if (p.has_vision) UpdatePlayers(p.vision);
}

void WorldModel::UseHeard(const sim::Percepts& p) {
  // the paper's fallback: a teammate's ball replaces the percept after 3 s unseen
  for (const auto& m : p.heard) {
    if (m.self || !m.teammate) continue;
    auto decoded = track::DecodeBall(m.text);
    if (!decoded.ok()) continue;
    const double age_s = static_cast<double>(track::CyclesSince(decoded->cycle, cycle_)) * config_.cycle_s;
    if (!fallback_.UseHeard(time_s_ - last_seen_s_, *decoded, age_s)) continue;
    const track::BallMeasurement z =
        track::HeardToMeasurement(*decoded, age_s, self(), config_.rolling_decay_per_s, config_.comm.heard_sigma_m);
    measurement_ = z;
    heard_ = Heard{*decoded, age_s};
    last_heard_s_ = time_s_;
    for (auto& t : trackers_) t->Update(z);
    return;
  }
}

void WorldModel::UpdatePlayers(const sim::VisionFrame& v) {
  for (const auto& pl : v.players) {
    // position from the head if seen, else the mean of the seen parts
    Vec2 sum;
    int n = 0;
    for (const auto& part : pl.parts) {
      const Vec3 w = sim::CameraToWalk(camera_, sim::ToSpherical(part.polar));
      if (part.part == sim::BodyPart::kHead) {
        sum = {w.x, w.y};
        n = 1;
        break;
      }
      sum += Vec2{w.x, w.y};
      ++n;
    }
    if (n == 0) continue;
    const Vec2 g = self_frame_.ToGlobal(sum / n);
    auto it = std::find_if(players_.begin(), players_.end(),
                           [&](const PlayerBelief& b) { return b.teammate == pl.teammate && b.unum == pl.unum; });
    if (it == players_.end()) {
      players_.push_back({pl.teammate, pl.unum, g, time_s_});
    } else {
      it->pos = g;
      it->time_s = time_s_;
    }
  }
  std::erase_if(players_, [&](const PlayerBelief& b) { return time_s_ - b.time_s > config_.perception.player_timeout_s; });
}

bool WorldModel::ball_known() const { return trackers_[control_]->Estimate().valid; }
Vec2 WorldModel::ball_local() const { return trackers_[control_]->Estimate().pos_m; }
Vec2 WorldModel::ball() const { return self_frame_.ToGlobal(ball_local()); }
Vec2 WorldModel::ball_velocity() const { return self_frame_.RotateToGlobal(trackers_[control_]->Estimate().vel_mps); }
Vec2 WorldModel::ball_global(int k) const { return self_frame_.ToGlobal(trackers_[k]->Estimate().pos_m); }

std::optional<std::string> WorldModel::SayMessage() const {
  if (time_since_ball_seen() > config_.perception.say_max_age_s || !ball_known()) return std::nullopt;
  track::CommBall b;
  b.valid = true;
  b.pos_m = ball();
  b.vel_mps = ball_velocity();
  b.cycle = cycle_;
  auto text = track::EncodeBall(b);
  if (!text.ok()) return std::nullopt;
  return *text;
}

}  // namespace ka::agent
