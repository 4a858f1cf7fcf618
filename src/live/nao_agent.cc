#include "live/nao_agent.h"

#include <algorithm>
#include <cmath>

#include "live/body_link.h"
#include "simspark/effectors.h"

namespace ka::live {

namespace {
constexpr double kCycleS = 0.02;        // s, SimSpark's cycle (simspark-facts.md §2.1)
constexpr double kFramePeriodS = 0.06;  // s, vision every 3 cycles (simspark-measured.md)
constexpr std::size_t kNeckYawHinge = 2 * motion::kNumLegJoints + motion::kNeckYaw;      // in Hinges() order
constexpr std::size_t kNeckPitchHinge = 2 * motion::kNumLegJoints + motion::kNeckPitch;
}  // namespace

Result<Behavior> ParseBehavior(std::string_view name) {
  if (name == "soccer") return Behavior::kSoccer;
  if (name == "stand") return Behavior::kStand;
  if (name == "keeper") return Behavior::kKeeper;
  if (name == "taker") return Behavior::kTaker;
  return Status::Error("unknown behaviour '" + std::string(name) + "' (soccer, stand, keeper or taker)");
}

const char* BehaviorName(Behavior b) {
  switch (b) {
    case Behavior::kSoccer: return "soccer";
    case Behavior::kStand: return "stand";
    case Behavior::kKeeper: return "keeper";
    case Behavior::kTaker: return "taker";
  }
  return "stand";
}

Result<std::unique_ptr<NaoAgent>> NaoAgent::Make(const NaoAgentSetup& setup,
                                                  std::vector<std::unique_ptr<track::BallTracker>> trackers) {
  auto model = motion::NaoModel::ForType(setup.robot_type);
  if (!model.ok()) return model.status();
  KA_RETURN_IF_ERROR(setup.walk.Validate());
  KA_RETURN_IF_ERROR(setup.imu.Validate());
  KA_RETURN_IF_ERROR(setup.engine.Validate());
  KA_RETURN_IF_ERROR(setup.fall.Validate());
  KA_RETURN_IF_ERROR(setup.get_up.Validate());
  KA_RETURN_IF_ERROR(setup.kick.Validate());
  KA_RETURN_IF_ERROR(setup.percepts.Validate());
  KA_RETURN_IF_ERROR(setup.skills.Validate());
  if (setup.behavior == Behavior::kKeeper || setup.behavior == Behavior::kTaker) {
    KA_RETURN_IF_ERROR(setup.keepaway.Validate());
    const int n = setup.behavior == Behavior::kKeeper ? setup.keepaway.keepers : setup.keepaway.takers;
    if (setup.keepaway_index < 0 || setup.keepaway_index >= n)
      return Status::Error("keepaway index " + std::to_string(setup.keepaway_index) + " is not one of the " +
                           std::to_string(n) + " " + BehaviorName(setup.behavior) + "s");
  }
  if (trackers.size() != setup.tracker_names.size() || trackers.empty())
    return Status::Error("a live agent needs one tracker per tracker name");
  if (setup.control_tracker < 0 || setup.control_tracker >= static_cast<int>(trackers.size()))
    return Status::Error("the control tracker is not one of the trackers");
  agent::WorldModel::Config wc = setup.world;
  wc.localize = setup.behavior != Behavior::kStand;
  agent::WorldModel wm(wc, std::move(trackers), setup.control_tracker);
  return std::unique_ptr<NaoAgent>(new NaoAgent(setup, *model, std::move(wm)));
}

NaoAgent::NaoAgent(const NaoAgentSetup& s, const motion::NaoModel& model, agent::WorldModel wm)
    : setup_(s),
      model_(model),
      wm_(std::move(wm)),
      soccer_(s.skills, s.goal_centre, s.kick_distance_m),
      engine_(model_, s.walk, s.imu, s.fall, s.engine),
      body_(model_, s.walk.cycle_s) {
  if (s.behavior == Behavior::kKeeper) keeper_.emplace(s.keepaway, s.skills, s.keepaway_index);
  if (s.behavior == Behavior::kTaker) taker_.emplace(s.keepaway, s.skills, s.keepaway_index);
  // the kick and the get-up (motion/kick.h, motion/getup.h)
  const motion::NaoModel model_copy = model_;
  const motion::KickParams kick = s.kick;
  const motion::GetUpParams get_up = s.get_up;
  const double cycle_s = s.walk.cycle_s;
  engine_.set_kick([model_copy, kick, cycle_s](const motion::KickRequest& r) {
    auto k = std::make_unique<motion::Kick>(model_copy, kick, cycle_s);
    k->Request(r);
    return std::unique_ptr<motion::Skill>(std::move(k));
  });
  engine_.set_get_up([model_copy, get_up, cycle_s] {
    return std::unique_ptr<motion::Skill>(std::make_unique<motion::GetUp>(model_copy, get_up, cycle_s));
  });
}

void NaoAgent::StartRun(const Pose2& start) {
  setup_.start_pose = start;
  wm_.Reset(start, last_now_.value_or(0));
  soccer_ = agent::SoccerAgent(setup_.skills, setup_.goal_centre, setup_.kick_distance_m);
  if (keeper_) keeper_->Reset();
  if (taker_) taker_->Reset();
  engine_.Restart();
  scoring_ = false;
  started_ = last_now_.has_value();
}

Status NaoAgent::OnMessage(std::string_view message) {
  ++counts_.messages;
  // decode into a scratch message first: a bad one changes nothing
  const Status s = simspark::DecodeAgentMessage(message, &doc_, &scratch_);
  if (!s.ok()) {
    ++counts_.parse_errors;
    return s;
  }
  std::swap(scratch_, msg_);
  const double now = msg_.now_s.value_or(last_now_.value_or(0) + kCycleS);
  last_now_ = now;

  counts_.see_messages += msg_.has_see ? 1 : 0;
  counts_.ball_percepts += msg_.see.ball ? 1 : 0;
  counts_.hear_messages += msg_.num_hear;
  counts_.unknown_predicates += msg_.unknown_predicates;
  counts_.bad_see_objects += msg_.see.bad_objects;
  if (msg_.game_state && msg_.game_state->unum) {
    unum_ = *msg_.game_state->unum;
    side_ = msg_.game_state->side;
  }
  if (msg_.see.ball) {
    const auto& r = msg_.see.ball_raw;
    ball_rows_.push_back({msg_.now_s ? std::string(msg_.now_raw) : simspark::FormatNumber(now, 6), std::string(r[0]),
                          std::string(r[1]), std::string(r[2])});
  }

  // the percepts, as the embedded simulator gives them
  const bool was_fallen = percepts_.fallen;
  const std::int64_t cycle = percepts_.cycle;
  simspark::ToPercepts(msg_, setup_.team, setup_.percepts, &percepts_);
  percepts_.cycle = started_ ? cycle + 1 : 0;
  // the keepaway players take turns to speak by cycle number: the server's, shared by every agent
  if (setup_.behavior == Behavior::kKeeper || setup_.behavior == Behavior::kTaker)
    percepts_.cycle = static_cast<std::int64_t>(std::llround(now / kCycleS));
  ReadBody(msg_, &sensed_);
  const bool walks = walking();
  if (walks) {
    // the body's own estimates: the engine's torso orientation, its odometry for the last cycle
    const motion::TorsoAttitude a = engine_.torso().attitude();
    // its yaw: away from the walk, the turn the odometry has not reported yet
    percepts_.torso = {a.roll_rad, a.pitch_rad, setup_.percepts.unreported_turn ? engine_.unreported_turn_rad() : 0.0};
    const motion::WalkOdometry& o = engine_.odometry();
    percepts_.odometry = {o.dx_m, o.dy_m, o.dtheta_rad};
    percepts_.fallen = engine_.fallen();
    percepts_.motion_busy = engine_.busy();
    // down or in a motion: how high the legs hold the torso, if a foot is on the ground
    percepts_.torso_height_m = percepts_.fallen || percepts_.motion_busy ? motion::TorsoHeightOnFeet(model_, sensed_, a.roll_rad, a.pitch_rad) : -1;
  } else {
    percepts_.odometry = {};
    percepts_.torso_height_m = -1;
  }
  if (percepts_.fallen) {
    ++counts_.fallen_cycles;
    if (!was_fallen) ++counts_.falls;
  }
  if (!started_) {
    wm_.Reset(setup_.start_pose, percepts_.time_s);
    started_ = true;
  }
  wm_.Update(percepts_);

  // in view: the latest camera frame, at most one frame period old, saw the ball
  if (percepts_.has_vision) {
    last_frame_s_ = now;
    in_view_ = percepts_.vision.ball.has_value();
  } else if (now - last_frame_s_ > kFramePeriodS + 1e-6) {
    in_view_ = false;
  }
  CycleRecord rec;
  rec.now_s = now;
  rec.game_time_s = msg_.game_state ? msg_.game_state->game_time_s : 0;
  if (const auto& z = wm_.measurement()) {
    rec.seen = true;
    rec.meas_m = z->pos_m;
    scoring_ = true;
  }
  rec.in_view = in_view_;
  rec.scoring = scoring_;
  rec.est_m.reserve(static_cast<std::size_t>(wm_.num_trackers()));
  for (int k = 0; k < wm_.num_trackers(); ++k) {
    const track::BallEstimate e = wm_.tracker(k).Estimate();
    rec.est_m.push_back(e.valid ? e.pos_m : Vec2{});
  }
  if (walks) rec.self = wm_.self();
  rec.fallen = percepts_.fallen;
  rec.motion_busy = percepts_.motion_busy;
  if (percepts_.has_vision && !percepts_.fallen && !percepts_.motion_busy)
    for (const sim::LandmarkPercept& lm : percepts_.vision.landmarks) {
      rec.landmarks_m.emplace_back(static_cast<int>(lm.id), wm_.PlaceLandmark(lm));
    }
  cycles_.push_back(std::move(rec));

  // decide and act
  cmd_ = sim::Command{};  // paused: nothing asked
  if (!paused_) Decide();
  Act();
  return Status::Ok();
}

void NaoAgent::Decide() {
  switch (setup_.behavior) {
    case Behavior::kSoccer: cmd_ = soccer_.Decide(wm_, percepts_); break;
    case Behavior::kStand: agent::TrackBallWithHead(wm_, setup_.skills, percepts_, &cmd_); break;
    case Behavior::kKeeper:
      if (decisions_) cmd_ = keeper_->Act(wm_, percepts_, *decisions_);
      break;
    case Behavior::kTaker: cmd_ = taker_->Act(wm_, percepts_); break;
  }
}

void NaoAgent::Act() {
  const double lim = simspark::kJointMaxSpeedRps;
  const double yaw = std::clamp(cmd_.neck_yaw_speed_rps, -lim, lim), pitch = std::clamp(cmd_.neck_pitch_speed_rps, -lim, lim);
  reply_.clear();
  if (walking()) {
    motion::MotionRequest req;
    req.walk = {cmd_.walk.vx_mps, cmd_.walk.vy_mps, cmd_.walk.omega_rps};
    if (cmd_.kick)
      req.kick = motion::KickRequest{cmd_.kick->foot == sim::Foot::kLeft ? motion::Side::kLeft : motion::Side::kRight,
                                     cmd_.kick->direction_rad, cmd_.kick->distance_m};
    engine_.Step(sensed_, req, setup_.walk.cycle_s);
    std::vector<double> speeds = body_.Command(engine_.targets(), sensed_.joints);
    // the head is the behaviour's: its neck speeds as they are
    speeds[kNeckYawHinge] = yaw;
    speeds[kNeckPitchHinge] = pitch;
    reply_ = HingeSpeedsMessage(body_.hinges(), speeds);
  } else {
    // standing: only the neck moves
    reply_ += *simspark::JointVelocityMessage("he1", yaw);
    reply_ += *simspark::JointVelocityMessage("he2", pitch);
  }
  if (cmd_.say) {
    auto say = simspark::SayMessage(*cmd_.say);
    if (say.ok()) reply_ += *say;
    else ++counts_.says_dropped;
  }
}

std::vector<long long> NaoAgent::divergence_resets() const {
  std::vector<long long> v;
  for (int k = 0; k < wm_.num_trackers(); ++k) v.push_back(wm_.tracker(k).stats().divergence_resets);
  return v;
}
std::vector<long long> NaoAgent::jump_resets() const {
  std::vector<long long> v;
  for (int k = 0; k < wm_.num_trackers(); ++k) v.push_back(wm_.tracker(k).stats().jump_resets);
  return v;
}
std::vector<long long> NaoAgent::rejected() const {
  std::vector<long long> v;
  for (int k = 0; k < wm_.num_trackers(); ++k) v.push_back(wm_.tracker(k).stats().rejected);
  return v;
}

}  // namespace ka::live
