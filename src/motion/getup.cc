#include "motion/getup.h"

#include <algorithm>
#include <cmath>

#include "geometry/geometry.h"

namespace ka::motion {

Status GetUpParams::Validate() const {
  if (!(time_scale > 0 && settle_max_s >= 0)) return Status::Error("getup.time_scale must be positive, getup.settle_max_s non-negative");
  if (!(snap_wait_max_s >= 0 && squat_wait_max_s >= 0)) return Status::Error("getup.snap_wait_max_s and getup.squat_wait_max_s must not be negative");
  if (!(tip.min_rate <= 1 && tip.max_rate >= 1 && tip.max_delay_s >= 0 && tip.lead_s >= 0))
    return Status::Error("getup.tip_min_rate must be at most 1, getup.tip_max_rate at least 1, getup.tip_max_delay_s and getup.tip_lead_s not negative");
  if (!(roll_over_time_scale > 0 && roll_over_done_deg >= 0 && roll_over_done_deg <= 90 && roll_over_filter_tau_s >= 0 &&
        roll_over_front_prep_scale >= 0 && roll_over_settle_max_s >= 0))
    return Status::Error(
        "getup.roll_over_time_scale must be positive, getup.roll_over_done_deg within 0-90, getup.roll_over_filter_tau_s, "
        "getup.roll_over_front_prep_scale and getup.roll_over_settle_max_s not negative");
  return Status::Ok();
}

void Describe(GetUpParams& p, ParamRegistry& r) {
  ParamRegistry::Scope s(r, "getup");
  r.Add("time_scale", &p.time_scale, "", "every get-up frame's move and hold time multiplied by this", "ours", {0.2, 5});
  r.Add("settle_max_s", &p.settle_max_s, "s", "longest wait for rest before the last rise", "ours", {0, 5});
  r.Add("balance_kp", &p.balance_kp, "deg/deg", "back get-up, squat and rise: ankle pitch per degree of the feet's pitch from the ground",
        "ours, found by scripts/getup-cma.py on rcssserver3d 0.7.2 (docs/motion.md; before it 0.5, chosen from trials of 0 to 3)", {-5, 5});
  r.Add("balance_kd_s", &p.balance_kd_s, "s", "back get-up, squat and rise: ankle pitch (deg) per deg/s of the feet's pitch rate",
        "ours, after trials on rcssserver3d 0.7.2 (0.02 to 0.1 stood at most 55 % within 4 s; docs/motion.md)", {-2, 2});
  r.Add("balance_squat", &p.balance_squat, "back get-up: the squat is balanced as well as the rise", "ours");
  r.Add("balance_hip_kp", &p.balance_hip_kp, "deg/deg",
        "back get-up, squat and rise: hip pitch taken off per degree of the feet's pitch forward (a hip strategy; 0: none)",
        "ours, found by scripts/getup-cma.py on rcssserver3d 0.7.2 (docs/motion.md; 2 and more threw the body backwards)", {-5, 5});
  r.Add("balance_max_deg", &p.balance_max_deg, "deg", "back get-up: the largest ankle correction of the balance", "ours", {0, 60});
  r.Add("snap_wait_max_s", &p.snap_wait_max_s, "s",
        "back get-up: after the legs are thrown down, the longest wait for the torso to lie back before the legs snap in (0: none)",
        "ours, after trials on rcssserver3d 0.7.2 (0.3 s at -70 deg: 48 % within 4 s of 60 falls, none: 68 %; docs/motion.md)", {0, 2});
  r.Add("snap_wait_pitch_deg", &p.snap_wait_pitch_deg, "deg",
        "back get-up: the torso's estimated pitch (< 0 backwards) below which it lies back and the legs snap in", "ours", {-120, 0});
  r.Add("situp_catch", &p.situp_catch,
        "back get-up: a torso sitting up past situp_pitch_deg in the jackknife has the legs snapped in at once (the arms at situp_shoulder_pitch_deg), "
        "then squats and stands",
        "ours, chosen after trials on rcssserver3d 0.7.2 (120 back falls, pushes jittered: 78 % stood within 4 s with it, 66 % without; "
        "docs/motion.md)");
  r.Add("situp_pitch_deg", &p.situp_pitch_deg, "deg",
        "back get-up: the torso's estimated pitch (< 0 backwards) past which the jackknife has sat it up too far",
        "ours, from traces on rcssserver3d 0.7.2 (the jackknife sat the torso up to -33..-26 deg in get-ups that stood, to -4..+16 in those that fell "
        "back flat; docs/motion.md)",
        {-90, 90});
  r.Add("situp_shoulder_pitch_deg", &p.situp_shoulder_pitch_deg, "deg",
        "back get-up, the sit-up catch: the arms' shoulder pitch while the legs snap in (-90 down, 0 forward)",
        "ours, found by scripts/getup-cma.py on rcssserver3d 0.7.2 with the catch's frames (docs/motion.md; by hand before, -60 to +45 tried: "
        "-20 caught about half the sit-ups, -60 none, +45 tipped them onto the front)",
        {-120, 120});
  r.Add("squat_wait_max_s", &p.squat_wait_max_s, "s", "back get-up: the squat waits at most this for rest before the rise (0: none)",
        "ours, after trials on rcssserver3d 0.7.2 (0.4 s: 67 % within 4 s of 60 falls, none: 68 %; docs/motion.md)", {0, 2});
  r.Add("tip_squat", &p.tip_squat, "back get-up: the tip feedback acts in the squats as well as the rise",
        "ours (on, as in the search: the backward falls in the rise start in the squat; docs/motion.md)");
  // the feedback's shape: where the search started (it acts only with a gain set); its gains: off
  const std::string start = "ours (the search's start; it acts only with a gain set, and none is by default: docs/motion.md)";
  const std::string off =
      "ours; off by default (0) after trials on rcssserver3d 0.7.2: a CMA-ES over the tip feedback (scripts/getup-tip-cma.py) found no setting "
      "that stood more falls within 4 s than none (docs/motion.md)";
  TipFeedback& t = p.tip;
  r.Add("tip_lead_s", &t.lead_s, "s", "back get-up, tip feedback: the torso's pitch is predicted this far ahead from the gyro's pitch rate", start, {0, 1});
  r.Add("tip_back_deg", &t.back_deg, "deg", "back get-up, tip feedback: the predicted torso pitch (< 0 backwards) past which it tips back", start, {-90, 90});
  r.Add("tip_back_hip_kp", &t.back_hip_kp, "deg/deg", "back get-up, tip feedback: hip flexion added per degree the torso tips back past tip_back_deg", off, {-5, 5});
  r.Add("tip_back_slow_per_deg", &t.back_slow_per_deg, "1/deg",
        "back get-up, tip feedback: the rise's clock slows by this per degree the torso tips back past tip_back_deg", off, {-1, 1});
  r.Add("tip_fwd_deg", &t.fwd_deg, "deg", "back get-up, tip feedback: the predicted torso pitch (> 0 forward) past which it tips forward", start, {-90, 90});
  r.Add("tip_fwd_hip_kp", &t.fwd_hip_kp, "deg/deg", "back get-up, tip feedback: hip flexion taken off per degree the torso tips forward past tip_fwd_deg", off, {-5, 5});
  r.Add("tip_fwd_fast_per_deg", &t.fwd_fast_per_deg, "1/deg",
        "back get-up, tip feedback: the rise's clock runs faster by this per degree the torso tips forward past tip_fwd_deg", off, {-1, 1});
  r.Add("tip_min_rate", &t.min_rate, "", "back get-up, tip feedback: the slowest the rise's clock runs (< 0: backwards, towards the squat)", start, {-3, 1});
  r.Add("tip_max_rate", &t.max_rate, "", "back get-up, tip feedback: the fastest the rise's clock runs", start, {1, 5});
  r.Add("tip_arm_kp", &t.arm_kp, "deg/deg",
        "back get-up, tip feedback: the arms' shoulder pitch raised forward per degree the torso tips back past tip_back_deg, lowered per degree "
        "it tips forward past tip_fwd_deg (at most 90 deg)",
        "ours; off by default (0) after trials on rcssserver3d 0.7.2 (120 back falls each: 1 and 3 stood 81 and 39 within 4 s, -1.5 101 as none did, "
        "-3 and -5 87 and 79; -1.5 on 300 more: 233, none 244; docs/motion.md)",
        {-5, 5});
  r.Add("tip_max_delay_s", &t.max_delay_s, "s", "back get-up, tip feedback: the most a frame's end is put off by the slowing", start, {0, 3});
  r.Add("back_roll_over", &p.back_roll_over,
        "on the back: roll over onto the front first (RollToFrontMotion), then the front get-up (the back get-up if not face down after the roll)",
        "ours; off by default after trials on rcssserver3d 0.7.2 (300 jittered back falls: none stood within 4 s with it, 81 % without; "
        "docs/motion.md)");
  r.Add("roll_over_time_scale", &p.roll_over_time_scale, "", "the roll-over's move and hold times multiplied by this (and by time_scale)", "ours",
        {0.2, 5});
  r.Add("roll_over_done_deg", &p.roll_over_done_deg, "deg",
        "the roll-over ends (the front get-up starts) once the low-passed up direction is this near the torso's -x (face down)", "ours", {0, 90});
  r.Add("roll_over_filter_tau_s", &p.roll_over_filter_tau_s, "s", "the time constant of the roll-over's ACC low-pass (0: none)", "ours", {0, 1});
  r.Add("roll_over_front_prep_scale", &p.roll_over_front_prep_scale, "",
        "after the roll-over, the front get-up's first frame (the body stretched face down) has its move and hold times multiplied by this",
        "ours, after trials on rcssserver3d 0.7.2 (300 jittered back falls with the roll-over and the 0.5 s wait for rest: 281 stood with 1, "
        "258 with 0.5; docs/motion.md)",
        {0, 2});
  r.Add("roll_over_settle_max_s", &p.roll_over_settle_max_s, "s",
        "after the roll-over, the longest wait for rest in the forward-fall pose before the front get-up (0: none)",
        "ours, changed after trials on rcssserver3d 0.7.2 (0 before them; 300 jittered back falls with the roll-over: 281 stood with 0.5 s, "
        "244 with none, none of either within 4 s; docs/motion.md)",
        {0, 2});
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

KeyFrame Balanced(KeyFrame f) {
  f.balance = true;
  return f;
}

constexpr const char* kSource = "ours, designed on rcssserver3d 0.7.2 (docs/motion.md)";

}  // namespace

KeyframeMotion GetUpFrontMotion(const GetUpParams& p) {
  // found on rcssserver3d 0.7.2 by scripts/getup-search.py (seed 1, its 35th evaluation;
  // start data/getup/front_start.json), rounded to the degree and 0.01 s (docs/motion.md)
  KeyframeMotion m{"getup_front", "ours, a random search on rcssserver3d 0.7.2 (scripts/getup-search.py)", {}};
  // face down: the arms back along the body, the hips and ankles stretched: the chest rises a little
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = -61, .shoulder_roll = 9}, {.hip_pitch = -25, .ankle_pitch = -15}), 0.58, 0.35, p));
  // the legs snapped in (asked in one cycle): the knees come under the hips and the pelvis hops up
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = -29, .shoulder_roll = 26},
                                     {.hip_yaw_pitch = -14, .hip_pitch = 92, .knee = -89, .ankle_pitch = 75}),
                           0.04, 0.31, p));
  // the thighs opened (hip yaw-pitch) and the arms forward: the feet come under the body
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = 9, .shoulder_roll = 7},
                                     {.hip_yaw_pitch = -42, .hip_pitch = 100, .knee = -109, .ankle_pitch = 42}),
                           0.82, 0.09, p));
  // a deep squat on flat feet, the arms back down
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = -60, .shoulder_roll = 2},
                                     {.hip_yaw_pitch = -5, .hip_pitch = 68, .knee = -129, .ankle_pitch = 75}),
                           0.50, 0.22, p));
  m.frames.push_back(Frame(StandPose(), 0.6, 0.3, p));
  return m;
}

