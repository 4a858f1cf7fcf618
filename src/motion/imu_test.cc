#include "motion/imu.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/geometry.h"

namespace ka::motion {
namespace {


// ACC at rest for a torso turned by q (torso to world): gravity's up in the
// torso frame, in the server's axes.
Eigen::Vector3d RestingAcc(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d up = q.conjugate() * Eigen::Vector3d(0, 0, 9.81);  // ours
  return {-up.y(), up.x(), up.z()};  // ours (x fwd, y left) -> server (x right, y fwd)
}

TEST(Imu, TheServersFrameTurnsIntoOurs) {
  // SimSpark's y is our forward, its x our right
  const Eigen::Vector3d v = FromServerTorso({1, 2, 3});
  EXPECT_EQ(v, Eigen::Vector3d(2, -1, 3));
}

// Tipping forward at 30 deg/s for 1 s: the gyro alone gives the pitch, and
// ACC (consistent with it) keeps it.
TEST(Imu, TheGyroGivesTheTiltAndGravityAgrees) {
  TorsoEstimator e;
  Eigen::Quaterniond truth = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d rate_ours(0, 30 / kRadToDeg, 0);  // about our y: nose down
  const Eigen::Vector3d gyr_server(-rate_ours.y() * kRadToDeg, rate_ours.x() * kRadToDeg, rate_ours.z() * kRadToDeg);
  for (int k = 0; k < 50; ++k) {
    truth = truth * Eigen::Quaterniond(Eigen::AngleAxisd(rate_ours.norm() * 0.02, rate_ours.normalized()));
    e.Update(gyr_server, RestingAcc(truth), 0.02);
  }
  EXPECT_NEAR(e.attitude().pitch_rad, 30 / kRadToDeg, 1e-6);
  EXPECT_NEAR(e.attitude().roll_rad, 0, 1e-9);
  EXPECT_FALSE(e.fallen());
}

// A wrong start (or a gyro bias) is pulled back to gravity's direction.
TEST(Imu, GravityCorrectsATiltTheGyroMissed) {
  TorsoEstimator e;
  const Eigen::Quaterniond truth(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));  // rolled 0.2 rad, still
  for (int k = 0; k < 250; ++k) e.Update(Eigen::Vector3d::Zero(), RestingAcc(truth), 0.02);  // 5 s
  EXPECT_NEAR(e.attitude().roll_rad, 0.2, 1e-3);
  // an acceleration far from g is not taken for gravity
  TorsoEstimator f;
  for (int k = 0; k < 250; ++k) f.Update(Eigen::Vector3d::Zero(), {0, 15, 0}, 0.02);
  EXPECT_NEAR(f.attitude().pitch_rad, 0, 1e-12);
}

// At rest, ACC alone gives roll and pitch at once, lying on the back as well as upright.
TEST(Imu, AResetFromAccTakesGravitysTilt) {
  for (double pitch : {0.0, 0.3, -0.5, 1.2}) {
    TorsoEstimator e;
    const Eigen::Quaterniond truth(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
    e.ResetFromAcc(FromServerTorso(RestingAcc(truth)));
    EXPECT_NEAR(e.attitude().pitch_rad, pitch, 1e-9) << pitch;
    EXPECT_NEAR(e.attitude().roll_rad, 0.1, 1e-9) << pitch;
  }
  TorsoEstimator e;
  e.ResetFromAcc(Eigen::Vector3d::Zero());  // no reading: upright
  EXPECT_NEAR(e.attitude().pitch_rad, 0, 1e-12);
}

// Levelled from ACC, a tilt the gyro left in the estimate goes and the heading stays.
TEST(Imu, LevellingFromAccKeepsTheHeading) {
  for (const Eigen::Vector3d axis : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}) {
    TorsoEstimator e;
    e.Reset(0.7);
    // a wrong 0.4 rad tilt from the gyro alone (ACC far from g is not taken for gravity)
    for (int k = 0; k < 20; ++k) e.UpdateOurFrame(axis, {0, 0, 30}, 0.02);
    ASSERT_GT(std::abs(e.attitude().roll_rad) + std::abs(e.attitude().pitch_rad), 0.3);
    e.LevelFromAcc({0, 0, 9.81});
    EXPECT_NEAR(e.attitude().roll_rad, 0, 1e-9);
    EXPECT_NEAR(e.attitude().pitch_rad, 0, 1e-9);
    EXPECT_NEAR(e.attitude().yaw_rad, 0.7, 1e-9);
  }
}

TEST(Imu, FallsForwardAndBackward) {
  for (double pitch : {1.4, -1.4}) {
    TorsoEstimator e;
    const Eigen::Quaterniond truth(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
    for (int k = 0; k < 400; ++k) e.Update(Eigen::Vector3d::Zero(), RestingAcc(truth), 0.02);
    EXPECT_TRUE(e.fallen()) << pitch;
    EXPECT_EQ(e.face_down(), pitch > 0) << pitch;  // nose down: on the front
  }
  TorsoEstimator upright;
  upright.Update(Eigen::Vector3d::Zero(), {0, 0, 9.81}, 0.02);
  EXPECT_FALSE(upright.fallen());
}

}  // namespace
}  // namespace ka::motion
