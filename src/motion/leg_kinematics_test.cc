#include "motion/leg_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"

namespace ka::motion {
namespace {

LegAngles RandomWithin(const LegGeometry& g, Rng& rng, double margin) {
  LegAngles q;
  for (int j = 0; j < kNumLegJoints; ++j)
    q[j] = rng.Uniform(g.joints[j].min_rad + margin, g.joints[j].max_rad - margin);
  return q;
}

TEST(LegKinematics, ZeroJointsStandStraightBelowTheHip) {
  const NaoModel m = *NaoModel::ForType(0);
  for (Side s : {Side::kLeft, Side::kRight}) {
    const LegGeometry& g = m.leg(s);
    const FootPose f = NeutralFoot(g);
    EXPECT_NEAR(f.ankle.y(), g.hip.y(), 1e-12);
    EXPECT_NEAR(f.ankle.x(), g.hip.x() + 0.005, 1e-12);
    EXPECT_TRUE(f.rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    // the sole 0.385 m below the torso centre (nao-motion-facts.md 1.3)
    EXPECT_NEAR(SoleCentre(g, f).z(), -0.385, 1e-12);
  }
}

// The signs of nao-motion-facts.md 1.5: hip pitch + swings the thigh
// forward, knee - flexes, ankle pitch + lifts the toes; a crouch of
// (a, -2a, a) keeps the foot level.
TEST(LegKinematics, JointSignsAsOnTheServer) {
  const NaoModel model = *NaoModel::ForType(0);
  const LegGeometry& g = model.leg(Side::kLeft);
  LegAngles q{};
  q[kHipPitch] = 0.4;
  EXPECT_GT(LegForward(g, q).ankle.x(), NeutralFoot(g).ankle.x() + 0.05);
  q = {};
  q[kKnee] = -0.6;
  EXPECT_LT(LegForward(g, q).ankle.x(), NeutralFoot(g).ankle.x() - 0.03);
  q = {};
  q[kAnklePitch] = 0.3;
  EXPECT_GT((LegForward(g, q).rotation * Eigen::Vector3d::UnitX()).z(), 0.2);
  q = {};
  q[kHipPitch] = 0.5;
  q[kKnee] = -1.0;
  q[kAnklePitch] = 0.5;
  const FootPose crouch = LegForward(g, q);
  EXPECT_TRUE(crouch.rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_GT(crouch.ankle.z(), NeutralFoot(g).ankle.z() + 0.02);  // the torso comes down
  // hip roll + takes the left leg out to the left
  q = {};
  q[kHipRoll] = 0.3;
  EXPECT_GT(LegForward(g, q).ankle.y(), g.hip.y() + 0.05);
}

// IK then FK returns the target, over the reachable workspace of every type
// and both legs: targets made by FK from random joints within the ranges.
TEST(LegKinematics, InverseThenForwardRoundTripsEveryType) {
  Rng rng(11);
  for (int type = 0; type <= 4; ++type) {
    const NaoModel m = *NaoModel::ForType(type);
    for (Side s : {Side::kLeft, Side::kRight}) {
      const LegGeometry& g = m.leg(s);
      int converged = 0;
      const int n = 300;
      for (int i = 0; i < n; ++i) {
        const LegAngles truth = RandomWithin(g, rng, 0.05);
        const FootPose target = LegForward(g, truth);
        // seeded near the truth, as a walk seeds with the last cycle's solution
        LegAngles seed = truth;
        for (double& a : seed) a += rng.Uniform(-0.15, 0.15);
        const IkResult r = LegInverse(g, target, seed);
        const FootPose got = LegForward(g, r.q);
        if (r.converged) {
          ++converged;
          EXPECT_LT((got.ankle - target.ankle).norm(), 1e-8) << "type " << type << " #" << i;
          EXPECT_TRUE(got.rotation.isApprox(target.rotation, 1e-8)) << "type " << type << " #" << i;
        }
        for (int j = 0; j < kNumLegJoints; ++j) {
          EXPECT_GE(r.q[j], g.joints[j].min_rad);
          EXPECT_LE(r.q[j], g.joints[j].max_rad);
        }
      }
      EXPECT_GE(converged, n * 98 / 100) << "type " << type;
    }
  }
}

// From the neutral seed: the poses a walk asks for (a crouch, the foot
// lifted, stepped forward, sideways and turned outwards). SimSpark's hip
// yaw-pitch turns only one way (-90..1 degrees), which for either leg is the
// toe turned out; a turning walk turns the leading foot out.
TEST(LegKinematics, WalkingPosesFromTheNeutralSeed) {
  for (int type = 0; type <= 4; ++type) {
    const NaoModel m = *NaoModel::ForType(type);
    for (Side s : {Side::kLeft, Side::kRight}) {
      const LegGeometry& g = m.leg(s);
      const FootPose n = NeutralFoot(g);
      for (double dx : {-0.06, 0.0, 0.08})
        for (double dy : {-0.03, 0.0, 0.04})
          for (double yaw : {0.0, 0.15, 0.3}) {
            FootPose t = n;
            t.ankle += Eigen::Vector3d(dx, s == Side::kLeft ? dy : -dy, 0.03 + 0.02);  // crouched 3 cm, lifted 2 cm
            t.rotation = Eigen::AngleAxisd(s == Side::kLeft ? yaw : -yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            const IkResult r = LegInverse(g, t, LegAngles{});
            EXPECT_TRUE(r.converged) << "type " << type << " dx " << dx << " dy " << dy << " yaw " << yaw
                                     << " error " << r.position_error_m << " m";
          }
    }
  }
}

TEST(LegKinematics, AnUnreachableTargetIsSaidSo) {
  const NaoModel model = *NaoModel::ForType(0);
  const LegGeometry& g = model.leg(Side::kLeft);
  {
    // the toe turned in: past the hip yaw-pitch joint's range
    FootPose t = NeutralFoot(g);
    t.ankle.z() += 0.03;
    t.rotation = Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const IkResult r = LegInverse(g, t, LegAngles{});
    EXPECT_FALSE(r.converged);
    EXPECT_FALSE(r.within_limits);
  }
  FootPose t = NeutralFoot(g);
  t.ankle.z() -= 0.05;  // below the straight leg's reach
  const IkResult r = LegInverse(g, t, LegAngles{});
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.position_error_m, 0.01);
  for (int j = 0; j < kNumLegJoints; ++j) {
    EXPECT_GE(r.q[j], g.joints[j].min_rad);
    EXPECT_LE(r.q[j], g.joints[j].max_rad);
  }
}

}  // namespace
}  // namespace ka::motion
