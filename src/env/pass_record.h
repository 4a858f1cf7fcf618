// The record of one keeper's kick (env/pass_follow.h follows it).
#pragma once

#include <string>

namespace ka::env {

// What became of one kick by a keeper, judged on the true state.
struct PassRecord {
  int passer = 0;               // keeper index
  int intended = -1;            // keeper index the passer aimed at
  double skill_s = 0;           // from the decision to pass to the foot meeting the ball
  double speed_mps = 0;         // ball speed just after the kick
  double distance_m = 0;        // ball travel until the pass ended
  std::string outcome;          // "received" (by a keeper), "intercepted" (a taker), "out", "stopped", "ended"
  bool to_intended = false;     // received by the keeper it was aimed at
};

}  // namespace ka::env
