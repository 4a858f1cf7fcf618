#include "sim/field.h"

namespace ka::sim {

Status FieldParams::Validate() const {
  if (goal_width_m >= width_m) return Status::Error("field.goal_width_m must be smaller than field.width_m");
  return Status::Ok();
}

void Describe(FieldParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "field");
  r.Add("length_m", &p.length_m, "m", "field length (x)", "rcssserver3d 0.6.5 FieldLength, RoboCup 2011", {4, 100});
  r.Add("width_m", &p.width_m, "m", "field width (y)", "rcssserver3d 0.6.5 FieldWidth", {4, 100});
  r.Add("goal_width_m", &p.goal_width_m, "m", "goal mouth width", "rcssserver3d GoalWidth", {0.1, 20});
  r.Add("goal_height_m", &p.goal_height_m, "m", "goal height; goal-post landmarks at this height",
        "rcssserver3d GoalHeight", {0.1, 5});
}

Vec3 LandmarkPosition(const FieldParams& f, Landmark l) {
  const double hx = f.length_m / 2, hy = f.width_m / 2, gy = f.goal_width_m / 2, gz = f.goal_height_m;
  switch (l) {
    case Landmark::kF1L: return {-hx, hy, 0};
    case Landmark::kF2L: return {-hx, -hy, 0};
    case Landmark::kF1R: return {hx, hy, 0};
    case Landmark::kF2R: return {hx, -hy, 0};
    case Landmark::kG1L: return {-hx, gy, gz};
    case Landmark::kG2L: return {-hx, -gy, gz};
    case Landmark::kG1R: return {hx, gy, gz};
    case Landmark::kG2R: return {hx, -gy, gz};
  }
  return {};
}

}  // namespace ka::sim
