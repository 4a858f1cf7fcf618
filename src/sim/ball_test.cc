#include "sim/ball.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/rng.h"

namespace ka::sim {
namespace {

constexpr double kDt = 0.02;  // s, the server's cycle

// One recorded ball trajectory (monitor ground truth, one row per cycle).
struct Track {
  std::vector<double> t, x, z;
};

Track ReadTrack(const std::string& name) {
  Track tr;
  std::ifstream in(std::string(KA_TESTDATA_DIR) + "/ball/" + name);
  EXPECT_TRUE(in.good()) << "cannot read testdata/ball/" << name;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    double t, x, y, z;
    row >> t >> x >> y >> z;
    tr.t.push_back(t);
    tr.x.push_back(x);
    tr.z.push_back(z);
  }
  return tr;
}

// index of the last row before the ball was set moving
std::size_t StartIndex(const Track& tr) {
  for (std::size_t i = 1; i < tr.x.size(); ++i)
    if (tr.x[i] != tr.x[i - 1] || tr.z[i] != tr.z[i - 1]) return i - 1;
  return 0;
}

// positions of a simulated roll, one per cycle from the start
std::vector<double> SimulateRoll(const BallParams& p, double v0, int cycles) {
  BallState b;
  b.pos = {0, 0, p.rest_height_m};
  SetBallVelocity(b, {v0, 0, 0});
  std::vector<double> x{b.pos.x};
  for (int i = 0; i < cycles; ++i) {
    StepBall(b, p, kDt);
    x.push_back(b.pos.x);
  }
  return x;
}

// least-squares fit of log(per-cycle displacement) against time, over the
// cycles [from, to): returns the decay rate k and the speed at t = 0
struct ExpFit {
  double k = 0;
  double v_at_zero = 0;
};
ExpFit FitDecay(const std::vector<double>& x, int from, int to) {
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (int i = from; i < to; ++i) {
    const double v = (x[i + 1] - x[i]) / kDt;
    const double t = (i + 0.5) * kDt;  // the displacement is the speed at mid-cycle
    const double y = std::log(v);
    n += 1, st += t, sy += y, stt += t * t, sty += t * y;
  }
  const double slope = (n * sty - st * sy) / (n * stt - st * st);
  const double icpt = (sy - slope * st) / n;
  return {-slope, std::exp(icpt)};
}

// the highest point of each flight after the first impact
std::vector<double> Apexes(const std::vector<double>& z) {
  std::vector<double> out;
  bool rising = false;
  double top = 0;
  for (std::size_t i = 1; i < z.size(); ++i) {
    if (z[i] > z[i - 1] + 1e-7) {
      rising = true;
      top = z[i];
    } else if (z[i] < z[i - 1] - 1e-7 && rising) {
      out.push_back(top);
      rising = false;
    }
  }
  return out;
}

struct RollCase {
  double v0;          // m/s, set speed
  const char* file;   // recording
  double distance_m;  // simspark-measured.md table
  double slow_s;      // simspark-measured.md: time until v < 0.01 m/s
};
const RollCase kRolls[] = {{0.5, "ball_roll_v0.5.tsv", 0.338, 3.4},
                           {1, "ball_roll_v1.tsv", 0.677, 4.0},
                           {2, "ball_roll_v2.tsv", 1.354, 4.7},
                           {3, "ball_roll_v3.tsv", 2.031, 5.1},
                           {5, "ball_roll_v5.tsv", 3.385, 5.5}};

TEST(Ball, DefaultsAreValid) { EXPECT_TRUE(Validate(BallParams{}).ok()); }

TEST(Ball, ValidateNamesTheBadField) {
  BallParams p;
  p.restitution = 1.2;
  const Status s = Validate(p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("ball.restitution"), std::string::npos) << s.message();
  p = {};
  p.rest_height_m = 0.05;  // above the radius
  EXPECT_FALSE(Validate(p).ok());
  p = {};
  p.mass_kg = 0;
  EXPECT_FALSE(Validate(p).ok());
}

TEST(Ball, DescribeRegistersEveryFieldUnderBall) {
  BallParams p;
  ParamRegistry r;
  Describe(p, r);
  EXPECT_EQ(r.entries().size(), 10u);
  for (const auto& e : r.entries()) {
    EXPECT_EQ(e.key.rfind("ball.", 0), 0u) << e.key;
    EXPECT_FALSE(e.unit.empty()) << e.key;
    EXPECT_FALSE(e.source.empty()) << e.key;
  }
  ASSERT_TRUE(r.Set("ball.rolling_decay_per_s", "2").ok());
  EXPECT_EQ(p.rolling_decay_per_s, 2.0);
  EXPECT_FALSE(r.Set("ball.restitution", "1.5").ok());
}

TEST(Ball, RollingDistancesMatchTheRealServer) {
  const BallParams p;
  for (const RollCase& c : kRolls) {
    const Track tr = ReadTrack(c.file);
    ASSERT_GT(tr.x.size(), 100u);
    const double recorded = tr.x.back() - tr.x[StartIndex(tr)];
    const std::vector<double> x = SimulateRoll(p, c.v0, 1000);
    const double simulated = x.back() - x.front();
    std::printf("[ball] roll v0=%.1f  distance: table %.3f  recorded %.4f  simulated %.4f m\n", c.v0, c.distance_m,
                recorded, simulated);
    EXPECT_NEAR(simulated, recorded, 0.05 * recorded) << c.file;
    EXPECT_NEAR(simulated, c.distance_m, 0.05 * c.distance_m) << c.file;
  }
}

TEST(Ball, TimeUntilSlowAndStopMatchTheRealServer) {
  const BallParams p;
  for (const RollCase& c : kRolls) {
    BallState b;
    SetBallVelocity(b, {0, -c.v0, 0});  // direction does not matter
    double t = 0, slow = -1;
    while (b.vel.y != 0 && t < 30) {
      StepBall(b, p, kDt);
      t += kDt;
      if (slow < 0 && std::abs(b.vel.y) < 0.01) slow = t;
    }
    std::printf("[ball] roll v0=%.1f  time to v<0.01: table %.1f  simulated %.2f s; stopped after %.2f s\n", c.v0,
                c.slow_s, slow, t);
    EXPECT_NEAR(slow, c.slow_s, 0.1) << c.v0;
    // it does stop, a couple of seconds later (the server's auto-disable)
    EXPECT_LT(t, 12.0);
    EXPECT_GT(t, slow + 1.0);
    EXPECT_EQ(b.vel.x, 0.0);
  }
}

TEST(Ball, DecayRateAndFirstCycleLossMatchTheRecordings) {
  const BallParams p;
  for (const RollCase& c : kRolls) {
    const Track tr = ReadTrack(c.file);
    const std::size_t i0 = StartIndex(tr);
    const std::vector<double> rec(tr.x.begin() + static_cast<long>(i0), tr.x.end());
    // fit after the ball has settled into the ground (10 cycles), for 2 s
    const ExpFit real = FitDecay(rec, 10, 110);
    const ExpFit sim = FitDecay(SimulateRoll(p, c.v0, 200), 10, 110);
    std::printf("[ball] roll v0=%.1f  decay k: recorded %.4f simulated %.4f /s;  v(0)/v0: recorded %.4f simulated %.4f\n",
                c.v0, real.k, sim.k, real.v_at_zero / c.v0, sim.v_at_zero / c.v0);
    EXPECT_NEAR(sim.k, real.k, 0.01 * real.k);
    EXPECT_NEAR(real.k, 1.0616, 0.02 * 1.0616);  // the recordings give simspark-measured.md's value
    EXPECT_NEAR(sim.v_at_zero / c.v0, real.v_at_zero / c.v0, 0.01);
  }
}

TEST(Ball, SpinlessStartLosesSpeedOnceThenDecaysExponentially) {
  const BallParams p;
  BallState b;
  SetBallVelocity(b, {2, 0, 0});
  StepBall(b, p, kDt);
  EXPECT_FALSE(b.sliding);
  EXPECT_NEAR(b.vel.x, 2 * p.rolling_ratio * std::exp(-p.rolling_decay_per_s * kDt), 1e-12);
  const double v1 = b.vel.x;
  StepBall(b, p, kDt);
  EXPECT_NEAR(b.vel.x, v1 * std::exp(-p.rolling_decay_per_s * kDt), 1e-12);
  // a push (velocity changed without SetBallVelocity) keeps its speed
  BallState pushed;
  pushed.vel = {2, 0, 0};
  StepBall(pushed, p, kDt);
  EXPECT_NEAR(pushed.vel.x, 2 * std::exp(-p.rolling_decay_per_s * kDt), 1e-12);
}

TEST(Ball, RestsAtTheMeasuredHeight) {
  const BallParams p;
  BallState b;
  b.pos = {1, 2, 0.3};
  for (int i = 0; i < 200; ++i) StepBall(b, p, kDt);
  EXPECT_EQ(b.pos.z, 0.04027);
  EXPECT_EQ(b.vel.z, 0.0);
  EXPECT_TRUE(BallOnGround(b, p));
  // rolling stays at that height
  SetBallVelocity(b, {1, 1, 0});
  for (int i = 0; i < 50; ++i) {
    StepBall(b, p, kDt);
    EXPECT_EQ(b.pos.z, 0.04027);
  }
}

TEST(Ball, BounceApexesOfAOneMetreDropMatchTheRealServer) {
  const BallParams p;
  const double table[] = {0.387, 0.187, 0.0995, 0.064};  // simspark-measured.md
  const Track a = ReadTrack("ball_drop_1m.tsv");
  const Track bb = ReadTrack("ball_drop_1m_b.tsv");
  const std::vector<double> rec_a = Apexes({a.z.begin() + static_cast<long>(StartIndex(a)) + 1, a.z.end()});
  const std::vector<double> rec_b = Apexes({bb.z.begin() + static_cast<long>(StartIndex(bb)) + 1, bb.z.end()});
  // simulate the same drop, sampled every cycle
  BallState b;
  b.pos = {0, 0, 1.0};
  std::vector<double> z{b.pos.z};
  double landed_s = -1;
  for (int i = 1; i <= 200; ++i) {
    StepBall(b, p, kDt);
    z.push_back(b.pos.z);
    if (landed_s < 0 && BallOnGround(b, p) && b.vel.z == 0) landed_s = i * kDt;
  }
  const std::vector<double> sim = Apexes(z);
  ASSERT_EQ(rec_a.size(), 4u);
  ASSERT_EQ(rec_b.size(), 4u);
  ASSERT_EQ(sim.size(), 4u);  // bouncing stops after the 4th bounce, as on the server
  for (int i = 0; i < 4; ++i) {
    std::printf("[ball] drop 1 m apex %d: table %.4f  recorded %.4f / %.4f  simulated %.4f m\n", i + 1, table[i],
                rec_a[i], rec_b[i], sim[i]);
    EXPECT_NEAR(sim[i], table[i], 0.10 * table[i]);
    EXPECT_NEAR(sim[i], rec_a[i], 0.10 * rec_a[i]);
    EXPECT_NEAR(sim[i], rec_b[i], 0.10 * rec_b[i]);
  }
  std::printf("[ball] drop 1 m: lies on the ground after %.2f s (measured ~1.8 s)\n", landed_s);
  EXPECT_NEAR(landed_s, 1.8, 0.15);
}

// apexes of a simulated 1 m drop, sampled every cycle
std::vector<double> DropApexes(const BallParams& p) {
  BallState b;
  b.pos = {0, 0, 1.0};
  std::vector<double> z{b.pos.z};
  for (int i = 0; i < 200; ++i) {
    StepBall(b, p, kDt);
    z.push_back(b.pos.z);
  }
  return Apexes(z);
}

TEST(Ball, DefaultRestitutionIsTheLeastSquaresFitToTheRecordedDrops) {
  // the fit: the restitution whose simulated apex heights above the rest
  // height best match both recordings in the log (least squares)
  const Track a = ReadTrack("ball_drop_1m.tsv");
  const Track bb = ReadTrack("ball_drop_1m_b.tsv");
  std::vector<double> rec = Apexes({a.z.begin() + static_cast<long>(StartIndex(a)) + 1, a.z.end()});
  const std::vector<double> rec_b = Apexes({bb.z.begin() + static_cast<long>(StartIndex(bb)) + 1, bb.z.end()});
  rec.insert(rec.end(), rec_b.begin(), rec_b.end());
  ASSERT_EQ(rec.size(), 8u);
  BallParams p;
  double best_e = 0, best_err = 1e300;
  for (double e = 0.50; e <= 0.80; e += 0.001) {
    p.restitution = e;
    const std::vector<double> sim = DropApexes(p);
    if (sim.size() < 4) continue;
    double err = 0;
    for (std::size_t i = 0; i < rec.size(); ++i) {
      const double r = std::log(rec[i] - p.rest_height_m) - std::log(sim[i % 4] - p.rest_height_m);
      err += r * r;
    }
    if (err < best_err) best_err = err, best_e = e;
  }
  std::printf("[ball] restitution fit to the recorded drops: %.3f (default %.3f)\n", best_e, BallParams{}.restitution);
  EXPECT_NEAR(BallParams{}.restitution, best_e, 0.002);
  // the server's configured 0.8 would bounce far too high
  p.restitution = 0.8;
  EXPECT_GT(DropApexes(p)[0], 1.3 * 0.387);
}

TEST(Ball, SlowImpactDoesNotBounce) {
  const BallParams p;
  BallState b;
  b.pos = {0, 0, p.rest_height_m + 0.02};  // impact at ~0.63 m/s < 0.8 m/s
  for (int i = 0; i < 10; ++i) StepBall(b, p, kDt);
  EXPECT_EQ(b.pos.z, p.rest_height_m);
  EXPECT_EQ(b.vel.z, 0.0);
  // just above the threshold it does bounce
  b.pos = {0, 0, p.rest_height_m + 0.05};  // ~0.98 m/s
  b.vel = {};
  bool went_up = false;
  for (int i = 0; i < 20; ++i) {
    StepBall(b, p, kDt);
    went_up = went_up || b.vel.z > 0;
  }
  EXPECT_TRUE(went_up);
}

TEST(Ball, FlightIsExactProjectileMotionWithoutDrag) {
  BallParams p;
  p.air_drag_nspm = 0;
  BallState b;
  b.pos = {0, 0, 5};
  b.vel = {3, -1, 4};
  for (int i = 0; i < 50; ++i) StepBall(b, p, kDt);
  const double t = 50 * kDt;
  EXPECT_NEAR(b.pos.x, 3 * t, 1e-12);
  EXPECT_NEAR(b.pos.y, -t, 1e-12);
  EXPECT_NEAR(b.pos.z, 5 + 4 * t - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(b.vel.z, 4 - 9.81 * t, 1e-12);
}

TEST(Ball, AirDragGivesTheTerminalSpeed) {
  const BallParams p;
  BallState b;
  b.pos = {0, 0, 1e4};
  for (int i = 0; i < 2000; ++i) StepBall(b, p, kDt);  // 40 s = 15 time constants
  EXPECT_NEAR(b.vel.z, -p.gravity_mps2 * p.mass_kg / p.air_drag_nspm, 1e-3);
}

TEST(Ball, ResultDoesNotDependOnTheStepSize) {
  const BallParams p;
  // a lob that bounces and rolls, cut into 20 ms and 5 ms steps
  BallState a, c;
  SetBallVelocity(a, {2.5, 0.7, 2.0});
  SetBallVelocity(c, {2.5, 0.7, 2.0});
  for (int i = 0; i < 150; ++i) StepBall(a, p, kDt);
  for (int i = 0; i < 600; ++i) StepBall(c, p, kDt / 4);
  // (impacts are found to within the 1 nm ground tolerance)
  EXPECT_NEAR(a.pos.x, c.pos.x, 1e-7);
  EXPECT_NEAR(a.pos.y, c.pos.y, 1e-7);
  EXPECT_NEAR(a.pos.z, c.pos.z, 1e-7);
  EXPECT_NEAR(a.vel.x, c.vel.x, 1e-7);
  EXPECT_GT(a.pos.x, 1.0);  // it did travel
}

TEST(Ball, LandingSpinlessBallStartsRollingAtFirstContact) {
  const BallParams p;
  BallState b;
  SetBallVelocity(b, {3, 0, 1.5});
  // in the air it keeps sliding and loses speed to drag only
  int steps = 0;
  double vx_before = 0;
  while (b.sliding && steps < 100) {
    vx_before = b.vel.x;
    StepBall(b, p, kDt);
    ++steps;
    if (b.sliding) {
      EXPECT_GT(b.pos.z, p.rest_height_m);
      EXPECT_NEAR(b.vel.x, vx_before * std::exp(-p.air_drag_nspm / p.mass_kg * kDt), 1e-12);
    }
  }
  // the landing (at about 2 * 1.5 / 9.81 s) keeps rolling_ratio of the speed
  EXPECT_NEAR(steps * kDt, 2 * 1.5 / 9.81, 0.03);
  EXPECT_NEAR(b.vel.x / vx_before, p.rolling_ratio, 0.01);
  EXPECT_GT(b.vel.z, 0);  // and it bounces (impact at ~1.4 m/s)
}

TEST(Ball, RandomStatesStayFiniteAndAboveTheGround) {
  const BallParams p;
  Rng rng(7);
  for (int run = 0; run < 200; ++run) {
    BallState b;
    b.pos = {rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(0.0, 3.0)};
    SetBallVelocity(b, {rng.Uniform(-8, 8), rng.Uniform(-8, 8), rng.Uniform(-6, 6)});
    for (int i = 0; i < 500; ++i) {
      StepBall(b, p, kDt);
      ASSERT_TRUE(std::isfinite(b.pos.x) && std::isfinite(b.pos.z) && std::isfinite(b.vel.z));
      ASSERT_GE(b.pos.z, p.rest_height_m);
    }
    // after 10 s everything is on the ground and slow
    EXPECT_TRUE(BallOnGround(b, p));
    EXPECT_LT(std::hypot(b.vel.x, b.vel.y), 0.3);
  }
}

}  // namespace
}  // namespace ka::sim
