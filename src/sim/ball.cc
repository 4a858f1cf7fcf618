#include "sim/ball.h"

#include <cmath>
#include <string>

namespace ka::sim {
namespace {

// tolerance for "at rest height" (m): well below any motion of one cycle
constexpr double kGroundTolM = 1e-9;
// impacts handled within one step before the rest is put on the ground
constexpr int kMaxImpactsPerStep = 8;

// (1 - exp(-c t)) / c, the distance factor of an exponentially decaying
// speed; t when c is 0
double DecayIntegral(double c, double t) {
  if (c * t < 1e-12) return t;
  return -std::expm1(-c * t) / c;
}

// (t - DecayIntegral(c, t)) / c, the displacement factor of a constant
// acceleration under linear drag; t^2 / 2 when c is 0
double DriftIntegral(double c, double t) {
  const double x = c * t;
  if (x < 1e-4) return t * t * (0.5 - x / 6.0 + x * x / 24.0);
  return (t - DecayIntegral(c, t)) / c;
}

// flight under gravity and linear drag for t seconds, exact
struct Flight {
  double c;  // 1/s, drag per mass
  double g;  // m/s^2
  Vec3 Pos(const BallState& b, double t) const {
    const double f = DecayIntegral(c, t);
    return b.pos + b.vel * f - Vec3{0, 0, g} * DriftIntegral(c, t);
  }
  double Z(const BallState& b, double t) const {
    return b.pos.z + b.vel.z * DecayIntegral(c, t) - g * DriftIntegral(c, t);
  }
  // dz/dt at time t
  double Vz(const BallState& b, double t) const {
    const double e = std::exp(-c * t);
    return b.vel.z * e - g * DecayIntegral(c, t);
  }
  void Advance(BallState& b, double t) const {
    const double e = std::exp(-c * t);
    const double fall = g * DecayIntegral(c, t);
    b.pos = Pos(b, t);
    b.vel = b.vel * e;
    b.vel.z -= fall;
  }
};

// time of the top of the flight for an upward speed vz > 0
double ApexTime(double c, double g, double vz) {
  const double x = c * vz / g;
  if (x < 1e-10) return vz / g;
  return std::log1p(x) / c;
}

// the time in [lo, hi] at which the falling ball's centre reaches `rest`,
// given z(lo) > rest >= z(hi) and z decreasing and concave on [lo, hi]
double ImpactTime(const Flight& f, const BallState& b, double rest, double lo, double hi) {
  // Newton from the right end converges monotonically for a concave z;
  // bisection guards against rounding
  double t = hi;
  for (int i = 0; i < 60; ++i) {
    const double h = f.Z(b, t) - rest;
    if (h > 0) lo = t; else hi = t;
    const double v = f.Vz(b, t);
    double next = (v < 0) ? t - h / v : 0.5 * (lo + hi);
    if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - t) < 1e-14 || hi - lo < 1e-14) break;
    t = next;
  }
  return hi;
}

// a spinless ball touching the ground starts to roll
void StartRolling(BallState& b, const BallParams& p) {
  if (!b.sliding) return;
  b.vel.x *= p.rolling_ratio;
  b.vel.y *= p.rolling_ratio;
  b.sliding = false;
}

// rolling on the ground for t seconds: exponential speed decay, then a stop
void Roll(BallState& b, const BallParams& p, double t) {
  // the ball sits at its rest height with no vertical motion
  b.pos.z = p.rest_height_m;
  b.vel.z = 0;
  StartRolling(b, p);
  // exact exponential decay of the horizontal speed
  const double k = p.rolling_decay_per_s;
  const double f = DecayIntegral(k, t);
  b.pos.x += b.vel.x * f;
  b.pos.y += b.vel.y * f;
  const double e = std::exp(-k * t);
  b.vel.x *= e;
  b.vel.y *= e;
  // stop below the auto-disable speed
  if (b.vel.x * b.vel.x + b.vel.y * b.vel.y < p.stop_speed_mps * p.stop_speed_mps) {
    b.vel.x = 0;
    b.vel.y = 0;
  }
}

Status CheckPositive(double v, const char* key) {
  if (std::isfinite(v) && v > 0) return Status::Ok();
  return Status::Error(std::string("ball.") + key + " must be a positive finite number");
}

}  // namespace

