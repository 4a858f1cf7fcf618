#include "live/body_link.h"

#include <numbers>

#include "motion/imu.h"
#include "simspark/effectors.h"

namespace ka::live {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

void ReadBody(const simspark::AgentMessage& m, motion::BodySensors* body) {
  if (m.now_s) body->time_s = *m.now_s;
  for (int j = 0; j < simspark::kNumJoints; ++j) {
    if (!m.has_joint(j)) continue;
    const std::string_view name = simspark::JointName(j);
    const double rad = m.joint_deg[static_cast<std::size_t>(j)] * kDegToRad;
    // perceptor names: hj1 hj2, laj1..4 raj1..4, llj1..7 rlj1..7
    if (name == "hj1") body->joints.up(motion::kNeckYaw) = rad;
    else if (name == "hj2") body->joints.up(motion::kNeckPitch) = rad;
    else if (name.size() == 4 && name[1] == 'a') {
      const int k = name[3] - '1';  // 0..3
      const int base = name[0] == 'l' ? motion::kLeftShoulderPitch : motion::kRightShoulderPitch;
      if (k >= 0 && k < 4) body->joints.upper[static_cast<std::size_t>(base + k)] = rad;
    } else if (name.size() == 4 && name[1] == 'l') {
      const int k = name[3] - '1';  // 0..6
      const std::size_t side = name[0] == 'l' ? 0 : 1;
      if (k >= 0 && k < motion::kNumLegJoints) body->joints.legs[side][static_cast<std::size_t>(k)] = rad;
      else if (k == motion::kNumLegJoints) body->joints.toes[side] = rad;
    }
  }
  if (m.gyro_dps) body->gyro_rps = motion::FromServerTorso({m.gyro_dps->x, m.gyro_dps->y, m.gyro_dps->z}) * kDegToRad;
  if (m.acc_mps2) body->acc_mps2 = motion::FromServerTorso({m.acc_mps2->x, m.acc_mps2->y, m.acc_mps2->z});
  for (std::size_t f = 0; f < 2; ++f) body->foot_contact[f] = m.feet[f].present;
}

std::string HingeSpeedsMessage(const std::vector<motion::HingeRef>& hinges, const std::vector<double>& speeds) {
  std::string out;
  for (std::size_t i = 0; i < hinges.size() && i < speeds.size(); ++i) {
    const auto msg = simspark::JointVelocityMessage(hinges[i].spec->effector, speeds[i]);
    if (msg.ok()) out += *msg;
  }
  return out;
}

}  // namespace ka::live
