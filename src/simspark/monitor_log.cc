#include "simspark/monitor_log.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "simspark/effectors.h"
#include "simspark/monitor.h"

namespace ka::simspark {

namespace {

// One node of the scene graph as the server sends it.
struct Node {
  enum Kind { kTransform, kMesh, kPrimitive, kLight } kind = kTransform;
  std::string attrs;     // what follows the type in a full frame (meshes, lights)
  Matrix4 m{};           // local matrix (transforms)
  bool dynamic = false;  // a transform that may move: diffs carry its SLT when it changed
  std::vector<Node> kids;
};

Node Transform(const Matrix4& m, std::vector<Node> kids = {}, bool dynamic = false) {
  Node n;
  n.m = m;
  n.kids = std::move(kids);
  n.dynamic = dynamic;
  return n;
}
Node Leaf(Node::Kind kind, std::string attrs) {
  Node n;
  n.kind = kind;
  n.attrs = std::move(attrs);
  return n;
}

Matrix4 Translate(double x, double y, double z) { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1}; }
Matrix4 RotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}
Matrix4 RotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1};
}
Matrix4 RotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1};
}
// the rotation that turns the server's .obj meshes (y up) into the field frame (z up)
constexpr Matrix4 kMeshRotation = {-1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1};
constexpr Matrix4 kGoalMeshRotation = {0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 1};
// the Nao's body axes (x right, y forward) in our walking frame (x forward, y left)
constexpr Matrix4 kNaoAxes = {0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

std::string Slt(const Matrix4& m) {
  std::string s = "(SLT";
  for (double v : m) s += " " + FormatMonitorNumber(v);
  return s + ")";
}

// A limb of the standing Nao: its transform's offset from the torso centre
// in the torso frame (x right, y forward, z up) and what hangs in it: a
// mesh (with its materials; "%s" is the side's, "#" the number's) or a joint
// sphere. Offsets of nao.rsg in the standing pose, as rcssserver3d 0.7.2
// recorded them (testdata/simspark/pair_monitor.txt).
struct Limb {
  double x, y, z;
  const char* mesh;       // models/<mesh>.obj, or null for a joint sphere
  const char* scale;      // sSc
  const char* materials;  // after the side's material
};
constexpr Limb kLimbs[] = {
    {0.098, 0, 0.075, nullptr, nullptr, "matYellow"},
    {0.108, 0.02, 0.075, "rupperarm0", "0.07", "matType0 naowhite"},
    {0.098, 0.09, 0.084, nullptr, nullptr, "matYellow"},
    {0.098, 0.14, 0.084, "rlowerarm", "0.05", "naowhite"},
    {-0.098, 0, 0.075, nullptr, nullptr, "matYellow"},
    {-0.108, 0.02, 0.075, "lupperarm0", "0.07", "matType0 naowhite"},
    {-0.098, 0.09, 0.084, nullptr, nullptr, "matYellow"},
    {-0.098, 0.14, 0.084, "llowerarm", "0.05", "naowhite"},
    {0.055, -0.01, -0.115, nullptr, nullptr, "matYellow"},
    {0.055, -0.01, -0.115, nullptr, nullptr, "matYellow"},
    {0.055, 0, -0.155, "rthigh", "0.07", "naowhite"},  // carries the number as well
    {0.055, 0.005, -0.2799, "rshank0", "0.08", "matType0 naowhite"},
    {0.055, -0.005, -0.3349, nullptr, nullptr, "matRed"},
    {0.055, 0.025, -0.3749, "rfoot", "0.08", "naowhite"},
    {-0.055, -0.01, -0.115, nullptr, nullptr, "matYellow"},
    {-0.055, -0.01, -0.115, nullptr, nullptr, "matYellow"},
    {-0.055, 0, -0.155, "lthigh", "0.07", "naowhite"},
    {-0.055, 0.005, -0.2799, "lshank0", "0.08", "matType0 naowhite"},
    {-0.055, -0.005, -0.3349, nullptr, nullptr, "matRed"},
    {-0.055, 0.025, -0.3749, "lfoot", "0.08", "naowhite"},
};
constexpr double kNeckZ = 0.09, kHeadZ = 0.065;  // m, above the torso centre and the neck (naoneckhead.rsg)
constexpr double kLyingHeightM = 0.1;            // m, torso centre of a robot lying on its side, ours

std::string Mesh(const std::string& model, const std::string& scale, const std::string& materials) {
  return "(setVisible 1) (load models/" + model + ".obj) (sSc " + scale + " " + scale + " " + scale +
         ")(resetMaterials " + materials + ")";
}
std::string Sphere(const char* material) {
  return std::string("(setVisible 1) (load StdUnitSphere) (sSc 0.01 0.01 0.01) (sMat ") + material + ")";
}

Node RobotNode(const MonitorRobotState& r) {
  const std::string side = r.side == Side::kRight ? "matRight" : "matLeft";
  const std::string num = "matNum" + std::to_string(r.unum);
  // the torso in the field frame: walking frame, sway, lying on its side, then the Nao's axes
  Matrix4 torso = Multiply(Translate(r.pose.p.x, r.pose.p.y, r.lying ? kLyingHeightM : r.torso_height_m),
                           Multiply(RotZ(r.pose.theta + r.torso.yaw_rad),
                                    Multiply(RotY(r.torso.pitch_rad), RotX(r.torso.roll_rad))));
  if (r.lying) torso = Multiply(torso, RotX(kPi / 2));
  torso = Multiply(torso, kNaoAxes);
  const Matrix4 neck = Multiply(torso, Multiply(Translate(0, 0, kNeckZ), RotZ(r.neck_yaw_rad)));
  const Matrix4 head = Multiply(neck, Multiply(Translate(0, 0, kHeadZ), RotX(r.neck_pitch_rad)));

  std::vector<Node> parts;
  parts.push_back(Transform(
      torso,
      {Transform(kMeshRotation,
                 {Leaf(Node::kMesh, Mesh("naobody0", "0.1", num + " " + side + " matType0 naowhite"))}),
       Transform(IdentityMatrix(),
                 {Leaf(Node::kPrimitive, "(setVisible 0) (setTransparent) (load StdUnitCylinder 1 1) (sSc 0.2 0.2 "
                                         "0.02) (sMat matSelect)")})},
      true));
  parts.push_back(Transform(
      neck, {Leaf(Node::kPrimitive, "(setVisible 1) (load StdCapsule 0.015 0.08) (sSc 1 1 1) (sMat matDarkGrey)")},
      true));
  parts.push_back(Transform(
      head, {Transform(kMeshRotation, {Leaf(Node::kMesh, Mesh("naohead", "0.1", side + " naoblack naogrey naowhite"))})},
      true));
  for (const Limb& l : kLimbs) {
    const Matrix4 m = Multiply(torso, Translate(l.x, l.y, l.z));
    if (!l.mesh) {
      parts.push_back(Transform(m, {Leaf(Node::kPrimitive, Sphere(l.materials))}, true));
      continue;
    }
    const std::string name = l.mesh;
    const std::string mats = (name == "rthigh" ? num + " " : std::string()) + side + " " + l.materials;
    parts.push_back(Transform(m, {Leaf(Node::kMesh, Mesh(name, l.scale, mats))}, true));
  }
  return Transform(IdentityMatrix(), std::move(parts));
}

// One goal: the net's mesh and the server's six (empty) collider transforms.
Node GoalNode(const MonitorLogParams& p, bool right) {
  const double half_w = p.goal_width_m / 2 + 0.02, d = p.goal_depth_m / 2, h = p.goal_height_m / 2;
  const Matrix4 at = Multiply(Translate((right ? 1 : -1) * (p.field_length_m / 2 + d), 0, h), RotZ(right ? kPi : 0));
  const std::string mesh = right ? "(setVisible 1) (setTransparent) (load models/rightsoccergoal.obj) (sSc 2.18 0.88 "
                                   "0.68)(resetMaterials naogoalnet sky-blue)"
                                 : "(setVisible 1) (setTransparent) (load models/leftsoccergoal.obj) (sSc 2.18 0.88 "
                                   "0.68)(resetMaterials naogoalnet yellow)";
  return Transform(at, {Transform(Multiply(Translate(d, 0, -h), kGoalMeshRotation), {Leaf(Node::kMesh, mesh)}),
                        Transform(Translate(0, -half_w, 0)), Transform(Translate(0, half_w, 0)),
                        Transform(Translate(-0.28, 0, 0)), Transform(Translate(0, 0, h + 0.02)),
                        Transform(Translate(d, half_w - 0.02, h)), Transform(Translate(d, -half_w + 0.02, h))});
}

std::vector<Node> Scene(const MonitorLogParams& p, const MonitorFrame& f) {
  const double hx = p.field_length_m / 2, hy = p.field_width_m / 2;
  std::vector<Node> s;
  s.push_back(Transform(Translate(-10, 10, 10), {Leaf(Node::kLight, "(setDiffuse 1 1 1 1) (setAmbient 0.8 0.8 0.8 1) "
                                                                    "(setSpecular 0.1 0.1 0.1 1)")}));
  s.push_back(Transform(Translate(10, -10, 10), {Leaf(Node::kLight, "(setDiffuse 1 1 1 1) (setAmbient 0 0 0 1) "
                                                                    "(setSpecular 0.1 0.1 0.1 1)")}));
  s.push_back(Transform(kMeshRotation, {Leaf(Node::kMesh, "(setVisible 1) (load models/naosoccerfield.obj) (sSc " +
                                                               FormatMonitorNumber(p.field_length_m / 12) + " 1 " +
                                                               FormatMonitorNumber(p.field_width_m / 8) +
                                                               ")(resetMaterials None_rcs-naofield.png)")}));
  s.push_back(Transform(kMeshRotation, {Leaf(Node::kMesh, "(setVisible 1) (load models/skybox.obj) (sSc 10 10 10)"
                                                          "(resetMaterials Material_skyrender_0001.tif)")}));
  s.push_back(GoalNode(p, false));
  s.push_back(GoalNode(p, true));
  // the corner flags
  s.push_back(Transform(Translate(-hx, hy, 0)));
  s.push_back(Transform(Translate(-hx, -hy, 0)));
  s.push_back(Transform(Translate(hx, hy, 0)));
  s.push_back(Transform(Translate(hx, -hy, 0)));
  const std::string r = FormatMonitorNumber(p.ball_radius_m);
  s.push_back(Transform(Translate(f.ball_m.x, f.ball_m.y, f.ball_m.z),
                        {Leaf(Node::kMesh, "(setVisible 1) (load models/soccerball.obj) (sSc " + r + " " + r + " " + r +
                                               ")(resetMaterials soccerball_rcs-soccerball.png)")},
                        true));
  for (const MonitorRobotState& rs : f.robots) s.push_back(RobotNode(rs));
  return s;
}

const char* KindName(Node::Kind k) {
  switch (k) {
    case Node::kMesh: return "StaticMesh";
    case Node::kPrimitive: return "SMN";
    case Node::kLight: return "Light";
    case Node::kTransform: break;
  }
  return "TRF";
}

// full frame: every node with its type and attributes
void WriteFull(const Node& n, std::vector<std::string>* slts, std::string* out) {
  *out += "(nd ";
  *out += KindName(n.kind);
  if (n.kind == Node::kTransform) {
    std::string slt = Slt(n.m);
    *out += " " + slt;
    if (n.dynamic) slts->push_back(std::move(slt));
  } else {
    *out += " " + n.attrs;
  }
  for (const Node& k : n.kids) WriteFull(k, slts, out);
  *out += ")";
}

// diff: bare nodes, a transform's SLT where it changed; leaves name their type as the server does
void WriteDiff(const Node& n, std::vector<std::string>* last, std::size_t* dyn, std::string* out) {
  *out += "(nd";
  if (n.kind == Node::kMesh || n.kind == Node::kPrimitive) *out += std::string(" ") + KindName(n.kind);
  if (n.dynamic) {
    std::string slt = Slt(n.m);
    std::string& prev = (*last)[(*dyn)++];
    if (slt != prev) {
      *out += " " + slt;
      prev = std::move(slt);
    }
  }
  for (const Node& k : n.kids) WriteDiff(k, last, dyn, out);
  *out += ")";
}

}  // namespace