Status Validate(const BallParams& p) {
  KA_RETURN_IF_ERROR(CheckPositive(p.radius_m, "radius_m"));
  KA_RETURN_IF_ERROR(CheckPositive(p.mass_kg, "mass_kg"));
  KA_RETURN_IF_ERROR(CheckPositive(p.gravity_mps2, "gravity_mps2"));
  KA_RETURN_IF_ERROR(CheckPositive(p.rest_height_m, "rest_height_m"));
  if (!(p.air_drag_nspm >= 0 && std::isfinite(p.air_drag_nspm)))
    return Status::Error("ball.air_drag_nspm must be >= 0");
  if (!(p.restitution >= 0 && p.restitution < 1)) return Status::Error("ball.restitution must be in [0, 1)");
  if (!(p.min_bounce_speed_mps >= 0 && std::isfinite(p.min_bounce_speed_mps)))
    return Status::Error("ball.min_bounce_speed_mps must be >= 0");
  if (!(p.rolling_ratio > 0 && p.rolling_ratio <= 1)) return Status::Error("ball.rolling_ratio must be in (0, 1]");
  if (!(p.rolling_decay_per_s >= 0 && std::isfinite(p.rolling_decay_per_s)))
    return Status::Error("ball.rolling_decay_per_s must be >= 0");
  if (!(p.stop_speed_mps >= 0 && std::isfinite(p.stop_speed_mps)))
    return Status::Error("ball.stop_speed_mps must be >= 0");
  if (p.rest_height_m > p.radius_m) return Status::Error("ball.rest_height_m must not exceed ball.radius_m");
  return Status::Ok();
}

void Describe(BallParams& p, ParamRegistry& r) {
  ParamRegistry::Scope scope(r, "ball");
  r.Add("radius_m", &p.radius_m, "m", "ball radius", "SimSpark ball.rsg (simspark-facts.md 4.1)", {0.001, 1});
  r.Add("mass_kg", &p.mass_kg, "kg", "ball mass", "SimSpark ball.rsg (simspark-facts.md 4.1)", {1e-4, 10});
  r.Add("gravity_mps2", &p.gravity_mps2, "m/s^2", "gravitational acceleration", "SimSpark spark.rb (simspark-facts.md 2.1)",
        {0.1, 100});
  r.Add("air_drag_nspm", &p.air_drag_nspm, "N s/m", "linear drag force per unit speed in flight",
        "SimSpark ball.rsg DragController (simspark-facts.md 4.1)", {0, 10});
  r.Add("restitution", &p.restitution, "1", "effective vertical restitution of a bounce",
        "fit to the measured 1 m drop (simspark-measured.md, testdata/ball/ball_drop_1m*.tsv)", {0, 0.999});
  r.Add("min_bounce_speed_mps", &p.min_bounce_speed_mps, "m/s", "slower impacts do not bounce",
        "SimSpark ball contact handler (simspark-facts.md 4.1)", {0, 100});
  r.Add("rolling_ratio", &p.rolling_ratio, "1", "speed kept when a spinless ball starts to roll",
        "measured (simspark-measured.md); 5/7 for a solid sphere", {0.01, 1});
  r.Add("rolling_decay_per_s", &p.rolling_decay_per_s, "1/s", "exponential decay rate of the rolling speed",
        "measured (simspark-measured.md)", {0, 100});
  r.Add("rest_height_m", &p.rest_height_m, "m", "ball centre height when resting on the ground",
        "measured (simspark-measured.md)", {0.001, 1});
  r.Add("stop_speed_mps", &p.stop_speed_mps, "m/s", "a rolling ball slower than this stops",
        "ODE auto-disable 0.01 rad/s times the radius (simspark-facts.md 2.1)", {0, 1});
}

bool BallOnGround(const BallState& b, const BallParams& p) {
  return b.pos.z <= p.rest_height_m + kGroundTolM && b.vel.z <= 0;
}

void SetBallVelocity(BallState& b, Vec3 vel) {
  b.vel = vel;
  b.sliding = true;
}

void StepBall(BallState& b, const BallParams& p, double dt_s) {
  KA_CHECK(dt_s >= 0);
  const Flight flight{p.air_drag_nspm / p.mass_kg, p.gravity_mps2};
  const double rest = p.rest_height_m;
  double left = dt_s;
  // a ball pushed into the ground is put back on its surface
  if (b.pos.z < rest) b.pos.z = rest;
  for (int impacts = 0; left > 0;) {
    // on (or pushed into) the ground and not leaving it
    if (b.pos.z <= rest + kGroundTolM && b.vel.z <= 0) {
      b.pos.z = rest;
      if (b.vel.z < -p.min_bounce_speed_mps && impacts < kMaxImpactsPerStep) {
        // driven into the ground fast: bounce
        ++impacts;
        StartRolling(b, p);
        b.vel.z = -b.vel.z * p.restitution;
        continue;
      }
      Roll(b, p, left);
      return;
    }
    // in flight: done if the ball stays above the ground for the whole step
    // (z is concave, so above at both ends means above in between)
    const double t_top = b.vel.z > 0 ? ApexTime(flight.c, flight.g, b.vel.z) : 0.0;
    if (t_top >= left || flight.Z(b, left) > rest) {
      flight.Advance(b, left);
      return;
    }
    if (flight.Z(b, t_top) <= rest + kGroundTolM) {
      // too slow to leave the ground at all: it stays down
      b.vel.z = 0;
      continue;
    }
    // fly to the impact; the ground branch above bounces or lands it
    const double t = ImpactTime(flight, b, rest, t_top, left);
    flight.Advance(b, t);
    b.pos.z = rest;
    left -= t;
    if (b.vel.z > 0) b.vel.z = 0;
  }
}

}  // namespace ka::sim
