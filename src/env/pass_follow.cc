#include "env/pass_follow.h"

#include <algorithm>

namespace ka::env {

void PassFollower::Kick(int passer, int intended, double skill_s, double speed_mps, Vec2 ball) {
  if (active_) Close("ended", ball);
  rec_ = PassRecord{};
  rec_.passer = passer;
  rec_.intended = intended;
  rec_.skill_s = skill_s;
  rec_.speed_mps = speed_mps;
  from_ = ball;
  active_ = true;
}

void PassFollower::RaiseSpeed(double speed_mps) {
  if (active_) rec_.speed_mps = std::max(rec_.speed_mps, speed_mps);
}

void PassFollower::Update(Vec2 ball, double ball_speed_mps, std::span<const Vec2> keepers, std::span<const Vec2> takers) {
  if (!active_) return;
  // someone has the ball: keepers first, then takers, never the passer
  const int nk = static_cast<int>(keepers.size()), n = nk + static_cast<int>(takers.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 robot = i < nk ? keepers[static_cast<std::size_t>(i)] : takers[static_cast<std::size_t>(i - nk)];
    if (i == rec_.passer || Distance(robot, ball) > p_.receive_distance_m) continue;
    rec_.to_intended = i == rec_.intended;
    Close(i < nk ? "received" : "intercepted", ball);
    return;
  }
  // else the ball left the region, or it stopped
  if (!region_.Contains(ball)) Close("out", ball);
  else if (ball_speed_mps < p_.stopped_speed_mps) Close("stopped", ball);
}

void PassFollower::Finish(Vec2 ball) {
  if (active_) Close("ended", ball);
}

void PassFollower::Clear() {
  active_ = false;
  done_.clear();
}

void PassFollower::Close(const char* outcome, Vec2 ball) {
  rec_.outcome = outcome;
  rec_.distance_m = Distance(from_, ball);
  active_ = false;
  done_.push_back(rec_);
}

}  // namespace ka::env