KeyframeMotion GetUpBackMotion(const GetUpParams& p) {
  // found on rcssserver3d 0.7.2 by scripts/getup-search.py from data/getup/back_start.json, with
  // three and then five falls per evaluation (docs/motion.md), rounded to the degree and 0.01 s;
  // the squats, the rise's time and the sit-up catch's snap by scripts/getup-cma.py (a CMA-ES over
  // them and the balance's gains, 24 jittered falls a candidate; docs/motion.md), rounded the same way
  KeyframeMotion m{"getup_back", "ours, random searches on rcssserver3d 0.7.2 (scripts/getup-search.py, scripts/getup-cma.py)", {}};
  const LegDeg snap_legs{.hip_yaw_pitch = -87, .hip_pitch = 99, .knee = -122, .ankle_pitch = 57};
  // a squat: it may wait for rest (getup.squat_wait_max_s) and is balanced unless getup.balance_squat is off
  auto squat = [&](const PoseDeg& pose, double move_s) {
    KeyFrame f = Frame(pose, move_s, 0.02, p, p.squat_wait_max_s);
    f.tip_feedback = p.tip_squat;
    return p.balance_squat ? Balanced(f) : f;
  };
  KeyFrame stand = Balanced(Frame(StandPose(), 0.67, 0.3, p));
  stand.tip_feedback = true;
  // 0. on the back: the straight legs raised (a jackknife) with the thighs turned out, the arms
  // above the head: the torso sits up part way
  KeyFrame jackknife = Frame(Symmetric({.shoulder_pitch = 60, .shoulder_roll = 4}, {.hip_yaw_pitch = -39, .hip_pitch = 100, .ankle_pitch = 30}),
                             0.52, 0.28, p);
  if (p.situp_catch) {
    jackknife.branch_to = kSitUpCatchFrame;
    jackknife.branch_pitch_above_rad = p.situp_pitch_deg * kDegToRad;
  }
  m.frames.push_back(jackknife);
  // 1. the legs thrown down and the arms swung down along the body
  KeyFrame down = Frame(Symmetric({.shoulder_pitch = -82, .shoulder_roll = 1}, {.hip_yaw_pitch = -15, .ankle_pitch = 4}), 0.12, 0.16, p);
  // a torso that sat up too far in the jackknife falls back later: the snap may wait for it to lie back
  down.wait_pitch_max_s = p.snap_wait_max_s;
  down.wait_pitch_below_rad = p.snap_wait_pitch_deg * kDegToRad;
  m.frames.push_back(down);
  // 2. the legs snapped in, the thighs wide open: the feet land under the hips, the torso over them
  m.frames.push_back(Frame(Symmetric({.shoulder_pitch = -60, .shoulder_roll = 2}, snap_legs), 0.12, 0.24, p));
  // 3. a deep squat on flat feet; 4. the stand
  m.frames.push_back(squat(Symmetric({.shoulder_pitch = -79, .shoulder_roll = 7}, {.hip_pitch = 64, .knee = -130, .ankle_pitch = 72}), 0.42));
  m.frames.push_back(stand);
  if (p.situp_catch) {
    m.frames.back().ends = true;
    // 5-7. the sit-up catch: the torso came up too far in the jackknife (it would fall back flat
    // before the snap); the legs snap in at once under the sitting torso (the hips a little less
    // flexed, the knees less, the toes lower than the main snap's, held longer), the arms part way
    // forward keep it leaning over the feet, then a squat with the hips more open and the stand
    m.frames.push_back(Frame(Symmetric({.shoulder_pitch = p.situp_shoulder_pitch_deg, .shoulder_roll = 2},
                                       {.hip_yaw_pitch = -87, .hip_pitch = 97, .knee = -119, .ankle_pitch = 32}),
                             0.17, 0.40, p));
    m.frames.push_back(squat(Symmetric({.shoulder_pitch = -72, .shoulder_roll = 7}, {.hip_pitch = 60, .knee = -130, .ankle_pitch = 75}), 0.46));
    m.frames.push_back(stand);
  }
  m.balance = {.kp = p.balance_kp, .kd_s = p.balance_kd_s, .max_deg = p.balance_max_deg, .hip_kp = p.balance_hip_kp};
  m.tip = p.tip;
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

KeyframeMotion RollToFrontMotion(Lying side, const GetUpParams& p) {
  KeyframeMotion m{"roll_to_front", "ours, a (1+1) search on rcssserver3d 0.7.2 (scripts/getup-roll.py --search)", {}};
  // written for a roll over the left side (the left side goes down first); mirrored for the right
  struct Side {
    ArmDeg down_arm, up_arm;  // the arm on the side it rolls over, the other
    LegDeg down_leg, up_leg;
  };
  const auto frame = [&](const Side& s, double move_s, double hold_s) {
    PoseDeg pose;
    const bool left = side != Lying::kRightSide;
    pose.left_arm = left ? s.down_arm : s.up_arm;
    pose.right_arm = left ? s.up_arm : s.down_arm;
    pose.left_leg = left ? s.down_leg : s.up_leg;
    pose.right_leg = left ? s.up_leg : s.down_leg;
    const double k = p.roll_over_time_scale;
    m.frames.push_back(Frame(pose, move_s * k, hold_s * k, p));
  };
  // found on rcssserver3d 0.7.2 by a (1+1) evolution strategy over three asymmetric frames, one
  // back fall each (docs/motion.md), rounded to the degree and 0.01 s; by hand after it: the last
  // frame's hold shortened (the roll ends as soon as it lies face down)
  // 0. the upper leg's knee folded under it, the thigh out: the foot set against the ground; the
  // lower arm above the head, the upper one down along the body; the body tips onto its lower side
  frame({.down_arm = {.shoulder_pitch = 112, .shoulder_roll = 32, .elbow_yaw = -100, .elbow_roll = 46},
         .up_arm = {.shoulder_pitch = -59, .shoulder_roll = 8, .elbow_yaw = 44, .elbow_roll = 19},
         .down_leg = {.hip_roll = -25, .hip_pitch = -1, .knee = -3},
         .up_leg = {.hip_roll = 45, .hip_pitch = -20, .knee = -130}},
        0.22, 0.54);
  // 1. the upper leg kicked straight and across, both legs back: the foot pushes the body over
  frame({.down_arm = {.shoulder_pitch = -58, .shoulder_roll = 22, .elbow_yaw = -5, .elbow_roll = 23},
         .up_arm = {.shoulder_pitch = -65, .elbow_yaw = -68, .elbow_roll = 45},
         .down_leg = {.hip_yaw_pitch = -26, .hip_roll = -25, .hip_pitch = -25, .knee = -22},
         .up_leg = {.hip_yaw_pitch = -26, .hip_roll = -20, .hip_pitch = -25, .knee = -26}},
        0.21, 0.0);
  // 2. the lower arm forward, the upper one's elbow bent: it lies face down
  frame({.down_arm = {.shoulder_pitch = 64, .shoulder_roll = 25, .elbow_roll = 45},
         .up_arm = {.shoulder_pitch = -24, .elbow_yaw = -105, .elbow_roll = 90},
         .down_leg = {.hip_roll = -25, .hip_pitch = -15, .knee = -73},
         .up_leg = {.hip_roll = 10, .hip_pitch = -25}},
        0.1, 0.3);
  return m;
}

GetUp::GetUp(const NaoModel& model, const GetUpParams& p, double cycle_s) : model_(model), p_(p), cycle_s_(cycle_s) {}

KeyframeMotion GetUpFrontAfterRollMotion(const GetUpParams& p) {
  KeyframeMotion m = GetUpFrontMotion(p);
  KeyFrame& f = m.frames.front();
  f.move_s = std::max(0.04, f.move_s * p.roll_over_front_prep_scale);
  f.hold_s *= p.roll_over_front_prep_scale;
  // first the arms out to the sides (arms the roll left above the head or under the chest sweep
  // round to the body's sides, not under the chest), then the pose a forward fall leaves it in (the
  // probe's push: arms down, hips and ankles 40 deg), from which the front get-up was found; ours,
  // after traces on rcssserver3d 0.7.2 (docs/motion.md: from the roll's own end, or the arms out
  // alone, the snap never tipped the pelvis over the head)
  m.frames.insert(m.frames.begin(),
                  {Frame(Symmetric({.shoulder_pitch = -20, .shoulder_roll = 90}, {}), 0.2, 0, p),
                   Frame(Symmetric({.shoulder_pitch = -90, .shoulder_roll = 8}, {.hip_pitch = 40, .ankle_pitch = 40}), 0.25, 0.1, p,
                         p.roll_over_settle_max_s)});
  m.name = "getup_front_after_roll";
  return m;
}

void GetUp::ChooseMain(Lying l, bool after_roll_over) {
  chosen_ = ChooseGetUp(l);
  KeyframeMotion m = l == Lying::kUpright             ? KeyframeMotion{"stand", "ours", {KeyFrame{StandPose(), 0.5, 0, 0}}}
                     : chosen_ == GetUpFrom::kBack    ? GetUpBackMotion(p_)
                     : after_roll_over                ? GetUpFrontAfterRollMotion(p_)
                                                      : GetUpFrontMotion(p_);
  main_ = std::make_unique<KeyframePlayer>(model_, std::move(m), cycle_s_);
}

void GetUp::Start(const BodySensors& sensed, const BodyPose& last_targets) {
  lying_ = Classify(sensed.acc_mps2);
  ChooseMain(lying_);
  rolled_over_ = lying_ == Lying::kBack && p_.back_roll_over;
  rolling_ = rolled_over_ || lying_ == Lying::kLeftSide || lying_ == Lying::kRightSide;
  roll_.reset();
  if (rolled_over_) {
    // over the side that lies lower (ACC's y: < 0, the left side down)
    const Lying over = sensed.acc_mps2.y() <= 0 ? Lying::kLeftSide : Lying::kRightSide;
    roll_ = std::make_unique<KeyframePlayer>(model_, RollToFrontMotion(over, p_), cycle_s_);
    roll_acc_ = sensed.acc_mps2;
    roll_->Start(sensed, last_targets);
  } else if (rolling_) {
    roll_ = std::make_unique<KeyframePlayer>(model_, RollToBackMotion(lying_, p_), cycle_s_);
    roll_->Start(sensed, last_targets);
  } else {
    main_->Start(sensed, last_targets);
  }
}

bool GetUp::Step(const BodySensors& sensed, BodyPose* targets) {
  if (!main_) return false;
  if (rolling_) {
    bool face_down = false;
    if (rolled_over_) {
      LowPassAcc(sensed.acc_mps2, p_.roll_over_filter_tau_s, cycle_s_, &roll_acc_);
      // face down: the up direction near the torso's -x
      face_down = roll_acc_.norm() > 1e-9 && -roll_acc_.x() / roll_acc_.norm() >= std::cos(p_.roll_over_done_deg * kDegToRad);
    }
    if (!face_down && roll_->Step(sensed, targets)) return true;
    rolling_ = false;
    // after the roll-over: from the front if it lies face down now, else from the back
    if (rolled_over_) ChooseMain(face_down || Classify(roll_acc_) == Lying::kFront ? Lying::kFront : Lying::kBack, true);
    main_->Start(sensed, *targets);
  }
  return main_->Step(sensed, targets);
}

double GetUp::max_s() const {
  double t = main_ ? main_->motion().max_s() : 0;
  // a roll-over goes on with either get-up: the longer
  if (rolled_over_) t = std::max(GetUpFrontAfterRollMotion(p_).max_s(), GetUpBackMotion(p_).max_s());
  if (roll_) t += roll_->motion().max_s();
  return t;
}

}  // namespace ka::motion
