// Robots pushing robots, measured on the truth in the same way in both
// worlds (the embedded simulator's state, the real server's monitor), so
// that the embedded robot's falls under contact can be set against the real
// robot's (docs/calibration.md, "Falls under pushing").
//
// A robot is in contact while it stands within distance_m of another
// standing robot; each such stretch is a spell. A fall (the robot's truth
// turning to lying) counts against the spell it came in, or that ended at
// most after_s before it: an impact fall if that spell lasted at most
// impact_s, a push fall otherwise. The push exposure is the time spells
// last beyond their first impact_s, so push_falls / push_robot_s is a rate
// per second of pushing, comparable to robot.push_fall_rate_per_s.
#pragma once

#include <span>
#include <vector>

#include "core/params.h"
#include "geometry/geometry.h"

namespace ka::keepaway {

struct ContactParams {
  double distance_m = 0.25;  // m, torsos nearer than this touch: twice robot.body_radius_m (0.105, measured) and 4 cm for arms and sway, ours
  double impact_s = 0.5;     // s, a spell's first part, whose falls are the impact's, ours
  double after_s = 1.0;      // s, a fall this soon after a spell ended still counts against it (a real robot takes about 1 s to reach the ground), ours
  Status Validate() const;
};
void Describe(ContactParams& p, ParamRegistry& r);

struct ContactCounts {
  double contact_robot_s = 0;  // robot-seconds in contact
  double push_robot_s = 0;     // of them, beyond the first impact_s of a spell
  long long spells = 0;        // spells begun
  long long falls = 0;         // every fall while measured
  long long impact_falls = 0;  // falls against a spell of at most impact_s
  long long push_falls = 0;    // falls against a longer spell
  void Add(const ContactCounts& o);
  // push_falls per push_robot_s; 0 without exposure
  double push_fall_rate_per_s() const { return push_robot_s > 0 ? static_cast<double>(push_falls) / push_robot_s : 0.0; }
  // impact_falls per spell; 0 without spells
  double impact_fall_share() const { return spells > 0 ? static_cast<double>(impact_falls) / static_cast<double>(spells) : 0.0; }
};

class ContactMeter {
 public:
  explicit ContactMeter(const ContactParams& p = {}) : p_(p) {}
  // Starts afresh: the next Update only sets how the robots stand.
  void Reset();
  // The truth at time t: every robot's ground point and whether it lies.
  void Update(double t, std::span<const Vec2> robots, std::span<const char> lying);
  const ContactCounts& counts() const { return counts_; }

 private:
  struct Robot {
    bool lying = false, in_contact = false;
    double spell_start_s = 0, last_contact_s = -1e18;
  };
  ContactParams p_;
  ContactCounts counts_;
  std::vector<Robot> robots_;
  bool started_ = false;
  double last_t_ = 0;
};

}  // namespace ka::keepaway
