#include "live/records.h"

#include <algorithm>
#include <cmath>

namespace ka::live {

void TruthTimeline::Add(const simspark::MonitorScene& scene, std::vector<simspark::RobotTruth> robots) {
  const double t = scene.time_s();
  const auto ball = scene.Ball();
  if (!(t > 0) || !ball) return;
  Sample s{t, *ball, std::move(robots)};
  if (!samples_.empty()) {
    const double last = samples_.back().time_s;
    if (std::abs(t - last) < 1e-6) {
      samples_.back() = std::move(s);
      return;
    }
    if (t < last) return;  // the clock went back (a new half): keep the first stretch
  }
  samples_.push_back(std::move(s));
}

std::optional<Vec3> TruthTimeline::BallAt(double t, double max_gap_s) const {
  if (samples_.empty()) return std::nullopt;
  // the first sample at or after t
  const auto it = std::lower_bound(samples_.begin(), samples_.end(), t,
                                   [](const Sample& s, double v) { return s.time_s < v; });
  if (it != samples_.end() && std::abs(it->time_s - t) < 1e-6) return it->ball;
  if (it == samples_.begin() || it == samples_.end()) {
    if (it == samples_.end() && std::abs(samples_.back().time_s - t) < 1e-6) return samples_.back().ball;
    return std::nullopt;
  }
  const Sample& a = *(it - 1);
  const Sample& b = *it;
  if (b.time_s - a.time_s > max_gap_s) return std::nullopt;
  const double w = (t - a.time_s) / (b.time_s - a.time_s);
  return a.ball + (b.ball - a.ball) * w;
}

std::optional<Pose2> TruthTimeline::RobotAt(simspark::Side side, int unum, double t, double max_gap_s) const {
  if (samples_.empty()) return std::nullopt;
  const auto it = std::lower_bound(samples_.begin(), samples_.end(), t,
                                   [](const Sample& s, double v) { return s.time_s < v; });
  // the nearest of the two neighbours
  const Sample* best = nullptr;
  if (it != samples_.end()) best = &*it;
  if (it != samples_.begin() && (best == nullptr || t - (it - 1)->time_s < best->time_s - t)) best = &*(it - 1);
  if (best == nullptr || std::abs(best->time_s - t) > max_gap_s) return std::nullopt;
  for (const auto& r : best->robots)
    if (r.side == side && r.unum == unum) return r.pose;
  return std::nullopt;
}

}  // namespace ka::live
