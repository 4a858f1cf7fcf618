#include "simspark/sim_percepts.h"

#include <cmath>

namespace ka::simspark {

namespace {
constexpr double kGravity = 9.81;  // m/s^2, SimSpark's world gravity (simspark-facts.md §2.1)
}

Status PerceptOptions::Validate() const {
  if (!(accel_tolerance_mps2 > 0 && accel_tolerance_mps2 < kGravity))
    return Status::Error("simspark.accel_tolerance_mps2 must be in (0, 9.81)");
  if (!(field_length_m > 0 && field_width_m > 0 && goal_width_m > 0 && goal_width_m < field_width_m && goal_height_m > 0))
    return Status::Error("simspark.field_* and simspark.goal_* must be positive, the goal narrower than the field");
  if (!(max_landmark_distance_m > 0)) return Status::Error("simspark.max_landmark_distance_m must be positive");
  if (!(fall_sd_xy_m >= 0 && fall_sd_theta_rad >= 0)) return Status::Error("simspark.fall_sd_* must not be negative");
  return Status::Ok();
}

void Describe(PerceptOptions& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "simspark");
  r.Add("tilt_from_accelerometer", &p.tilt_from_accelerometer,
        "estimate torso roll/pitch from ACC (else an upright torso)", "ours: off for a standing robot");
  r.Add("accel_tolerance_mps2", &p.accel_tolerance_mps2, "m/s^2",
        "use ACC for tilt only when its magnitude is this close to g", "ours", {0.01, 9.8});
  r.Add("field_length_m", &p.field_length_m, "m", "the live server's field length: the live agent's landmarks",
        "rcssserver3d 0.7.2 naosoccersim.rb FieldLength", {1, 200});
  r.Add("field_width_m", &p.field_width_m, "m", "the live server's field width", "rcssserver3d 0.7.2 naosoccersim.rb FieldWidth", {1, 200});
  r.Add("goal_width_m", &p.goal_width_m, "m", "the live server's goal width (goal-post landmarks)", "rcssserver3d 0.7.2 naosoccersim.rb GoalWidth",
        {0.1, 50});
  r.Add("goal_height_m", &p.goal_height_m, "m", "the live server's goal height (the posts' tops, landmarks)",
        "rcssserver3d 0.7.2 naosoccersim.rb GoalHeight", {0.1, 10});
  r.Add("max_landmark_distance_m", &p.max_landmark_distance_m, "m", "the live agent localises with landmarks up to this far",
        "ours, after live soccer runs on rcssserver3d 0.7.2: at 12 m it saw none and drifted 0.7 m (docs/simspark.md)", {1, 100});
  r.Add("fall_sd_xy_m", &p.fall_sd_xy_m, "m", "the live agent's position sd after a fall, at least (localizer.fall_sd_xy_m)",
        "ours, after live soccer runs on rcssserver3d 0.7.2 (docs/simspark.md)", {0, 10});
  r.Add("fall_sd_theta_rad", &p.fall_sd_theta_rad, "rad", "the live agent's heading sd after a fall, at least (localizer.fall_sd_theta_rad)",
        "ours, after live soccer runs on rcssserver3d 0.7.2 (docs/simspark.md)", {0, 4});
  r.Add("landmarks_while_fallen", &p.landmarks_while_fallen, "the live agent corrects its pose with landmarks seen while fallen",
        "ours: off, a lying robot's camera is not where its torso estimate puts it");
  r.Add("ball_while_fallen", &p.ball_while_fallen, "the live agent's trackers take the ball seen while lying",
        "ours: on; off (the embedded robot sees nothing lying) gave 0.121 / 0.093 m against 0.113 / 0.076 on rcssserver3d 0.7.2, seeds 1-5 (docs/calibration.md)");
  r.Add("relocalize", &p.relocalize, "the live agent solves its pose anew from two landmarks after a fall or a run of gated frames",
        "ours, after live soccer runs on rcssserver3d 0.7.2: get-ups left beliefs 1-2 m and up to 180 deg off (docs/calibration.md)");
  r.Add("landmarks_while_busy", &p.landmarks_while_busy, "the live agent corrects its pose with landmarks seen while a kick or a get-up runs",
        "ours, after live soccer runs on rcssserver3d 0.7.2: off, landmarks taken during the get-up moved the belief 1 m off (docs/calibration.md)");
  r.Add("unreported_turn", &p.unreported_turn,
        "the live agent's torso orientation carries the turn its odometry has not reported yet (a kick's, a fall's), from the gyro",
        "measured on rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace, the believed camera's axis 24 deg off the monitor's head while lying without it (seeds 1-10), 2.8 deg with it (seeds 1-5; scripts/trace-stats.py camera) (docs/calibration.md, 0.6.5); was off");
}

