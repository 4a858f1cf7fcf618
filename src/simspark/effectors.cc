#include "simspark/effectors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "simspark/perceptors.h"

namespace ka::simspark {

namespace {

bool IsTokenChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x21 && u <= 0x7e && c != '(' && c != ')';
}

std::string Hex(char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(c)));
  return buf;
}

}  // namespace

std::string FormatNumber(double v, int decimals) {
  if (!std::isfinite(v)) v = 0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 12), v);
  std::string s(buf);
  // drop trailing zeros and a trailing point
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

Result<std::string> SceneMessage(int robot_type, std::string_view rsg) {
  if (robot_type < 0 || robot_type > 4) return Status::Error("robot type must be 0..4 (nao_hetero.rsg)");
  if (rsg.empty() || !std::all_of(rsg.begin(), rsg.end(), IsTokenChar))
    return Status::Error("scene file name must be non-empty printable characters without spaces or parentheses");
  return "(scene " + std::string(rsg) + " " + std::to_string(robot_type) + ")";
}

Result<std::string> InitMessage(int unum, std::string_view team) {
  if (unum < 0 || unum > 11) return Status::Error("uniform number must be 0..11 (0: the server chooses)");
  if (team.empty() || team.size() > 64) return Status::Error("team name must have 1..64 characters");
  for (char c : team)
    if (!IsTokenChar(c)) return Status::Error("team name has a character the server cannot read: " + Hex(c));
  return "(init (unum " + std::to_string(unum) + ")(teamname " + std::string(team) + "))";
}

std::string BeamMessage(double x_m, double y_m, double rot_deg) {
  return "(beam " + FormatNumber(x_m, 4) + " " + FormatNumber(y_m, 4) + " " + FormatNumber(rot_deg, 3) + ")";
}

Result<std::string> JointVelocityMessage(std::string_view joint, double rad_per_s) {
  // accept effector (he1, lae3) and perceptor (hj1, laj3) names alike
  std::string name(joint);
  const auto k = name.find_first_of("0123456789");
  if (k == std::string::npos || k == 0) return Status::Error("unknown joint '" + name + "'");
  if (name[k - 1] == 'e') name[k - 1] = 'j';
  if (JointIndex(name) < 0) return Status::Error("unknown joint '" + std::string(joint) + "'");
  if (!std::isfinite(rad_per_s)) return Status::Error("joint speed must be finite");
  name[k - 1] = 'e';
  const double v = std::clamp(rad_per_s, -kJointMaxSpeedRps, kJointMaxSpeedRps);
  return "(" + name + " " + FormatNumber(v, 4) + ")";
}

Status ValidateSay(std::string_view text) {
  if (text.empty()) return Status::Error("say message is empty");
  if (text.size() > static_cast<std::size_t>(kSayMaxLength))
    return Status::Error("say message has " + std::to_string(text.size()) + " characters; SimSpark drops more than " +
                         std::to_string(kSayMaxLength));
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '(' || c == ')')
      return Status::Error("say message has a parenthesis at position " + std::to_string(i));
    // the server's S-expression parser (sfsexp, parser.c) ends an atom at a quote: '"' opens a
    // string that swallows the rest of the message, its (syn) too (the server then waits for
    // ever in sync mode), '\'' quotes what follows; '\\' escapes the next character (the say's
    // closing parenthesis at the end); ';' opening an atom starts a comment
    if (c == '"' || c == '\'' || c == '\\' || (c == ';' && i == 0))
      return Status::Error("say message has " + std::string(1, c) + " at position " + std::to_string(i) +
                           ", which the server's S-expression parser does not take inside a message");
    if (!IsTokenChar(c))
      return Status::Error("say message has character " + Hex(c) + " at position " + std::to_string(i) +
                           " (allowed: 0x21-0x7E)");
  }
  return Status::Ok();
}

Result<std::string> SayMessage(std::string_view text) {
  KA_RETURN_IF_ERROR(ValidateSay(text));
  return "(say " + std::string(text) + ")";
}

Result<std::string> EncodeCommand(const sim::Command& c, bool sync) {
  // this client has no walk or kick engine
  if (c.walk.vx_mps != 0 || c.walk.vy_mps != 0 || c.walk.omega_rps != 0)
    return Status::Error("walk commands need a walk engine, which the SimSpark client does not have");
  if (c.kick) return Status::Error("kick commands need a kick motion, which the SimSpark client does not have");
  // neck joints
  std::string out;
  auto he1 = JointVelocityMessage("he1", c.neck_yaw_speed_rps);
  if (!he1.ok()) return he1.status();
  auto he2 = JointVelocityMessage("he2", c.neck_pitch_speed_rps);
  if (!he2.ok()) return he2.status();
  out += *he1;
  out += *he2;
  // say, then sync
  if (c.say) {
    auto say = SayMessage(*c.say);
    if (!say.ok()) return say.status();
    out += *say;
  }
  if (sync) out += SyncMessage();
  return out;
}

}  // namespace ka::simspark
