#include "motion/getup.h"

namespace ka::motion {

Status GetUpParams::Validate() const {
  if (!(time_scale > 0 && settle_max_s >= 0)) return Status::Error("getup.time_scale must be positive, getup.settle_max_s non-negative");
  return Status::Ok();
}

void Describe(GetUpParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "getup");
  r.Add("time_scale", &p.time_scale, "", "every get-up frame's move and hold time multiplied by this", "ours", {0.2, 5});
  r.Add("settle_max_s", &p.settle_max_s, "s", "longest wait for rest before the last rise", "ours", {0, 5});
}

PoseDeg StandPose() {
  return Symmetric({.shoulder_pitch = -90, .shoulder_roll = 8}, {.hip_pitch = 20, .knee = -40, .ankle_pitch = 20});
}

const char* GetUpName(GetUpFrom f) { return f == GetUpFrom::kFront ? "front" : "back"; }

GetUpFrom ChooseGetUp(Lying l) { return l == Lying::kFront ? GetUpFrom::kFront : GetUpFrom::kBack; }

namespace {

KeyFrame Frame(const PoseDeg& pose, double move_s, double hold_s, const GetUpParams& p, double wait_max_s = 0) {
  return {pose, move_s * p.time_scale, hold_s * p.time_scale, wait_max_s};
}

constexpr const char* kSource = "ours, designed on rcssserver3d 0.7.2 (docs/motion.md)";

}  // namespace

KeyframeMotion GetUpFrontMotion(const GetUpParams& p) {
  KeyframeMotion m{"getup_front", kSource, {}};
  // face down: the arms straight into the ground lift the chest, the legs fold under the hips
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = 0, .shoulder_roll = 10}, {.hip_pitch = 100, .knee = -130, .ankle_pitch = 45}), 0.4, 0.1, p));
  // the thighs open forward under the body
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = 20, .shoulder_roll = 10}, {.hip_yaw_pitch = -45, .hip_pitch = 100, .knee = -130, .ankle_pitch = 45}), 0.4, 0.2, p));
  // the arms push the torso back over the feet
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = 90, .shoulder_roll = 10}, {.hip_yaw_pitch = -20, .hip_pitch = 80, .knee = -130, .ankle_pitch = 45}), 0.4, 0.1, p));
  // crouched on the feet, then up
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = -90, .shoulder_roll = 10}, {.hip_pitch = 60, .knee = -120, .ankle_pitch = 60}), 0.4, 0.1, p, p.settle_max_s));
  m.frames.push_back(Frame(StandPose(), 0.5, 0.2, p));
  return m;
}

KeyframeMotion GetUpBackMotion(const GetUpParams& p) {
  KeyframeMotion m{"getup_back", kSource, {}};
  // on the back: the arms behind the torso, the legs folded
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = -120, .shoulder_roll = 20}, {.hip_pitch = 100, .knee = -130, .ankle_pitch = 45}), 0.4, 0.1, p));
  // the arms push the torso up to sitting
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = -120, .shoulder_roll = 5, .elbow_roll = 0}, {.hip_yaw_pitch = -45, .hip_pitch = 100, .knee = -130, .ankle_pitch = 45}), 0.4, 0.2, p));
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = 90, .shoulder_roll = 10}, {.hip_yaw_pitch = -20, .hip_pitch = 100, .knee = -130, .ankle_pitch = 45}), 0.4, 0.1, p));
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = -90, .shoulder_roll = 10}, {.hip_pitch = 60, .knee = -120, .ankle_pitch = 60}), 0.4, 0.1, p, p.settle_max_s));
  m.frames.push_back(Frame(StandPose(), 0.5, 0.2, p));
  return m;
}

KeyframeMotion RollToBackMotion(Lying side, const GetUpParams& p) {
  KeyframeMotion m{"roll_to_back", kSource, {}};
  // the upper arm swung forward over the chest and the upper leg lifted: the body tips onto its back
  PoseDeg push = Symmetric({.shoulder_pitch = -90, .shoulder_roll = 10}, {});
  ArmDeg& lower_arm = side == Lying::kLeftSide ? push.left_arm : push.right_arm;
  lower_arm = {.shoulder_pitch = -90, .shoulder_roll = 90};  // pushes the ground away from the lower side
  m.frames.push_back(Frame(push, 0.3, 0.3, p));
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = -90, .shoulder_roll = 10}, {}), 0.3, 0.0, p, p.settle_max_s));
  return m;
}

GetUp::GetUp(const NaoModel& model, const GetUpParams& p, double cycle_s) : model_(model), p_(p), cycle_s_(cycle_s) {}

void GetUp::Start(const BodySensors& sensed, const BodyPose& last_targets) {
  lying_ = Classify(sensed.acc_mps2);
  chosen_ = ChooseGetUp(lying_);
  rolling_ = lying_ == Lying::kLeftSide || lying_ == Lying::kRightSide;
  main_ = std::make_unique<KeyframePlayer>(model_, chosen_ == GetUpFrom::kFront ? GetUpFrontMotion(p_) : GetUpBackMotion(p_), cycle_s_);
  if (lying_ == Lying::kUpright) main_ = std::make_unique<KeyframePlayer>(model_, KeyframeMotion{"stand", "ours", {KeyFrame{StandPose(), 0.5, 0, 0}}}, cycle_s_);
  roll_.reset();
  if (rolling_) {
    roll_ = std::make_unique<KeyframePlayer>(model_, RollToBackMotion(lying_, p_), cycle_s_);
    roll_->Start(sensed, last_targets);
  } else {
    main_->Start(sensed, last_targets);
  }
}

bool GetUp::Step(const BodySensors& sensed, BodyPose* targets) {
  if (!main_) return false;
  if (rolling_) {
    if (roll_->Step(sensed, targets)) return true;
    rolling_ = false;
    main_->Start(sensed, *targets);
  }
  return main_->Step(sensed, targets);
}

double GetUp::max_s() const {
  double t = main_ ? main_->motion().max_s() : 0;
  if (roll_) t += roll_->motion().max_s();
  return t;
}

}  // namespace ka::motion
