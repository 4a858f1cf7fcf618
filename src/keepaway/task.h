// The keepaway task of the paper's Section IV-B, general in the number of
// keepers and takers: the region, the episode start, the referee that ends
// an episode, and the parameters of all of it.
//
// The referee needs the true world state, but keepaway/ never sees the
// simulator: it takes plain geometry (RefereeInput) that the experiment code
// fills from the simulator's ground truth. Agents never get a RefereeInput.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "core/params.h"
#include "core/rng.h"
#include "geometry/geometry.h"
#include "keepaway/contact.h"
#include "keepaway/skills.h"

namespace ka::keepaway {

struct KeepawayParams {
  // teams
  int keepers = 3;                  // 1, the paper's 3 vs 1 (Section IV-B)
  int takers = 1;                   // 1, the paper: one taker, "more or better takers would require enhanced low-level skills"
  // region: a rectangle at the centre of the field
  double region_length_m = 6.0;     // m, along x, the paper: "a 6 m by 6 m area in the center of the field"
  double region_width_m = 6.0;      // m, along y, the paper
  // start (keepaway-facts.md 1.2: keepers at corners with inward jitter, takers at the remaining corner, ball near a keeper)
  double start_inset_m = 0.4;       // m, least distance of a start position from its corner along each axis, ours
  double start_jitter_m = 0.5;      // m, uniform extra inward offset per axis, ours: 2D uses [0, 3] m of 20 m (15 %)
  double ball_offset_m = 0.45;      // m, ball placed this far from the first keeper towards the region centre, ours
  double ball_jitter_m = 0.1;       // m, uniform jitter of the ball start per axis, ours
  // end of an episode (keepaway-facts.md 1.2: out of the region, or a take)
  double touch_distance_m = 0.16;   // m, ball centre within this of a taker's centre is a touch (body 0.10 + ball 0.042 + contact), ours; ends at once as in rcssserver3d keepaway
  double control_distance_m = 0.28; // m, ball centre within this of a taker's centre counts towards control, ours: the foot's reach, kick zone 0.24 m + ball radius 0.042 m; changed from 0.35 after looking at always-hold episodes (docs/keepaway.md)
  double control_time_s = 0.4;      // s, accumulated taker control time that ends the episode, ours (2D: 4 cycles of 100 ms)
  double max_episode_s = 600.0;     // s, an episode is cut here (truncated, not a taker's win), ours
  // the SMDP
  double hold_duration_s = 0.2;     // s, HOLD-BALL lasts this long, the paper (Section IV-B)
  KeeperSkillParams skill;          // the hand-coded skills
  ContactParams contact;            // measuring falls under contact (evaluation only)
  Status Validate() const;
};
void Describe(KeepawayParams& p, ParamRegistry& r);
// Checks that the region holds the robots: `robot_radius_m` is the body's.
Status ValidateRegion(const KeepawayParams& p, double robot_radius_m);

// The largest team sizes (a SimSpark team has 11 players).
inline constexpr int kMaxKeepers = 11;
inline constexpr int kMaxTakers = 11;

// The region, centred at the field centre.
struct Region {
  double half_length_m = 3, half_width_m = 3;
  bool Contains(Vec2 p) const { return std::abs(p.x) <= half_length_m && std::abs(p.y) <= half_width_m; }
  Vec2 centre() const { return {0, 0}; }
  // The point inside the region shrunk by `margin_m` nearest to `p`.
  Vec2 Clamp(Vec2 p, double margin_m) const;
};
Region MakeRegion(const KeepawayParams& p);

// Where an episode starts.
struct EpisodeStart {
  std::vector<Pose2> keepers;  // keeper k has uniform number k + 1
  std::vector<Pose2> takers;
  Vec2 ball;
};
// A start drawn from `rng`: the first three keepers at three corners (a
// random rotation picks which), further keepers near the centre, every
// taker at the remaining corner, everyone facing the centre, the ball near
// keeper 1 on its way to the centre.
EpisodeStart DrawStart(const KeepawayParams& p, Rng& rng);

enum class EndReason { kNone, kOut, kTaken, kTimeLimit };
std::string_view EndReasonName(EndReason r);  // "none", "out", "taken", "time"

// The true positions the referee judges, filled by the experiment.
struct RefereeInput {
  double time_s = 0;
  Vec2 ball;
  std::span<const Vec2> keepers;
  std::span<const Vec2> takers;
};

// Ends an episode when the ball leaves the region (its centre outside the
// rectangle), a taker touches it (centre distance <= touch_distance_m, as
// rcssserver3d's keepaway ends on a taker's touch), or a taker controls it
// for control_time_s: the 2D referee's counter (keepaway-facts.md 1.2) adds
// every cycle with a taker within control_distance_m of the ball, goes back
// to 0 on a cycle with a keeper and no taker that near, and otherwise keeps.
// The end is absorbing: once ended, the referee keeps returning the same
// reason and time.
class Referee {
 public:
  explicit Referee(const KeepawayParams& p) : p_(p), region_(MakeRegion(p)) {}
  void Reset(double start_s);
  // Judges one cycle; returns the end reason (kNone while play goes on).
  EndReason Update(const RefereeInput& in);
  bool ended() const { return reason_ != EndReason::kNone; }
  EndReason reason() const { return reason_; }
  double start_s() const { return start_s_; }
  double end_s() const { return end_s_; }
  // Episode length: the time the keepers kept the ball (so far, if not ended).
  double duration_s() const { return end_s_ - start_s_; }
  double control_s() const { return control_s_; }

 private:
  KeepawayParams p_;
  Region region_;
  double start_s_ = 0, end_s_ = 0, last_s_ = 0, control_s_ = 0;
  EndReason reason_ = EndReason::kNone;
};

}  // namespace ka::keepaway
