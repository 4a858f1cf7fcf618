// SimSpark's hearing rules (rcssserver3d 0.7.2, SoccerRuleAspect::Broadcast
// and AgentState; reference/simspark-facts.md §2.3): a message reaches every
// agent of both teams within 50 m of the speaker; each listener has two
// separate capacities, for teammates and for opponents: accepting a message
// costs `decay`, every cycle refunds `inc` up to `max`. With the defaults a
// listener accepts at most one teammate and one opponent message every 2
// cycles; the first one processed wins. The speaker always hears itself.
#pragma once

#include <cstddef>

#include "core/params.h"
#include "core/status.h"
#include "geometry/geometry.h"

namespace ka::sim {

struct HearParams {
  double range_m = 50;  // m, farthest listener (speaker torso to listener), SimSpark mAudioCutDist
  int max_chars = 20;   // characters, longer messages are dropped, SimSpark mSayMsgSize
  int hear_max = 2;     // capacity units, ceiling of each capacity (and its start value), SimSpark AgentState mHearMax
  int hear_inc = 1;     // capacity units, refund per cycle, SimSpark AgentState mHearInc
  int hear_decay = 2;   // capacity units, cost of an accepted message, SimSpark AgentState mHearDecay
};

Status Validate(const HearParams& p);
// Registers every field under "hear.<field>".
void Describe(HearParams& p, ParamRegistry& r);

// One listener's two capacities. Call TryAccept for each message of a cycle
// in processing order, then Tick once at the end of the cycle.
class HearCapacity {
 public:
  explicit HearCapacity(const HearParams& p = {});
  // Accepts (and pays for) a message from a teammate or an opponent, or
  // refuses it when that capacity is exhausted. Not for the listener's own
  // messages, which are always heard.
  bool TryAccept(bool teammate);
  // One cycle passed: refunds both capacities.
  void Tick();
  int mate_capacity() const { return mate_; }
  int opponent_capacity() const { return opp_; }

 private:
  int max_, inc_, decay_;
  int mate_, opp_;
};

// Who is heard by whom, ignoring capacity: the message length is allowed and
// the listener is within range of the speaker (positions on the field).
bool InHearRange(const HearParams& p, Vec2 speaker, Vec2 listener);

// The whole rule for one message and one listener: the speaker's own message
// is always delivered; another listener needs the length limit, the range and
// capacity (which it pays only when the other two hold).
bool Hears(const HearParams& p, HearCapacity& listener_capacity, bool self, bool teammate, Vec2 speaker,
           Vec2 listener, std::size_t message_chars);

// The direction SimSpark reports to a listener: atan2 of (speaker -
// listener) in the listener team's field frame (the right team's frame is
// turned by 180 degrees), not relative to the listener's heading.
double HearDirectionRad(Vec2 speaker, Vec2 listener, bool listener_is_right_team);

}  // namespace ka::sim
