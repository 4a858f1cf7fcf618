#include "motion/nao_model.h"

#include <cmath>

#include "geometry/geometry.h"

namespace ka::motion {

namespace {

constexpr double kMaxSpeed = 6.1395;  // rad/s, every hinge (hingejoint.rsg: 351.77 deg/s)

// Per type (naorobottypes.rb, nao-motion-facts.md 1.4).
struct TypeValues {
  double hip1_rel_torso_x, thigh_rel_hip2_z, ankle_rel_shank_z, lj5_speed, lj6_speed;
  bool toes;
};
constexpr TypeValues kTypes[5] = {
    {0.055, -0.04, -0.055, kMaxSpeed, kMaxSpeed, false},
    {0.055, -0.05832, -0.07332, kMaxSpeed, kMaxSpeed, false},
    {0.055, -0.04, -0.055, 8.80667, 3.47234, false},
    {0.072954143, -0.067868424, -0.082868424, kMaxSpeed, kMaxSpeed, false},
    {0.055, -0.04, -0.055, kMaxSpeed, kMaxSpeed, true},
};
constexpr double kToeLengthM = 0.035517656;  // m, type 4 (naorobottypes.rb)

// SimSpark's body frame (x right, y forward, z up) into ours (x forward, y left, z up).
Eigen::Vector3d FromServer(double x, double y, double z) { return {y, -x, z}; }

LegGeometry MakeLeg(const TypeValues& t, Side side) {
  const bool left = side == Side::kLeft;
  LegGeometry g;
  // the hip point: torso + (+-Hip1RelTorso_X, -0.01, -0.115) in SimSpark's frame, + to the right
  g.hip = FromServer(left ? -t.hip1_rel_torso_x : t.hip1_rel_torso_x, -0.01, -0.115);
  // thigh: 0.12 m for type 0, longer by the type's extra ThighRelHip2_Z; the shank likewise
  g.thigh_m = 0.12 + (-t.thigh_rel_hip2_z - 0.04);
  g.shank_m = 0.10 + (-t.ankle_rel_shank_z - 0.055);
  // axes (naoleg.rsg): lj1 L (-0.7071, 0, -0.7071), R (-0.7071, 0, 0.7071); roll (0, 1, 0); pitch (1, 0, 0)
  const double h = std::sqrt(0.5);
  g.axes[kHipYawPitch] = FromServer(-h, 0, left ? -h : h);
  g.axes[kHipRoll] = FromServer(0, 1, 0);
  g.axes[kHipPitch] = FromServer(1, 0, 0);
  g.axes[kKnee] = FromServer(1, 0, 0);
  g.axes[kAnklePitch] = FromServer(1, 0, 0);
  g.axes[kAnkleRoll] = FromServer(0, 1, 0);
  // ranges (deg, nao-motion-facts.md 1.5); the rolls are mirrored
  static constexpr std::string_view kPer[2][6] = {{"llj1", "llj2", "llj3", "llj4", "llj5", "llj6"},
                                                  {"rlj1", "rlj2", "rlj3", "rlj4", "rlj5", "rlj6"}};
  static constexpr std::string_view kEff[2][6] = {{"lle1", "lle2", "lle3", "lle4", "lle5", "lle6"},
                                                  {"rle1", "rle2", "rle3", "rle4", "rle5", "rle6"}};
  const int k = left ? 0 : 1;
  const double lims[6][2] = {{-90, 1},
                             {left ? -25.0 : -45.0, left ? 45.0 : 25.0},
                             {-25, 100},
                             {-130, 1},
                             {-45, 75},
                             {left ? -45.0 : -25.0, left ? 25.0 : 45.0}};
  for (int j = 0; j < kNumLegJoints; ++j) {
    g.joints[j].perceptor = kPer[k][j];
    g.joints[j].effector = kEff[k][j];
    g.joints[j].min_rad = lims[j][0] * kDegToRad;
    g.joints[j].max_rad = lims[j][1] * kDegToRad;
    g.joints[j].max_speed_rps = j == kAnklePitch ? t.lj5_speed : j == kAnkleRoll ? t.lj6_speed : kMaxSpeed;
  }
  return g;
}

// Neck and arms, the same for every type (naoneckhead.rsg, naoarm.rsg;
// nao-motion-facts.md 1.5, degrees).
std::array<JointSpec, kNumUpperJoints> UpperJoints() {
  struct Row {
    std::string_view per, eff;
    double lo, hi;
  };
  static constexpr Row kRows[kNumUpperJoints] = {
      {"hj1", "he1", -120, 120},  {"hj2", "he2", -45, 45},    {"laj1", "lae1", -120, 120}, {"laj2", "lae2", -1, 95},
      {"laj3", "lae3", -120, 120}, {"laj4", "lae4", -90, 1},   {"raj1", "rae1", -120, 120}, {"raj2", "rae2", -95, 1},
      {"raj3", "rae3", -120, 120}, {"raj4", "rae4", -1, 90}};
  std::array<JointSpec, kNumUpperJoints> out;
  for (int j = 0; j < kNumUpperJoints; ++j) out[j] = {kRows[j].per, kRows[j].eff, kRows[j].lo * kDegToRad, kRows[j].hi * kDegToRad, kMaxSpeed};
  return out;
}

}  // namespace

Result<NaoModel> NaoModel::ForType(int type) {
  if (type < 0 || type > 4) return Status::Error("unknown robot type " + std::to_string(type) + " (SimSpark has types 0-4)");
  const TypeValues& t = kTypes[type];
  NaoModel m;
  m.type = type;
  m.legs[0] = MakeLeg(t, Side::kLeft);
  m.legs[1] = MakeLeg(t, Side::kRight);
  m.upper = UpperJoints();
  const LegGeometry& l = m.legs[0];
  m.torso_height_m = -l.hip.z() + l.thigh_m + l.shank_m - l.ankle_to_sole.z();
  m.toes = t.toes;
  m.toe_length_m = t.toes ? kToeLengthM : 0.0;
  return m;
}

}  // namespace ka::motion
