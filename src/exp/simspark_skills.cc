#include "exp/simspark_skills.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/rng.h"
#include "exp/stats.h"
#include "exp/track_output.h"
#include "geometry/geometry.h"
#include "motion/fall.h"
#include "simspark/monitor.h"

namespace ka::exp {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kBallRadiusM = 0.042;  // ball.rsg (nao-motion-facts.md 1.7)

// The pose that tips a standing robot over: the ankles and hips bent the
// way it should fall, the knees straight; ours.
motion::PoseDeg PushPose(motion::GetUpFrom to) {
  if (to == motion::GetUpFrom::kFront)
    return motion::Symmetric({.shoulder_pitch = -90, .shoulder_roll = 8}, {.hip_pitch = 40, .ankle_pitch = 40});
  return motion::Symmetric({.shoulder_pitch = -90, .shoulder_roll = 8}, {.hip_pitch = -25, .ankle_pitch = -40});
}

// The robot's own recovery, as an agent would run it: the fall detector
// notices, the body comes to rest (or a second passes), the get-up runs; a
// robot still lying after it tries again.
class Recovery {
 public:
  Recovery(const motion::NaoModel& model, const Config& c, const std::optional<motion::KeyframeMotion>& override_motion)
      : model_(model), getup_(model, c.getup, c.walk.cycle_s), cycle_s_(c.walk.cycle_s), override_(override_motion) {}
  // Starts when lying; true while it is busy (the targets are written).
  bool Step(const motion::BodySensors& b, const motion::FallDetector& fall, motion::BodyPose* target) {
    if (running_) {
      running_ = skill_->Step(b, target);
      if (!running_) after_s_ = 0;
      return true;
    }
    after_s_ += cycle_s_;
    if (!fall.fallen()) {
      waiting_s_ = 0;
      return false;
    }
    // lying: wait for rest (a second at most), then get up; after a get-up, wait for the detector's hysteresis
    if (after_s_ < 0.5) return true;
    waiting_s_ += cycle_s_;
    if (!fall.at_rest() && waiting_s_ < 1.0) return true;
    waiting_s_ = 0;
    ++attempts_;
    if (override_) {
      player_ = std::make_unique<motion::KeyframePlayer>(model_, *override_, cycle_s_);
      skill_ = player_.get();
    } else {
      skill_ = &getup_;
    }
    skill_->Start(b, *target);
    detected_ = motion::LyingName(motion::Classify(b.acc_mps2));
    chosen_ = override_ ? override_->name : motion::GetUpName(getup_.chosen());
    running_ = skill_->Step(b, target);
    return true;
  }
  int attempts() const { return attempts_; }
  void ResetAttempts() { attempts_ = 0; }
  // The robot was put upright by the trainer: whatever ran is dropped.
  void Cancel() {
    running_ = false;
    skill_ = nullptr;
    after_s_ = 10;
    waiting_s_ = 0;
  }
  const std::string& detected() const { return detected_; }
  const std::string& chosen() const { return chosen_; }
  bool running() const { return running_; }
  double torso_pitch_rad() const { return player_ ? player_->torso_pitch_rad() : getup_.torso_pitch_rad(); }

 private:
  motion::NaoModel model_;
  motion::GetUp getup_;
  double cycle_s_;
  std::optional<motion::KeyframeMotion> override_;
  std::unique_ptr<motion::KeyframePlayer> player_;
  motion::Skill* skill_ = nullptr;
  bool running_ = false;
  double after_s_ = 10, waiting_s_ = 0;
  int attempts_ = 0;
  std::string detected_, chosen_;
};

BodyProbeOptions ProbeOptions(const live::ServerOptions& server, int type, double max_seconds) {
  BodyProbeOptions po;
  po.server = server;
  po.robot_type = type;
  po.beam_x_m = -4;
  po.beam_y_m = 0;
  po.max_seconds = max_seconds;
  return po;
}

}  // namespace

