#include "motion/engine.h"

#include <cmath>
#include <numbers>

#include "geometry/geometry.h"

namespace ka::motion {

Status EngineParams::Validate() const {
  if (!(blend_s >= 0 && max_lying_wait_s >= 0 && settle_s >= 0))
    return Status::Error("motion.blend_s, motion.max_lying_wait_s and motion.settle_s must not be negative");
  if (!(upright_tilt_rad > 0 && upright_tilt_rad < 1.5)) return Status::Error("motion.upright_tilt_rad must be in (0, 1.5)");
  return Status::Ok();
}

void Describe(EngineParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "motion");
  r.Add("blend_s", &p.blend_s, "s", "from a skill's last pose back into the walk's stance", "ours", {0, 5});
  r.Add("max_lying_wait_s", &p.max_lying_wait_s, "s", "the get-up starts after this lying even if never at rest", "ours", {0, 30});
  r.Add("settle_s", &p.settle_s, "s", "after the start the body only eases into the stance; falls not acted on",
        "ours; a robot being made and beamed reads ACC 0-30 m/s^2 (measured, docs/motion.md)", {0, 10});
  r.Add("skill_turn_odometry", &p.skill_turn_odometry,
        "back in the walk after a fall or a skill, the odometry reports the turn the gyro saw meanwhile",
        "ours; a get-up on rcssserver3d 0.7.2 can leave the body facing anywhere (docs/calibration.md)");
  r.Add("level_after_get_up", &p.level_after_get_up, "when a get-up ends, the torso estimate's roll and pitch are taken from the filtered ACC",
        "ours; after get-ups on rcssserver3d 0.7.2 the estimate's tilt put far landmarks metres off (docs/calibration.md)");
  r.Add("upright_tilt_rad", &p.upright_tilt_rad, "rad", "the torso's heading is read only this close to upright", "ours",
        {0.01, 1.5});
}

BodyPose StanceUpperBody() {
  BodyPose p;
  // arms down (UT Austin Villa's -90 degree shoulder pitch, nao-motion-facts.md 1.5), a little
  // away from the body; ours
  p.up(kLeftShoulderPitch) = p.up(kRightShoulderPitch) = -std::numbers::pi / 2;
  p.up(kLeftShoulderRoll) = 0.15;
  p.up(kRightShoulderRoll) = -0.15;
  return p;
}

MotionEngine::MotionEngine(const NaoModel& model, const WalkParams& walk, const ImuParams& imu, const FallParams& fall,
                           const EngineParams& p)
    : model_(model), walk_params_(walk), p_(p), walk_(model_, walk), torso_(imu), fall_(fall, walk.cycle_s),
      targets_(StanceUpperBody()) {
  targets_.legs = walk_.legs();
}

void MotionEngine::WalkPose() {
  const BodyPose upper = StanceUpperBody();
  const double neck_yaw = targets_.up(kNeckYaw), neck_pitch = targets_.up(kNeckPitch);
  targets_.upper = upper.upper;
  targets_.up(kNeckYaw) = neck_yaw;
  targets_.up(kNeckPitch) = neck_pitch;
  targets_.legs = walk_.legs();
  targets_.toes = {0, 0};
  if (blend_left_s_ > 0 && blend_total_s_ > 0) targets_ = Blend(targets_, blend_from_, std::min(1.0, blend_left_s_ / blend_total_s_));
}

void MotionEngine::StartSkill(std::unique_ptr<Skill> s, const BodySensors& sensed) {
  if (state_ == State::kWalk && !away_heading_) away_heading_ = walk_heading_;
  skill_ = std::move(s);
  skill_->Start(sensed, targets_);
  state_ = State::kSkill;
}

double MotionEngine::unreported_turn_rad() const {
  return away_heading_ ? NormalizeAngle(torso_.heading() - *away_heading_) : 0.0;
}

void MotionEngine::Restart() {
  skill_.reset();
  skill_is_get_up_ = false;
  state_ = State::kWalk;
  walk_ = Walk(model_, walk_params_);
  fall_.Reset();
  fallen_ = false;
  lying_s_ = 0;
  walk_heading_.reset();
  away_heading_.reset();
  started_ = false;  // the next Step eases into the stance from the sensed pose
  relevel_ = true;
  calm_cycles_ = 0;
  last_acc_.setZero();
}

