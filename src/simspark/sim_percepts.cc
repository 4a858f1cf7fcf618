#include "simspark/sim_percepts.h"

#include <cmath>

namespace ka::simspark {

namespace {
constexpr double kGravity = 9.81;  // m/s^2, SimSpark's world gravity (simspark-facts.md §2.1)
}

Status PerceptOptions::Validate() const {
  if (!(accel_tolerance_mps2 > 0 && accel_tolerance_mps2 < kGravity))
    return Status::Error("simspark.accel_tolerance_mps2 must be in (0, 9.81)");
  return Status::Ok();
}

void Describe(PerceptOptions& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "simspark");
  r.Add("tilt_from_accelerometer", &p.tilt_from_accelerometer,
        "estimate torso roll/pitch from ACC (else an upright torso)", "ours: off for a standing robot");
  r.Add("accel_tolerance_mps2", &p.accel_tolerance_mps2, "m/s^2",
        "use ACC for tilt only when its magnitude is this close to g", "ours", {0.01, 9.8});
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
