// The agent's world model: everything it believes, built from its percepts
// alone. It holds the self-localization, any number of ball trackers fed the
// identical measurement stream (one of them, the "control" tracker, drives
// the agent's skills), the communication fallback, and the positions of
// other players as last seen.
#pragma once

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/localizer.h"
#include "core/params.h"
#include "sim/io/camera.h"
#include "sim/io/percept.h"
#include "track/ball_codec.h"
#include "track/comm_fallback.h"
#include "track/params.h"
#include "track/tracker.h"

namespace ka::agent {

struct PerceptionParams {
  double sigma_range_rel = 0.01;      // 1, believed range sd relative to distance, ours (SimSpark 0.0965 % plus ground projection)
  double sigma_range_floor_m = 0.005; // m, believed range sd floor: 0.01 rounding and calibration (simspark-facts.md 3)
  double sigma_cross_standing_rad = 0.004;  // rad, believed cross-range angle sd standing: 0.148 deg noise + IMU (ours)
  double sigma_cross_walking_rad = 0.02;    // rad, walking: torso sway the IMU misses (~1.1 deg), ours
  double walking_speed_mps = 0.05;    // m/s, believed own speed above which the walking sigma applies, ours
  // m, down (the percept's fallen flag) a ball seen is placed through a camera whose pose the body
  // hardly knows: this sd, added in quadrature to both of the measurement's. Measured on
  // rcssserver3d 0.7.2, type 0, by simspark track --scenario soccer --trace, seeds 1-10 twice (0.6.7
  // agent): 3571 ball percepts while fallen, placed with the belief against the monitor's ball,
  // median 0.153 m (walking 0.022), a per-axis sd of 0.13 m for a Rayleigh-distributed miss
  double sigma_fallen_m = 0.13;
  double player_timeout_s = 4.0;      // s, a player not seen for this long is forgotten, ours
  double say_max_age_s = 0.5;         // s, only balls seen this recently are broadcast, ours
  // the trackers take the ball seen while lying; not a parameter of its own: on in both worlds (the
  // embedded robot sees from its lying torso, robot.lying_vision), the live session sets it from
  // simspark.ball_while_fallen
  bool ball_while_fallen = true;
  // fallen, the believed camera is on a lying torso (sim::ComputeLyingCameraPose): on its back
  // (the torso's estimated pitch below 0) its centre lies lying_back_offset_m along the torso's up
  // axis from where the robot stood, lying_back_height_m high, on its front the front's; off: the
  // camera of a standing torso. Measured on rcssserver3d 0.7.2, type 0, by simspark track
  // --scenario soccer --trace, seeds 1-10: the monitor's torso against where it last stood
  // upright (tilted under 10 deg; docs/calibration.md, 0.6.5)
  bool lying_camera = true;  // measured better in both worlds (docs/calibration.md, 0.6.5); was off
  double lying_back_offset_m = 0.40;   // m, 148 back falls, 12640 cycles on the back: 0.404, sd 0.076
  double lying_back_height_m = 0.086;  // m, the same cycles
  double lying_front_offset_m = 0.17;  // m, 29 front falls, 5643 cycles on the front: 0.173, sd 0.208
  double lying_front_height_m = 0.156; // m, the same cycles
  // fallen but on its feet (a get-up's squat and rise, and the get-up's busy tail once the fallen
  // flag has cleared): with the torso tilted less than feet_camera_max_tilt_deg and a foot on the
  // ground (the percept's torso_height_m), the believed camera sits on a torso that high straight
  // above the believed body, not on a lying one, ours
  bool feet_camera = true;
  double feet_camera_max_tilt_deg = 60;  // deg, ours
  // m, feet_camera after a back fall: the first cycle on its feet moves the believed body this far
  // back along its heading (the back get-up's feet land behind where it stood; the get-up's own
  // odometry). Measured on rcssserver3d 0.7.2, type 0, seeds 1-10 (0.6.5 agent): 74 back falls, the
  // cycles from the torso's estimated pitch passing -20 deg to standing, the monitor's torso along
  // the heading it stood with: median -0.173 m (10 % -0.34, 90 % +0.23)
  double feet_camera_back_shift_m = 0.17;
  // the ball placed by its measured distance and its known height (sim::CameraToWalkAtHeight) rather
  // than along the believed camera's ray: SimSpark's distances are good to 0.1 %, while the ray is
  // tilted by the IMU estimate's error (docs/calibration.md, 0.6.3), ours
  bool ball_by_distance = true;
  // 1, the ball and the landmarks (localizer.landmarks_by_distance) seen steeper than this height
  // difference over horizontal distance are placed along the ray, ours
  double by_distance_max_steep = 1.0;
  Status Validate() const;
};
void Describe(PerceptionParams& p, ParamRegistry& r);

// The measurement the agent makes of a ball it sees at `pos_local` (torso
// frame), with the noise model it believes: shared by the live world model
// and by offline replay, so both hand the trackers identical inputs.
track::BallMeasurement MakeBallMeasurement(Vec2 pos_local, const sim::Odometry& odo, const PerceptionParams& p,
                                           double cycle_s, bool fallen = false);

struct PlayerBelief {
  bool teammate = false;
  int unum = 0;
  Vec2 pos;          // field frame
  double time_s = -1e9;  // when last seen
};

class WorldModel {
 public:
  struct Config {
    PerceptionParams perception;
    LocalizerParams localizer;
    sim::CameraGeometry camera;  // the agent's own knowledge of its body
    FieldKnowledge field;
    double cycle_s = 0.02;
    track::CommParams comm;        // the paper's fallback: a heard ball replaces the percept after 3000 ms unseen
    double rolling_decay_per_s = 1.0616;  // 1/s, to roll a heard ball forward to now (simspark-measured.md)
    double ball_radius_m = 0.042;  // m, the ball's centre above the ground, to place it by its distance (SimSpark ball.rsg)
    bool localize = true;          // false: the pose stays at the beam (a standing robot that knows where it was beamed)
    // the sd of the start pose belief: a beam lands uniformly within +-w of
    // its command, sd w / sqrt(3) (robot.beam_noise_*, known to the agent as SimSpark's rule)
    double start_sd_xy_m = 0.05;
    double start_sd_theta_rad = 0.05;
  };