Result<GetUpProbeResult> RunGetUpProbe(const Config& config, const GetUpProbeOptions& opt) {
  if (opt.trials < 1) return Status::Error("--trials must be at least 1");
  auto model = motion::NaoModel::ForType(opt.robot_type);
  if (!model.ok()) return model.status();
  KA_RETURN_IF_ERROR(config.fall.Validate());
  KA_RETURN_IF_ERROR(config.getup.Validate());
  motion::FallDetector fall(config.fall, config.walk.cycle_s);
  Recovery recovery(*model, config, opt.motion);
  const motion::BodyPose stand = motion::ToBodyPose(motion::StandPose());
  if (!(opt.push_jitter_deg >= 0 && opt.push_jitter_deg <= 20)) return Status::Error("--push-jitter must be 0 to 20 deg");
  Rng jitter(opt.seed);
  // this trial's push: the pose, drawn anew per trial when jittered
  auto draw_push = [&] {
    motion::PoseDeg p = PushPose(opt.from);
    if (opt.push_jitter_deg > 0) {
      const double d = opt.push_jitter_deg;
      const double hip = jitter.Uniform(-d, d), ankle = jitter.Uniform(-d, d), roll = jitter.Uniform(-d / 2, d / 2);
      for (motion::LegDeg* leg : {&p.left_leg, &p.right_leg}) {
        leg->hip_pitch += hip;
        leg->ankle_pitch += ankle;
      }
      p.left_leg.hip_roll += roll;
      p.right_leg.hip_roll -= roll;
    }
    return motion::ToBodyPose(p);
  };
  motion::BodyPose push = draw_push();
  enum class Phase { kSettle, kPush, kDown, kCheck } phase = Phase::kSettle;
  GetUpProbeResult res;
  GetUpTrial trial;
  double phase_t = -1, settle_s = 2.0, t_down = -1, up_since = -1, detected_t = -1, settle_down_since = -1;
  auto next = [&](Phase p, double now) {
    phase = p;
    phase_t = now;
  };
  auto finish = [&](double now, double z) {
    trial.final_torso_z_m = z;
    trial.attempts = recovery.attempts();
    trial.detected = recovery.detected();
    trial.chosen = recovery.chosen();
    if (trial.fell && up_since >= 0 && now - up_since >= kStandAgainHoldS && !fall.fallen()) {
      trial.stood = true;
      trial.time_to_stand_s = up_since - t_down;
    }
    if (detected_t >= 0 && t_down >= 0) trial.detect_delay_s = detected_t - t_down;
    res.trials.push_back(trial);
    trial = {};
    recovery.ResetAttempts();
    t_down = up_since = detected_t = -1;
    settle_s = 1.0 + (opt.push_jitter_deg > 0 ? jitter.Uniform(0, 0.5) : 0.0);
    push = draw_push();
    next(Phase::kSettle, now);
  };
  const double budget = opt.trials * (opt.timeout_s + opt.stand_check_s + 8) + 5;
  auto probe = RunSimsparkBody(config, ProbeOptions(opt.server, opt.robot_type, budget),
                               [&](const motion::BodySensors& b, BodyProbeContext& ctx, motion::BodyPose* target) {
    const double now = b.time_s;
    if (phase_t < 0) {
      phase_t = now;
      *target = stand;
    }
    fall.Update(b);
    const auto robot = ctx.scene().Robot(simspark::Side::kLeft, 1);
    const double z = robot ? robot->torso_m.z : 1.0;
    if (opt.trace && robot)
      std::fprintf(stderr, "t %.2f ph %d z %.3f xy %.3f %.3f acc %.1f %.1f %.1f fallen %d rec %d mt %.2f pitch %.0f gy %.0f yaw %.1f\n", now,
                   static_cast<int>(phase), z, robot->torso_m.x, robot->torso_m.y, b.acc_mps2.x(), b.acc_mps2.y(), b.acc_mps2.z(), fall.fallen(),
                   recovery.running(), ctx.scene().time_s(), recovery.torso_pitch_rad() * kRadToDeg, b.gyro_rps.y() * kRadToDeg,
                   std::atan2(robot->forward.y, robot->forward.x) * kRadToDeg);
    if (opt.trace && robot) {
      // the body in its sagittal plane: offsets along the head's horizontal direction, heights;
      // tilt: the up axis from the vertical, > 0 face down
      // (upright, the up axis has no horizontal direction: the forward axis's then)
      const Vec2 up_h{robot->up.x, robot->up.y}, fwd_h{robot->forward.x, robot->forward.y};
      const Vec2 dir = Norm(up_h) > 0.2 ? up_h : fwd_h;
      const double c = dir.x / std::max(1e-9, Norm(dir)), sn = dir.y / std::max(1e-9, Norm(dir));
      const double tilt = std::acos(std::clamp(robot->up.z, -1.0, 1.0)) * kRadToDeg * (robot->forward.z < 0 ? 1 : -1);
      std::fprintf(stderr, "  parts tilt %.0f", tilt);
      for (const simspark::BodyPartTruth& part : ctx.scene().BodyParts(simspark::Side::kLeft, 1)) {
        if (part.name.empty() || (part.name[0] != 'l' && part.name != "naohead") || part.name.find("upperarm") != std::string::npos)
          continue;
        const double fwd = (part.position_m.x - robot->torso_m.x) * c + (part.position_m.y - robot->torso_m.y) * sn;
        std::fprintf(stderr, " %s %.2f,%.2f", part.name.c_str(), fwd, part.position_m.z);
      }
      std::fprintf(stderr, "\n");
    }
    // the monitor's fall and rise, for the measurement only
    if (phase != Phase::kSettle) {
      if (!trial.fell && z < kNotStandingTorsoM) {
        trial.fell = true;
        t_down = now;
      }
      if (trial.fell) up_since = z >= kNotStandingTorsoM ? (up_since < 0 ? now : up_since) : -1;
      if (detected_t < 0 && fall.fallen()) detected_t = now;
    }
    switch (phase) {
      case Phase::kSettle:
        // standing (or getting up from an unplanned fall) before the push
        if (recovery.Step(b, fall, target)) break;
        *target = stand;
        if (now - phase_t >= settle_s) next(Phase::kPush, now);
        break;
      case Phase::kPush:
        *target = push;
        if (fall.fallen()) next(Phase::kDown, now);
        else if (now - phase_t > 3.0) finish(now, z);  // it did not fall: a trial without a fall
        break;
      case Phase::kDown:
        if (!recovery.Step(b, fall, target)) next(Phase::kCheck, now);
        break;
      case Phase::kCheck:
        // up again: it must stay up; a fall again runs the get-up again
        if (recovery.Step(b, fall, target)) break;
        if (now - phase_t >= opt.stand_check_s) finish(now, z);
        break;
    }
    // down between trials (a re-stand that fell again) as long as a trial may take: stood up again
    settle_down_since = phase == Phase::kSettle && z < kNotStandingTorsoM ? (settle_down_since < 0 ? now : settle_down_since) : -1;
    const bool stuck_in_settle = settle_down_since >= 0 && now - settle_down_since > opt.timeout_s;
    const bool failed = (phase == Phase::kDown || phase == Phase::kCheck) && t_down >= 0 && now - t_down > opt.timeout_s;
    if (failed || stuck_in_settle) {
      // a failed trial: the trainer stands the robot up where it lies
      if (failed) finish(now, z);
      settle_down_since = -1;
      phase_t = now;
      if (robot) {
        auto cmd = simspark::TrainerAgentHeading(simspark::Side::kLeft, 1,
                                                 {robot->pose.p.x, robot->pose.p.y, model->torso_height_m + 0.02}, robot->pose.theta);
        if (cmd.ok()) (void)ctx.SendTrainer(*cmd);
      }
      // upright again: the body eases into the stand, the detector starts afresh
      recovery.Cancel();
      fall.Reset();
      *target = stand;
      settle_s = 2.0;
    }
    return static_cast<int>(res.trials.size()) < opt.trials;
  });
  if (!probe.ok()) return probe.status();
  res.sim_seconds = probe->sim_seconds;
  res.wall_seconds = probe->wall_seconds;
  return res;
}

