// Self-localization: the agent's estimate of its own pose on the field, an
// extended Kalman filter over (x, y, heading) driven by the walk engine's
// odometry and corrected by the flags and goal posts its camera reports.
// It sees only percepts; its error comes from the same camera-pose errors
// that affect the ball.
#pragma once

#include <array>
#include <optional>

#include "core/params.h"
#include "geometry/geometry.h"
#include "sim/io/camera.h"
#include "sim/io/percept.h"

namespace ka::agent {

struct LocalizerParams {
  double odo_sd_rel = 0.10;         // 1, relative sd of odometry per cycle (walk slip), ours; robot.motion_scale_sd
  double odo_sd_abs_m = 0.004;      // m, sd per cycle of each translation while walking: a 0.02 m/s drift with 1 s correlation as a random walk, sqrt(2 sd^2 tau dt)
  double odo_sd_theta_rad = 0.006;  // rad, sd per cycle of the heading while walking: a 0.03 rad/s drift, same reasoning
  double meas_sd_range_rel = 0.01;  // 1, sd of a landmark's range relative to its distance, ours (distance noise 0.1 % plus ground projection)
  double meas_sd_bearing_standing_rad = 0.006;  // rad, sd of a landmark's bearing standing (vision 0.15 deg, IMU 0.2 deg), ours
  double meas_sd_bearing_walking_rad = 0.04;    // rad, walking: the IMU error follows the gait (~1.5 deg amplitude), correlated from frame to frame, so its sd is inflated to ~2.3 deg, ours
  double meas_sd_abs_m = 0.01;      // m, floor of the landmark position sd (calibration offset, rounding), ours
  double gate_sigma = 4.0;          // 1, landmark observations beyond this many sd are ignored, ours
  double max_landmark_distance_m = 12.0;  // m, farther landmarks are ignored (angle errors grow with distance), ours
  // after a fall (the robot up again) the pose's sd is raised to at least these, so that landmarks
  // are taken again where the fall and the get-up moved and turned the body unseen by odometry;
  // 0: off (the embedded robot, whose falls move it nowhere); ours
  double fall_sd_xy_m = 0.0;
  double fall_sd_theta_rad = 0.0;
  // landmarks taken while fallen: off, in both worlds a lying robot's camera is not where the
  // upright camera model puts it (the embedded robot is down with robot.lying_vision); ours, was on
  // until 0.6.4, when the embedded robot was blind while down
  bool landmarks_while_fallen = false;
  // landmarks taken while a kick or a get-up runs: the embedded robot's torso estimate is as good
  // then as when it walks; a real one's, after a get-up's swings, is not yet; ours
  bool landmarks_while_busy = true;
  // Re-localisation: the pose solved from one frame's two landmarks farthest apart replaces the
  // belief after a fall (when fall_sd_* inflate it) and after `relocalize_after_gated_frames`
  // frames in a row whose landmarks were all gated out (a belief confidently wrong). Off: the
  // embedded robot, whose belief a fall does not lose; ours
  bool relocalize = false;
  // landmarks placed by their measured distance and the field's height (sim::CameraToWalkAtHeight);
  // ours, measured better in both worlds (docs/calibration.md, 0.6.3)
  bool landmarks_by_distance = true;
  // 1, not a parameter of its own: the world model sets it from perception.by_distance_max_steep
  double by_distance_max_steep = 1.0;
  double relocalize_min_separation_m = 4.0;  // m, the pair's observed separation at least this; ours
  int relocalize_after_gated_frames = 5;     // frames (every third cycle: 0.3 s); ours
  double relocalize_sd_xy_m = 0.3;           // m, the solved pose's position sd; ours
  double relocalize_sd_theta_rad = 0.15;     // rad, its heading sd; ours
  Status Validate() const;
};
void Describe(LocalizerParams& p, ParamRegistry& r);

// Landmark positions known to the agent (the field is known in advance).
struct FieldKnowledge {
  std::array<Vec3, sim::kNumLandmarks> landmarks{};
};
FieldKnowledge MakeFieldKnowledge(double length_m, double width_m, double goal_width_m, double goal_height_m);

class Localizer {
 public:
  Localizer(const LocalizerParams& p, const FieldKnowledge& field) : p_(p), field_(field) {}
  // Starts at a known pose (the beam position) with the given sd.
  void Reset(const Pose2& pose, double sd_xy_m, double sd_theta_rad);
  void Predict(const sim::Odometry& odo);
  // The pose's sd raised to at least these (the covariance's variances; correlations dropped).
  void Inflate(double sd_xy_m, double sd_theta_rad);
  // Corrects with every landmark in the frame, given the agent's own camera pose estimate
  // (after re-localising from it, when one is due and the frame allows).
  void Correct(const sim::VisionFrame& frame, const sim::CameraPose& camera);
  // Where a landmark percept lies in the walking frame, seen with `camera`, as Correct places it.
  Vec2 PlaceLandmark(const sim::LandmarkPercept& lm, const sim::CameraPose& camera) const;
  // The pose that puts the frame's two landmarks farthest apart (within max_landmark_distance_m,
  // observed at least relocalize_min_separation_m apart) where the field has them; nullopt if
  // the frame has no such pair.
  std::optional<Pose2> SolveFromFrame(const sim::VisionFrame& frame, const sim::CameraPose& camera) const;
  long long relocalizations() const { return relocalizations_; }
  const Pose2& pose() const { return pose_; }
  double var_theta() const { return P_[2][2]; }
  long long corrections() const { return corrections_; }

 private:
  // The frame's landmarks within max_landmark_distance_m: where the camera puts each (torso
  // frame) and where the field has it.
  struct Observation {
    Vec2 z, landmark;
  };
  struct Observations {
    std::array<Observation, sim::kNumLandmarks> at{};
    int n = 0;
  };
  Observations Observe(const sim::VisionFrame& frame, const sim::CameraPose& camera) const;
  // false: gated out
  bool CorrectOne(Vec2 local_obs, Vec2 landmark, double sd_range, double sd_cross);
  bool walking_ = false;
  bool relocalize_due_ = false;  // a fall or a run of gated frames asks for it
  int gated_frames_ = 0;         // frames in a row with landmarks, every one gated out
  long long relocalizations_ = 0;
  LocalizerParams p_;
  FieldKnowledge field_;
  Pose2 pose_;
  double P_[3][3] = {};
  long long corrections_ = 0;
};

}  // namespace ka::agent
