// What became of each keeper's kick, judged on the true state, with one set
// of rules for both worlds. PassFollower follows one kick until a robot has
// the ball (received by a keeper, intercepted by a taker), the ball leaves
// the region or stops; a new kick ends the one followed ("ended"), so does
// the episode's end.
//
// The embedded episode tells PassFollower of a kick the step its foot meets
// the ball (the simulator knows). On the real server LivePassJudge finds
// that moment on the monitor's truth: the ball's speed, from successive
// monitor frames, jumps near a keeper whose kick motion started shortly
// before; a kick motion with no such jump missed the ball.
#pragma once

#include <span>
#include <vector>

#include "env/pass_follow.h"
#include "exp/keepaway_episode.h"
#include "geometry/geometry.h"
#include "keepaway/task.h"

namespace ka::exp {

using env::PassFollower;
using env::PassFollowParams;

struct LivePassParams {
  double kick_jump_mps = 0.5;       // m/s, a rise of the ball's speed between two monitor frames that is a kick, ours
  double kick_reach_m = 0.5;        // m, the ball this near the kicker's ground point before the jump, ours
  double kick_contact_max_s = 1.5;  // s of game time from a kick motion's start to its jump, at most; later: a miss, ours
  double speed_window_s = 0.1;      // s, a kick's speed is the highest in this long after the jump, ours
  double frame_gap_max_s = 0.2;     // s, two monitor frames further apart give no ball velocity, ours
  PassFollowParams follow;
};

// The passes of a live episode, judged on the monitor's frames (game time).
//
// A kick starts at the monitor frame where the ball's speed rises by
// kick_jump_mps or more over the previous frame's while the ball was within
// kick_reach_m of a keeper whose kick motion started at most
// kick_contact_max_s before (KickStarted; the nearest such keeper is the
// passer). The kick motion alone would start it too early (the wind-up
// before the foot meets the ball, the ball still at rest) and would count
// kicks that miss; the jump alone would count a keeper walking into the
// ball. A kick motion with no jump in its time is a kick miss.
class LivePassJudge {
 public:
  LivePassJudge(const keepaway::KeepawayParams& kp, LivePassParams p = {});

  // A new episode starting at game time `start_s`.
  void Reset(double start_s);
  // Keeper `keeper` decided to pass at game time `game_s` (its skill time starts).
  void PassDecided(int keeper, double game_s);
  // Keeper `keeper`'s kick motion started at game time `game_s`, aimed at keeper `intended` (-1: none).
  void KickStarted(int keeper, int intended, double game_s);
  // One monitor frame with a new game time: the ball and the robots' ground points.
  void Update(const keepaway::RefereeInput& in);
  // The episode's end: the kick followed ends "ended".
  void Finish();

  const std::vector<PassRecord>& passes() const { return follower_.passes(); }
  long long kick_misses() const { return misses_; }

 private:
  struct PendingKick {
    bool pending = false;
    int intended = -1;
    double started_s = 0;
  };
  LivePassParams p_;
  PassFollower follower_;
  std::vector<double> decided_s_;     // per keeper, its last pass decision (the episode's start if none)
  std::vector<PendingKick> kicks_;    // per keeper, a kick motion not yet matched to a jump
  bool have_prev_ = false, have_speed_ = false;
  double prev_t_ = 0, prev_speed_ = 0, kick_t_ = -1;
  Vec2 prev_ball_, last_ball_;
  long long misses_ = 0;
};

}  // namespace ka::exp