nlohmann::json GetUpProbeJson(const GetUpProbeResult& r, const GetUpProbeOptions& opt) {
  nlohmann::json j;
  j["from"] = motion::GetUpName(opt.from);
  j["robot_type"] = opt.robot_type;
  j["motion"] = opt.motion ? opt.motion->name : "built-in";
  nlohmann::json trials = nlohmann::json::array();
  std::vector<double> times, delays;
  int fell = 0, stood = 0, within4 = 0;
  for (const GetUpTrial& t : r.trials) {
    trials.push_back({{"fell", t.fell}, {"detected", t.detected}, {"chosen", t.chosen}, {"detect_delay_s", t.detect_delay_s},
                      {"time_to_stand_s", t.time_to_stand_s}, {"stood", t.stood}, {"attempts", t.attempts},
                      {"final_torso_z_m", t.final_torso_z_m}});
    if (!t.fell) continue;
    ++fell;
    if (t.detect_delay_s > -1) delays.push_back(t.detect_delay_s);
    if (t.stood) {
      ++stood;
      times.push_back(t.time_to_stand_s);
      if (t.time_to_stand_s <= 4.0) ++within4;
    }
  }
  j["trials"] = trials;
  j["falls"] = fell;
  j["stood"] = stood;
  j["success_rate"] = fell > 0 ? static_cast<double>(stood) / fell : 0.0;
  j["within_4s_rate"] = fell > 0 ? static_cast<double>(within4) / fell : 0.0;
  j["time_to_stand_median_s"] = Median(times);
  j["time_to_stand_max_s"] = times.empty() ? 0.0 : *std::max_element(times.begin(), times.end());
  j["detect_delay_median_s"] = Median(delays);
  j["time_to_stand_definition"] = "monitor: from the torso centre below 0.25 m to back at >= 0.25 m for good (held >= 0.5 s)";
  j["sim_seconds"] = r.sim_seconds;
  j["wall_seconds"] = r.wall_seconds;
  return j;
}

