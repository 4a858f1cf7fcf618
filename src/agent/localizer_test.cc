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

// One frame's two landmarks farthest apart give the pose at once, whichever way the robot faces.
TEST(Localizer, AFramesLandmarkPairGivesThePose) {
  const FieldKnowledge f = MakeFieldKnowledge(30, 20, 2.1, 0.8);
  LocalizerParams p;
  p.max_landmark_distance_m = 25;
  Localizer loc(p, f);
  const sim::CameraPose cam = sim::ComputeCameraPose({}, {}, 0, 0);
  for (const Pose2 truth : {Pose2{{-3.0, 1.0}, 0.3}, Pose2{{2.0, -4.0}, 3.0}, Pose2{{6.0, 2.0}, -1.2}}) {
    const auto pose = loc.SolveFromFrame(SeeLandmarks(f, truth, cam), cam);
    ASSERT_TRUE(pose.has_value()) << truth.p.x;
    EXPECT_NEAR(pose->p.x, truth.p.x, 1e-6);
    EXPECT_NEAR(pose->p.y, truth.p.y, 1e-6);
    EXPECT_NEAR(NormalizeAngle(pose->theta - truth.theta), 0, 1e-6);
  }
  // a frame of one goal's posts only (2.1 m apart) is below the pair's least separation
  const Pose2 at_goal{{8.0, 0.0}, 0.0};
  sim::VisionFrame v = SeeLandmarks(f, at_goal, cam);
  std::erase_if(v.landmarks, [](const sim::LandmarkPercept& l) { return l.id != sim::Landmark::kG1R && l.id != sim::Landmark::kG2R; });
  ASSERT_EQ(v.landmarks.size(), 2u);
  EXPECT_FALSE(loc.SolveFromFrame(v, cam).has_value());
}

// A get-up that left the body facing the other way: with the pose inflated after the fall the
// filter cannot turn half round; re-localisation solves it from the first frame.
TEST(Localizer, AfterAFallReLocalisationFindsABeliefHalfATurnOff) {
  const FieldKnowledge f = MakeFieldKnowledge(30, 20, 2.1, 0.8);
  LocalizerParams p;
  p.max_landmark_distance_m = 25;
  LocalizerParams q = p;
  q.relocalize = true;
  const Pose2 truth{{-3.0, 1.0}, 0.3 + kPi};
  const sim::CameraPose cam = sim::ComputeCameraPose({}, {}, 0, 0);
  Localizer filter_only(p, f), relocalizing(q, f);
  for (Localizer* l : {&filter_only, &relocalizing}) {
    l->Reset({{-2.6, 0.7}, 0.3}, 0.02, 0.01);
    l->Inflate(0.5, 1.0);
  }
  for (int i = 0; i < 40; ++i)
    for (Localizer* l : {&filter_only, &relocalizing}) {
      l->Predict({});
      l->Correct(SeeLandmarks(f, truth, cam), cam);
    }
  EXPECT_EQ(filter_only.relocalizations(), 0);
  EXPECT_GT(std::abs(NormalizeAngle(filter_only.pose().theta - truth.theta)), 1.0);
  EXPECT_EQ(relocalizing.relocalizations(), 1);
  EXPECT_LT(Norm(relocalizing.pose().p - truth.p), 0.01);
  EXPECT_NEAR(NormalizeAngle(relocalizing.pose().theta - truth.theta), 0, 0.005);
}

// A confident wrong belief without a fall: once `relocalize_after_gated_frames` frames in a row
// had every landmark gated out, the pose is solved anew.
TEST(Localizer, ARunOfGatedFramesReLocalises) {
  const FieldKnowledge f = MakeFieldKnowledge(30, 20, 2.1, 0.8);
  LocalizerParams p;
  p.max_landmark_distance_m = 25;
  p.relocalize = true;
  p.relocalize_after_gated_frames = 4;
  const Pose2 truth{{-3.0, 1.0}, 0.3};
  const sim::CameraPose cam = sim::ComputeCameraPose({}, {}, 0, 0);
  Localizer loc(p, f);
  loc.Reset({{-2.3, 0.6}, 0.7}, 0.02, 0.01);
  for (int i = 0; i < 4; ++i) {
    loc.Predict({});
    loc.Correct(SeeLandmarks(f, truth, cam), cam);
  }
  // four gated frames: due, not yet done
  EXPECT_EQ(loc.corrections(), 0);
  EXPECT_EQ(loc.relocalizations(), 0);
  loc.Predict({});
  loc.Correct(SeeLandmarks(f, truth, cam), cam);
  EXPECT_EQ(loc.relocalizations(), 1);
  EXPECT_GT(loc.corrections(), 0);
  EXPECT_LT(Norm(loc.pose().p - truth.p), 0.01);
}

}  // namespace
}  // namespace ka::agent