void MotionEngine::Step(const BodySensors& sensed, const MotionRequest& request, double dt) {
  torso_.UpdateOurFrame(sensed.gyro_rps, sensed.acc_mps2, dt);
  if (relevel_) {
    const double g = torso_.params().gravity_mps2, n = sensed.acc_mps2.norm(), m = last_acc_.norm();
    const bool steady = m > 0 && sensed.acc_mps2.dot(last_acc_) > std::cos(5 * kDegToRad) * n * m;
    const bool calm = std::abs(n - g) < 0.1 * g && steady && sensed.gyro_rps.cwiseAbs().maxCoeff() < 20 * kDegToRad;
    calm_cycles_ = calm ? calm_cycles_ + 1 : 0;
    last_acc_ = sensed.acc_mps2;
    if (calm_cycles_ >= kRelevelCycles) {
      torso_.ResetFromAcc(sensed.acc_mps2);
      relevel_ = false;
    }
  }
  odo_ = {};
  fall_.Update(sensed);
  // the start: ease from the pose the body has into the stance, nothing else
  if (!started_) {
    started_ = true;
    settle_left_s_ = p_.settle_s;
    blend_from_ = sensed.joints;
    blend_left_s_ = blend_total_s_ = p_.settle_s;
  }
  if (settle_left_s_ > 0) {
    settle_left_s_ -= dt;
    blend_left_s_ = std::max(0.0, blend_left_s_ - dt);
    WalkPose();
    return;
  }
  const bool was_fallen = fallen_;
  fallen_ = fall_.fallen();
  if (fallen_ && !was_fallen) {
    ++falls_;
    first_get_up_ = true;
  }

  // a fall ends whatever runs, except a get-up (which starts lying)
  const bool getting_up = state_ == State::kSkill && skill_is_get_up_;
  if (fallen_ && state_ != State::kLying && !getting_up) {
    if (state_ == State::kWalk && !away_heading_) away_heading_ = walk_heading_;
    skill_.reset();
    state_ = State::kLying;
    lying_s_ = 0;
  }

  switch (state_) {
    case State::kLying: {
      lying_s_ += dt;
      // hold the pose it fell in until at rest; then get up, front or back
      if (!fallen_) {
        state_ = State::kWalk;  // it came to rest upright
        walk_ = Walk(model_, walk_params_);
        blend_from_ = sensed.joints;
        blend_left_s_ = blend_total_s_ = p_.blend_s;
      } else if (fall_.at_rest() || lying_s_ >= p_.max_lying_wait_s) {
        if (make_get_up_) {
          StartSkill(make_get_up_(), sensed);
          skill_is_get_up_ = true;
          ++get_ups_;
          get_ups_back_ += fall_.lying() == Lying::kBack;
          if (first_get_up_) falls_back_ += fall_.lying() == Lying::kBack;
          first_get_up_ = false;
        }
      }
      break;
    }
    case State::kSkill: {
      if (!skill_->Step(sensed, &targets_)) {
        // the skill ended: back to the walk's stance from its last pose
        if (skill_is_get_up_ && p_.level_after_get_up) torso_.LevelFromAcc(fall_.filtered_acc());
        skill_.reset();
        skill_is_get_up_ = false;
        state_ = State::kWalk;
        walk_ = Walk(model_, walk_params_);
        blend_from_ = targets_;
        blend_left_s_ = blend_total_s_ = p_.blend_s;
      }
      break;
    }
    case State::kWalk: {
      if (request.kick && make_kick_) {
        if (auto k = make_kick_(*request.kick)) {
          StartSkill(std::move(k), sensed);
          skill_is_get_up_ = false;
          ++kicks_;
          if (skill_->Step(sensed, &targets_)) break;
          state_ = State::kWalk;  // a kick that ends at once
        }
      }
      walk_.Step(request.walk, &sensed);
      odo_ = walk_.odometry();
      // the torso's heading, meaningful only near upright
      if (torso_.up().z() > std::cos(p_.upright_tilt_rad)) {
        const double heading = torso_.heading();
        if (away_heading_ && p_.skill_turn_odometry) odo_.dtheta_rad += NormalizeAngle(heading - *away_heading_);
        away_heading_.reset();
        walk_heading_ = heading;
      }
      blend_left_s_ = std::max(0.0, blend_left_s_ - dt);
      WalkPose();
      break;
    }
  }
}

}  // namespace ka::motion