std::string FormatGetUpProbe(const GetUpProbeResult& r) {
  std::string out = "trial  fell  detected    get-up  attempts  stood  to stand (s)\n";
  char line[160];
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    const GetUpTrial& t = r.trials[i];
    std::snprintf(line, sizeof line, "%5zu  %-4s  %-10s  %-6s  %8d  %-5s  %12.2f\n", i + 1, t.fell ? "yes" : "no",
                  t.detected.c_str(), t.chosen.c_str(), t.attempts, t.stood ? "yes" : "no", t.time_to_stand_s);
    out += line;
  }
  GetUpProbeOptions o;
  const nlohmann::json j = GetUpProbeJson(r, o);
  std::snprintf(line, sizeof line, "stood %d of %d falls (%.0f %% within 4 s); to stand: median %.2f s, max %.2f s\n",
                j["stood"].get<int>(), j["falls"].get<int>(), 100 * j["within_4s_rate"].get<double>(),
                j["time_to_stand_median_s"].get<double>(), j["time_to_stand_max_s"].get<double>());
  return out + line;
}

Result<KickProbeResult> RunKickProbe(const Config& config, const KickProbeOptions& opt) {
  if (opt.trials < 1) return Status::Error("--trials must be at least 1");
  auto model = motion::NaoModel::ForType(opt.robot_type);
  if (!model.ok()) return model.status();
  KA_RETURN_IF_ERROR(config.fall.Validate());
  KA_RETURN_IF_ERROR(config.getup.Validate());
  KA_RETURN_IF_ERROR(config.kick.Validate());
  motion::FallDetector fall(config.fall, config.walk.cycle_s);
  Recovery recovery(*model, config, std::nullopt);
  motion::Kick kick(*model, config.kick, config.walk.cycle_s);
  std::optional<motion::KeyframePlayer> tuned;
  motion::Skill* skill = &kick;
  if (opt.motion) {
    tuned.emplace(*model, *opt.motion, config.walk.cycle_s);
    skill = &*tuned;
  }
  kick.Request({opt.foot, 0, 0});
  const motion::KickZone zone = motion::ZoneFor(opt.foot, config.kick);
  const motion::BodyPose stand = motion::ToBodyPose(motion::StandPose());
  enum class Phase { kSettle, kPlace, kKick, kRoll } phase = Phase::kSettle;
  KickProbeResult res;
  KickTrial trial;
  double phase_t = -1, settle_s = 2.0, still_s = 0, rest_s = 0;
  int placements = 0;  // of this trial's ball
  Pose2 robot_at_kick;
  Vec2 ball_start, ball_prev, placed_at;
  auto next = [&](Phase p, double now) {
    phase = p;
    phase_t = now;
  };
  const double budget = opt.trials * 16.0 + 5;
  auto probe = RunSimsparkBody(config, ProbeOptions(opt.server, opt.robot_type, budget),
                               [&](const motion::BodySensors& b, BodyProbeContext& ctx, motion::BodyPose* target) {
    const double now = b.time_s;
    if (phase_t < 0) {
      phase_t = now;
      *target = stand;
    }
    fall.Update(b);
    const auto robot = ctx.scene().Robot(simspark::Side::kLeft, 1);
    const auto ball = ctx.scene().Ball();
    if (phase == Phase::kKick || phase == Phase::kRoll) trial.fell = trial.fell || fall.fallen();
    switch (phase) {
      case Phase::kSettle:
        if (recovery.Step(b, fall, target)) break;
        *target = stand;
        // after the kick-off (it puts the ball on the centre spot): the game clock runs
        if (now - phase_t >= settle_s && robot && ctx.scene().time_s() > 0.5) {
          // the ball at rest in the kick zone, placed with the robot's true pose
          const Vec2 off = opt.offsets.empty() ? Vec2{opt.offset_x_m, opt.offset_y_m}
                                               : opt.offsets[res.trials.size() % opt.offsets.size()];
          trial.offset_x_m = off.x;
          trial.offset_y_m = off.y;
          const Vec2 local{zone.x_m + off.x, zone.y_m + off.y};
          const Vec2 at = ToGlobal(robot->pose, local);
          // play on: a ball kicked out has left the server in a kick-in that holds the ball
          if (!ctx.SendTrainer(*simspark::TrainerPlayMode(simspark::ServerPlayMode::kPlayOn)).ok()) return false;
          if (!ctx.SendTrainer(simspark::TrainerBall({at.x, at.y, kBallRadiusM}, {0, 0, 0})).ok()) return false;
          placed_at = at;
          still_s = rest_s = 0;
          next(Phase::kPlace, now);
        }
        break;
      case Phase::kPlace:
        *target = stand;
        // the monitor shows the ball where it was put (its updates come every few cycles), at rest
        if (ball) {
          const Vec2 p{ball->x, ball->y};
          const bool at_rest = Norm(p - ball_prev) < 0.001;
          still_s = at_rest && Norm(p - placed_at) < 0.02 ? still_s + config.walk.cycle_s : 0;
          // put against the foot, it is pushed off; the old ball, at rest, may show before the new one
          rest_s = at_rest && Norm(p - placed_at) < 0.1 && now - phase_t > 0.5 ? rest_s + config.walk.cycle_s : 0;
          ball_prev = p;
        }
        if (now - phase_t > 3) {
          next(Phase::kSettle, now);  // placed again
          if (++placements >= 3) {
            // it cannot lie there (the foot is in the way): a miss, not kicked
            trial.placed = false;
            trial.miss = true;
            res.trials.push_back(trial);
            trial = {};
            placements = 0;
          }
          break;
        }
        // at rest where it was put, or, put against the foot, at rest where the foot pushed it
        if ((still_s >= 0.2 || rest_s >= 1.0) && robot && ball) {
          robot_at_kick = robot->pose;
          ball_start = {ball->x, ball->y};
          const Vec2 local = ToLocal(robot_at_kick, ball_start);
          trial.ball_x_m = local.x;
          trial.ball_y_m = local.y;
          skill->Start(b, *target);
          placements = 0;
          next(Phase::kKick, now);
        }
        break;
      case Phase::kKick:
        if (trial.contact_s < 0 && ball && Norm(Vec2{ball->x, ball->y} - ball_start) > 0.02) trial.contact_s = now - phase_t;
        if (fall.fallen() || !skill->Step(b, target)) {
          trial.duration_s = now - phase_t;
          ball_prev = ball ? Vec2{ball->x, ball->y} : ball_start;
          still_s = 0;
          next(Phase::kRoll, now);
        }
        break;
      case Phase::kRoll:
        // the body stands (or gets up); the ball rolls until it rests
        if (!recovery.Step(b, fall, target)) *target = stand;
        if (ball) {
          const Vec2 p{ball->x, ball->y};
          if (trial.contact_s < 0 && Norm(p - ball_start) > 0.02) trial.contact_s = trial.duration_s + now - phase_t;
          still_s = Norm(p - ball_prev) < 0.002 ? still_s + config.walk.cycle_s : 0;
          ball_prev = p;
        }
        if ((still_s >= 0.3 || now - phase_t > 10) && !recovery.running()) {
          const Vec2 d = ball_prev - ball_start;
          trial.distance_m = Norm(d);
          const Vec2 local = Rotate(d, -robot_at_kick.theta);
          trial.direction_rad = std::atan2(local.y, local.x);
          trial.miss = trial.distance_m < opt.miss_below_m;
          res.trials.push_back(trial);
          trial = {};
          settle_s = 1.0;
          next(Phase::kSettle, now);
        }
        break;
    }
    return static_cast<int>(res.trials.size()) < opt.trials;
  });
  if (!probe.ok()) return probe.status();
  res.sim_seconds = probe->sim_seconds;
  res.wall_seconds = probe->wall_seconds;
  return res;
}

