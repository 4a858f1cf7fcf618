#include "exp/walk_optimize.h"

#include <algorithm>
#include <cmath>

namespace ka::exp {

motion::WalkRequest RandomWalkCommand(Rng& rng, const motion::WalkParams& p) {
  const double T = p.step_period_s;
  motion::WalkRequest r;
  if (rng.Uniform() < 0.1) return r;  // a stop
  bool any = false;
  while (!any) {
    if (rng.Uniform() < 0.6) {
      const double u = rng.Uniform(-1.0, 1.0);
      r.vx_mps = u * (u >= 0 ? p.max_step_x_m : p.max_step_back_m) / T;
      any = true;
    }
    if (rng.Uniform() < 0.6) {
      r.vy_mps = rng.Uniform(-1.0, 1.0) * p.max_step_y_m / T;
      any = true;
    }
    if (rng.Uniform() < 0.6) {
      r.omega_rps = rng.Uniform(-1.0, 1.0) * p.max_turn_rad / T;
      any = true;
    }
  }
  return r;
}

void WalkTally::Begin(const motion::WalkRequest& command, const Pose2& truth) {
  End();
  segments_.push_back({});
  segments_.back().command = command;
  start_ = last_ = truth;
  open_ = true;
}

void WalkTally::Add(const Pose2& truth, const motion::WalkOdometry& odo, double dt) {
  if (!open_) return;
  WalkSegment& s = segments_.back();
  s.seconds += dt;
  // the turns summed, not wrapped into one turn
  const double odo_yaw = s.odometry.theta + odo.dtheta_rad;
  const double true_yaw = s.truth.theta + NormalizeAngle(truth.theta - last_.theta);
  s.odometry = Compose(s.odometry, Pose2{{odo.dx_m, odo.dy_m}, odo.dtheta_rad});
  s.odometry.theta = odo_yaw;
  s.true_path_m += Norm(truth.p - last_.p);
  s.truth = {Between(start_, truth).p, true_yaw};
  last_ = truth;
}

void WalkTally::End() {
  if (open_ && segments_.back().seconds <= 0) segments_.pop_back();
  open_ = false;
}

double WalkTally::seconds() const {
  double t = 0;
  for (const WalkSegment& s : segments_) t += s.seconds;
  return t;
}

Pose2 WalkTally::MeanTrueVelocity() const {
  Pose2 v;
  const double t = seconds();
  if (t <= 0) return v;
  for (const WalkSegment& s : segments_) {
    v.p.x += s.truth.p.x;
    v.p.y += s.truth.p.y;
    v.theta += s.truth.theta;
  }
  return {{v.p.x / t, v.p.y / t}, v.theta / t};
}

namespace {
// The time-weighted mean of f over the segments.
template <typename F>
double TimeMean(const std::vector<WalkSegment>& segments, F f) {
  double t = 0, sum = 0;
  for (const WalkSegment& s : segments) {
    t += s.seconds;
    sum += f(s);
  }
  return t > 0 ? sum / t : 0;
}
}  // namespace

double WalkTally::MeanTrueSpeed() const {
  return TimeMean(segments_, [](const WalkSegment& s) { return s.true_path_m; });
}
double WalkTally::MeanTrueTurnRate() const {
  return TimeMean(segments_, [](const WalkSegment& s) { return std::abs(s.truth.theta); });
}
double WalkTally::MeanAskedSpeed() const {
  return TimeMean(segments_, [](const WalkSegment& s) { return std::hypot(s.command.vx_mps, s.command.vy_mps) * s.seconds; });
}
double WalkTally::MeanAskedTurnRate() const {
  return TimeMean(segments_, [](const WalkSegment& s) { return std::abs(s.command.omega_rps) * s.seconds; });
}

double WalkTally::MeanOdometryErrorM() const {
  if (segments_.empty()) return 0;
  double e = 0;
  for (const WalkSegment& s : segments_) e += Norm(s.odometry.p - s.truth.p);
  return e / static_cast<double>(segments_.size());
}

double WalkTally::OdometryErrorPerMetre() const {
  double e = 0, m = 0;
  for (const WalkSegment& s : segments_) {
    e += Norm(s.odometry.p - s.truth.p);
    m += s.true_path_m;
  }
  return m > 0 ? e / m : 0;
}

double WalkTally::MeanOdometryYawErrorRad() const {
  if (segments_.empty()) return 0;
  double e = 0;
  for (const WalkSegment& s : segments_) e += std::abs(NormalizeAngle(s.odometry.theta - s.truth.theta));
  return e / static_cast<double>(segments_.size());
}

EsResult OnePlusOneEs(const std::function<double(const std::vector<double>&)>& f, const std::vector<double>& x0,
                      const std::vector<double>& sigma, const std::vector<double>& lo, const std::vector<double>& hi,
                      const EsOptions& opt) {
  const std::size_t n = x0.size();
  Rng rng(opt.seed);
  EsResult r;
  auto clamp = [&](std::vector<double> x) {
    for (std::size_t i = 0; i < n; ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
    return x;
  };
  r.best = clamp(x0);
  r.best_value = f(r.best);
  r.evaluations = 1;
  r.history.push_back(r.best_value);
  double scale = 1.0;
  // the 1/5th rule: grow the step after a success, shrink it after a
  // failure, so that about one mutation in five succeeds
  const double grow = std::exp(0.8 / std::sqrt(static_cast<double>(n) + 1.0)), shrink = std::pow(grow, -0.25);
  while (r.evaluations < opt.evaluations) {
    std::vector<double> x = r.best;
    for (std::size_t i = 0; i < n; ++i) x[i] += scale * sigma[i] * rng.Normal();
    x = clamp(std::move(x));
    const double v = f(x);
    ++r.evaluations;
    if (v <= r.best_value) {
      r.best = std::move(x);
      r.best_value = v;
      scale *= grow;
    } else {
      scale *= shrink;
    }
    r.history.push_back(r.best_value);
  }
  return r;
}

}  // namespace ka::exp
