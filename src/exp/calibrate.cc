#include "exp/calibrate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "core/io.h"
#include "core/rng.h"
#include "exp/plot.h"
#include "exp/simspark_live.h"
#include "exp/stats.h"
#include "motion/imu.h"
#include "motion/nao_model.h"
#include "simspark/monitor.h"

namespace ka::exp {

namespace {

constexpr double kStartX = -4, kStartY = 0;  // m, where the walking robot starts (own team frame); ours
constexpr double kWindowS = 1.0;             // s, the windows of true against odometry motion; ours
constexpr double kSteadyFromS = 3.0;         // s after the command: the walk is at its speed; ours
// The sd of a one-window mean of an Ornstein-Uhlenbeck process of sd 1 whose
// correlation time equals the window: sqrt(2 (T/tau - 1 + exp(-T/tau))) tau / T at T = tau.
const double kOuWindowSd = std::sqrt(2.0 * std::exp(-1.0));

// The torso's tilt in its heading frame from its up axis: pitch + nose down, roll + right side down.
void Tilt(const simspark::RobotTruth& r, double* roll, double* pitch) {
  const Vec2 u = Rotate(Vec2{r.up.x, r.up.y}, -r.pose.theta);
  *pitch = std::atan2(u.x, r.up.z);
  *roll = std::atan2(-u.y, r.up.z);
}

bool Down(const simspark::RobotTruth& r) { return r.torso_m.z < live::kFallenTorsoHeightM; }

Status Place(BodyProbeContext& ctx, int unum, Vec3 pose_deg) {
  auto move = simspark::TrainerAgentHeading(simspark::Side::kLeft, unum, {pose_deg.x, pose_deg.y, 0.4}, pose_deg.z * kDegToRad);
  return move.ok() ? ctx.SendTrainer(*move) : move.status();
}

motion::BodyPose Legs(const motion::Walk& walk) {
  motion::BodyPose p = motion::StanceUpperBody();
  p.legs = walk.legs();
  return p;
}

// --- the walk -------------------------------------------------------------

struct WalkPlan {
  std::string name;
  motion::WalkRequest command;
};
// The commands keepaway's skills give when they go somewhere: far beyond the walk's limits.
std::vector<WalkPlan> WalkPlans() {
  return {{"forward", {2.0, 0, 0}},   {"backward", {-1.0, 0, 0}}, {"left", {0, 1.0, 0}},
          {"right", {0, -1.0, 0}},    {"turn_left", {0, 0, 3.0}}, {"turn_right", {0, 0, -3.0}}};
}

Status RunWalkPart(const Config& config, const CalibrateOptions& opt, CalibrationResult* out) {
  auto model = motion::NaoModel::ForType(opt.robot_type);
  if (!model.ok()) return model.status();
  const motion::WalkParams& wp = config.walk;
  std::vector<WalkPlan> order;
  for (int k = 0; k < opt.trials; ++k)
    for (const WalkPlan& p : WalkPlans()) order.push_back(p);
  motion::Walk walk(*model, wp);
  motion::TorsoEstimator imu;
  enum class Phase { kSettle, kStand, kWalk, kStop } phase = Phase::kSettle;
  double phase_t = -1;
  std::size_t next = 0;
  WalkTrial trial{"standing", {}, {}, false};
  Pose2 odo;
  Status trainer = Status::Ok();
  BodyProbeOptions po;
  po.server = opt.server;
  po.robot_type = opt.robot_type;
  po.beam_x_m = kStartX;
  po.beam_y_m = kStartY;
  po.max_seconds = 4 + opt.stand_s + static_cast<double>(order.size()) * (opt.walk_s + 5) + 10;
  auto probe = RunSimsparkBody(config, po, [&](const motion::BodySensors& b, BodyProbeContext& ctx, motion::BodyPose* target) {
    const double now = b.time_s;
    if (phase_t < 0) phase_t = now, imu.Reset(0);
    imu.UpdateOurFrame(b.gyro_rps, b.acc_mps2, wp.cycle_s);
    const auto robot = ctx.scene().Robot(simspark::Side::kLeft, 1);
    const motion::WalkRequest command = phase == Phase::kWalk ? trial.command : motion::WalkRequest{};
    walk.Step(command, &b);
    *target = Legs(walk);
    if (!robot) return true;
    // the sample of this cycle
    if (phase == Phase::kStand || phase == Phase::kWalk) {
      const motion::WalkOdometry& w = walk.odometry();
      odo = Compose(odo, Pose2{{w.dx_m, w.dy_m}, w.dtheta_rad});
      WalkSample s;
      s.t_s = now - phase_t;
      s.truth = robot->pose;
      Tilt(*robot, &s.roll_rad, &s.pitch_rad);
      const motion::TorsoAttitude a = imu.attitude();
      s.imu_roll_rad = a.roll_rad;
      s.imu_pitch_rad = a.pitch_rad;
      s.odometry = odo;
      trial.samples.push_back(s);
    }
    const bool down = Down(*robot);
    auto start = [&](Phase p) {
      phase = p;
      phase_t = now;
      odo = {};
    };
    auto replace = [&] {
      trainer = Place(ctx, 1, {kStartX, kStartY, 0});
      walk = motion::Walk(*model, wp);
      start(Phase::kSettle);
    };
    switch (phase) {
      case Phase::kSettle:
        if (now - phase_t >= 2.0) {
          if (down) {
            replace();
          } else if (out->walks.empty()) {
            start(Phase::kStand);
          } else if (next < order.size()) {
            trial = {order[next].name, order[next].command, {}, false};
            ++next;
            start(Phase::kWalk);
          } else {
            return false;
          }
        }
        break;
      case Phase::kStand:
      case Phase::kWalk:
        // a trial ends after its time or at a fall; a walk stops standing before the robot is put back
        if (down) trial.fell = true;
        if (down || now - phase_t >= (phase == Phase::kStand ? opt.stand_s : opt.walk_s)) {
          const bool stop = phase == Phase::kWalk && !down;
          out->walks.push_back(std::move(trial));
          trial = {};
          if (stop) {
            start(Phase::kStop);
          } else {
            replace();
          }
        }
        break;
      case Phase::kStop:
        if (down || now - phase_t >= 1.5) replace();
        break;
    }
    return trainer.ok();
  });
  if (!probe.ok()) return probe.status();
  KA_RETURN_IF_ERROR(trainer);
  out->sim_seconds += probe->sim_seconds;
  if (next < order.size()) return Status::Error("the walk trials did not finish in the simulated time allowed");
  return Status::Ok();
}

// --- the kick -------------------------------------------------------------

Status RunKickPart(const Config& config, const CalibrateOptions& opt, CalibrationResult* out) {
  KickProbeOptions ko;
  ko.server = opt.server;
  ko.robot_type = opt.robot_type;
  // the zone: a grid of 2 cm steps over +-8 cm around its centre
  for (int ix = -4; ix <= 4; ++ix)
    for (int iy = -4; iy <= 4; ++iy) ko.offsets.push_back({0.02 * ix, 0.02 * iy});
  ko.trials = static_cast<int>(ko.offsets.size());
  const motion::KickZone aim = motion::ZoneFor(motion::Side::kRight, config.kick);
  out->kick_centre = {aim.x_m, aim.y_m};
  auto grid = RunKickProbe(config, ko);
  if (!grid.ok()) return grid.status();
  out->kick_grid = *grid;
  // the kicks as keepaway makes them: the ball anywhere in the zone the skills line it up in
  Rng rng = Rng(opt.seed).Split(0x4b49434b);
  ko.offsets.clear();
  ko.trials = 10 * opt.trials;
  for (int i = 0; i < ko.trials; ++i)
    ko.offsets.push_back({rng.Uniform(-config.kick.zone_half_x_m, config.kick.zone_half_x_m),
                          rng.Uniform(-config.kick.zone_half_y_m, config.kick.zone_half_y_m)});
  auto zone = RunKickProbe(config, ko);
  if (!zone.ok()) return zone.status();
  out->kick_zone = *zone;
  out->sim_seconds += grid->sim_seconds + zone->sim_seconds;
  return Status::Ok();
}

// --- contact --------------------------------------------------------------

struct ContactPlan {
  std::string setup;
  double other_rot_deg;      // the walked-into robot's heading
  bool other_walks;          // it walks forward too
};
std::vector<ContactPlan> ContactPlans() {
  return {{"into_standing", 180, false}, {"into_crossing", 90, false}, {"head_on", 180, true}};
}

Status RunContactPart(const Config& config, const CalibrateOptions& opt, CalibrationResult* out) {
  auto model = motion::NaoModel::ForType(opt.robot_type);
  if (!model.ok()) return model.status();
  const motion::WalkParams& wp = config.walk;
  constexpr double kGapM = 1.6;  // m between the two at the start; ours
  std::vector<ContactPlan> order;
  for (int k = 0; k < opt.trials; ++k)
    for (const ContactPlan& p : ContactPlans()) order.push_back(p);
  std::vector<motion::Walk> walks(2, motion::Walk(*model, wp));
  enum class Phase { kPlace, kRun } phase = Phase::kPlace;
  std::size_t next = 0;
  double phase_t = -1, met_t = -1, last_t = -1;
  ContactTrial trial;
  std::vector<std::pair<double, double>> dist;  // time, torso distance
  bool down[2] = {false, false};
  Vec2 other_start;
  Status trainer = Status::Ok();
  auto place = [&](BodyProbeContext& ctx, const ContactPlan& p) -> Status {
    KA_RETURN_IF_ERROR(Place(ctx, 1, {kStartX, kStartY, 0}));
    return Place(ctx, 2, {kStartX + kGapM, kStartY, p.other_rot_deg});
  };
  BodyProbeOptions po;
  po.server = opt.server;
  po.robot_type = opt.robot_type;
  po.max_seconds = static_cast<double>(order.size()) * (opt.contact_s + 12) + 20;
  const std::vector<Vec3> beams = {{kStartX, kStartY, 0}, {kStartX + kGapM, kStartY, 180}};
  auto probe = RunSimsparkBodies(config, po, beams, [&](int i, const motion::BodySensors& b, BodyProbeContext& ctx,
                                                        motion::BodyPose* target) {
    const double now = b.time_s;
    const bool run = ctx.all_robots_in() && phase == Phase::kRun && next > 0 && !down[i] &&
                     (i == 0 || order[next - 1].other_walks);
    walks[i].Step(run ? motion::WalkRequest{2.0, 0, 0} : motion::WalkRequest{}, &b);
    *target = Legs(walks[i]);
    if (i != 0 || !ctx.all_robots_in()) return true;
    // robot 0's replies drive the trials
    const auto r0 = ctx.scene().Robot(simspark::Side::kLeft, 1), r1 = ctx.scene().Robot(simspark::Side::kLeft, 2);
    if (!r0 || !r1) return true;
    if (phase_t < 0) phase_t = now;
    const double dt = last_t < 0 ? wp.cycle_s : now - last_t;
    last_t = now;
    if (phase == Phase::kPlace) {
      if (now - phase_t >= 2.0) {
        if (next >= order.size()) return false;
        if (Down(*r0) || Down(*r1)) {
          trainer = place(ctx, order[next]);  // placed again: one landed badly
          for (auto& w : walks) w = motion::Walk(*model, wp);
          phase_t = now;
          return trainer.ok();
        }
        trial = {};
        trial.setup = order[next].setup;
        trial.min_distance_m = 1e9;
        ++next;
        dist.clear();
        down[0] = down[1] = false;
        met_t = -1;
        other_start = r1->pose.p;
        phase = Phase::kRun;
        phase_t = now;
      }
      return true;
    }
    // a contact trial
    const double d = Norm(r0->pose.p - r1->pose.p);
    dist.push_back({now, d});
    trial.min_distance_m = std::min(trial.min_distance_m, d);
    if (met_t < 0 && d < kContactDistanceM) {
      met_t = now;
      trial.met = true;
      // the closing speed over the last 0.4 s
      for (auto it = dist.rbegin(); it != dist.rend(); ++it) {
        if (now - it->first >= 0.4 - 1e-9) {
          trial.closing_mps = (it->second - d) / (now - it->first);
          break;
        }
      }
    }
    const bool pressed = met_t >= 0 && d < kContactDistanceM + 0.05;
    for (int k = 0; k < 2; ++k) {
      const bool is_down = Down(k == 0 ? *r0 : *r1);
      if (is_down && !down[k] && met_t >= 0) {
        if (now - met_t <= 1.0) {
          ++trial.impact_falls;
        } else if (pressed) {
          ++trial.push_falls;
        }
      }
      if (!is_down && !down[k] && pressed && now - met_t > 1.0) trial.pushing_s += dt;
      down[k] = down[k] || is_down;
    }
    if (!down[1]) trial.pushed_m = Norm(r1->pose.p - other_start);
    const bool over = (met_t >= 0 && now - met_t >= opt.contact_s) || now - phase_t >= opt.contact_s + 8 ||
                      (down[0] && down[1]);
    if (over) {
      out->contacts.push_back(trial);
      trainer = place(ctx, next < order.size() ? order[next] : order.back());
      for (auto& w : walks) w = motion::Walk(*model, wp);
      phase = Phase::kPlace;
      phase_t = now;
    }
    return trainer.ok();
  });
  if (!probe.ok()) return probe.status();
  KA_RETURN_IF_ERROR(trainer);
  out->sim_seconds += probe->sim_seconds;
  if (out->contacts.size() < order.size()) return Status::Error("the contact trials did not finish in the simulated time allowed");
  return Status::Ok();
}

// --- get-up ---------------------------------------------------------------

Status RunGetUpPart(const Config& config, const CalibrateOptions& opt, CalibrationResult* out) {
  GetUpProbeOptions go;
  go.server = opt.server;
  go.robot_type = opt.robot_type;
  go.trials = 5 * opt.trials;
  for (motion::GetUpFrom from : {motion::GetUpFrom::kFront, motion::GetUpFrom::kBack}) {
    go.from = from;
    auto r = RunGetUpProbe(config, go);
    if (!r.ok()) return r.status();
    (from == motion::GetUpFrom::kFront ? out->getup_front : out->getup_back) = *r;
    out->sim_seconds += r->sim_seconds;
  }
  return Status::Ok();
}

// --- statistics -----------------------------------------------------------

// The index of a trial's first sample at or after time t (the last one if none); the samples are in time order.
std::size_t At(const WalkTrial& w, double t) {
  const auto it = std::lower_bound(w.samples.begin(), w.samples.end(), t - 1e-9,
                                   [](const WalkSample& s, double v) { return s.t_s < v; });
  return it == w.samples.end() ? w.samples.size() - 1 : static_cast<std::size_t>(it - w.samples.begin());
}

// Heading unwrapped over a trial.
std::vector<double> Unwrapped(const WalkTrial& w, bool odometry) {
  std::vector<double> th;
  for (const WalkSample& s : w.samples) {
    const double a = odometry ? s.odometry.theta : s.truth.theta;
    th.push_back(th.empty() ? a : th.back() + NormalizeAngle(a - th.back()));
  }
  return th;
}

// Which axis a walk command drives: 0 x, 1 y, 2 turn; and its sign.
int Axis(const motion::WalkRequest& c, double* sign) {
  const double a[3] = {c.vx_mps, c.vy_mps, c.omega_rps};
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(a[i]) > std::abs(a[k])) k = i;
  *sign = a[k] < 0 ? -1 : 1;
  return k;
}

// The true motion along the trial's own axis over [t, t + dt] (m/s or rad/s), from the truth or the odometry.
double AxisRate(const WalkTrial& w, int axis, double t, double dt, bool odometry) {
  const std::size_t ia = At(w, t), ib = At(w, t + dt);
  const WalkSample& a = w.samples[ia];
  const WalkSample& b = w.samples[ib];
  const double span = b.t_s - a.t_s;
  if (span <= 0) return 0;
  if (axis == 2) {
    // the turns summed cycle by cycle, not wrapped
    double turned = 0;
    for (std::size_t i = ia + 1; i <= ib; ++i) {
      const Pose2& p0 = odometry ? w.samples[i - 1].odometry : w.samples[i - 1].truth;
      const Pose2& p1 = odometry ? w.samples[i].odometry : w.samples[i].truth;
      turned += NormalizeAngle(p1.theta - p0.theta);
    }
    return turned / span;
  }
  const Pose2 m = odometry ? Between(a.odometry, b.odometry) : Between(a.truth, b.truth);
  return (axis == 0 ? m.p.x : m.p.y) / span;
}

double Rms(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return x.empty() ? 0 : std::sqrt(s / static_cast<double>(x.size()));
}
double Sd(const std::vector<double>& x) { return Summarize(x).sd; }

// A centred moving average over `half` samples either side.
std::vector<double> Smooth(const std::vector<double>& x, int half) {
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t lo = i >= static_cast<std::size_t>(half) ? i - half : 0;
    const std::size_t hi = std::min(x.size() - 1, i + half);
    double s = 0;
    for (std::size_t k = lo; k <= hi; ++k) s += x[k];
    y[i] = s / static_cast<double>(hi - lo + 1);
  }
  return y;
}