nlohmann::json KickProbeJson(const KickProbeResult& r, const KickProbeOptions& opt) {
  nlohmann::json j;
  j["foot"] = opt.foot == motion::Side::kLeft ? "left" : "right";
  j["robot_type"] = opt.robot_type;
  j["offset_m"] = {{"x", opt.offset_x_m}, {"y", opt.offset_y_m}};
  j["motion"] = opt.motion ? opt.motion->name : "built-in";
  j["miss_below_m"] = opt.miss_below_m;
  nlohmann::json trials = nlohmann::json::array();
  std::vector<double> dist, dir_deg;
  int misses = 0, falls = 0;
  for (const KickTrial& t : r.trials) {
    trials.push_back({{"offset_x_m", t.offset_x_m}, {"offset_y_m", t.offset_y_m}, {"ball_x_m", t.ball_x_m},
                      {"ball_y_m", t.ball_y_m}, {"distance_m", t.distance_m}, {"direction_deg", t.direction_rad * kRadToDeg},
                      {"miss", t.miss}, {"fell", t.fell}, {"contact_s", t.contact_s}, {"duration_s", t.duration_s},
                      {"placed", t.placed}});
    dist.push_back(t.distance_m);
    misses += t.miss ? 1 : 0;
    falls += t.fell ? 1 : 0;
    if (!t.miss) dir_deg.push_back(t.direction_rad * kRadToDeg);
  }
  const MeanCi d = Summarize(dir_deg);
  j["trials"] = trials;
  j["distance_median_m"] = Median(dist);
  j["distance_mean_m"] = Summarize(dist).mean;
  j["direction_mean_deg"] = d.mean;
  j["direction_sd_deg"] = d.sd;
  j["misses"] = misses;
  j["miss_rate"] = r.trials.empty() ? 0.0 : static_cast<double>(misses) / static_cast<double>(r.trials.size());
  j["falls"] = falls;
  j["direction_definition"] = "ball start to rest, in the robot's torso frame at the kick's start (0 = straight ahead, + left)";
  j["sim_seconds"] = r.sim_seconds;
  j["wall_seconds"] = r.wall_seconds;
  return j;
}

