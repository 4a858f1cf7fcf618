// The monitor protocol on port 3200 (reference/simspark-facts.md §8): the
// scene graph as full frames `(header)(RSG 0 1)(scene)` and deltas
// `(header)(RDS 0 1)(scene)`, decoded enough to give the true ball position
// and each robot's torso pose; and the trainer commands a monitor may send.
//
// A full frame lists every node with its type and, for transforms, a
// column-major 4x4 local matrix `(SLT m0 .. m15)` (translation m12..m14). A
// delta lists the same nodes in the same order as bare `(nd ...)`, with an
// SLT only where the matrix changed; MonitorScene applies it node by node.
// Robots are found by their body mesh (models/naobody*.obj) and its
// materials (matLeft / matRight, matNum<N>), the ball by models/soccerball.obj.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/status.h"
#include "geometry/geometry.h"
#include "simspark/perceptors.h"
#include "simspark/sexp.h"

namespace ka::simspark {

using Matrix4 = std::array<double, 16>;  // column-major, as SLT
Matrix4 IdentityMatrix();
Matrix4 Multiply(const Matrix4& a, const Matrix4& b);
inline Vec3 Translation(const Matrix4& m) { return {m[12], m[13], m[14]}; }

struct RobotTruth {
  Side side = Side::kNone;
  int unum = 0;          // 0 if the body carries no matNum material
  Vec3 torso_m;          // torso centre, field frame
  Pose2 pose;            // ground projection; theta = heading of the Nao's forward axis (its local +Y)
  Vec3 up{0, 0, 1};       // the torso's own up axis (its local +Z) in the field frame
  Vec3 forward{0, 1, 0};  // the torso's own forward axis (its local +Y) in the field frame
  bool has_head = false;  // the scene has the robot's head (models/naohead.obj)
  Vec3 head_forward{0, 1, 0};  // the head's forward axis (its local +Y) in the field frame
  Vec3 head_up{0, 0, 1};       // the head's up axis (its local +Z) in the field frame
  Vec3 head_m;            // the head's centre (where the camera is), field frame; with has_head
};

// One body part of a robot: the mesh's model name without "models/" and
// ".obj" ("lfoot", "rshank", "naobody0", ...) and where its mesh sits.
struct BodyPartTruth {
  std::string name;
  Vec3 position_m;  // field frame
};

// A foul the server's referee called (soccerruleaspect.cpp), as its monitor
// header reports it: (foul INDEX TYPE TEAM UNUM), TEAM 1 left, 2 right.
// Types (SoccerRuleAspect::EFoulType in 0.7.2): 0 crowding, 1 touching,
// 2 illegal defence, 3 illegal attack, 4 incapable (too long on the
// ground or not standing: the robot is beamed out), 5 kick-off,
// 6 charging, 7 self-collision.
//
// The server records a penalised robot's foul again every cycle while it
// holds the robot up (FoulHoldTime 0.5 s, then it is moved off the field:
// 26 records, soccerruleaspect.cpp); a record on the same robot for the same
// foul within kFoulRepeatS of game time of its previous one is a repeat.
struct MonitorFoul {
  int index = 0;  // the server's running foul number, from 1
  int type = 0;
  Side side = Side::kNone;
  int unum = 0;
  double time_s = 0;    // the game clock of the message that reported it
  bool repeat = false;  // the same penalty as an earlier record
};
inline constexpr double kFoulRepeatS = 1.0;  // s: FoulHoldTime 0.5 s (naosoccersim.rb) and a margin; ours
// "crowding", "touching", ..., "self_collision"; "type_N" beyond them.
std::string FoulTypeName(int type);

struct MonitorHeader {
  std::optional<double> time_s;        // (time T): the game clock
  std::optional<int> play_mode;        // (play_mode IDX)
  std::optional<std::string> team_left, team_right;
  std::optional<int> score_left, score_right, half;
};

class MonitorScene {
 public:
  // Applies one monitor message. A delta before any full frame, or one that
  // does not fit the full frame's node structure, is an error and leaves
  // the scene as it was.
  Status Apply(std::string_view message);

  bool has_scene() const { return !nodes_.empty(); }
  int full_frames() const { return full_frames_; }
  int delta_frames() const { return delta_frames_; }

  // The latest header values (each one as last sent).
  double time_s() const { return time_s_; }
  int play_mode() const { return play_mode_; }
  const std::string& team_left() const { return team_left_; }
  const std::string& team_right() const { return team_right_; }
  // Every foul record reported so far, each once, in the server's order (a
  // foul is kept even when the rest of its message did not fit the scene);
  // a penalty is a record that is not a repeat.
  const std::vector<MonitorFoul>& fouls() const { return fouls_; }

  // The ball centre in the field frame.
  std::optional<Vec3> Ball() const;
  // Every robot of the scene, in scene order.
  std::vector<RobotTruth> Robots() const;
  std::optional<RobotTruth> Robot(Side side, int unum) const;
  // Every mesh of one robot (the torso's and the limbs'), in scene order;
  // empty when the robot is not in the scene.
  std::vector<BodyPartTruth> BodyParts(Side side, int unum) const;

  std::size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    std::int32_t parent = -1;
    std::int32_t first_child = -1;
    std::int32_t next = -1;
    bool has_matrix = false;
    Matrix4 m{};
  };
  struct RobotRef {
    std::int32_t torso = -1;  // the transform node that carries the torso pose
    std::int32_t head = -1;   // the one that carries the head's
    Side side = Side::kNone;
    int unum = 0;
    std::vector<std::pair<std::string, std::int32_t>> parts;  // mesh name, mesh node
  };

  Status ApplyFull(SexpView scene);
  Status ApplyDelta(SexpView scene);
  void ApplyHeader(SexpView header);
  void ApplyFouls(SexpView header);
  Matrix4 WorldMatrix(std::int32_t node) const;

  SexpDoc doc_;
  std::vector<Node> nodes_;
  std::int32_t ball_ = -1;
  std::vector<RobotRef> robots_;
  double time_s_ = 0;
  int play_mode_ = 0;
  std::string team_left_, team_right_;
  int full_frames_ = 0, delta_frames_ = 0;
  std::vector<MonitorFoul> fouls_;
};

// Trainer commands (monitor -> server; trainercommandparser.cpp).
std::string TrainerKickOff(Side side);                   // (kickOff Left)
Result<std::string> TrainerPlayMode(ServerPlayMode mode);  // (playMode PlayOn)
std::string TrainerDropBall();                           // (dropBall)
std::string TrainerBall(Vec3 pos_m, Vec3 vel_mps);       // (ball (pos x y z) (vel vx vy vz))
// (agent (team Left)(unum N)(move x y z dir)): field frame, degrees.
Result<std::string> TrainerAgent(Side side, int unum, Vec3 pos_m, double dir_deg);
// The same for a robot facing `heading_rad` (its forward axis, the Nao's
// local +y, from the field's +x): the move's angle is the heading less 90
// degrees (nao-motion-facts.md 5).
Result<std::string> TrainerAgentHeading(Side side, int unum, Vec3 pos_m, double heading_rad);
std::string TrainerRequestFullState();                   // (reqfullstate)

}  // namespace ka::simspark
