#include "sim/simulator.h"

#include <algorithm>
#include <cmath>

#include "sim/io/say.h"

namespace ka::sim {

// Random stream numbers, fixed so that adding a stream never shifts another.
namespace stream {
constexpr std::uint64_t kPhysics = 1;
constexpr std::uint64_t kRobotBase = 1000;
constexpr std::uint64_t kVisionBase = 2000;
constexpr std::uint64_t kSetupBase = 3000;
}  // namespace stream

Status SimParams::Validate() const {
  KA_RETURN_IF_ERROR(field.Validate());
  KA_RETURN_IF_ERROR(robot.Validate());
  KA_RETURN_IF_ERROR(ka::sim::Validate(ball));
  KA_RETURN_IF_ERROR(ka::sim::Validate(vision));
  KA_RETURN_IF_ERROR(ka::sim::Validate(hear));
  return Status::Ok();
}

void DescribeCamera(CameraGeometry& g, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "camera");
  r.Add("torso_height_m", &g.torso_height_m, "m", "torso centre above ground, standing",
        "head height 0.537 m (simspark-measured.md) minus neck and head offsets", {0.05, 2});
  r.Add("neck_offset_z_m", &g.neck_offset_z_m, "m", "neck (yaw hinge hj1) above torso centre", "SimSpark naoneckhead.rsg $Neck_Z", {0, 1});
  r.Add("head_offset_z_m", &g.head_offset_z_m, "m", "head centre (camera) above the neck", "SimSpark naoneckhead.rsg $Head_Z", {0, 1});
  r.Add("pitch_axis_below_head_m", &g.pitch_axis_below_head_m, "m", "neck pitch hinge hj2 below the head centre",
        "SimSpark naoneckhead.rsg, hj2 anchor 0 0 -0.005", {0, 1});
}

void Describe(SimParams& p, ParamRegistry& r) {
  {
    ParamRegistry::Scope s(r, "timing");
    r.Add("cycle_s", &p.timing.cycle_s, "s", "simulation step", "SimSpark SetSimStep(0.02) (simspark-facts.md 2.1)", {0.001, 1});
    r.Add("action_delay_cycles", &p.timing.action_delay_cycles, "cycles",
          "cycles a command waits before acting (reply to n acts in n+2)", "simspark-measured.md timing", {0, 10});
  }
  Describe(p.field, r);
  Describe(p.ball, r);
  Describe(p.robot, r);
  DescribeCamera(p.camera, r);
  Describe(p.vision, r);
  Describe(p.hear, r);
}

Simulator::Simulator(const SimParams& params, std::uint64_t seed)
    : params_(params),
      step_factors_(MakeRobotStepFactors(params.robot, params.timing.cycle_s)),
      physics_rng_(Rng(seed).Split(stream::kPhysics)) {
  world_.ball.pos = {0, 0, params_.ball.rest_height_m};
}

int Simulator::AddRobot(Team team, int unum, const Pose2& pose) { return AddRobotAt(team, unum, pose, false); }

int Simulator::BeamRobot(Team team, int unum, const Pose2& commanded) { return AddRobotAt(team, unum, commanded, true); }

int Simulator::AddRobotAt(Team team, int unum, const Pose2& pose, bool beam) {
  const int i = num_robots();
  const Rng root(physics_rng_.seed());
  RobotTruth r;
  r.team = team;
  r.unum = unum;
  r.state.pose = pose;
  // the camera's fixed calibration offset and phase, drawn once per robot
  Rng setup = root.Split(stream::kSetupBase + static_cast<std::uint64_t>(i));
  r.calibration = DrawCalibrationOffset(params_.vision, setup);
  r.vision_phase = static_cast<int>(setup.UniformInt(static_cast<std::uint64_t>(params_.vision.interval_cycles)));
  if (beam) {
    const RobotParams& rp = params_.robot;
    r.state.pose.p.x += setup.Uniform(-rp.beam_noise_xy_m, rp.beam_noise_xy_m);
    r.state.pose.p.y += setup.Uniform(-rp.beam_noise_xy_m, rp.beam_noise_xy_m);
    r.state.pose.theta = NormalizeAngle(r.state.pose.theta + setup.Uniform(-rp.beam_noise_rad, rp.beam_noise_rad));
  }
  world_.robots.push_back(r);
  robot_rngs_.push_back(root.Split(stream::kRobotBase + static_cast<std::uint64_t>(i)));
  vision_rngs_.push_back(root.Split(stream::kVisionBase + static_cast<std::uint64_t>(i)));
  pending_.emplace_back();
  active_.emplace_back();
  inbox_.emplace_back();
  hear_capacity_.emplace_back(params_.hear);
  return i;
}

