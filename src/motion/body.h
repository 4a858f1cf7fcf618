// The whole body at once: a pose for every hinge, what the body senses each
// cycle, and the interface every motion (walk, kick, get-up) implements, so
// one engine can run them in turn and one driver can send them to a server.
//
// Units and frames are ours: radians, seconds, the torso frame x forward, y
// left, z up (nao_model.h). The server's own frame and degrees are turned
// into these where its messages are read (live/).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "motion/joint_controller.h"
#include "motion/leg_kinematics.h"
#include "motion/nao_model.h"

namespace ka::motion {

// An angle for every hinge (rad).
struct BodyPose {
  std::array<LegAngles, 2> legs{};                // Side order, LegJoint order
  std::array<double, kNumUpperJoints> upper{};    // UpperJoint order
  std::array<double, 2> toes{};                   // Side order; type 4's toe hinge (llj7, rlj7)

  double& leg(Side s, LegJoint j) { return legs[static_cast<std::size_t>(s)][static_cast<std::size_t>(j)]; }
  double leg(Side s, LegJoint j) const { return legs[static_cast<std::size_t>(s)][static_cast<std::size_t>(j)]; }
  double& up(UpperJoint j) { return upper[static_cast<std::size_t>(j)]; }
  double up(UpperJoint j) const { return upper[static_cast<std::size_t>(j)]; }
};

// The pose between a and b, w in [0, 1] (every hinge linearly).
BodyPose Blend(const BodyPose& a, const BodyPose& b, double w);

// What the body senses in one cycle.
struct BodySensors {
  double time_s = 0;                          // the server's simulation time
  BodyPose joints;                            // reported angles, one cycle behind the last command
  Eigen::Vector3d gyro_rps = Eigen::Vector3d::Zero();  // torso angular velocity, our frame
  Eigen::Vector3d acc_mps2 = Eigen::Vector3d::Zero();  // torso acceleration minus gravity (+g up at rest), our frame
  std::array<bool, 2> foot_contact{};         // a force on the sole (FRP), Side order
};

// m, the torso centre's height above the ground by the legs' kinematics: of the soles with a
// force on them (`sensed.foot_contact`), the lowest under a torso rolled and pitched as
// `roll_rad`, `pitch_rad` say (the IMU's estimate; ours: pitch + tips forward), from the sensed
// joint angles. Negative when no sole touches. The torso of zero joints standing upright: 0.385.
double TorsoHeightOnFeet(const NaoModel& model, const BodySensors& sensed, double roll_rad, double pitch_rad);

// One hinge of the body: its spec and where its angle sits in a BodyPose.
struct HingeRef {
  const JointSpec* spec = nullptr;
  enum class Part { kLeg, kUpper, kToe } part = Part::kLeg;
  int side = 0;   // kLeg, kToe: Side
  int index = 0;  // kLeg: LegJoint; kUpper: UpperJoint
  double& in(BodyPose& p) const;
  double in(const BodyPose& p) const;
};
// Every hinge the model has (22, or 24 with toes), legs first; the specs point into `model`.
std::vector<HingeRef> Hinges(const NaoModel& model);

// The toe hinge of type 4 (llj7 / rlj7): not in LegGeometry's chain.
const JointSpec& ToeJoint(Side s);

// Target poses to hinge speeds: one JointController per hinge.
class BodyController {
 public:
  explicit BodyController(const NaoModel& model, double cycle_s = 0.02);
  // The speed of every hinge (rad/s, Hinges() order) that moves the body
  // towards `target` in one cycle, from the reported angles in `sensed`.
  const std::vector<double>& Command(const BodyPose& target, const BodyPose& sensed);
  const std::vector<HingeRef>& hinges() const { return hinges_; }
  void Reset();

 private:
  NaoModel model_;  // owns the specs hinges_ points to
  std::vector<HingeRef> hinges_;
  std::vector<JointController> ctl_;
  std::vector<double> speeds_;
};

// A motion that runs for a while and ends: a kick, a get-up. It starts from
// the pose the body has and says when it is done.
class Skill {
 public:
  virtual ~Skill() = default;
  // Begins from the sensed body and the targets of the cycle before.
  virtual void Start(const BodySensors& sensed, const BodyPose& last_targets) = 0;
  // One cycle: writes this cycle's targets; false once the motion has ended
  // (the targets written are then its final pose).
  virtual bool Step(const BodySensors& sensed, BodyPose* targets) = 0;
};

}  // namespace ka::motion
