#include "exp/pass_follow.h"

#include <algorithm>

namespace ka::exp {

LivePassJudge::LivePassJudge(const keepaway::KeepawayParams& kp, LivePassParams p)
    : p_(p),
      follower_(keepaway::MakeRegion(kp), p.follow),
      decided_s_(static_cast<std::size_t>(kp.keepers), 0.0),
      kicks_(static_cast<std::size_t>(kp.keepers)) {}

void LivePassJudge::Reset(double start_s) {
  follower_.Clear();
  std::fill(decided_s_.begin(), decided_s_.end(), start_s);
  std::fill(kicks_.begin(), kicks_.end(), PendingKick{});
  have_prev_ = have_speed_ = false;
  prev_t_ = prev_speed_ = 0;
  kick_t_ = -1;
  misses_ = 0;
}

void LivePassJudge::PassDecided(int keeper, double game_s) {
  if (keeper >= 0 && keeper < static_cast<int>(decided_s_.size())) decided_s_[static_cast<std::size_t>(keeper)] = game_s;
}

void LivePassJudge::KickStarted(int keeper, int intended, double game_s) {
  if (keeper < 0 || keeper >= static_cast<int>(kicks_.size())) return;
  PendingKick& k = kicks_[static_cast<std::size_t>(keeper)];
  if (k.pending) ++misses_;  // the one before never met the ball
  k = {true, intended, game_s};
}

void LivePassJudge::Update(const keepaway::RefereeInput& in) {
  // the ball's velocity from the previous frame, when it is near enough in time
  const double dt = in.time_s - prev_t_;
  const bool speed_known = have_prev_ && dt > 0 && dt <= p_.frame_gap_max_s;
  const double speed = speed_known ? Distance(in.ball, prev_ball_) / dt : 0.0;
  // kick motions whose time passed without the ball jumping missed it
  for (PendingKick& k : kicks_)
    if (k.pending && in.time_s - k.started_s > p_.kick_contact_max_s) {
      k.pending = false;
      ++misses_;
    }
  // a jump of the ball's speed near a keeper whose kick motion runs: the foot met the ball
  int kicker = -1;
  if (speed_known && have_speed_ && speed - prev_speed_ >= p_.kick_jump_mps) {
    double best = p_.kick_reach_m;
    for (std::size_t k = 0; k < kicks_.size() && k < in.keepers.size(); ++k) {
      const double d = Distance(in.keepers[k], prev_ball_);
      if (kicks_[k].pending && d <= best) best = d, kicker = static_cast<int>(k);
    }
  }
  if (kicker >= 0) {
    const std::size_t k = static_cast<std::size_t>(kicker);
    follower_.Kick(kicker, kicks_[k].intended, in.time_s - decided_s_[k], speed, in.ball);
    kicks_[k].pending = false;
    kick_t_ = in.time_s;
  } else if (speed_known) {
    // the kick's first frames: its speed is their highest; then the pass rules
    if (kick_t_ >= 0 && in.time_s - kick_t_ <= p_.speed_window_s) follower_.RaiseSpeed(speed);
    follower_.Update(in.ball, speed, in.keepers, in.takers);
  }
  have_speed_ = speed_known;
  prev_speed_ = speed;
  have_prev_ = true;
  prev_t_ = in.time_s;
  prev_ball_ = last_ball_ = in.ball;
}

void LivePassJudge::Finish() { follower_.Finish(last_ball_); }

}  // namespace ka::exp
