// What became of each keeper's kick, judged on the true state, with one set
// of rules for both worlds. PassFollower follows one kick until a robot has
// the ball (received by a keeper, intercepted by a taker), the ball leaves
// the region or stops; a new kick ends the one followed ("ended"), so does
// the episode's end. The embedded episode (env/keepaway_env.h) tells it of a
// kick the step its foot meets the ball (the simulator knows); on the real
// server exp::LivePassJudge (exp/pass_follow.h) finds that moment on the
// monitor's truth.
#pragma once

#include <span>
#include <vector>

#include "env/pass_record.h"
#include "geometry/geometry.h"
#include "keepaway/task.h"

namespace ka::env {

struct PassFollowParams {
  double receive_distance_m = 0.3;  // m, a robot this near the ball after a kick has received it, ours
  double stopped_speed_mps = 0.05;  // m/s, a pass slower than this has stopped, ours
};

// Follows one kick at a time; the finished ones are kept in kick order.
class PassFollower {
 public:
  explicit PassFollower(const keepaway::Region& region, PassFollowParams p = {}) : region_(region), p_(p) {}

  // Keeper `passer`'s kick met the ball, now at `ball`: the kick followed so
  // far ends there ("ended"), this one is followed. `intended` is the keeper
  // it was aimed at (-1: none), `skill_s` the time since the decision to
  // pass, `speed_mps` the ball's speed just after the kick.
  void Kick(int passer, int intended, double skill_s, double speed_mps, Vec2 ball);
  // The kick followed left the foot faster than first seen (the real
  // server's foot pushes the ball over a few cycles): its speed is the highest.
  void RaiseSpeed(double speed_mps);
  // One look at the true state after a step without a kick: the first robot
  // (keepers, then takers, in index order; not the passer) within the receive
  // distance has the ball; else the ball out of the region; else a ball
  // slower than the stopped speed.
  void Update(Vec2 ball, double ball_speed_mps, std::span<const Vec2> keepers, std::span<const Vec2> takers);
  // The episode's end: the kick followed ends "ended" at `ball`.
  void Finish(Vec2 ball);

  bool following() const { return active_; }
  const std::vector<PassRecord>& passes() const { return done_; }
  void Clear();

 private:
  void Close(const char* outcome, Vec2 ball);

  keepaway::Region region_;
  PassFollowParams p_;
  bool active_ = false;
  PassRecord rec_;
  Vec2 from_;
  std::vector<PassRecord> done_;
};

}  // namespace ka::env