sim::TorsoOrientation TiltFromAccelerometer(Vec3 a) {
  // the up direction in the torso frame is (-sin p, sin r cos p, cos r cos p)
  sim::TorsoOrientation t;
  const double n = Norm(a);
  if (!(n > 0)) return t;
  const Vec3 u = a * (1.0 / n);
  t.pitch_rad = Atan2(-u.x, std::hypot(u.y, u.z));
  t.roll_rad = Atan2(u.y, u.z);
  return t;
}

void ToPercepts(const AgentMessage& m, std::string_view own_team, const PerceptOptions& opt, sim::Percepts* p) {
  // time, play mode, neck angles
  if (m.now_s) p->time_s = *m.now_s;
  if (m.game_state) p->play_mode = ToSimPlayMode(m.game_state->play_mode);
  if (m.has_joint(kNeckYaw)) p->neck_yaw_rad = m.joint_deg[kNeckYaw] * kDegToRad;
  if (m.has_joint(kNeckPitch)) p->neck_pitch_rad = m.joint_deg[kNeckPitch] * kDegToRad;
  p->odometry = {};
  p->motion_busy = false;

  // torso orientation: upright, or tilt from a resting accelerometer
  p->torso = {};
  p->fallen = false;
  if (m.acc_mps2) {
    const Vec3 a = FromServerTorsoFrame(*m.acc_mps2);
    const bool resting = std::abs(Norm(a) - kGravity) < opt.accel_tolerance_mps2;
    if (resting) {
      const sim::TorsoOrientation tilt = TiltFromAccelerometer(a);
      // lying: the torso's up axis more than 60 degrees from vertical
      p->fallen = a.z < kGravity * 0.5;
      if (opt.tilt_from_accelerometer) p->torso = tilt;
    }
  }

  // vision
  p->has_vision = m.has_see;
  p->vision.Clear();
  if (m.has_see) {
    p->vision.ball = m.see.ball;
    p->vision.landmarks = m.see.landmarks;
    for (int i = 0; i < m.see.num_players; ++i) {
      const SeenPlayer& sp = m.see.players[static_cast<std::size_t>(i)];
      sim::PlayerPercept pp;
      pp.teammate = sp.team == own_team;
      pp.unum = sp.unum;
      pp.parts = sp.parts;
      p->vision.players.push_back(std::move(pp));
    }
  }

  // hearing; the 0.6.5 form has no team label: counted as a teammate
  p->heard.clear();
  for (int i = 0; i < m.num_hear; ++i) {
    const HearMsg& h = m.hear[static_cast<std::size_t>(i)];
    sim::HeardMessage hm;
    hm.time_s = h.time_s;
    hm.self = h.self;
    hm.teammate = h.self || h.team.empty() || h.team == own_team;
    hm.direction_rad = h.direction_deg * kDegToRad;
    hm.text = h.text;
    p->heard.push_back(std::move(hm));
  }
}

Vec3 HeadPolarToTorso(const sim::Polar& polar, double neck_yaw_rad, double neck_pitch_rad,
                      const sim::TorsoOrientation& torso, const sim::CameraGeometry& geometry) {
  const sim::CameraPose cam = sim::ComputeCameraPose(geometry, torso, neck_yaw_rad, neck_pitch_rad);
  return sim::CameraToWalk(cam, sim::ToSpherical(polar));
}

}  // namespace ka::simspark