void Simulator::PlaceBall(Vec3 pos, Vec3 vel) {
  world_.ball = BallState{};
  world_.ball.pos = pos;
  if (vel.x != 0 || vel.y != 0 || vel.z != 0) SetBallVelocity(world_.ball, vel);
}

void Simulator::PlaceRobot(int i, const Pose2& pose) {
  RobotState& s = world_.robots[i].state;
  s.pose = pose;
  s.vel_body = {};
  s.omega = 0;
  s.kick_timer = -1;
  s.fallen_timer = -1;
}

void Simulator::SenseVision(int i, VisionFrame* out) {
  const RobotTruth& me = world_.robots[i];
  const RobotState& s = me.state;
  // down, the torso lies lower (robot.lying_vision)
  CameraGeometry g = params_.camera;
  g.torso_height_m = TorsoHeight(s, params_.robot, g.torso_height_m);
  const CameraPose cam = ToField(ComputeCameraPose(g, s.sway, s.neck_yaw, s.neck_pitch), TorsoPose(s, params_.robot));
  Rng& rng = vision_rngs_[i];
  // the ball
  out->ball = Observe(params_.vision, cam, world_.ball.pos, me.calibration, rng);
  // flags and goal posts
  for (int l = 0; l < kNumLandmarks; ++l) {
    const auto id = static_cast<Landmark>(l);
    if (auto p = Observe(params_.vision, cam, LandmarkPosition(params_.field, id), me.calibration, rng))
      out->landmarks.push_back({id, *p});
  }
  // other robots: head and feet
  const double head_z = params_.camera.torso_height_m + params_.camera.neck_offset_z_m + params_.camera.head_offset_z_m;
  for (int j = 0; j < num_robots(); ++j) {
    if (j == i) continue;
    const RobotTruth& o = world_.robots[j];
    const Pose2& op = o.state.pose;
    const Frame2 of(op);
    const Vec2 lf = of.ToGlobal({0, params_.robot.kick_foot_y_m});
    const Vec2 rf = of.ToGlobal({0, -params_.robot.kick_foot_y_m});
    PlayerPercept pp;
    pp.teammate = o.team == me.team;
    pp.unum = o.unum;
    if (auto h = Observe(params_.vision, cam, {op.p.x, op.p.y, o.state.fallen_timer >= 0 ? 0.1 : head_z}, me.calibration, rng))
      pp.parts.push_back({BodyPart::kHead, *h});
    if (auto f = Observe(params_.vision, cam, {rf.x, rf.y, 0.02}, me.calibration, rng))
      pp.parts.push_back({BodyPart::kRightFoot, *f});
    if (auto f = Observe(params_.vision, cam, {lf.x, lf.y, 0.02}, me.calibration, rng))
      pp.parts.push_back({BodyPart::kLeftFoot, *f});
    if (!pp.parts.empty()) out->players.push_back(std::move(pp));
  }
}

void Simulator::Sense(int i, Percepts* out) {
  const RobotTruth& me = world_.robots[i];
  const RobotState& s = me.state;
  out->cycle = world_.cycle;
  out->time_s = world_.time_s;
  out->play_mode = PlayMode::kPlayOn;
  out->neck_yaw_rad = s.neck_yaw;
  out->neck_pitch_rad = s.neck_pitch;
  // the IMU's estimate: the true sway plus the estimate's error (in yaw a share of it: the live
  // agent's yaw is its gyro's, and SimSpark's gyro is noise-free)
  const RobotParams& rp = params_.robot;
  out->torso = {s.sway.roll_rad + s.imu_error.roll_rad, s.sway.pitch_rad + s.imu_error.pitch_rad,
                s.sway.yaw_rad + rp.imu_yaw_error_scale * s.imu_error.yaw_rad + (rp.imu_sees_unreported_turn ? s.skill_turn + LyingTurn(s, rp) : 0.0)};
  out->odometry = s.odometry;
  out->fallen = ShowsFallen(s, rp);
  // down, the legs' kinematics tell the torso's height once the get-up's rise has the feet under
  // it, through the get-up's busy tail
  out->torso_height_m = s.fallen_timer >= 0 && GetUpRise(s, rp) > 0 ? TorsoHeight(s, rp, params_.camera.torso_height_m) : -1;
  out->motion_busy = MotionBusy(s);
  out->vision.Clear();
  // the camera fires every interval cycles at this robot's phase; down, from the lying torso
  // (robot.lying_vision) or not at all
  out->has_vision = (world_.cycle + me.vision_phase) % params_.vision.interval_cycles == 0 && (!out->fallen || rp.lying_vision);
  if (out->has_vision) SenseVision(i, &out->vision);
  out->heard.swap(inbox_[i]);
  inbox_[i].clear();
}

