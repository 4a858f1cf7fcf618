#include "motion/getup.h"

#include <gtest/gtest.h>

namespace ka::motion {
namespace {

// Runs a skill from lying with `up` until it ends; the cycles it took.
int RunToEnd(Skill& s, const Eigen::Vector3d& up, bool still) {
  BodySensors b;
  b.acc_mps2 = up.normalized() * 9.81;
  b.gyro_rps = still ? Eigen::Vector3d::Zero() : Eigen::Vector3d(1, 1, 1);
  s.Start(b, {});
  BodyPose t;
  int n = 1;
  while (s.Step(b, &t) && n < 100000) ++n;
  return n;
}

TEST(GetUp, ChoosesByHowItLies) {
  const NaoModel model = *NaoModel::ForType(0);
  GetUp g(model);
  RunToEnd(g, {-1, 0, 0}, true);
  EXPECT_EQ(g.lying_at_start(), Lying::kFront);
  EXPECT_EQ(g.chosen(), GetUpFrom::kFront);
  RunToEnd(g, {1, 0, 0}, true);
  EXPECT_EQ(g.chosen(), GetUpFrom::kBack);
  RunToEnd(g, {0, -1, 0}, true);
  EXPECT_EQ(g.lying_at_start(), Lying::kLeftSide);
  EXPECT_EQ(g.chosen(), GetUpFrom::kBack);
  EXPECT_EQ(ChooseGetUp(Lying::kRightSide), GetUpFrom::kBack);
}

// Each get-up ends (Step false) within its nominal length when the body is
// still, and within its longest when it never comes to rest.
TEST(GetUp, EndsWithinItsDuration) {
  for (int type = 0; type <= 4; ++type) {
    const NaoModel model = *NaoModel::ForType(type);
    for (const Eigen::Vector3d& up : {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}) {
      GetUp g(model);
      const int quiet = RunToEnd(g, up, true);
      const double nominal = (g.chosen() == GetUpFrom::kFront ? GetUpFrontMotion() : GetUpBackMotion()).nominal_s() +
                             (g.lying_at_start() == Lying::kRightSide ? RollToBackMotion(Lying::kRightSide).nominal_s() : 0);
      EXPECT_LE(quiet * 0.02, nominal + 0.02 * 10) << "type " << type;
      GetUp h(model);
      const int shaking = RunToEnd(h, up, false);
      EXPECT_LE(shaking * 0.02, h.max_s() + 0.05) << "type " << type;
      // never at rest, a get-up that waits for rest takes longer
      if (h.max_s() > nominal + 1e-9) EXPECT_GT(shaking, quiet) << "type " << type;
      else EXPECT_EQ(shaking, quiet) << "type " << type;
    }
  }
}

TEST(GetUp, ParamsScaleTheFrames) {
  GetUpParams slow;
  slow.time_scale = 2;
  EXPECT_NEAR(GetUpFrontMotion(slow).nominal_s(), 2 * GetUpFrontMotion().nominal_s(), 1e-9);
  GetUpParams bad;
  bad.time_scale = 0;
  EXPECT_FALSE(bad.Validate().ok());
}

}  // namespace
}  // namespace ka::motion