std::string Num(double v);

std::vector<const WalkTrial*> Trials(const CalibrationResult& r, const std::string& name) {
  std::vector<const WalkTrial*> v;
  for (const WalkTrial& w : r.walks)
    if (w.name == name && !w.fell && !w.samples.empty() && w.samples.back().t_s > kSteadyFromS + 1) v.push_back(&w);
  return v;
}

struct Speeds {
  std::vector<double> steady, accel;
};
// Steady speed after kSteadyFromS, and the linear ramp that reaches 90 % of it when the walk does.
Speeds SpeedsOf(const std::vector<const WalkTrial*>& ws) {
  Speeds s;
  for (const WalkTrial* w : ws) {
    double sign = 1;
    const int axis = Axis(w->command, &sign);
    const double end = w->samples.back().t_s;
    const double v = sign * AxisRate(*w, axis, kSteadyFromS, end - kSteadyFromS, false);
    s.steady.push_back(v);
    for (double t = 0; t + 0.4 <= end; t += 0.02) {
      const double vt = sign * AxisRate(*w, axis, t, 0.4, false);  // a gait cycle's mean
      if (vt >= 0.9 * v) {
        s.accel.push_back(0.9 * v / std::max(t + 0.2, 0.02));
        break;
      }
    }
  }
  return s;
}