std::string FormatKickProbe(const KickProbeResult& r) {
  std::string out = "trial  ball x (m)  ball y (m)  distance (m)  direction (deg)  miss  fell\n";
  char line[160];
  for (std::size_t i = 0; i < r.trials.size(); ++i) {
    const KickTrial& t = r.trials[i];
    std::snprintf(line, sizeof line, "%5zu  %10.3f  %10.3f  %12.2f  %15.1f  %-4s  %s\n", i + 1, t.ball_x_m, t.ball_y_m,
                  t.distance_m, t.direction_rad * kRadToDeg, t.miss ? "yes" : "no", t.fell ? "yes" : "no");
    out += line;
  }
  const nlohmann::json j = KickProbeJson(r, KickProbeOptions{});
  std::snprintf(line, sizeof line, "distance median %.2f m; direction mean %.1f deg, sd %.1f deg; %d misses, %d falls of %zu\n",
                j["distance_median_m"].get<double>(), j["direction_mean_deg"].get<double>(), j["direction_sd_deg"].get<double>(),
                j["misses"].get<int>(), j["falls"].get<int>(), r.trials.size());
  return out + line;
}

namespace {

Status ReadArm(const nlohmann::json& j, motion::ArmDeg* a) {
  if (!j.is_object()) return Status::Error("an arm must be an object");
  a->shoulder_pitch = j.value("shoulder_pitch", a->shoulder_pitch);
  a->shoulder_roll = j.value("shoulder_roll", a->shoulder_roll);
  a->elbow_yaw = j.value("elbow_yaw", a->elbow_yaw);
  a->elbow_roll = j.value("elbow_roll", a->elbow_roll);
  return Status::Ok();
}

Status ReadLeg(const nlohmann::json& j, motion::LegDeg* l) {
  if (!j.is_object()) return Status::Error("a leg must be an object");
  l->hip_yaw_pitch = j.value("hip_yaw_pitch", l->hip_yaw_pitch);
  l->hip_roll = j.value("hip_roll", l->hip_roll);
  l->hip_pitch = j.value("hip_pitch", l->hip_pitch);
  l->knee = j.value("knee", l->knee);
  l->ankle_pitch = j.value("ankle_pitch", l->ankle_pitch);
  l->ankle_roll = j.value("ankle_roll", l->ankle_roll);
  return Status::Ok();
}

nlohmann::json ArmJson(const motion::ArmDeg& a) {
  return {{"shoulder_pitch", a.shoulder_pitch}, {"shoulder_roll", a.shoulder_roll}, {"elbow_yaw", a.elbow_yaw}, {"elbow_roll", a.elbow_roll}};
}
nlohmann::json LegJson(const motion::LegDeg& l) {
  return {{"hip_yaw_pitch", l.hip_yaw_pitch}, {"hip_roll", l.hip_roll}, {"hip_pitch", l.hip_pitch},
          {"knee", l.knee}, {"ankle_pitch", l.ankle_pitch}, {"ankle_roll", l.ankle_roll}};
}

}  // namespace

