// Agent -> server effector messages (reference/simspark-facts.md §1.3, §1.5,
// §2.3). The server parses every top-level expression of one framed
// message, so a cycle's reply is the concatenation of these strings; the
// Reply builder collects them. Numbers are written in fixed notation (no
// exponent), which the server's parser reads.
#pragma once

#include <string>
#include <string_view>

#include "core/status.h"
#include "sim/io/command.h"

namespace ka::simspark {

inline constexpr int kSayMaxLength = 20;                   // characters, SoccerRuleAspect mSayMsgSize (simspark-facts.md §2.3)
inline constexpr double kJointMaxSpeedRps = 6.1395;        // rad/s, hinge effector clamp, 351.77 deg/s (simspark-facts.md §5)
inline constexpr const char* kNaoScene = "rsg/agent/nao/nao_hetero.rsg";

// Fixed-point text of v with at most `decimals` decimals, trailing zeros
// dropped ("0.5", "-2", "0.0001"); never an exponent.
std::string FormatNumber(double v, int decimals = 6);

// (scene rsg/agent/nao/nao_hetero.rsg TYPE), TYPE 0..4.
Result<std::string> SceneMessage(int robot_type = 0, std::string_view rsg = kNaoScene);
// (init (unum N)(teamname NAME)); unum 0 lets the server choose (1..11).
// A team name must be 1..64 characters of 0x21-0x7E without parentheses.
Result<std::string> InitMessage(int unum, std::string_view team);
// (beam x y rot): metres in the own team's frame, degrees, 0 = facing the
// opponent goal.
std::string BeamMessage(double x_m, double y_m, double rot_deg);
// (he1 v) etc.: target velocity in rad/s for the joint's effector (he1,
// lae3, rle4, ...; perceptor names hj1, laj3, ... are accepted too). The
// server clamps to +-6.1395 rad/s; so do we.
Result<std::string> JointVelocityMessage(std::string_view joint, double rad_per_s);
// SimSpark 0.7.2's rules for a say message: 1..20 characters, each in
// 0x21-0x7E, no '(' or ')', no quote ('"' or '\''), no '\\' and no ';' first: the server's parser
// would cut the message there. The error names the first violation.
Status ValidateSay(std::string_view text);
Result<std::string> SayMessage(std::string_view text);
// (syn): the agent's cycle is done (agent sync mode).
inline std::string SyncMessage() { return "(syn)"; }

// The effectors of sim::Command the Nao client drives without a motion
// engine: the neck joint speeds and say. Walk and kick commands need a
// walking/kicking engine, which this client does not have: they are
// refused if non-zero. `sync` appends (syn).
Result<std::string> EncodeCommand(const sim::Command& c, bool sync);

}  // namespace ka::simspark