void Simulator::Act(int i, const Command& command) { pending_[i].queue.push_back(command); }

void Simulator::DeliverSay(int speaker, const std::string& text) {
  if (!ValidateSayMessage(text).ok()) return;  // the server drops invalid messages
  const RobotTruth& sp = world_.robots[speaker];
  for (int j = 0; j < num_robots(); ++j) {
    const RobotTruth& l = world_.robots[j];
    const bool self = j == speaker, teammate = sp.team == l.team;
    if (!Hears(params_.hear, hear_capacity_[j], self, teammate, sp.state.pose.p, l.state.pose.p, text.size())) continue;
    HeardMessage m;
    m.time_s = world_.time_s;
    m.text = text;
    m.self = self;
    m.teammate = teammate;
    if (!self) m.direction_rad = HearDirectionRad(sp.state.pose.p, l.state.pose.p, l.team == Team::kRight);
    inbox_[j].push_back(std::move(m));
  }
}

void Simulator::ResolveKick(int i) {
  RobotTruth& r = world_.robots[i];
  RobotState& s = r.state;
  const RobotParams& p = params_.robot;
  s.kick_contact_done = true;
  BallState& ball = world_.ball;
  const Vec2 b = ToLocal(s.pose, XY(ball.pos));
  const double foot_y = s.kick.foot == Foot::kLeft ? p.kick_foot_y_m : -p.kick_foot_y_m;
  const double lateral = b.y - foot_y;
  const bool on_ground = ball.pos.z < 2.5 * params_.ball.radius_m;
  const bool in_zone = b.x >= p.kick_zone_min_x_m && b.x <= p.kick_zone_max_x_m &&
                       std::abs(lateral) <= p.kick_zone_half_width_m && on_ground;
  // a kick may topple the kicker, a little after the contact (Step topples it then; at once for 0);
  // a toppling kick misses the ball (robot.kick_fall_leaves_ball)
  const bool topples = physics_rng_.Bernoulli(p.kick_fall_probability);
  if (topples) s.kick_fall_at_s = s.kick_timer + p.kick_fall_after_contact_s;
  if (in_zone && !(topples && p.kick_fall_leaves_ball)) {
    // an off-centre contact sends the ball off-line and shorter
    const double rel = lateral / p.kick_zone_half_width_m;
    const double depth = (b.x - p.kick_zone_min_x_m) / (p.kick_zone_max_x_m - p.kick_zone_min_x_m);
    const double quality = (1.0 - 0.5 * rel * rel) * (1.0 - 0.4 * (depth - 0.5) * (depth - 0.5) * 4);
    const double inward = s.kick.foot == Foot::kLeft ? -p.kick_inward_rad : p.kick_inward_rad;
    const double dir = std::clamp(s.kick.direction_rad, -p.kick_max_angle_rad, p.kick_max_angle_rad) + inward +
                       p.kick_offcentre_gain * lateral + p.kick_direction_sd_rad * physics_rng_.Normal();
    const double want = std::clamp(s.kick.distance_m, p.kick_min_distance_m, p.kick_max_distance_m);
    const double dist = std::max(0.0, want * quality * (1.0 + p.kick_distance_sd * physics_rng_.Normal()));
    const Vec2 v = Rotate(FromPolar(dist * params_.ball.rolling_decay_per_s / params_.ball.rolling_ratio, dir), s.pose.theta);
    SetBallVelocity(ball, {v.x, v.y, 0});
    world_.last_touch = i;
    ++world_.kicks;
  } else {
    ++world_.kick_misses;
  }
  // the turn the kick makes from here to its end (no draw without the form: the streams stay)
  if (p.kick_turn_sd_rad > 0 || p.kick_big_turn_probability > 0) {
    const bool big = p.kick_big_turn_probability > 0 && physics_rng_.Bernoulli(p.kick_big_turn_probability);
    s.kick_turn = (big ? p.kick_big_turn_sd_rad : p.kick_turn_sd_rad) * physics_rng_.Normal();
  }
}

