#include "sim/hear.h"

#include <algorithm>

namespace ka::sim {

Status Validate(const HearParams& p) {
  if (!(p.range_m >= 0)) return Status::Error("hear.range_m must be >= 0");
  if (p.max_chars < 1) return Status::Error("hear.max_chars must be >= 1");
  if (p.hear_max < 0) return Status::Error("hear.hear_max must be >= 0");
  if (p.hear_inc < 0) return Status::Error("hear.hear_inc must be >= 0");
  if (p.hear_decay < 1) return Status::Error("hear.hear_decay must be >= 1");
  return Status::Ok();
}

void Describe(HearParams& p, ParamRegistry& r) {
  ParamRegistry::Scope scope(r, "hear");
  r.Add("range_m", &p.range_m, "m", "farthest listener from the speaker",
        "SimSpark SoccerRuleAspect mAudioCutDist (simspark-facts.md 2.3)", {0, 1000});
  r.Add("max_chars", &p.max_chars, "characters", "longer messages are dropped",
        "SimSpark SoccerRuleAspect mSayMsgSize (simspark-facts.md 2.3)", {1, 1000});
  r.Add("hear_max", &p.hear_max, "units", "ceiling and start value of each hearing capacity",
        "SimSpark AgentState mHearMax (simspark-facts.md 2.3)", {0, 1000});
  r.Add("hear_inc", &p.hear_inc, "units", "capacity refunded per cycle",
        "SimSpark AgentState mHearInc (simspark-facts.md 2.3)", {0, 1000});
  r.Add("hear_decay", &p.hear_decay, "units", "capacity an accepted message costs",
        "SimSpark AgentState mHearDecay (simspark-facts.md 2.3)", {1, 1000});
}

HearCapacity::HearCapacity(const HearParams& p)
    : max_(p.hear_max), inc_(p.hear_inc), decay_(p.hear_decay), mate_(p.hear_max), opp_(p.hear_max) {}

bool HearCapacity::TryAccept(bool teammate) {
  // pay from the sender's side when enough is left
  int& cap = teammate ? mate_ : opp_;
  if (cap < decay_) return false;
  cap -= decay_;
  return true;
}

void HearCapacity::Tick() {
  // refund both sides up to the ceiling
  mate_ = std::min(max_, mate_ + inc_);
  opp_ = std::min(max_, opp_ + inc_);
}

bool InHearRange(const HearParams& p, Vec2 speaker, Vec2 listener) {
  return Distance(speaker, listener) <= p.range_m;
}

bool Hears(const HearParams& p, HearCapacity& listener_capacity, bool self, bool teammate, Vec2 speaker,
           Vec2 listener, std::size_t message_chars) {
  // too long: nobody hears it, not even the speaker
  if (message_chars > static_cast<std::size_t>(p.max_chars)) return false;
  // the speaker hears itself, without cost
  if (self) return true;
  // others need range, then capacity
  if (!InHearRange(p, speaker, listener)) return false;
  return listener_capacity.TryAccept(teammate);
}

double HearDirectionRad(Vec2 speaker, Vec2 listener, bool listener_is_right_team) {
  const double a = Heading(speaker - listener);
  return listener_is_right_team ? NormalizeAngle(a + kPi) : a;
}

}  // namespace ka::sim
