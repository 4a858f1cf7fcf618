// What an agent perceives, and nothing else. These types are shared by the
// embedded simulator and by the SimSpark protocol client (simspark/), so an
// agent runs unchanged on either. Agent code depends on this header and on
// io/command.h only (CMake target ka_sim_io); it cannot reach the world state.
//
// Conventions: SI units and radians. Polar percepts are in the agent's head
// (camera) frame as SimSpark's RestrictedVisionPerceptor reports them:
// horizontal angle positive to the left, vertical positive up, both measured
// from the camera's forward axis; already noisy and rounded (in degrees,
// to 0.01, then converted to radians).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/geometry.h"

namespace ka::sim {

// One object seen by the camera (SimSpark's `(pol d h v)`).
struct Polar {
  double distance_m = 0;
  double horizontal_rad = 0;
  double vertical_rad = 0;
};

// Field landmarks SimSpark reports: corner flags and goal-post tops.
enum class Landmark : std::uint8_t { kF1L, kF2L, kF1R, kF2R, kG1L, kG2L, kG1R, kG2R };
inline constexpr int kNumLandmarks = 8;
const char* LandmarkName(Landmark l);  // "F1L", ...

struct LandmarkPercept {
  Landmark id = Landmark::kF1L;
  Polar polar;
};

// Body parts SimSpark reports for a seen robot.
enum class BodyPart : std::uint8_t { kHead, kRightLowerArm, kLeftLowerArm, kRightFoot, kLeftFoot };
inline constexpr int kNumBodyParts = 5;
const char* BodyPartName(BodyPart p);  // "head", "rlowerarm", ...

struct BodyPartPercept {
  BodyPart part = BodyPart::kHead;
  Polar polar;
};

// The parts seen of one robot, at most one of each kind, stored inline (a
// frame is built every third cycle for every agent; no allocation).
class BodyParts {
 public:
  // Adds a part; a second percept of a kind already present replaces it.
  void push_back(const BodyPartPercept& p) {
    for (int i = 0; i < n_; ++i)
      if (parts_[static_cast<std::size_t>(i)].part == p.part) {
        parts_[static_cast<std::size_t>(i)] = p;
        return;
      }
    parts_[static_cast<std::size_t>(n_++)] = p;
  }
  void clear() { n_ = 0; }
  bool empty() const { return n_ == 0; }
  std::size_t size() const { return static_cast<std::size_t>(n_); }
  const BodyPartPercept& operator[](std::size_t i) const { return parts_[i]; }
  const BodyPartPercept* begin() const { return parts_.data(); }
  const BodyPartPercept* end() const { return parts_.data() + n_; }

 private:
  std::array<BodyPartPercept, kNumBodyParts> parts_{};
  int n_ = 0;
};

struct PlayerPercept {
  bool teammate = false;  // same team as the observer
  int unum = 0;           // uniform number, 1..11
  BodyParts parts;
};

// One camera frame (SimSpark's `See`), every third cycle.
struct VisionFrame {
  std::optional<Polar> ball;
  std::vector<LandmarkPercept> landmarks;
  std::vector<PlayerPercept> players;
  void Clear() {
    ball.reset();
    landmarks.clear();
    players.clear();
  }
};

// A message heard (SimSpark's `hear`).
struct HeardMessage {
  double time_s = 0;          // game time of the message
  bool self = false;          // the agent's own message
  bool teammate = false;      // from a teammate (false: opponent)
  double direction_rad = 0;   // direction to the speaker (SimSpark: field frame); 0 for self
  std::string text;           // at most 20 characters
};

// The walk engine's belief of how far the torso frame moved in the last
// cycle, expressed in the previous torso frame (the odometry of the paper).
struct Odometry {
  double dx_m = 0;
  double dy_m = 0;
  double dtheta_rad = 0;
};

// The agent's estimate of its torso orientation relative to the upright
// walking frame (from gyro and accelerometer integration). It differs from
// the truth by the IMU filter's error; the simulator models that error.
struct TorsoOrientation {
  double roll_rad = 0;
  double pitch_rad = 0;
  double yaw_rad = 0;  // yaw of the torso relative to the walk frame (sway)
};

enum class PlayMode : std::uint8_t { kBeforeKickOff, kKickOffLeft, kKickOffRight, kPlayOn, kGoalLeft, kGoalRight, kGameOver, kOther };

// Everything an agent receives at one cycle.
struct Percepts {
  std::int64_t cycle = 0;
  double time_s = 0;              // simulation time the percepts describe
  PlayMode play_mode = PlayMode::kPlayOn;
  double neck_yaw_rad = 0;        // joint perceptor hj1 (noise-free, as in SimSpark)
  double neck_pitch_rad = 0;      // joint perceptor hj2
  TorsoOrientation torso;         // the agent's IMU estimate
  Odometry odometry;              // walk engine's belief for the last cycle
  bool fallen = false;            // the agent can tell (accelerometer)
  // m, the torso centre's height above the ground the body senses with a foot on the ground (the
  // legs' kinematics, live: motion::TorsoHeightOnFeet), given while fallen or in a motion (a get-up's
  // busy tail); < 0: not known
  double torso_height_m = -1;
  bool motion_busy = false;       // a kick or get-up motion is running; walk commands are ignored
  bool has_vision = false;        // `vision` holds this cycle's frame
  VisionFrame vision;
  std::vector<HeardMessage> heard;
};

}  // namespace ka::sim