  // `trackers` all see the same measurements; `control` indexes the one the
  // skills use.
  WorldModel(const Config& config, std::vector<std::unique_ptr<track::BallTracker>> trackers, int control);
  // A copy believes what the original believes, every tracker's state included.
  WorldModel(const WorldModel& o);
  WorldModel& operator=(const WorldModel& o);
  WorldModel(WorldModel&&) noexcept = default;
  WorldModel& operator=(WorldModel&&) noexcept = default;

  // Starts an episode at a known pose (the beam).
  void Reset(const Pose2& start_pose, double time_s);
  // Takes one cycle's percepts.
  void Update(const sim::Percepts& p);

  // self
  const Pose2& self() const { return localizer_.pose(); }
  // A landmark of the latest frame in the torso frame, placed as the self-localisation places it.
  Vec2 PlaceLandmark(const sim::LandmarkPercept& lm) const { return localizer_.PlaceLandmark(lm, camera_); }
  // the same with its rotation precomputed
  const Frame2& self_frame() const { return self_frame_; }
  double time_s() const { return time_s_; }
  // ball, from the control tracker
  bool ball_known() const;
  Vec2 ball() const;          // field frame
  Vec2 ball_local() const;    // torso frame
  Vec2 ball_velocity() const; // field frame
  double time_since_ball_seen() const { return time_s_ - last_seen_s_; }
  // Since the ball was last seen or last heard through the fallback: a heard
  // ball is acted on as a seen one is (walked to, looked at).
  double time_since_ball_informed() const { return time_s_ - std::max(last_seen_s_, last_heard_s_); }
  // The ball belief comes from a teammate's message, not the own camera.
  bool ball_from_hearing() const { return last_heard_s_ > last_seen_s_; }
  // every tracker
  int num_trackers() const { return static_cast<int>(trackers_.size()); }
  const track::BallTracker& tracker(int k) const { return *trackers_[k]; }
  Vec2 ball_global(int k) const;
  int control_index() const { return control_; }
  // The skills act on tracker `k` from now on (every tracker sees every measurement).
  void set_control(int k) {
    KA_CHECK(k >= 0 && k < num_trackers());
    control_ = k;
  }
  // this cycle's inputs, for logging
  const std::optional<track::BallMeasurement>& measurement() const { return measurement_; }
  struct Heard {
    track::CommBall ball;  // as decoded
    double age_s = 0;      // how old the sender's estimate was
  };
  const std::optional<Heard>& heard() const { return heard_; }
  const sim::Odometry& odometry() const { return odometry_; }
  // the camera pose the agent believes it has (walking frame)
  const sim::CameraPose& camera() const { return camera_; }
  const FieldKnowledge& field() const { return config_.field; }
  const Config& config() const { return config_; }
  // players as last seen
  const std::vector<PlayerBelief>& players() const { return players_; }
  // The ball message to broadcast this cycle, if any.
  std::optional<std::string> SayMessage() const;

 private:
  void UpdatePlayers(const sim::VisionFrame& v);
  void UseHeard(const sim::Percepts& p);

  Config config_;
  Localizer localizer_;
  bool was_fallen_ = false;  // the last percepts said fallen
  bool fell_back_ = false;   // the fall now (or the last one) began with the torso pitched back
  bool getting_up_ = false;  // fallen, or still busy in the motion that followed the fall (its get-up)
  bool back_shifted_ = false;  // this fall's feet_camera_back_shift_m has been applied
  std::vector<std::unique_ptr<track::BallTracker>> trackers_;
  track::CommFallback fallback_;  // the paper's 3 s communication fallback
  int control_ = 0;
  double time_s_ = 0;
  double last_seen_s_ = -1e9;
  double last_heard_s_ = -1e9;  // a heard ball last fed to the trackers
  std::int64_t cycle_ = 0;
  sim::CameraPose camera_;
  Frame2 self_frame_;
  sim::Odometry odometry_;
  std::optional<track::BallMeasurement> measurement_;
  std::optional<Heard> heard_;
  std::vector<PlayerBelief> players_;
};

}  // namespace ka::agent
