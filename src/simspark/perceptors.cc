#include "simspark/perceptors.h"

#include <string>

namespace ka::simspark {

namespace {

constexpr std::string_view kPlayModeNames[kNumServerPlayModes] = {
    "BeforeKickOff",     "KickOff_Left",      "KickOff_Right",         "PlayOn",
    "KickIn_Left",       "KickIn_Right",      "corner_kick_left",      "corner_kick_right",
    "goal_kick_left",    "goal_kick_right",   "offside_left",          "offside_right",
    "GameOver",          "Goal_Left",         "Goal_Right",            "free_kick_left",
    "free_kick_right",   "direct_free_kick_left", "direct_free_kick_right", "pass_left",
    "pass_right"};

constexpr std::string_view kJointNames[kNumJoints] = {
    "hj1",  "hj2",  "raj1", "raj2", "raj3", "raj4", "laj1", "laj2", "laj3", "laj4", "rlj1", "rlj2",
    "rlj3", "rlj4", "rlj5", "rlj6", "rlj7", "llj1", "llj2", "llj3", "llj4", "llj5", "llj6", "llj7"};

constexpr std::string_view kFootNames[kNumFeet] = {"lf", "rf", "lf1", "rf1"};

Status Bad(std::string_view predicate, std::string_view what) {
  return Status::Error("bad " + std::string(predicate) + " perceptor: " + std::string(what));
}

// (pol d h v) in metres and degrees -> radians; also hands out the raw atoms
bool ReadPolar(SexpView pol, sim::Polar* out, std::array<std::string_view, 3>* raw = nullptr) {
  if (!pol.is_list() || pol.head() != "pol") return false;
  double v[3];
  if (!ReadNumbers(pol, v, 3)) return false;
  out->distance_m = v[0];
  out->horizontal_rad = v[1] * kDegToRad;
  out->vertical_rad = v[2] * kDegToRad;
  if (raw != nullptr) {
    SexpView a = pol.at(1);
    for (int i = 0; i < 3; ++i, a = a.next()) (*raw)[static_cast<std::size_t>(i)] = a.atom();
  }
  return true;
}

// the name of a `(n NAME)` element
std::string_view ReadName(SexpView list) {
  const SexpView n = list.find("n");
  if (!n.valid() || n.size() != 2 || !n.at(1).is_atom()) return {};
  return n.at(1).atom();
}

bool ReadVec3(SexpView list, std::string_view key, Vec3* out) {
  double v[3];
  if (!ReadNumbers(list.find(key), v, 3)) return false;
  *out = {v[0], v[1], v[2]};
  return true;
}

bool ParseLandmark(std::string_view name, sim::Landmark* out) {
  if (name.size() != 3 || (name[0] != 'F' && name[0] != 'G') || (name[1] != '1' && name[1] != '2') ||
      (name[2] != 'L' && name[2] != 'R'))
    return false;
  // F1L F2L F1R F2R G1L G2L G1R G2R, as sim::Landmark
  const int base = name[0] == 'F' ? 0 : 4;
  const int idx = base + (name[2] == 'R' ? 2 : 0) + (name[1] == '2' ? 1 : 0);
  *out = static_cast<sim::Landmark>(idx);
  return true;
}

bool ParseBodyPart(std::string_view name, sim::BodyPart* out) {
  for (int i = 0; i < sim::kNumBodyParts; ++i) {
    const auto p = static_cast<sim::BodyPart>(i);
    if (name == sim::BodyPartName(p)) {
      *out = p;
      return true;
    }
  }
  return false;
}

Status DecodeGameState(SexpView gs, GameStateMsg* out) {
  *out = GameStateMsg{};
  bool have_t = false, have_pm = false;
  for (SexpView e = gs.at(1); e.valid(); e = e.next()) {
    if (!e.is_list() || e.size() != 2 || !e.at(1).is_atom()) return Bad("GS", "element is not (key value)");
    const std::string_view key = e.head();
    const std::string_view val = e.at(1).atom();
    int i = 0;
    if (key == "t") {
      if (!AtomToDouble(val, &out->game_time_s)) return Bad("GS", "t is not a number");
      have_t = true;
    } else if (key == "pm") {
      out->play_mode = ParsePlayMode(val);
      have_pm = true;
    } else if (key == "unum") {
      if (!AtomToInt(val, &i)) return Bad("GS", "unum is not an integer");
      out->unum = i;
    } else if (key == "team") {
      if (val == "left") out->side = Side::kLeft;
      else if (val == "right") out->side = Side::kRight;
      else return Bad("GS", "team is neither left nor right");
    } else if (key == "sl" || key == "sr") {
      if (!AtomToInt(val, &i)) return Bad("GS", "score is not an integer");
      (key == "sl" ? out->score_left : out->score_right) = i;
    }
  }
  if (!have_t || !have_pm) return Bad("GS", "t or pm missing");
  return Status::Ok();
}

Status DecodePlayer(SexpView p, SeenPlayer* out) {
  out->team.clear();
  out->unum = 0;
  out->parts.clear();
  for (SexpView e = p.at(1); e.valid(); e = e.next()) {
    if (!e.is_list() || e.size() != 2) return Bad("See", "player element is not (key value)");
    const std::string_view key = e.head();
    if (key == "team") {
      if (!e.at(1).is_atom()) return Bad("See", "player team");
      out->team.assign(e.at(1).atom());
    } else if (key == "id") {
      if (!e.at(1).is_atom() || !AtomToInt(e.at(1).atom(), &out->unum)) return Bad("See", "player id");
    } else {
      sim::BodyPartPercept bp;
      if (!ReadPolar(e.at(1), &bp.polar)) return Bad("See", "player body part without (pol d h v)");
      // body parts we do not know are skipped (other robot models)
      if (ParseBodyPart(key, &bp.part)) out->parts.push_back(bp);
    }
  }
  return Status::Ok();
}

// One object of `See`; false when its form is wrong (a missing number, a
// "nan" from the server's line clipping).
bool DecodeSeeObject(SexpView obj, SeeMsg* out) {
  if (!obj.is_list()) return false;
  const std::string_view name = obj.head();
  sim::LandmarkPercept lm;
  if (name == "B") {
    // the ball
    sim::Polar b;
    std::array<std::string_view, 3> raw{};
    if (obj.size() != 2 || !ReadPolar(obj.at(1), &b, &raw)) return false;
    out->ball = b;
    out->ball_raw = raw;
  } else if (ParseLandmark(name, &lm.id)) {
    // flags and goal posts
    if (obj.size() != 2 || !ReadPolar(obj.at(1), &lm.polar)) return false;
    out->landmarks.push_back(lm);
  } else if (name == "P") {
    // players, with their body parts
    if (out->num_players == static_cast<int>(out->players.size())) out->players.emplace_back();
    if (!DecodePlayer(obj, &out->players[static_cast<std::size_t>(out->num_players)]).ok()) return false;
    ++out->num_players;
  } else if (name == "L") {
    // field lines: two end points
    SeenLine l;
    if (obj.size() != 3 || !ReadPolar(obj.at(1), &l.a) || !ReadPolar(obj.at(2), &l.b)) return false;
    out->lines.push_back(l);
  } else {
    // debug elements (mypos, myorien, ballpos) and future objects
    ++out->unknown_objects;
  }
  return true;
}

Status DecodeSee(SexpView see, SeeMsg* out) {
  // Each object stands alone: one that does not decode is counted and
  // skipped, and the rest of the frame is kept. rcssserver3d 0.7.2 sends
  // `(L (pol nan nan nan) ...)` about once per 5000 frames, when its line
  // clipping takes acos of a value just above 1.
  out->Clear();
  for (SexpView obj = see.at(1); obj.valid(); obj = obj.next())
    if (!DecodeSeeObject(obj, out)) ++out->bad_objects;
  return Status::Ok();
}

Status DecodeHear(SexpView h, HearMsg* out) {
  // (hear TEAM TIME self|DIR MSG) since 0.6.8; (hear TIME self|DIR MSG) in 0.6.5
  const int n = h.size();
  if (n != 4 && n != 5) return Bad("hear", "wrong number of elements");
  for (SexpView e = h.at(1); e.valid(); e = e.next())
    if (!e.is_atom()) return Bad("hear", "element is not an atom");
  SexpView e = h.at(1);
  if (n == 5) {
    out->team.assign(e.atom());
    e = e.next();
  } else {
    out->team.clear();
  }
  if (!AtomToDouble(e.atom(), &out->time_s)) return Bad("hear", "time is not a number");
  e = e.next();
  out->self = e.atom() == "self";
  out->direction_deg = 0;
  if (!out->self && !AtomToDouble(e.atom(), &out->direction_deg)) return Bad("hear", "direction is neither self nor a number");
  out->text.assign(e.next().atom());
  return Status::Ok();
}

}  // namespace

std::string_view PlayModeName(ServerPlayMode m) {
  const int i = static_cast<int>(m);
  return i < kNumServerPlayModes ? kPlayModeNames[i] : std::string_view("unknown");
}

ServerPlayMode ParsePlayMode(std::string_view name) {
  for (int i = 0; i < kNumServerPlayModes; ++i)
    if (kPlayModeNames[i] == name) return static_cast<ServerPlayMode>(i);
  return ServerPlayMode::kUnknown;
}

sim::PlayMode ToSimPlayMode(ServerPlayMode m) {
  switch (m) {
    case ServerPlayMode::kBeforeKickOff: return sim::PlayMode::kBeforeKickOff;
    case ServerPlayMode::kKickOffLeft: return sim::PlayMode::kKickOffLeft;
    case ServerPlayMode::kKickOffRight: return sim::PlayMode::kKickOffRight;
    case ServerPlayMode::kPlayOn: return sim::PlayMode::kPlayOn;
    case ServerPlayMode::kGoalLeft: return sim::PlayMode::kGoalLeft;
    case ServerPlayMode::kGoalRight: return sim::PlayMode::kGoalRight;
    case ServerPlayMode::kGameOver: return sim::PlayMode::kGameOver;
    default: return sim::PlayMode::kOther;
  }
}

std::string_view JointName(int joint) {
  return joint >= 0 && joint < kNumJoints ? kJointNames[joint] : std::string_view();
}

int JointIndex(std::string_view name) {
  // hj1 hj2 | raj1..4 laj1..4 | rlj1..7 llj1..7, computed from the name
  if (name.size() == 3 && name[0] == 'h' && name[1] == 'j' && (name[2] == '1' || name[2] == '2')) return name[2] - '1';
  if (name.size() != 4 || name[2] != 'j' || (name[0] != 'r' && name[0] != 'l')) return -1;
  const int k = name[3] - '1';
  const bool left = name[0] == 'l';
  if (name[1] == 'a' && k >= 0 && k < 4) return 2 + (left ? 4 : 0) + k;
  if (name[1] == 'l' && k >= 0 && k < 7) return 10 + (left ? 7 : 0) + k;
  return -1;
}

std::string_view FootName(int foot) { return foot >= 0 && foot < kNumFeet ? kFootNames[foot] : std::string_view(); }

void SeeMsg::Clear() {
  ball.reset();
  ball_raw = {};
  landmarks.clear();
  num_players = 0;
  lines.clear();
  unknown_objects = 0;
  bad_objects = 0;
}

void AgentMessage::Clear() {
  now_s.reset();
  now_raw = {};
  game_state.reset();
  gyro_dps.reset();
  acc_mps2.reset();
  joint_deg.fill(0);
  joints_present = 0;
  feet.fill(FootForce{});
  has_see = false;
  see.Clear();
  num_hear = 0;
  unknown_predicates = 0;
}

Status DecodeAgentMessage(std::string_view text, SexpDoc* doc, AgentMessage* out) {
  out->Clear();
  KA_RETURN_IF_ERROR(doc->Parse(text));
  for (SexpView p = doc->root(); p.valid(); p = p.next()) {
    const std::string_view name = p.head();
    if (name == "HJ") {
      // hinge joints: (HJ (n raj1) (ax 31.72)), the most frequent predicate
      double ax = 0;
      if (!ReadNumbers(p.find("ax"), &ax, 1)) return Bad("HJ", "no (ax angle)");
      const int j = JointIndex(ReadName(p));
      if (j < 0) {
        ++out->unknown_predicates;
        continue;
      }
      out->joint_deg[static_cast<std::size_t>(j)] = ax;
      out->joints_present |= 1u << j;
    } else if (name == "time") {
      double t = 0;
      const SexpView now = p.find("now");
      if (!ReadNumbers(now, &t, 1)) return Bad("time", "no (now T)");
      out->now_s = t;
      out->now_raw = now.at(1).atom();
    } else if (name == "GS") {
      GameStateMsg gs;
      KA_RETURN_IF_ERROR(DecodeGameState(p, &gs));
      out->game_state = gs;
    } else if (name == "GYR") {
      Vec3 v;
      if (!ReadVec3(p, "rt", &v)) return Bad("GYR", "no (rt x y z)");
      out->gyro_dps = v;
    } else if (name == "ACC") {
      Vec3 v;
      if (!ReadVec3(p, "a", &v)) return Bad("ACC", "no (a x y z)");
      out->acc_mps2 = v;
    } else if (name == "FRP") {
      // foot pressure: (FRP (n lf) (c x y z) (f x y z))
      FootForce f;
      if (!ReadVec3(p, "c", &f.contact_m) || !ReadVec3(p, "f", &f.force_n)) return Bad("FRP", "no (c x y z) (f x y z)");
      const std::string_view foot = ReadName(p);
      int k = -1;
      for (int i = 0; i < kNumFeet; ++i)
        if (kFootNames[i] == foot) k = i;
      if (k < 0) {
        ++out->unknown_predicates;
        continue;
      }
      f.present = true;
      out->feet[static_cast<std::size_t>(k)] = f;
    } else if (name == "See") {
      KA_RETURN_IF_ERROR(DecodeSee(p, &out->see));
      out->has_see = true;
    } else if (name == "hear") {
      if (out->num_hear == static_cast<int>(out->hear.size())) out->hear.emplace_back();
      KA_RETURN_IF_ERROR(DecodeHear(p, &out->hear[static_cast<std::size_t>(out->num_hear)]));
      ++out->num_hear;
    } else if (!p.is_list() || name.empty()) {
      return Status::Error("malformed message: a top-level element is not a named predicate");
    } else {
      ++out->unknown_predicates;
    }
  }
  return Status::Ok();
}

}  // namespace ka::simspark
