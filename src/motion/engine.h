// The body's motions in turn: the walk, a kick, lying after a fall and
// getting up. Each cycle the engine takes what the body senses and what the
// agent asks for (a walk velocity, or a kick) and gives every hinge's target,
// the odometry of the cycle (what it believes the body moved), the torso's
// orientation estimate, and whether a motion the agent cannot interrupt runs.
//
// States: walking (also standing, with a zero command); a skill (a kick or a
// get-up) running to its end; lying (fallen by the FallDetector, waiting to be
// at rest before the get-up). A fall ends whatever runs but a get-up. After a
// skill the legs blend back into the walk's stance over `blend_s`. For the
// first `settle_s` the body only eases from where it is into the stance, and
// falls are not acted on (the robot is being made and beamed).
//
// The kick and the get-ups are Skills made by factories the owner sets, so
// the engine knows only the Skill interface (body.h).
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include "core/params.h"
#include "core/status.h"
#include "motion/body.h"
#include "motion/fall.h"
#include "motion/imu.h"
#include "motion/kick.h"
#include "motion/walk.h"

namespace ka::motion {

struct MotionRequest {
  WalkRequest walk;
  std::optional<KickRequest> kick;  // starts a kick when the engine walks or stands
};

struct EngineParams {
  double blend_s = 0.2;          // s, from a skill's last pose back into the walk's stance; ours
  double max_lying_wait_s = 2.0; // s, the get-up starts after this even if never at rest (fall.rest_*); ours
  double settle_s = 0.6;         // s, after the start the body only eases into the stance, falls not acted on; ours
                                 // (a new robot drops onto its feet and is beamed: ACC jumps 0-30 m/s^2 meanwhile, measured)
  // true: back in the walk after a fall or a skill, the odometry reports the turn the gyro saw
  // since the walk stopped (a get-up can leave the body facing anywhere, measured; ours)
  bool skill_turn_odometry = true;
  double upright_tilt_rad = 0.5236;  // rad, the torso's heading is read only this close to upright (30 deg); ours
  // true: when a get-up ends, the torso estimate's roll and pitch are taken from the filtered ACC
  // (the get-up's swings leave the gyro's integral tilted); ours
  bool level_after_get_up = true;
  Status Validate() const;
};
void Describe(EngineParams& p, ParamRegistry& r);  // keys "motion.<field>"

class MotionEngine {
 public:
  enum class State { kWalk, kSkill, kLying };
  using SkillFactory = std::function<std::unique_ptr<Skill>()>;
  using KickFactory = std::function<std::unique_ptr<Skill>(const KickRequest&)>;

  MotionEngine(const NaoModel& model, const WalkParams& walk, const ImuParams& imu, const FallParams& fall,
               const EngineParams& p = {});

  // The skills; without them a kick request is ignored and a fallen robot lies.
  void set_kick(KickFactory f) { make_kick_ = std::move(f); }
  // The get-up, made when the robot lies at rest; it chooses how to rise from how it lies.
  void set_get_up(SkillFactory f) { make_get_up_ = std::move(f); }

  // One cycle, dt after the last.
  void Step(const BodySensors& sensed, const MotionRequest& request, double dt);
  // The robot was put somewhere else, upright (a trainer's move, a beam):
  // whatever ran is dropped, the walk starts again from standing, and for
  // `settle_s` the body only eases into the stance, as at the start. The
  // counts are kept.
  void Restart();
  // after Restart, this many cycles in a row of a still body set the torso estimate from ACC
  static constexpr int kRelevelCycles = 3;

  const BodyPose& targets() const { return targets_; }
  // this cycle's: the walk's while walking, zero during a fall or a skill, and on the first
  // upright walking cycle after them the turn the gyro saw meanwhile (skill_turn_odometry)
  const WalkOdometry& odometry() const { return odo_; }
  // rad, the torso estimate's turn that odometry has not reported yet: its heading now against
  // the one the walk left at for a kick, a fall or a get-up (0 while walking); with the
  // estimate's roll and pitch it is the torso's whole orientation in the odometry's frame
  double unreported_turn_rad() const;
  const TorsoEstimator& torso() const { return torso_; }
  const FallDetector& fall() const { return fall_; }
  State state() const { return state_; }
  bool busy() const { return state_ != State::kWalk; }  // the agent's walk commands are not followed
  bool fallen() const { return fallen_; }
  long long falls() const { return falls_; }
  long long kicks() const { return kicks_; }
  long long get_ups() const { return get_ups_; }
  long long get_ups_back() const { return get_ups_back_; }  // of them, from lying on the back
  // falls whose first get-up began on the back (a fall's retries not counted again)
  long long falls_back() const { return falls_back_; }

 private:
  void StartSkill(std::unique_ptr<Skill> s, const BodySensors& sensed);
  void WalkPose();

  NaoModel model_;
  WalkParams walk_params_;
  EngineParams p_;
  Walk walk_;
  TorsoEstimator torso_;
  FallDetector fall_;
  std::unique_ptr<Skill> skill_;
  KickFactory make_kick_;
  SkillFactory make_get_up_;
  State state_ = State::kWalk;
  BodyPose targets_, blend_from_;
  WalkOdometry odo_;
  double blend_left_s_ = 0, blend_total_s_ = 0, lying_s_ = 0, settle_left_s_ = 0;
  bool started_ = false;
  // after Restart: the torso estimate is set again from ACC once the body is still (a body placed
  // anew, by the trainer between runs, was turned without the gyro seeing it): kRelevelCycles
  // cycles in a row of ACC within 10 % of 1 g, turned less than 5 deg from the cycle before, and
  // every gyro axis under 20 deg/s (ours)
  bool relevel_ = false;
  int calm_cycles_ = 0;
  Eigen::Vector3d last_acc_ = Eigen::Vector3d::Zero();
  bool fallen_ = false, skill_is_get_up_ = false;
  bool first_get_up_ = false;  // the fall being lain has not had its get-up yet
  // rad, the gyro's heading at the last upright walking cycle, and (while a fall or a skill
  // keeps the body from walking) the one it had when the walk stopped
  std::optional<double> walk_heading_, away_heading_;
  long long falls_ = 0, kicks_ = 0, get_ups_ = 0, get_ups_back_ = 0, falls_back_ = 0;
};

// The arms and head of the walking stance: arms down beside the body, the head level.
BodyPose StanceUpperBody();

}  // namespace ka::motion
