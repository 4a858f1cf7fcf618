// Decoding of the Nao's perceptor message (server -> agent), every 20 ms,
// into typed values. Formats from rcssserver3d 0.7.2 and 0.6.5
// (reference/simspark-facts.md §1.4, §2.3, §3), checked against the
// recorded traffic in testdata/simspark/.
//
// Units here are the wire's (degrees, deg/s, m/s^2, N) so that a decoded
// message shows what was sent; sim_percepts.h turns them into the
// simulator's percept types (radians, the agent's torso frame).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"
#include "geometry/geometry.h"
#include "sim/io/percept.h"
#include "simspark/sexp.h"

namespace ka::simspark {

// SimSpark's play modes in the monitor's index order (soccertypes.h; 0.7.2
// has 21, 0.6.5 the first 17).
enum class ServerPlayMode : std::uint8_t {
  kBeforeKickOff, kKickOffLeft, kKickOffRight, kPlayOn, kKickInLeft, kKickInRight, kCornerKickLeft,
  kCornerKickRight, kGoalKickLeft, kGoalKickRight, kOffsideLeft, kOffsideRight, kGameOver, kGoalLeft,
  kGoalRight, kFreeKickLeft, kFreeKickRight, kDirectFreeKickLeft, kDirectFreeKickRight, kPassLeft, kPassRight,
  kUnknown,
};
inline constexpr int kNumServerPlayModes = 21;
// The wire name ("BeforeKickOff", "corner_kick_left", ...; "unknown").
std::string_view PlayModeName(ServerPlayMode m);
ServerPlayMode ParsePlayMode(std::string_view name);  // kUnknown if not a mode name
sim::PlayMode ToSimPlayMode(ServerPlayMode m);

enum class Side : std::uint8_t { kNone, kLeft, kRight };

// The Nao's hinge joints by perceptor name (hj1, hj2, raj1..4, laj1..4,
// rlj1..7, llj1..7; the 7th leg joint is the toe of hetero type 4).
inline constexpr int kNumJoints = 24;
std::string_view JointName(int joint);  // perceptor name; the effector name replaces 'j' by 'e'
int JointIndex(std::string_view perceptor_name);  // -1 if unknown
inline constexpr int kNeckYaw = 0;    // hj1
inline constexpr int kNeckPitch = 1;  // hj2

// Foot force perceptors: lf, rf (and lf1, rf1 on the toes of type 4).
inline constexpr int kNumFeet = 4;
std::string_view FootName(int foot);

struct GameStateMsg {
  std::optional<int> unum;           // only in the first GS after the team is known
  Side side = Side::kNone;           // idem
  std::optional<int> score_left;     // 0.6.8+
  std::optional<int> score_right;    // 0.6.8+
  double game_time_s = 0;            // `t`, the game clock (stops before kick-off)
  ServerPlayMode play_mode = ServerPlayMode::kUnknown;
};

struct FootForce {
  bool present = false;  // omitted by the server when the foot has no contact
  Vec3 contact_m;        // force-weighted contact point, foot frame
  Vec3 force_n;          // total contact force
};

struct SeenLine {
  sim::Polar a, b;  // end points, radians
};

struct SeenPlayer {
  std::string team;  // team name as sent
  int unum = 0;
  sim::BodyParts parts;
};

// The content of one `See`, angles in radians.
struct SeeMsg {
  std::optional<sim::Polar> ball;
  std::array<std::string_view, 3> ball_raw{};  // the ball's three numbers as sent (views into the message)
  std::vector<sim::LandmarkPercept> landmarks;
  std::vector<SeenPlayer> players;
  int num_players = 0;  // entries of `players` in use (the rest keep their storage)
  std::vector<SeenLine> lines;
  int unknown_objects = 0;
  int bad_objects = 0;   // objects of the wrong form (a "nan", a missing number): counted and skipped
  void Clear();
};

struct HearMsg {
  std::string team;             // the speaker's team label (0.6.8+; empty in the 0.6.5 form)
  double time_s = 0;            // game time
  bool self = false;
  double direction_deg = 0;     // field-frame direction to the speaker; 0 for self
  std::string text;
};

// One server -> agent message. Reusing one object for a stream of messages
// keeps its storage: decoding then does not allocate.
struct AgentMessage {
  std::optional<double> now_s;         // (time (now T)): simulation time
  std::string_view now_raw;            // T as sent (a view into the message)
  std::optional<GameStateMsg> game_state;
  std::optional<Vec3> gyro_dps;        // (GYR (n torso) (rt x y z)), torso frame, deg/s
  std::optional<Vec3> acc_mps2;        // (ACC (n torso) (a x y z)), torso frame
  std::array<double, kNumJoints> joint_deg{};
  std::uint32_t joints_present = 0;    // bit i: joint i was in the message
  std::array<FootForce, kNumFeet> feet{};
  bool has_see = false;
  SeeMsg see;
  std::vector<HearMsg> hear;
  int num_hear = 0;                    // entries of `hear` in use
  int unknown_predicates = 0;          // names we do not know (ignored, as the server's own parser does)

  bool has_joint(int j) const { return (joints_present >> j) & 1u; }
  void Clear();
};

// Decodes one message (the payload of one frame). A top-level predicate
// whose form is wrong (a missing number, a bad angle) makes the whole message
// an error naming it; inside `See` each object stands alone, and one of the
// wrong form is counted in `see.bad_objects` and skipped. Unknown predicates
// are counted and skipped.
Status DecodeAgentMessage(std::string_view text, SexpDoc* scratch, AgentMessage* out);

}  // namespace ka::simspark