std::string BeliefsPath(const std::string& log_path) {
  std::string p = log_path;
  for (const std::string_view suffix : {".gz", ".log"})
    if (p.size() > suffix.size() && p.compare(p.size() - suffix.size(), suffix.size(), suffix) == 0)
      p.resize(p.size() - suffix.size());
  return p + ".beliefs.csv";
}

std::string MonitorLogDigest(std::string_view log_text) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64: offset basis, prime
  for (const char c : log_text) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string FormatMonitorNumber(double v) {
  if (!std::isfinite(v) || std::abs(v) < 1e-12) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string MonitorLogWriter::Message(const MonitorFrame& f) {
  std::vector<std::pair<Side, int>> robots;
  for (const auto& r : f.robots) robots.emplace_back(r.side, r.unum);
  if (robots != robots_) full_next_ = true;
  const std::vector<Node> scene = Scene(p_, f);
  const std::string time = "(time " + FormatNumber(f.time_s, 3) + ")";
  const std::string mode = "(play_mode " + std::to_string(static_cast<int>(f.play_mode)) + ")";
  std::string out;
  if (full_next_) {
    // the game-state predicates, in the server's order
    const auto n = [](double v) { return FormatMonitorNumber(v); };
    out = "((FieldLength " + n(p_.field_length_m) + ")(FieldWidth " + n(p_.field_width_m) +
          ")(FieldHeight 40)(GoalWidth " + n(p_.goal_width_m) + ")(GoalDepth " + n(p_.goal_depth_m) +
          ")(GoalHeight " + n(p_.goal_height_m) + ")(BorderSize 0)(FreeKickDistance 2)(WaitBeforeKickOff 30)" +
          "(AgentRadius 0.4)(BallRadius " + n(p_.ball_radius_m) + ")(BallMass " + n(p_.ball_mass_kg) +
          ")(RuleGoalPauseTime 3)(RuleKickInPauseTime 1)(RuleHalfTime 300)(play_modes";
    for (int m = 0; m < kNumServerPlayModes; ++m) out += " " + std::string(PlayModeName(static_cast<ServerPlayMode>(m)));
    out += ")" + time + "(team_left " + p_.team_left + ")(team_right " + p_.team_right + ")(half 1)(score_left " +
           std::to_string(f.score_left) + ")(score_right " + std::to_string(f.score_right) + ")" + mode +
           ")(RSG 0 1)(";
    last_slt_.clear();
    for (const Node& nd : scene) WriteFull(nd, &last_slt_, &out);
    out += ")";
    full_next_ = false;
    robots_ = std::move(robots);
  } else {
    out = "(" + time;
    if (f.play_mode != last_mode_) out += mode;
    if (f.score_left != last_score_left_) out += "(score_left " + std::to_string(f.score_left) + ")";
    if (f.score_right != last_score_right_) out += "(score_right " + std::to_string(f.score_right) + ")";
    out += ")(RDS 0 1)(";
    std::size_t dyn = 0;
    for (const Node& nd : scene) WriteDiff(nd, &last_slt_, &dyn, &out);
    out += ")";
  }
  last_mode_ = f.play_mode;
  last_score_left_ = f.score_left;
  last_score_right_ = f.score_right;
  return out;
}

}  // namespace ka::simspark
