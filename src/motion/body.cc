#include "motion/body.h"

#include <algorithm>
#include <cmath>

namespace ka::motion {

double TorsoHeightOnFeet(const NaoModel& model, const BodySensors& sensed, double roll_rad, double pitch_rad) {
  // the world's up axis in the torso frame, for a torso turned Ry(pitch) Rx(roll) from level (as
  // sim::ComputeCameraPose turns it): the third row of that rotation
  const Eigen::Vector3d up{-std::sin(pitch_rad), std::cos(pitch_rad) * std::sin(roll_rad), std::cos(pitch_rad) * std::cos(roll_rad)};
  double height = -1;
  for (Side s : {Side::kLeft, Side::kRight}) {
    if (!sensed.foot_contact[static_cast<std::size_t>(s)]) continue;
    const LegGeometry& g = model.leg(s);
    const Eigen::Vector3d sole = SoleCentre(g, LegForward(g, sensed.joints.legs[static_cast<std::size_t>(s)]));
    height = std::max(height, -up.dot(sole));
  }
  return height;
}

BodyPose Blend(const BodyPose& a, const BodyPose& b, double w) {
  BodyPose out;
  for (std::size_t s = 0; s < 2; ++s) {
    for (std::size_t j = 0; j < static_cast<std::size_t>(kNumLegJoints); ++j)
      out.legs[s][j] = a.legs[s][j] + (b.legs[s][j] - a.legs[s][j]) * w;
    out.toes[s] = a.toes[s] + (b.toes[s] - a.toes[s]) * w;
  }
  for (std::size_t j = 0; j < out.upper.size(); ++j) out.upper[j] = a.upper[j] + (b.upper[j] - a.upper[j]) * w;
  return out;
}

double& HingeRef::in(BodyPose& p) const {
  switch (part) {
    case Part::kLeg: return p.legs[static_cast<std::size_t>(side)][static_cast<std::size_t>(index)];
    case Part::kUpper: return p.upper[static_cast<std::size_t>(index)];
    case Part::kToe: break;
  }
  return p.toes[static_cast<std::size_t>(side)];
}

double HingeRef::in(const BodyPose& p) const { return in(const_cast<BodyPose&>(p)); }

const JointSpec& ToeJoint(Side s) {
  // naolegtoe.rsg: axis (1,0,0), range -1..70 degrees, the common speed limit (nao-motion-facts.md 1.4)
  static const JointSpec left{"llj7", "lle7", -0.017453, 1.22173, 6.1395};
  static const JointSpec right{"rlj7", "rle7", -0.017453, 1.22173, 6.1395};
  return s == Side::kLeft ? left : right;
}

std::vector<HingeRef> Hinges(const NaoModel& model) {
  std::vector<HingeRef> h;
  for (int s = 0; s < 2; ++s)
    for (int j = 0; j < kNumLegJoints; ++j)
      h.push_back({&model.legs[static_cast<std::size_t>(s)].joints[static_cast<std::size_t>(j)], HingeRef::Part::kLeg, s, j});
  for (int j = 0; j < kNumUpperJoints; ++j) h.push_back({&model.upper[static_cast<std::size_t>(j)], HingeRef::Part::kUpper, 0, j});
  if (model.toes)
    for (int s = 0; s < 2; ++s) h.push_back({&ToeJoint(static_cast<Side>(s)), HingeRef::Part::kToe, s, 0});
  return h;
}

BodyController::BodyController(const NaoModel& model, double cycle_s) : model_(model), hinges_(Hinges(model_)) {
  ctl_.assign(hinges_.size(), JointController(cycle_s));
  speeds_.assign(hinges_.size(), 0.0);
}

const std::vector<double>& BodyController::Command(const BodyPose& target, const BodyPose& sensed) {
  for (std::size_t i = 0; i < hinges_.size(); ++i)
    speeds_[i] = ctl_[i].Command(hinges_[i].in(target), hinges_[i].in(sensed), *hinges_[i].spec);
  return speeds_;
}

void BodyController::Reset() {
  for (JointController& c : ctl_) c.Reset();
}

}  // namespace ka::motion