Result<motion::KeyframeMotion> KeyframeMotionFromJson(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("frames") || !j["frames"].is_array())
    return Status::Error("a key-frame motion must be a JSON object with a \"frames\" array");
  motion::KeyframeMotion m;
  m.name = j.value("name", std::string("from file"));
  m.source = j.value("source", std::string("file"));
  try {
    for (const auto& f : j["frames"]) {
      motion::KeyFrame k;
      const nlohmann::json& p = f.at("pose");
      k.pose.neck_yaw = p.value("neck_yaw", 0.0);
      k.pose.neck_pitch = p.value("neck_pitch", 0.0);
      if (p.contains("arms")) {
        KA_RETURN_IF_ERROR(ReadArm(p["arms"], &k.pose.left_arm));
        k.pose.right_arm = k.pose.left_arm;
      }
      if (p.contains("legs")) {
        KA_RETURN_IF_ERROR(ReadLeg(p["legs"], &k.pose.left_leg));
        k.pose.right_leg = k.pose.left_leg;
      }
      if (p.contains("left_arm")) KA_RETURN_IF_ERROR(ReadArm(p["left_arm"], &k.pose.left_arm));
      if (p.contains("right_arm")) KA_RETURN_IF_ERROR(ReadArm(p["right_arm"], &k.pose.right_arm));
      if (p.contains("left_leg")) KA_RETURN_IF_ERROR(ReadLeg(p["left_leg"], &k.pose.left_leg));
      if (p.contains("right_leg")) KA_RETURN_IF_ERROR(ReadLeg(p["right_leg"], &k.pose.right_leg));
      k.move_s = f.value("move_s", k.move_s);
      k.hold_s = f.value("hold_s", k.hold_s);
      k.wait_stable_max_s = f.value("wait_stable_max_s", k.wait_stable_max_s);
      k.balance = f.value("balance", false);
      k.wait_pitch_max_s = f.value("wait_pitch_max_s", 0.0);
      k.wait_pitch_below_rad = f.value("wait_pitch_below_deg", 0.0) * kDegToRad;
      k.branch_to = f.value("branch_to", -1);
      k.branch_pitch_above_rad = f.value("branch_pitch_above_deg", 0.0) * kDegToRad;
      k.ends = f.value("ends", false);
      if (!(k.move_s >= 0 && k.hold_s >= 0 && k.wait_stable_max_s >= 0 && k.wait_pitch_max_s >= 0))
        return Status::Error("frame times must be non-negative");
      m.frames.push_back(k);
    }
  } catch (const nlohmann::json::exception& e) {
    return Status::Error(std::string("key-frame motion: ") + e.what());
  }
  if (m.frames.empty()) return Status::Error("a key-frame motion needs at least one frame");
  // the balance of the frames marked "balance" (AnkleBalance; none without it)
  if (j.contains("balance")) {
    const nlohmann::json& b = j["balance"];
    if (!b.is_object()) return Status::Error("a key-frame motion's \"balance\" must be an object (kp, kd_s, max_deg, hip_kp)");
    try {
      m.balance = {.kp = b.value("kp", 0.0), .kd_s = b.value("kd_s", 0.0), .max_deg = b.value("max_deg", 25.0),
                   .hip_kp = b.value("hip_kp", 0.0)};
    } catch (const nlohmann::json::exception& e) {
      return Status::Error(std::string("key-frame motion's balance: ") + e.what());
    }
    if (!(m.balance.max_deg >= 0)) return Status::Error("a key-frame motion's balance max_deg must not be negative");
  }
  return m;
}