Estimate Make(const std::string& key, const std::vector<double>& xs, double previous, const std::string& how,
              bool adopt = true) {
  const MeanCi m = Summarize(xs);
  return {key, m.mean, m.sd, m.n, previous, how, adopt && m.n > 0};
}
Estimate Make(const std::string& key, double value, double spread, long long n, double previous, const std::string& how,
              bool adopt = true) {
  return {key, value, spread, n, previous, how, adopt && n > 0};
}

template <typename T>
std::vector<T> Concat(std::vector<T> a, const std::vector<T>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

const std::vector<std::string>& CalibrationParts() {
  static const std::vector<std::string> parts = CalibrateOptions{}.parts;
  return parts;
}

CalibrationResult RunCalibration(const Config& config, const CalibrateOptions& opt) {
  CalibrationResult r;
  const double wall0 = live::WallNow();
  struct Part {
    const char* name;
    std::function<Status(const Config&, const CalibrateOptions&, CalibrationResult*)> run;
  };
  const Part parts[] = {{"walk", RunWalkPart}, {"kick", RunKickPart}, {"contact", RunContactPart}, {"getup", RunGetUpPart}};
  for (const Part& p : parts) {
    if (std::find(opt.parts.begin(), opt.parts.end(), p.name) == opt.parts.end()) continue;
    std::printf("calibrate: %s ...\n", p.name);
    std::fflush(stdout);
    if (Status s = p.run(config, opt, &r); !s.ok()) {
      r.failed = std::string(p.name) + ": " + s.message();
      break;
    }
  }
  r.wall_seconds = live::WallNow() - wall0;
  return r;
}

std::vector<Estimate> EstimateRobot(const CalibrationResult& r, const sim::RobotParams& base) {
  std::vector<Estimate> e;
  const std::string steady = "mean true speed from 3 s after the command to its end (8 s), monitor";
  // walk limits
  const Speeds fw = SpeedsOf(Trials(r, "forward")), bw = SpeedsOf(Trials(r, "backward"));
  const Speeds side = SpeedsOf(Concat(Trials(r, "left"), Trials(r, "right")));
  const Speeds turn = SpeedsOf(Concat(Trials(r, "turn_left"), Trials(r, "turn_right")));
  e.push_back(Make("robot.max_forward_mps", fw.steady, base.max_forward_mps, steady + ", forward asked 2 m/s"));
  e.push_back(Make("robot.max_backward_mps", bw.steady, base.max_backward_mps, steady + ", backward asked 1 m/s"));
  e.push_back(Make("robot.max_side_mps", side.steady, base.max_side_mps, steady + ", sideways asked 1 m/s, left and right"));
  e.push_back(Make("robot.max_turn_rps", turn.steady, base.max_turn_rps, steady + ", turning asked 3 rad/s, both ways"));
  e.push_back(Make("robot.accel_mps2", Concat(Concat(fw.accel, bw.accel), side.accel), base.accel_mps2,
                   "0.9 v / t90: the linear ramp reaching 90 % of the steady speed when the walk's gait-cycle mean does"));
  e.push_back(Make("robot.turn_accel_rps2", turn.accel, base.turn_accel_rps2, "the same for turning"));

  // true against odometry, one-second windows of steady walking
  std::vector<double> ratio, turn_ratio, err_xy, err_w;
  for (const WalkTrial& w : r.walks) {
    if (w.name == "standing" || w.fell || w.samples.empty()) continue;
    double sign = 1;
    const int axis = Axis(w.command, &sign);
    const double end = w.samples.back().t_s;
    for (double t = 2.0; t + kWindowS <= end + 1e-9; t += kWindowS) {
      const double tr = AxisRate(w, axis, t, kWindowS, false), od = AxisRate(w, axis, t, kWindowS, true);
      if (std::abs(od) > 1e-3) (axis == 2 ? turn_ratio : ratio).push_back(tr / od);
    }
  }
  const double scale = ratio.empty() ? 1.0 : Summarize(ratio).mean;
  const double tscale = turn_ratio.empty() ? 1.0 : Summarize(turn_ratio).mean;
  for (const WalkTrial& w : r.walks) {
    if (w.name == "standing" || w.fell || w.samples.empty()) continue;
    double sign = 1;
    const int axis = Axis(w.command, &sign);
    const double end = w.samples.back().t_s;
    for (double t = 2.0; t + kWindowS <= end + 1e-9; t += kWindowS) {
      const double s = axis == 2 ? tscale : scale;
      for (int k = 0; k < 2; ++k) {
        // the drift across and along the walk, beyond the mean scale
        const double tr = AxisRate(w, k, t, kWindowS, false), od = AxisRate(w, k, t, kWindowS, true);
        err_xy.push_back(tr - (axis == 2 ? 1.0 : s) * od);
      }
      err_w.push_back(AxisRate(w, 2, t, kWindowS, false) - (axis == 2 ? s : 1.0) * AxisRate(w, 2, t, kWindowS, true));
    }
  }
  e.push_back(Make("robot.motion_scale_mean", scale, Sd(ratio), static_cast<long long>(ratio.size()), base.motion_scale_mean,
                   "mean over 1 s windows of steady walking of the true distance along the walk over the odometry's"));
  e.push_back(Make("robot.motion_turn_scale_mean", tscale, Sd(turn_ratio), static_cast<long long>(turn_ratio.size()),
                   base.motion_turn_scale_mean, "the same for the turn of the turning trials"));
  e.push_back(Make("robot.motion_drift_sd_mps", Rms(err_xy) / kOuWindowSd, 0, static_cast<long long>(err_xy.size()),
                   base.motion_drift_sd_mps,
                   "RMS over 1 s windows of the true body velocity minus the scaled odometry's (x and y), over 0.858, the "
                   "sd of a 1 s mean of a unit Ornstein-Uhlenbeck drift of 1 s correlation time"));
  e.push_back(Make("robot.motion_turn_drift_sd_rps", Rms(err_w) / kOuWindowSd, 0, static_cast<long long>(err_w.size()),
                   base.motion_turn_drift_sd_rps, "the same for the turn rate"));
  e.push_back(Make("robot.odometry_noise_sd", 0.0, 0, static_cast<long long>(ratio.size()), base.odometry_noise_sd,
                   "the walk's odometry is its own plan: the real error is all in the truth's departure from it "
                   "(robot.motion_*), none left for the odometry"));

  // sway and gait frequency, forward at full speed
  std::vector<double> roll_amp, pitch_amp, yaw_amp, freq;
  for (const WalkTrial* w : Trials(r, "forward")) {
    std::vector<double> roll, pitch, yaw;
    const auto th = Unwrapped(*w, false);
    std::vector<double> th_steady;
    for (std::size_t i = 0; i < w->samples.size(); ++i) {
      if (w->samples[i].t_s < kSteadyFromS) continue;
      roll.push_back(w->samples[i].roll_rad);
      pitch.push_back(w->samples[i].pitch_rad);
      th_steady.push_back(th[i]);
    }
    const auto th_mean = Smooth(th_steady, 10);  // the gait cycle's mean heading (0.4 s)
    for (std::size_t i = 0; i < th_steady.size(); ++i) yaw.push_back(th_steady[i] - th_mean[i]);
    roll_amp.push_back(std::sqrt(2.0) * Sd(roll));
    pitch_amp.push_back(std::sqrt(2.0) * Sd(pitch));
    yaw_amp.push_back(std::sqrt(2.0) * Sd(yaw));
    // the roll's upward zero crossings, after a 0.1 s smoothing
    const auto rs = Smooth(roll, 2);
    const double mean = Summarize(rs).mean;
    int up = 0;
    for (std::size_t i = 1; i < rs.size(); ++i) up += rs[i - 1] < mean && rs[i] >= mean ? 1 : 0;
    if (rs.size() > 1) freq.push_back(up / (0.02 * static_cast<double>(rs.size() - 1)));
  }
  e.push_back(Make("robot.step_frequency_hz", freq, base.step_frequency_hz,
                   "upward crossings of its mean by the torso's roll (0.1 s smoothed) per second, forward"));
  e.push_back(Make("robot.sway_roll_rad", roll_amp, base.sway_roll_rad, "sqrt(2) sd of the torso's true roll, forward, steady"));
  e.push_back(Make("robot.sway_pitch_rad", pitch_amp, base.sway_pitch_rad, "sqrt(2) sd of its pitch"));
  e.push_back(Make("robot.sway_yaw_rad", yaw_amp, base.sway_yaw_rad,
                   "sqrt(2) sd of its heading less the heading's gait-cycle (0.4 s) mean"));

  // the IMU estimate's error (roll and pitch)
  std::vector<double> standing_err;
  for (const WalkTrial& w : r.walks) {
    if (w.name != "standing") continue;
    for (const WalkSample& s : w.samples) {
      if (s.t_s < 0.5) continue;
      standing_err.push_back(s.imu_roll_rad - s.roll_rad);
      standing_err.push_back(s.imu_pitch_rad - s.pitch_rad);
    }
  }
  const double standing = Rms(standing_err);
  // the estimate's mean error per trial: it leans against the walk
  auto mean_error = [](const WalkTrial& w, bool pitch) {
    std::vector<double> err;
    for (const WalkSample& s : w.samples)
      if (s.t_s >= kSteadyFromS) err.push_back(pitch ? s.imu_pitch_rad - s.pitch_rad : s.imu_roll_rad - s.roll_rad);
    return Summarize(err).mean;
  };
  // the simulator's lean is in proportion to the speed over the forward (sideways) limit
  const double v_fwd = fw.steady.empty() ? 0 : Summarize(fw.steady).mean;
  std::vector<double> lean_fwd, lean_side;
  for (const std::string name : {"forward", "backward", "left", "right"}) {
    for (const WalkTrial* w : Trials(r, name)) {
      double sign = 1;
      const int axis = Axis(w->command, &sign);
      const double v = SpeedsOf({w}).steady[0];
      if (axis == 0 && v > 0.01 && v_fwd > 0.01) lean_fwd.push_back(-mean_error(*w, true) * sign * v_fwd / v);
      if (axis == 1) lean_side.push_back(-mean_error(*w, false) * sign);
    }
  }
  e.push_back(Make("robot.imu_lean_forward_rad", lean_fwd, base.imu_lean_forward_rad,
                   "minus the estimate's mean pitch error walking forward (backward: the other way, scaled to full forward speed)"));
  e.push_back(Make("robot.imu_lean_side_rad", lean_side, base.imu_lean_side_rad,
                   "minus its mean roll error walking sideways, signed by the direction"));
  std::vector<double> slow_all, gait_all, fast_all;
  for (const WalkTrial* w : Trials(r, "forward")) {
    for (int k = 0; k < 2; ++k) {
      std::vector<double> err;
      const double bias = mean_error(*w, k == 1);
      for (const WalkSample& s : w->samples)
        if (s.t_s >= kSteadyFromS) err.push_back((k == 0 ? s.imu_roll_rad - s.roll_rad : s.imu_pitch_rad - s.pitch_rad) - bias);
      const auto slow = Smooth(err, 50);  // 2 s
      std::vector<double> rest(err.size());
      for (std::size_t i = 0; i < err.size(); ++i) rest[i] = err[i] - slow[i];
      const auto gait = Smooth(rest, 2);  // 0.1 s
      for (std::size_t i = 0; i < err.size(); ++i) {
        slow_all.push_back(slow[i]);
        gait_all.push_back(gait[i]);
        fast_all.push_back(rest[i] - gait[i]);
      }
    }
  }
  e.push_back(Make("robot.imu_error_standing_rad", standing, 0, static_cast<long long>(standing_err.size()),
                   base.imu_error_standing_rad, "RMS of the estimate's roll and pitch error standing (TorsoEstimator, monitor)"));
  e.push_back(Make("robot.imu_drift_walking_rad", std::max(0.0, Rms(slow_all) - standing), 0,
                   static_cast<long long>(slow_all.size()), base.imu_drift_walking_rad,
                   "RMS of the error's 2 s mean walking forward, its lean taken out, less the standing error"));
  e.push_back(Make("robot.imu_error_walking_rad", std::sqrt(2.0) * Rms(gait_all), 0, static_cast<long long>(gait_all.size()),
                   base.imu_error_walking_rad, "sqrt(2) RMS of the rest, 0.1 s smoothed: the part that follows the gait"));
  e.push_back(Make("robot.imu_error_noise_rad", Rms(fast_all), 0, static_cast<long long>(fast_all.size()),
                   base.imu_error_noise_rad, "RMS of what is left: the fast part"));

  // the kick zone from the grid: the hits' extent along each axis through the centre, half a step beyond
  const double step = 0.02;
  double x_lo = 1, x_hi = -1, y_lo = 1, y_hi = -1;
  // the zone's centre the probe aimed at (torso frame, the right foot)
  const double centre_x = r.kick_centre.x, centre_y = r.kick_centre.y;
  for (const KickTrial& t : r.kick_grid.trials) {
    if (t.miss) continue;
    if (std::abs(t.offset_y_m) < 1e-9) x_lo = std::min(x_lo, t.offset_x_m), x_hi = std::max(x_hi, t.offset_x_m);
    if (std::abs(t.offset_x_m) < 1e-9) y_lo = std::min(y_lo, t.offset_y_m), y_hi = std::max(y_hi, t.offset_y_m);
  }
  const long long grid_n = static_cast<long long>(r.kick_grid.trials.size());
  const bool zone_ok = x_hi >= x_lo && y_hi >= y_lo;
  const std::string grid = "the ball put on a 2 cm grid of +-8 cm around the kick zone's centre; the hits' extent through the centre, +-1 cm";
  e.push_back(Make("robot.kick_zone_min_x_m", centre_x + x_lo - step / 2, step / 2, grid_n, base.kick_zone_min_x_m, grid, zone_ok));
  e.push_back(Make("robot.kick_zone_max_x_m", centre_x + x_hi + step / 2, step / 2, grid_n, base.kick_zone_max_x_m, grid, zone_ok));
  e.push_back(Make("robot.kick_foot_y_m", -(centre_y + (y_lo + y_hi) / 2), step / 2, grid_n, base.kick_foot_y_m, grid, zone_ok));
  e.push_back(Make("robot.kick_zone_half_width_m", (y_hi - y_lo + step) / 2, step / 2, grid_n, base.kick_zone_half_width_m, grid,
                   zone_ok));
  // distance and direction, the ball anywhere in the zone the skills aim for
  std::vector<double> dist, dir, lateral, contact, duration;
  long long kicks = 0, kick_falls = 0;
  for (const KickProbeResult* k : {&r.kick_grid, &r.kick_zone}) {
    for (const KickTrial& t : k->trials) {
      ++kicks;
      kick_falls += t.fell ? 1 : 0;
      if (t.miss) continue;
      duration.push_back(t.duration_s);
      if (t.contact_s >= 0) contact.push_back(t.contact_s);
    }
  }
  for (const KickTrial& t : r.kick_zone.trials) {
    if (t.miss) continue;
    dist.push_back(t.distance_m);
    dir.push_back(t.direction_rad);
    lateral.push_back(t.ball_y_m - centre_y);
  }
  const MeanCi d = Summarize(dist), a = Summarize(dir);
  const double median = Median(dist);
  // the direction's slope against the lateral offset (least squares)
  double sxy = 0, sxx = 0;
  const double mx = Summarize(lateral).mean;
  for (std::size_t i = 0; i < lateral.size(); ++i) sxy += (lateral[i] - mx) * (dir[i] - a.mean), sxx += (lateral[i] - mx) * (lateral[i] - mx);
  const double gain = sxx > 0 ? sxy / sxx : 0;
  double resid = 0;
  for (std::size_t i = 0; i < lateral.size(); ++i) {
    const double r0 = dir[i] - a.mean - gain * (lateral[i] - mx);
    resid += r0 * r0;
  }
  const long long nz = d.n;
  const std::string zone = "the ball at uniform places in the zone the skills line it up in (kick.zone_half_*), right foot";
  e.push_back(Make("robot.kick_max_distance_m", median, d.sd, nz, base.kick_max_distance_m, "median distance; " + zone));
  e.push_back(Make("robot.kick_min_distance_m", median, d.sd, nz, base.kick_min_distance_m,
                   "the kick has one strength (motion/kick.h): as far as the longest"));
  e.push_back(Make("robot.kick_distance_sd", d.mean > 0 ? d.sd / d.mean : 0, 0, nz, base.kick_distance_sd, "sd / mean of the distance; " + zone));
  e.push_back(Make("robot.kick_inward_rad", a.mean, a.sd, nz, base.kick_inward_rad,
                   "mean direction off the foot's axis, + towards the support foot (right foot: + left)"));
  e.push_back(Make("robot.kick_direction_sd_rad", nz > 2 ? std::sqrt(resid / static_cast<double>(nz - 2)) : a.sd, 0, nz,
                   base.kick_direction_sd_rad, "sd of the direction about its line against the lateral offset"));
  e.push_back(Make("robot.kick_offcentre_gain", gain, 0, nz, base.kick_offcentre_gain,
                   "slope of the direction against the ball's lateral offset from the zone's centre, least squares"));
  e.push_back(Make("robot.kick_max_angle_rad", 0.0, 0, nz, base.kick_max_angle_rad,
                   "the kick goes along the kicking foot (motion/kick.h): the skills turn the body"));
  e.push_back(Make("robot.kick_duration_s", Median(duration), Sd(duration), static_cast<long long>(duration.size()),
                   base.kick_duration_s, "median time from the kick's start to its end"));
  e.push_back(Make("robot.kick_contact_s", Median(contact), Sd(contact), static_cast<long long>(contact.size()),
                   base.kick_contact_s, "median time from the kick's start to the ball moving 2 cm"));
  e.push_back(Make("robot.kick_fall_probability", kicks ? static_cast<double>(kick_falls) / static_cast<double>(kicks) : 0, 0,
                   kicks, base.kick_fall_probability, "kicker falls over all kicks"));

  // contact
  std::vector<double> min_d, closing;
  long long hard = 0, impact = 0, push = 0;
  double pushing = 0, closing_sum = 0;
  for (const ContactTrial& c : r.contacts) {
    if (!c.met) continue;
    min_d.push_back(c.min_distance_m);
    closing.push_back(c.closing_mps);
    if (c.closing_mps > base.collision_fall_speed_mps) hard += 2, impact += c.impact_falls, closing_sum += 2 * c.closing_mps;
    push += c.push_falls;
    pushing += c.pushing_s;
  }
  e.push_back(Make("robot.body_radius_m", Median(min_d) / 2, Sd(min_d) / 2, static_cast<long long>(min_d.size()), base.body_radius_m,
                   "half the torso centres' closest distance while pressed together"));
  // the chance of falling at impact grows with the closing speed: in proportion to it, no flat part
  e.push_back(Make("robot.collision_fall_probability", 0.0, 0, hard, base.collision_fall_probability,
                   "no flat part: the chance is in proportion to the closing speed (robot.collision_fall_per_mps); " +
                       std::to_string(impact) + " of " + std::to_string(hard) + " robots fell"));
  e.push_back(Make("robot.collision_fall_per_mps", closing_sum > 0 ? static_cast<double>(impact) / closing_sum : 0, 0, hard,
                   base.collision_fall_per_mps,
                   "robots down within 1 s of meeting over the sum of their closing speeds (maximum likelihood of a chance "
                   "in proportion to the speed, for chances well below 1), robots meeting faster than robot.collision_fall_speed_mps"));
  // n: the robot-seconds pressed together (rounded); at least 5 to be taken
  e.push_back(Make("robot.push_fall_rate_per_s", pushing > 0 ? static_cast<double>(push) / pushing : 0, 0, std::lround(pushing),
                   base.push_fall_rate_per_s,
                   std::to_string(push) + " falls while pressed together after the first second, over the robot-seconds upright and "
                       "pressed (n)" + (push == 0 && pushing > 0 ? "; 95 % upper bound " + Num(3.0 / pushing) + " /s" : std::string()),
                   pushing >= 5));

  // get-up: the time from the fall to standing again, the failures at the trial's timeout
  std::vector<double> up;
  for (const GetUpProbeResult* g : {&r.getup_front, &r.getup_back})
    for (const GetUpTrial& t : g->trials)
      if (t.fell) up.push_back(t.stood && t.time_to_stand_s >= 0 ? t.time_to_stand_s : GetUpProbeOptions{}.timeout_s);
  e.push_back(Make("robot.getup_time_s", up, base.getup_time_s,
                   "mean time from the torso below 0.25 m to standing again, front and back falls (a failed one at the 10 s timeout)"));
  return e;
}

nlohmann::json CalibrationStatistics(const CalibrationResult& r) {
  nlohmann::json j;
  nlohmann::json walk = nlohmann::json::object();
  for (const WalkPlan& p : WalkPlans()) {
    const Speeds s = SpeedsOf(Trials(r, p.name));
    double odo_err = 0, path = 0, yaw_err = 0, turned = 0;
    long long falls = 0, n = 0;
    for (const WalkTrial& w : r.walks) {
      if (w.name != p.name) continue;
      ++n;
      falls += w.fell ? 1 : 0;
      if (w.samples.empty()) continue;
      const WalkSample& a = w.samples.front();
      const WalkSample& b = w.samples.back();
      const Pose2 tr = Between(a.truth, b.truth);
      const auto th = Unwrapped(w, false), tho = Unwrapped(w, true);
      odo_err += Norm(tr.p - Between(a.odometry, b.odometry).p);
      path += Norm(tr.p);
      yaw_err += std::abs((th.back() - th.front()) - (tho.back() - tho.front()));
      turned += std::abs(th.back() - th.front());
    }
    const MeanCi v = Summarize(s.steady), acc = Summarize(s.accel);
    walk[p.name] = {{"trials", n}, {"falls", falls}, {"steady_speed", v.mean}, {"steady_speed_sd", v.sd},
                    {"accel", acc.mean}, {"accel_sd", acc.sd},
                    {"odometry_error_per_m", path > 0 ? odo_err / path : 0.0},
                    {"odometry_yaw_error_per_rad", turned > 0.5 ? yaw_err / turned : 0.0},
                    {"odometry_yaw_error_rad", n ? yaw_err / static_cast<double>(n) : 0.0}};
  }
  j["walk"] = walk;
  auto kicks = [](const KickProbeResult& k) {
    std::vector<double> d, a;
    long long miss = 0, falls = 0;
    for (const KickTrial& t : k.trials) {
      miss += t.miss ? 1 : 0;
      falls += t.fell ? 1 : 0;
      if (!t.miss) d.push_back(t.distance_m), a.push_back(t.direction_rad * kRadToDeg);
    }
    const MeanCi md = Summarize(d), ma = Summarize(a);
    return nlohmann::json{{"kicks", k.trials.size()}, {"misses", miss}, {"falls", falls}, {"distance_median_m", Median(d)},
                          {"distance_mean_m", md.mean}, {"distance_sd_m", md.sd}, {"direction_mean_deg", ma.mean},
                          {"direction_sd_deg", ma.sd}};
  };
  j["kick"] = {{"grid", kicks(r.kick_grid)}, {"zone", kicks(r.kick_zone)}};
  nlohmann::json contact = nlohmann::json::object();
  for (const ContactPlan& p : ContactPlans()) {
    std::vector<double> closing, pushed, min_d;
    long long n = 0, met = 0, impact = 0, push = 0;
    double pushing = 0;
    for (const ContactTrial& c : r.contacts) {
      if (c.setup != p.setup) continue;
      ++n;
      if (!c.met) continue;
      ++met;
      closing.push_back(c.closing_mps);
      pushed.push_back(c.pushed_m);
      min_d.push_back(c.min_distance_m);
      impact += c.impact_falls;
      push += c.push_falls;
      pushing += c.pushing_s;
    }
    contact[p.setup] = {{"trials", n}, {"met", met}, {"closing_mps", Summarize(closing).mean},
                        {"impact_falls", impact}, {"push_falls", push}, {"pushing_robot_s", pushing},
                        {"pushed_m", Summarize(pushed).mean}, {"min_distance_m", Summarize(min_d).mean}};
  }
  j["contact"] = contact;
  auto getups = [](const GetUpProbeResult& g) {
    std::vector<double> t;
    long long fell = 0, stood = 0, within4 = 0;
    for (const GetUpTrial& x : g.trials) {
      if (!x.fell) continue;
      ++fell;
      if (x.stood && x.time_to_stand_s >= 0) ++stood, t.push_back(x.time_to_stand_s), within4 += x.time_to_stand_s <= 4 ? 1 : 0;
    }
    return nlohmann::json{{"falls", fell}, {"stood", stood}, {"within_4s", within4}, {"time_median_s", Median(t)},
                          {"time_mean_s", Summarize(t).mean}};
  };
  j["getup"] = {{"front", getups(r.getup_front)}, {"back", getups(r.getup_back)}};
  return j;
}

namespace {

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string WalkCsv(const CalibrationResult& r) {
  CsvBuilder c;
  for (const char* h : {"trial", "name", "t_s", "x_m", "y_m", "theta_rad", "roll_rad", "pitch_rad", "imu_roll_rad",
                        "imu_pitch_rad", "odo_x_m", "odo_y_m", "odo_theta_rad"})
    c.Field(h);
  c.EndRow();
  for (std::size_t i = 0; i < r.walks.size(); ++i) {
    for (const WalkSample& s : r.walks[i].samples) {
      c.Field(static_cast<long long>(i)).Field(r.walks[i].name).Field(s.t_s).Field(s.truth.p.x).Field(s.truth.p.y)
          .Field(s.truth.theta).Field(s.roll_rad).Field(s.pitch_rad).Field(s.imu_roll_rad).Field(s.imu_pitch_rad)
          .Field(s.odometry.p.x).Field(s.odometry.p.y).Field(s.odometry.theta);
      c.EndRow();
    }
  }
  return c.text();
}

std::string KickCsv(const CalibrationResult& r) {
  CsvBuilder c;
  for (const char* h : {"set", "offset_x_m", "offset_y_m", "ball_x_m", "ball_y_m", "distance_m", "direction_rad", "miss",
                        "fell", "contact_s", "duration_s"})
    c.Field(h);
  c.EndRow();
  for (const auto& [name, k] : {std::pair{"grid", &r.kick_grid}, std::pair{"zone", &r.kick_zone}}) {
    for (const KickTrial& t : k->trials) {
      c.Field(name).Field(t.offset_x_m).Field(t.offset_y_m).Field(t.ball_x_m).Field(t.ball_y_m).Field(t.distance_m)
          .Field(t.direction_rad).Field(t.miss ? 1 : 0).Field(t.fell ? 1 : 0).Field(t.contact_s).Field(t.duration_s);
      c.EndRow();
    }
  }
  return c.text();
}

std::string ContactCsv(const CalibrationResult& r) {
  CsvBuilder c;
  for (const char* h : {"setup", "met", "closing_mps", "min_distance_m", "impact_falls", "push_falls", "pushing_s", "pushed_m"})
    c.Field(h);
  c.EndRow();
  for (const ContactTrial& t : r.contacts) {
    c.Field(t.setup).Field(t.met ? 1 : 0).Field(t.closing_mps).Field(t.min_distance_m).Field(t.impact_falls)
        .Field(t.push_falls).Field(t.pushing_s).Field(t.pushed_m);
    c.EndRow();
  }
  return c.text();
}

std::string GetUpCsv(const CalibrationResult& r) {
  CsvBuilder c;
  for (const char* h : {"from", "fell", "detected", "attempts", "stood", "time_to_stand_s"}) c.Field(h);
  c.EndRow();
  for (const auto& [name, g] : {std::pair{"front", &r.getup_front}, std::pair{"back", &r.getup_back}}) {
    for (const GetUpTrial& t : g->trials) {
      c.Field(name).Field(t.fell ? 1 : 0).Field(t.detected).Field(t.attempts).Field(t.stood ? 1 : 0).Field(t.time_to_stand_s);
      c.EndRow();
    }
  }
  return c.text();
}

// The speed along each direction's axis (gait-cycle means) over the first trial of each.
Status WalkFigure(const std::string& dir, const CalibrationResult& r) {
  std::vector<const WalkTrial*> first;
  for (const WalkPlan& p : WalkPlans()) {
    auto t = Trials(r, p.name);
    if (t.empty()) return Status::Ok();
    first.push_back(t.front());
  }
  CsvBuilder c;
  c.Field("t_s");
  for (const WalkPlan& p : WalkPlans()) c.Field(p.name);
  c.EndRow();
  double end = 1e9;
  for (const WalkTrial* w : first) end = std::min(end, w->samples.back().t_s);
  for (double t = 0; t + 0.4 <= end; t += 0.1) {
    c.Field(t + 0.2);
    for (const WalkTrial* w : first) {
      double sign = 1;
      const int axis = Axis(w->command, &sign);
      c.Field(sign * AxisRate(*w, axis, t, 0.4, false));
    }
    c.EndRow();
  }
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/walk_speed.csv", c.text()));
  Figure f;
  f.png_path = dir + "/walk_speed.png";
  f.data_path = dir + "/walk_speed.csv";
  Panel p;
  p.title = "true speed along the command (gait-cycle means), first trial of each";
  p.xlabel = "s since the command";
  p.ylabel = "m/s or rad/s";
  int col = 2;
  for (const WalkPlan& w : WalkPlans()) p.lines.push_back({w.name, col++, "lines", "", 1.5});
  f.panels.push_back(p);
  return DrawFigure(f);
}

Status KickFigure(const std::string& dir, const CalibrationResult& r) {
  if (std::none_of(r.kick_zone.trials.begin(), r.kick_zone.trials.end(), [](const KickTrial& t) { return !t.miss; }))
    return Status::Ok();
  CsvBuilder c;
  for (const char* h : {"lateral_offset_m", "distance_m", "direction_deg"}) c.Field(h);
  c.EndRow();
  for (const KickTrial& t : r.kick_zone.trials) {
    if (t.miss) continue;
    c.Field(t.offset_y_m).Field(t.distance_m).Field(t.direction_rad * kRadToDeg);
    c.EndRow();
  }
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/kick.csv", c.text()));
  Figure f;
  f.png_path = dir + "/kick.png";
  f.data_path = dir + "/kick.csv";
  Panel a, b;
  a.title = "kick distance against the ball's lateral offset (right foot)";
  a.xlabel = "offset from the zone's centre, to the left (m)";
  a.ylabel = "m";
  a.lines.push_back({"distance", 2, "points", "", 1.5});
  b.title = "kick direction off the foot's axis";
  b.xlabel = a.xlabel;
  b.ylabel = "deg, + left";
  b.lines.push_back({"direction", 3, "points", "", 1.5});
  f.panels = {a, b};
  return DrawFigure(f);
}

}  // namespace

Status WriteCalibration(const std::string& dir, const CalibrationResult& r, const std::vector<Estimate>& est,
                        const CalibrateOptions& opt, const nlohmann::json& metadata) {
  KA_RETURN_IF_ERROR(EnsureDirectory(dir));
  // calibration.toml: the adopted values under the embedded simulator's keys
  std::string toml = "# The embedded robot measured on rcssserver3d 0.7.2 (sync mode) by `keepaway3d simspark calibrate "
                     "--robot-type " + std::to_string(opt.robot_type) + " --trials " + std::to_string(opt.trials) +
                     " --seed " + std::to_string(opt.seed) + "`; docs/calibration.md.\n";
  toml += r.failed.empty() ? "" : "# incomplete: " + r.failed + "\n";
  toml += "[robot]\n";
  for (const Estimate& e : est) {
    if (!e.adopt) continue;
    char line[160];
    std::snprintf(line, sizeof line, "%s = %.6g  # sd %.3g, n %lld; was %.6g\n", e.key.substr(6).c_str(), e.value, e.spread,
                  e.n, e.previous);
    toml += line;
  }
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/calibration.toml", toml));
  // table.md
  std::string md = "| parameter | previous | measured | sd | n | adopted | how |\n|---|---|---|---|---|---|---|\n";
  for (const Estimate& e : est)
    md += "| `" + e.key + "` | " + Num(e.previous) + " | " + Num(e.value) + " | " + Num(e.spread) + " | " + std::to_string(e.n) +
          " | " + (e.adopt ? "yes" : "no") + " | " + e.how + " |\n";
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/table.md", md));
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/walk.csv", WalkCsv(r)));
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/kicks.csv", KickCsv(r)));
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/contacts.csv", ContactCsv(r)));
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/getups.csv", GetUpCsv(r)));
  nlohmann::json j = metadata;
  j["robot_type"] = opt.robot_type;
  j["trials"] = opt.trials;
  j["seed"] = opt.seed;
  j["complete"] = r.failed.empty();
  if (!r.failed.empty()) j["failed"] = r.failed;
  j["sim_seconds"] = r.sim_seconds;
  j["wall_seconds"] = r.wall_seconds;
  nlohmann::json params = nlohmann::json::object();
  for (const Estimate& e : est)
    params[e.key] = {{"value", e.value}, {"sd", e.spread}, {"n", e.n}, {"previous", e.previous}, {"adopted", e.adopt},
                     {"how", e.how}};
  j["parameters"] = params;
  j["statistics"] = CalibrationStatistics(r);
  KA_RETURN_IF_ERROR(WriteFileAtomic(dir + "/summary.json", j.dump(2) + "\n"));
  if (!GnuplotAvailable()) return Status::Ok();
  KA_RETURN_IF_ERROR(WalkFigure(dir, r));
  return KickFigure(dir, r);
}

}  // namespace ka::exp
