#include "env/soccer_env.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "track/factory.h"

namespace ka::env {

namespace {

// Random streams of a run, fixed numbers (docs/design.md).
constexpr std::uint64_t kRunStreamScenario = 11;
constexpr std::uint64_t kRunStreamWorld = 12;

Rng RunRoot(std::uint64_t seed, int run) { return Rng(seed).Split(static_cast<std::uint64_t>(run)); }

// The agent's knowledge for the scenario: the standing robot knows its beam
// pose, as in the real-server measurement, and does not localize.
agent::WorldModel::Config ScenarioWorldModel(const SoccerGame& g) {
  agent::WorldModel::Config w = g.setup().world_model;
  w.localize = g.scenario() == SoccerScenario::kSoccer;
  return w;
}

}  // namespace

Result<SoccerScenario> ParseSoccerScenario(const std::string& name) {
  if (name == "soccer") return SoccerScenario::kSoccer;
  if (name == "standing") return SoccerScenario::kStanding;
  return Status::Error("unknown scenario '" + name + "' (soccer, standing)");
}

const char* SoccerScenarioName(SoccerScenario s) { return s == SoccerScenario::kSoccer ? "soccer" : "standing"; }

const char* SoccerEndName(SoccerEnd e) {
  switch (e) {
    case SoccerEnd::kGoal: return "goal";
    case SoccerEnd::kTime: return "time";
    case SoccerEnd::kNone: break;
  }
  return "none";
}

Result<SoccerGame> SoccerGame::Create(const SoccerSetup& setup, SoccerScenario scenario, std::uint64_t seed,
                                      const std::string& control_tracker) {
  KA_RETURN_IF_ERROR(setup.soccer.Validate());
  KA_RETURN_IF_ERROR(setup.standing.Validate());
  SoccerGame g;
  g.trackers_ = track::TrackerNames();
  g.control_ = -1;
  for (int k = 0; k < static_cast<int>(g.trackers_.size()); ++k)
    if (g.trackers_[k] == control_tracker) g.control_ = k;
  if (g.control_ < 0) return Status::Error("unknown control tracker '" + control_tracker + "'");
  KA_RETURN_IF_ERROR(track::MakeTrackers(g.trackers_, setup.track).status());
  g.setup_ = std::make_shared<const SoccerSetup>(setup);
  g.scenario_ = scenario;
  g.seed_ = seed;
  return g;
}

double SoccerGame::max_time_s() const {
  return scenario_ == SoccerScenario::kSoccer ? setup_->soccer.max_time_s : setup_->standing.duration_s;
}

SoccerEpisode::SoccerEpisode(const SoccerGame& game, int run, std::vector<std::unique_ptr<track::BallTracker>> trackers)
    : game_(game),
      run_(run),
      scen_(RunRoot(game.seed(), run).Split(kRunStreamScenario)),
      sim_(game.setup().sim, RunRoot(game.seed(), run).Split(kRunStreamWorld).NextU64()),
      wm_(ScenarioWorldModel(game), std::move(trackers), game.control()),
      agent_(game.setup().skill, {game.setup().sim.field.length_m / 2, 0}, game.setup().soccer.kick_distance_m) {}

Result<SoccerEpisode> SoccerEpisode::Create(const SoccerGame& game, int run, SoccerListener* listener) {
  if (run < 0) return Status::Error("a run index is at least 0 (got " + std::to_string(run) + ")");
  const SoccerSetup& s = game.setup();
  auto trackers = track::MakeTrackers(game.trackers(), s.track);
  if (!trackers.ok()) return trackers.status();
  SoccerEpisode e(game, run, std::move(trackers).value());
  e.listener_ = listener;
  const bool soccer = game.scenario() == SoccerScenario::kSoccer;
  const double z0 = s.sim.ball.rest_height_m;

  // start: the robot in its half, the ball near the centre (soccer); or a standing robot (standing)
  Rng& scen = e.scen_;
  if (soccer) {
    const auto& p = s.soccer;
    e.start_ = {{scen.Uniform(p.robot_x_min_m, p.robot_x_max_m), scen.Uniform(-p.robot_y_abs_m, p.robot_y_abs_m)},
                scen.Uniform(-kPi / 2, kPi / 2)};
    e.sim_.PlaceBall({scen.Uniform(p.ball_x_min_m, p.ball_x_max_m), scen.Uniform(-p.ball_y_abs_m, p.ball_y_abs_m), z0});
  } else {
    e.start_ = {{s.standing.robot_x_m, s.standing.robot_y_m}, 0};
  }
  // the soccer robot is beamed as SimSpark beams, with noise its belief does
  // not know; the standing one is scored, as on the real server, where the
  // monitor's true pose places its estimates, so it stands exactly at its beam
  if (soccer) e.sim_.BeamRobot(sim::Team::kLeft, 1, e.start_);
  else e.sim_.AddRobot(sim::Team::kLeft, 1, e.start_);
  e.wm_.Reset(e.start_, 0);
  return e;
}

Status SoccerEpisode::Step() {
  if (done()) return Status::Error("the run has ended (" + std::string(SoccerEndName(end_)) + "): no cycle follows");
  const SoccerSetup& s = game_.setup();
  const bool soccer = game_.scenario() == SoccerScenario::kSoccer;
  const double r = s.sim.ball.radius_m, z0 = s.sim.ball.rest_height_m;
  const double hx = s.sim.field.length_m / 2, hy = s.sim.field.width_m / 2;

  // the standing setup: the trainer puts the ball 1-5 m away and rolls it, every few seconds
  if (!soccer && sim_.truth().time_s >= next_ball_s_ - 1e-9) {
    const auto& st = s.standing;
    const double d = scen_.Uniform(st.min_distance_m, st.max_distance_m),
                 a = scen_.Uniform(-st.max_bearing_rad, st.max_bearing_rad);
    const Vec2 p = ToGlobal(start_, FromPolar(d, a));
    const Vec2 v = FromPolar(scen_.Uniform(st.min_speed_mps, st.max_speed_mps), scen_.Uniform(-kPi, kPi));
    sim_.PlaceBall({p.x, p.y, z0}, {v.x, v.y, 0});
    placed_at_s_ = sim_.truth().time_s;
    next_ball_s_ += st.interval_s;
    // the new ball is in view only once a camera frame has seen it
    in_view_ = false;
    placed_ = true;
  }
  sim_.Sense(0, &per_);
  wm_.Update(per_);
  // in view: the latest camera frame, at most one frame period old, saw the ball
  if (per_.has_vision) {
    in_view_ = per_.vision.ball.has_value();
    placed_ = false;
    last_frame_cycle_ = per_.cycle;
  } else if (placed_ || per_.cycle - last_frame_cycle_ > s.sim.vision.interval_cycles) {
    in_view_ = false;
  }
  // score from the first sighting on: before it no tracker has anything to say
  if (wm_.measurement()) scoring_ = true;
  const sim::WorldTruth& truth = sim_.truth();
  true_ball_ = truth.ball.pos;
  true_pose_ = sim::TorsoPose(truth.robots[0].state, s.sim.robot);
  // a placement is not a thing a tracker meets in a game: its first cycles are not scored
  const bool settling = !soccer && truth.time_s < placed_at_s_ + s.standing.exclude_after_placement_s - 1e-9;
  scored_ = scoring_ && !settling;

  // act
  sim::Command cmd;
  if (soccer) cmd = agent_.Decide(wm_, per_);
  else agent::TrackBallWithHead(wm_, s.skill, per_, &cmd);
  sim_.Act(0, cmd);
  if (listener_) listener_->OnCycle(*this);
  sim_.Step();
  ++cycles_;

  // referee: a goal ends the run; a ball out of the field is put back in
  const Vec3 b = sim_.truth().ball.pos;
  if (soccer && b.x > hx + r && std::abs(b.y) < s.sim.field.goal_width_m / 2 && b.z < s.sim.field.goal_height_m) {
    end_ = SoccerEnd::kGoal;
    return Status::Ok();
  }
  if (soccer && (std::abs(b.x) > hx + r || std::abs(b.y) > hy + r)) {
    const double in = s.soccer.out_inset_m;
    sim_.PlaceBall({std::clamp(b.x, -hx + in, hx - in), std::clamp(b.y, -hy + in, hy - in), z0});
  }
  if (sim_.truth().time_s >= game_.max_time_s() - 1e-9) end_ = SoccerEnd::kTime;
  return Status::Ok();
}

}  // namespace ka::env