nlohmann::json KeyframeMotionJson(const motion::KeyframeMotion& m) {
  nlohmann::json frames = nlohmann::json::array();
  for (const motion::KeyFrame& f : m.frames) {
    const motion::PoseDeg& p = f.pose;
    frames.push_back({{"pose", {{"neck_yaw", p.neck_yaw}, {"neck_pitch", p.neck_pitch}, {"left_arm", ArmJson(p.left_arm)},
                                {"right_arm", ArmJson(p.right_arm)}, {"left_leg", LegJson(p.left_leg)}, {"right_leg", LegJson(p.right_leg)}}},
                      {"move_s", f.move_s}, {"hold_s", f.hold_s}, {"wait_stable_max_s", f.wait_stable_max_s},
                      {"balance", f.balance}, {"wait_pitch_max_s", f.wait_pitch_max_s},
                      {"wait_pitch_below_deg", f.wait_pitch_below_rad * kRadToDeg}, {"branch_to", f.branch_to},
                      {"branch_pitch_above_deg", f.branch_pitch_above_rad * kRadToDeg}, {"ends", f.ends}});
  }
  return {{"name", m.name},
          {"source", m.source},
          {"frames", frames},
          {"balance", {{"kp", m.balance.kp}, {"kd_s", m.balance.kd_s}, {"max_deg", m.balance.max_deg}, {"hip_kp", m.balance.hip_kp}}}};
}

}  // namespace ka::exp
