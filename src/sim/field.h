// The soccer field: dimensions of the RoboCup 2011 server (rcssserver3d
// 0.6.5) by default, and the landmarks the vision perceptor reports.
#pragma once

#include "core/params.h"
#include "geometry/geometry.h"
#include "sim/io/percept.h"

namespace ka::sim {

struct FieldParams {
  double length_m = 21.0;      // m, FieldLength of rcssserver3d 0.6.5, RoboCup 2011 (simspark-facts.md 4.2)
  double width_m = 14.0;       // m, FieldWidth, 0.6.5 (simspark-facts.md 4.2)
  double goal_width_m = 2.1;   // m, GoalWidth (simspark-facts.md 4.2)
  double goal_height_m = 0.8;  // m, GoalHeight; the goal-post landmarks sit at this height (simspark-facts.md 3)
  Status Validate() const;
};
void Describe(FieldParams& p, ParamRegistry& r);

// Field-frame position of a landmark (origin at the centre, +x towards the
// right goal, z up): corner flags at z = 0, goal-post tops at z = goal height.
Vec3 LandmarkPosition(const FieldParams& f, Landmark l);

}  // namespace ka::sim