void Simulator::MaybeFallWalking(int i) {
  const RobotParams& p = params_.robot;
  if (p.walk_fall_rate_per_s <= 0) return;  // no draw: the streams stay as without the form
  RobotState& s = world_.robots[i].state;
  if (s.fallen_timer >= 0 || MotionBusy(s)) return;
  const double effort = WalkEffort(s, p);
  if (effort <= 0) return;
  if (robot_rngs_[static_cast<std::size_t>(i)].Bernoulli(1.0 - std::exp(-p.walk_fall_rate_per_s * effort * params_.timing.cycle_s)))
    Topple(s);
}

void Simulator::Topple(RobotState& s) {
  const RobotParams& p = params_.robot;
  s.fallen_timer = 0;
  // a toppling kick has leant the torso over the support foot (the kicking foot's other side)
  const bool in_kick = s.kick_timer >= 0;
  const double support_side = s.kick.foot == Foot::kRight ? 1.0 : -1.0;
  s.kick_timer = -1;
  ++world_.falls;
  // where it ends up: the body lies where it fell, and the get-up moves and turns it when it
  // ends (robot.cc), unknown to the walk's odometry; drawn now (no draw without the form, so
  // the streams stay as without it)
  s.getup_shift = {};
  s.getup_turn = 0;
  if (p.fall_shift_sd_m > 0) s.getup_shift = Vec2{p.fall_shift_sd_m * physics_rng_.Normal(), p.fall_shift_sd_m * physics_rng_.Normal()};
  // which way it falls, drawn once for the forms that need it
  const bool lying_off_feet = p.lying_torso_offset_m > 0 || p.lying_torso_offset_front_m > 0 || p.lying_torso_side_sd_m > 0;
  const bool back = (p.back_fall_shift_m > 0 || lying_off_feet || p.lying_vision) && physics_rng_.Bernoulli(p.back_fall_share);
  s.fell_back = back;
  s.lying_turn = p.lying_turn_sd_rad > 0 ? p.lying_turn_sd_rad * physics_rng_.Normal() : 0.0;
  s.getup_extra_s = p.getup_retry_probability > 0 && physics_rng_.Bernoulli(p.getup_retry_probability) ? p.getup_retry_s : 0.0;
  // a fall backwards: the back get-up brings the feet in under the hips, behind where they stood
  if (p.back_fall_shift_m > 0 && back) s.getup_shift -= FromPolar(p.back_fall_shift_m, s.pose.theta);
  if (p.fall_turn_sd_rad > 0) s.getup_turn = p.fall_turn_sd_rad * physics_rng_.Normal();
  s.lying_offset = {};
  if (lying_off_feet)
    s.lying_offset = {back ? -p.lying_torso_offset_m : p.lying_torso_offset_front_m, p.lying_torso_side_sd_m * physics_rng_.Normal()};
  // from where the toppling kick had the torso when the fall began (no draw without the form)
  if (in_kick && (p.topple_torso_shift_m > 0 || p.topple_torso_along_sd_m > 0 || p.topple_torso_across_sd_m > 0)) {
    const double along = p.topple_torso_along_sd_m * physics_rng_.Normal();
    const double across = support_side * p.topple_torso_shift_m + p.topple_torso_across_sd_m * physics_rng_.Normal();
    s.lying_offset += Vec2{along, across};
    // and the get-up stands it up there
    if (p.getup_at_topple) s.getup_shift += Rotate(Vec2{along, across}, s.pose.theta);
  }
}

