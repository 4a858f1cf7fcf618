#include "agent/localizer.h"

#include <cmath>
#include <gtest/gtest.h>

#include "core/rng.h"

namespace ka::agent {
namespace {

// A camera frame of every landmark as a standing robot at `truth` sees it
// (noise-free; the agent's camera pose is exact).
sim::VisionFrame SeeLandmarks(const FieldKnowledge& f, const Pose2& truth, const sim::CameraPose& cam) {
  sim::VisionFrame v;
  for (int i = 0; i < sim::kNumLandmarks; ++i) {
    const Vec3 L = f.landmarks[i];
    const Vec2 local = ToLocal(truth, {L.x, L.y});
    const Spherical s = sim::WalkToCamera(cam, {local.x, local.y, L.z});
    if (std::abs(s.horizontal) > kPi / 3) continue;  // the 120 degree cone
    v.landmarks.push_back({static_cast<sim::Landmark>(i), {s.distance, s.horizontal, s.vertical}});
  }
  return v;
}

TEST(Localizer, DeadReckoningFollowsExactOdometry) {
  const FieldKnowledge f = MakeFieldKnowledge(21, 14, 2.1, 0.8);
  Localizer loc({}, f);
  loc.Reset({{0, 0}, 0}, 0.01, 0.01);
  Pose2 truth;
  for (int i = 0; i < 100; ++i) {
    const sim::Odometry o{0.01, 0.002, 0.01};
    truth = Compose(truth, Pose2{{o.dx_m, o.dy_m}, o.dtheta_rad});
    loc.Predict(o);
  }
  EXPECT_NEAR(loc.pose().p.x, truth.p.x, 1e-12);
  EXPECT_NEAR(loc.pose().p.y, truth.p.y, 1e-12);
  EXPECT_NEAR(loc.pose().theta, truth.theta, 1e-12);
}

TEST(Localizer, LandmarksPullAWrongStartToTheTruth) {
  const FieldKnowledge f = MakeFieldKnowledge(21, 14, 2.1, 0.8);
  Localizer loc({}, f);
  const Pose2 truth{{3.0, 1.0}, 0.2};
  loc.Reset({{3.3, 0.8}, 0.25}, 0.5, 0.2);  // 36 cm and 3 degrees off
  const sim::CameraPose cam = sim::ComputeCameraPose({}, {}, 0, 0);
  for (int i = 0; i < 40; ++i) {
    loc.Predict({});
    loc.Correct(SeeLandmarks(f, truth, cam), cam);
  }
  EXPECT_NEAR(loc.pose().p.x, truth.p.x, 0.02);
  EXPECT_NEAR(loc.pose().p.y, truth.p.y, 0.02);
  EXPECT_NEAR(loc.pose().theta, truth.theta, 0.005);
  EXPECT_GT(loc.corrections(), 0);
}

TEST(Localizer, AFarOutlierIsGatedOut) {
  const FieldKnowledge f = MakeFieldKnowledge(21, 14, 2.1, 0.8);
  Localizer loc({}, f);
  const Pose2 truth{{3.0, 1.0}, 0.0};
  loc.Reset(truth, 0.01, 0.005);
  const sim::CameraPose cam = sim::ComputeCameraPose({}, {}, 0, 0);
  sim::VisionFrame v = SeeLandmarks(f, truth, cam);
  ASSERT_FALSE(v.landmarks.empty());
  for (auto& l : v.landmarks) l.polar.horizontal_rad += 0.5;  // everything 29 degrees off
  loc.Correct(v, cam);
  EXPECT_EQ(loc.corrections(), 0);
  EXPECT_NEAR(loc.pose().p.x, 3.0, 1e-12);
}

// A pose believed with confidence but 0.8 m and 0.4 rad off (a robot that
// fell and got up turned): its landmarks are gated out; after Inflate they
// are taken and pull it back.
TEST(Localizer, AfterInflatingAConfidentWrongPoseIsCorrected) {
  const FieldKnowledge f = MakeFieldKnowledge(30, 20, 2.1, 0.8);
  LocalizerParams p;
  p.max_landmark_distance_m = 25;
  const Pose2 truth{{-3.0, 1.0}, 0.3};
  const sim::CameraPose cam = sim::ComputeCameraPose({}, {}, 0, 0);
  Localizer stuck(p, f), freed(p, f);
  for (Localizer* l : {&stuck, &freed}) l->Reset({{-2.3, 0.6}, 0.7}, 0.02, 0.01);
  freed.Inflate(0.5, 1.0);
  for (int i = 0; i < 40; ++i)
    for (Localizer* l : {&stuck, &freed}) {
      l->Predict({});
      l->Correct(SeeLandmarks(f, truth, cam), cam);
    }
  EXPECT_EQ(stuck.corrections(), 0);
  EXPECT_GT(Norm(stuck.pose().p - truth.p), 0.7);
  EXPECT_GT(freed.corrections(), 0);
  EXPECT_LT(Norm(freed.pose().p - truth.p), 0.05);
  EXPECT_NEAR(freed.pose().theta, truth.theta, 0.01);
}

}  // namespace
}  // namespace ka::agent
