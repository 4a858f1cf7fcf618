#include "track/synthetic.h"

#include <algorithm>
#include <cmath>

#include "track/common.h"

namespace ka::track {

std::vector<SyntheticStep> MakeSynthetic(const SyntheticParams& p, Rng& rng) {
  std::vector<SyntheticStep> out;
  out.reserve(static_cast<std::size_t>(p.cycles));
  Pose2 robot;
  Vec2 ball = p.ball_start_m, vel = p.ball_vel_mps;
  const double b = std::exp(-p.decay_per_s * p.dt_s);
  const double a = p.decay_per_s > 0 ? -std::expm1(-p.decay_per_s * p.dt_s) / p.decay_per_s : p.dt_s;
  const int kick_every = p.kick_interval_s > 0 ? static_cast<int>(std::lround(p.kick_interval_s / p.dt_s)) : 0;

  for (int i = 0; i < p.cycles; ++i) {
    SyntheticStep st;
    // the robot walks one cycle along its arc
    st.motion = {p.robot_speed_mps * p.dt_s, 0.0, p.robot_turn_radps * p.dt_s};
    robot = Compose(robot, Pose2{{st.motion.dx_m, st.motion.dy_m}, st.motion.dtheta_rad});

    // a kick sends the ball to roll out at a random point near the robot:
    // an exponential decay rolls v0 / k in total
    if (kick_every > 0 && i > 0 && i % kick_every == 0) {
      const Vec2 target = robot.p + FromPolar(rng.Uniform(0.5, p.kick_reach_m), rng.Uniform(-kPi, kPi));
      vel = (target - ball) * p.decay_per_s;
    }
    // the ball rolls one cycle
    ball += vel * a;
    vel *= b;

    // the truth in the torso frame
    st.truth_pos_m = ToLocal(robot, ball);
    st.truth_vel_mps = Rotate(vel, -robot.theta);

    // a camera frame every vision_interval cycles, noise in polar form
    if (i % p.vision_interval == 0) {
      const double r = Norm(st.truth_pos_m);
      const double sr = std::max(p.range_sigma_frac * r, p.range_sigma_min_m);
      const double sc = std::hypot(r * p.angle_sigma_rad, p.extra_sigma_m);
      Vec2 z = st.truth_pos_m;
      if (p.noise) {
        const double bearing = Heading(z) + rng.Normal(0, p.angle_sigma_rad);
        const double range = r + rng.Normal(0, sr);
        z = FromPolar(range, bearing) + Vec2{rng.Normal(0, p.extra_sigma_m), rng.Normal(0, p.extra_sigma_m)};
      }
      st.seen = true;
      st.z = MakeBallMeasurement(z, std::hypot(sr, p.extra_sigma_m), sc);
    }
    out.push_back(st);
  }
  return out;
}

}  // namespace ka::track