void Simulator::ResolveCollisions() {
  const RobotParams& p = params_.robot;
  BallState& ball = world_.ball;
  // robot against robot: push apart; a hard bump may topple, drawn once when
  // the contact starts (a sustained push is one collision)
  const int n = num_robots();
  if (static_cast<int>(in_contact_.size()) != n * n) in_contact_.assign(static_cast<std::size_t>(n * n), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      RobotState& a = world_.robots[i].state;
      RobotState& b = world_.robots[j].state;
      const Vec2 d = b.pose.p - a.pose.p;
      const double dist = Norm(d);
      const double min_d = 2 * p.body_radius_m;
      char& contact = in_contact_[static_cast<std::size_t>(i * n + j)];
      if (dist >= min_d) {
        contact = 0;
        continue;
      }
      const Vec2 nrm = dist > 1e-9 ? d / dist : Vec2{1, 0};
      // friction: the contact stops a share of their sliding past each other
      // this cycle (each takes half), then they are pushed apart
      if (p.contact_friction > 0) {
        const Vec2 tng{-nrm.y, nrm.x};
        const Vec2 rel = (a.pose.p - step_start_[static_cast<std::size_t>(i)]) - (b.pose.p - step_start_[static_cast<std::size_t>(j)]);
        const Vec2 slide = tng * (0.5 * p.contact_friction * Dot(rel, tng));
        a.pose.p -= slide;
        b.pose.p += slide;
      }
      const Vec2 push = nrm * (0.5 * (min_d - dist));
      a.pose.p -= push;
      b.pose.p += push;
      const bool new_contact = !contact;
      contact = 1;
      // a hard bump may topple either robot when the contact starts; a push
      // that goes on topples at a rate per second of pushing
      const Vec2 va = Rotate(a.vel_body, a.pose.theta), vb = Rotate(b.vel_body, b.pose.theta);
      const double closing = std::abs(Dot(va - vb, nrm));
      if (closing <= p.collision_fall_speed_mps) continue;
      const double pf = new_contact ? std::min(1.0, p.collision_fall_probability + p.collision_fall_per_mps * closing)
                                    : 1.0 - std::exp(-p.push_fall_rate_per_s * params_.timing.cycle_s);
      for (RobotState* s : {&a, &b}) {
        if (s->fallen_timer < 0 && physics_rng_.Bernoulli(pf)) Topple(*s);
      }
    }
  }
  // robot against ball: the ball is pushed out of the body and bounces off it
  if (ball.pos.z > 0.5) return;
  for (int i = 0; i < num_robots(); ++i) {
    const RobotState& s = world_.robots[i].state;
    const Vec2 d = XY(ball.pos) - s.pose.p;
    const double dist = Norm(d);
    const double min_d = p.body_radius_m + params_.ball.radius_m;
    if (dist >= min_d) continue;
    const Vec2 n = dist > 1e-9 ? d / dist : Vec2{1, 0};
    ball.pos.x = s.pose.p.x + n.x * min_d;
    ball.pos.y = s.pose.p.y + n.y * min_d;
    const Vec2 vr = s.fallen_timer >= 0 ? Vec2{} : Rotate(s.vel_body, s.pose.theta);
    const Vec2 vb{ball.vel.x, ball.vel.y};
    const double vn = Dot(vb - vr, n);
    if (vn < 0) {
      const Vec2 nv = vb - n * ((1.0 + params_.robot.ball_restitution) * vn);
      ball.vel.x = nv.x;
      ball.vel.y = nv.y;
    }
    world_.last_touch = i;
  }
}

void Simulator::Step() {
  const double dt = params_.timing.cycle_s;
  step_start_.resize(static_cast<std::size_t>(num_robots()));
  for (int i = 0; i < num_robots(); ++i) step_start_[static_cast<std::size_t>(i)] = world_.robots[i].state.pose.p;
  // each robot executes the command whose latency has passed
  for (int i = 0; i < num_robots(); ++i) {
    auto& q = pending_[i].queue;
    while (static_cast<int>(q.size()) > params_.timing.action_delay_cycles) {
      active_[i] = std::move(q.front());
      q.erase(q.begin());
    }
    Command& c = active_[i];
    if (c.say) DeliverSay(i, *c.say);
    StepRobot(world_.robots[i].state, params_.robot, c, step_factors_, robot_rngs_[i]);
    MaybeFallWalking(i);
    // a one-shot request (kick, say) acts once
    c.kick.reset();
    c.say.reset();
  }
  // kicks meet the ball at the contact time of their motion, and a toppling one falls later
  for (int i = 0; i < num_robots(); ++i) {
    RobotState& s = world_.robots[i].state;
    if (s.kick_timer >= params_.robot.kick_contact_s && !s.kick_contact_done) ResolveKick(i);
    if (s.kick_fall_at_s >= 0 && s.kick_timer >= s.kick_fall_at_s) {
      s.kick_fall_at_s = -1;
      Topple(s);
    }
  }
  StepBall(world_.ball, params_.ball, dt);
  ResolveCollisions();
  for (auto& h : hear_capacity_) h.Tick();
  ++world_.cycle;
  world_.time_s = static_cast<double>(world_.cycle) * dt;
}

}  // namespace ka::sim
