#include "exp/learn_params.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "keepaway/state.h"

namespace ka::exp {

namespace {
constexpr double kPaperRegionM = 6.0;       // m, the region the widths are for (paper IV-B)
}  // namespace

Status LearnParams::Validate() const {
  if (window_episodes < 1) return Status::Error("learn.window_episodes must be >= 1");
  if (curve_points < 2) return Status::Error("learn.curve_points must be >= 2");
  if (eval_episodes < 0) return Status::Error("learn.eval_episodes must be >= 0");
  if (!(tile_centre_m > 0 && tile_k1_m > 0 && tile_taker_m > 0 && tile_angle_deg > 0))
    return Status::Error("learn.tile_* widths must be positive");
  return sarsa.Validate();
}

void Describe(LearnParams& p, ParamRegistry& r) {
  {
    ParamRegistry::Scope scope(r, "learn");
    r.Add("window_episodes", &p.window_episodes, "episodes", "moving-average window of the learning curve",
          "ours (2D keepaway tools: 1000 of 13,749 episodes, keepaway-facts.md)", {1, 1e7});
    r.Add("curve_points", &p.curve_points, "1", "points of the learning curve over the simulated hours", "ours",
          {2, 1e6});
    r.Add("eval_episodes", &p.eval_episodes, "episodes",
          "greedy evaluation of each final policy (learning and exploration off)", "ours", {0, 1e7});
    r.Add("tile_centre_m", &p.tile_centre_m, "m", "tile width of the distances to the centre (6 m region)",
          "docs/learning.md: the 2D framework's x 0.3", {1e-3, 100});
    r.Add("tile_k1_m", &p.tile_k1_m, "m", "tile width of the distances from K1 to the others (6 m region)",
          "docs/learning.md: the 2D framework's x 0.3", {1e-3, 100});
    r.Add("tile_taker_m", &p.tile_taker_m, "m", "tile width of a receiver's nearest-taker distance (6 m region)",
          "docs/learning.md: the 2D framework's x 0.3", {1e-3, 100});
    r.Add("tile_angle_deg", &p.tile_angle_deg, "deg", "tile width of the angles", "the 2D framework (keepaway-facts.md)",
          {1e-3, 180});
  }
  rl::Describe(p.sarsa, r);
}

std::vector<rl::TileVariable> KeepawayTileVariables(const keepaway::KeepawayParams& p, const LearnParams& lp) {
  // the extents the region allows, and the widths scaled to its size
  const double diag = std::hypot(p.region_length_m, p.region_width_m);
  const double scale = std::max(p.region_length_m, p.region_width_m) / kPaperRegionM;
  const rl::TileVariable centre{lp.tile_centre_m * scale, 0.0, 0.5 * diag};
  const rl::TileVariable k1{lp.tile_k1_m * scale, 0.0, diag};
  const rl::TileVariable taker{lp.tile_taker_m * scale, 0.0, diag};
  const rl::TileVariable angle{lp.tile_angle_deg * std::numbers::pi / 180.0, 0.0, std::numbers::pi};

  // one entry per variable, in the layout's order
  const keepaway::StateLayout l{p.keepers, p.takers};
  std::vector<rl::TileVariable> v(static_cast<std::size_t>(keepaway::NumStateVars(p.keepers, p.takers)));
  v[static_cast<std::size_t>(l.DistK1Centre())] = centre;
  for (int i = 2; i <= p.keepers; ++i) {
    v[static_cast<std::size_t>(l.DistK1Keeper(i))] = k1;
    v[static_cast<std::size_t>(l.DistKeeperCentre(i))] = centre;
    v[static_cast<std::size_t>(l.MinDistKeeperTaker(i))] = taker;
    v[static_cast<std::size_t>(l.MinAngleKeeperTaker(i))] = angle;
    v[static_cast<std::size_t>(l.WalkAroundAngle(i))] = angle;
    v[static_cast<std::size_t>(l.TurnAngle(i))] = angle;
  }
  for (int j = 1; j <= p.takers; ++j) {
    v[static_cast<std::size_t>(l.DistK1Taker(j))] = k1;
    v[static_cast<std::size_t>(l.DistTakerCentre(j))] = centre;
  }
  return v;
}

}  // namespace ka::exp
