#include "keepaway/contact.h"

#include <algorithm>

namespace ka::keepaway {

Status ContactParams::Validate() const {
  if (!(distance_m > 0)) return Status::Error("keepaway.contact.distance_m must be positive");
  if (impact_s < 0 || after_s < 0) return Status::Error("keepaway.contact.impact_s and after_s must not be negative");
  return Status::Ok();
}

void Describe(ContactParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "contact");
  r.Add("distance_m", &p.distance_m, "m", "robots' ground points nearer than this touch (measuring falls under contact in both worlds)",
        "ours: twice robot.body_radius_m (0.105 m, measured) and 4 cm for arms and sway", {1e-3, 10});
  r.Add("impact_s", &p.impact_s, "s", "a contact's first part: its falls are the impact's, later ones the push's", "ours", {0, 10});
  r.Add("after_s", &p.after_s, "s", "a fall this soon after a contact ended still counts against it",
        "ours: a real robot takes about 1 s to reach the ground", {0, 10});
}

void ContactCounts::Add(const ContactCounts& o) {
  contact_robot_s += o.contact_robot_s;
  push_robot_s += o.push_robot_s;
  spells += o.spells;
  falls += o.falls;
  impact_falls += o.impact_falls;
  push_falls += o.push_falls;
}

void ContactMeter::Reset() {
  counts_ = {};
  robots_.clear();
  started_ = false;
}

void ContactMeter::Update(double t, std::span<const Vec2> robots, std::span<const char> lying) {
  const std::size_t n = std::min(robots.size(), lying.size());
  if (!started_ || robots_.size() != n) {
    // how they stand now; a robot already lying is no new fall
    robots_.assign(n, Robot{});
    for (std::size_t i = 0; i < n; ++i) robots_[i].lying = lying[i] != 0;
    started_ = true;
    last_t_ = t;
    return;
  }
  const double dt = t - last_t_;
  if (!(dt > 0)) return;  // the same instant again, or a clock set back
  last_t_ = t;
  for (std::size_t i = 0; i < n; ++i) {
    Robot& r = robots_[i];
    const bool lies = lying[i] != 0;
    if (lies && !r.lying) {
      ++counts_.falls;
      // against the spell it came in or that just ended
      if (r.in_contact || t - r.last_contact_s <= p_.after_s)
        ++(r.last_contact_s - r.spell_start_s <= p_.impact_s ? counts_.impact_falls : counts_.push_falls);
    }
    r.lying = lies;
    bool touch = false;
    for (std::size_t j = 0; j < n && !lies && !touch; ++j)
      touch = j != i && lying[j] == 0 && Distance(robots[i], robots[j]) < p_.distance_m;
    if (touch) {
      if (!r.in_contact) {
        ++counts_.spells;
        r.spell_start_s = last_t_ - dt;
      }
      counts_.contact_robot_s += dt;
      if (t - r.spell_start_s > p_.impact_s) counts_.push_robot_s += std::min(dt, t - r.spell_start_s - p_.impact_s);
      r.last_contact_s = t;
    }
    r.in_contact = touch;
  }
}

}  // namespace ka::keepaway
