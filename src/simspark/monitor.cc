#include "simspark/monitor.h"

#include <cmath>
#include <iterator>
#include <string>
#include <utility>

#include "simspark/effectors.h"

namespace ka::simspark {

namespace {

Status Bad(std::string_view what) { return Status::Error("bad monitor message: " + std::string(what)); }

bool IsNode(SexpView v) { return v.is_list() && v.head() == "nd"; }

std::string_view SideWord(Side s) { return s == Side::kRight ? "Right" : "Left"; }

// materials of a mesh: team side and uniform number
// "models/lfoot.obj" -> "lfoot"
std::string MeshName(std::string_view model) {
  std::string_view name = model.substr(7);
  if (name.size() > 4 && name.substr(name.size() - 4) == ".obj") name.remove_suffix(4);
  return std::string(name);
}

void ReadMaterials(SexpView mesh, Side* side, int* unum) {
  const SexpView mats = mesh.find("resetMaterials");
  for (SexpView a = mats.at(1); a.valid(); a = a.next()) {
    const std::string_view m = a.atom();
    if (m == "matLeft") *side = Side::kLeft;
    if (m == "matRight") *side = Side::kRight;
    int n = 0;
    if (m.size() > 6 && m.substr(0, 6) == "matNum" && AtomToInt(m.substr(6), &n)) *unum = n;
  }
}

}  // namespace

Matrix4 IdentityMatrix() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Matrix4 Multiply(const Matrix4& a, const Matrix4& b) {
  // column-major: (a*b)[c*4+r] = sum_k a[k*4+r] * b[c*4+k]
  Matrix4 out{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[static_cast<std::size_t>(k * 4 + r)] * b[static_cast<std::size_t>(c * 4 + k)];
      out[static_cast<std::size_t>(c * 4 + r)] = s;
    }
  return out;
}

Status MonitorScene::Apply(std::string_view message) {
  KA_RETURN_IF_ERROR(doc_.Parse(message));
  // (header)(RSG|RDS 0 1)(scene); the scene part may be missing in a header-only message
  const SexpView header = doc_.root();
  if (!header.is_list()) return Bad("no header");
  ApplyFouls(header);
  const SexpView kind = header.next();
  const SexpView scene = kind.next();
  if (kind.valid()) {
    if (!scene.is_list() || scene.next().valid()) return Bad("expected (header)(RSG|RDS ..)(scene)");
    if (kind.head() == "RSG") {
      KA_RETURN_IF_ERROR(ApplyFull(scene));
      ++full_frames_;
    } else if (kind.head() == "RDS") {
      if (!has_scene()) return Bad("a delta frame before any full frame");
      KA_RETURN_IF_ERROR(ApplyDelta(scene));
      ++delta_frames_;
    } else {
      return Bad("the second element is neither RSG nor RDS");
    }
  }
  ApplyHeader(header);
  return Status::Ok();
}

std::string FoulTypeName(int type) {
  static const char* const kNames[] = {"crowding", "touching", "illegal_defence", "illegal_attack",
                                       "incapable", "kick_off", "charging", "self_collision"};
  if (type >= 0 && type < static_cast<int>(std::size(kNames))) return kNames[type];
  return "type_" + std::to_string(type);
}

void MonitorScene::ApplyFouls(SexpView header) {
  // the message's clock, for repeats
  double t = time_s_;
  for (SexpView e = header.first(); e.valid(); e = e.next())
    if (e.is_list() && e.size() == 2 && e.head() == "time" && e.at(1).is_atom()) AtomToDouble(e.at(1).atom(), &t);
  for (SexpView e = header.first(); e.valid(); e = e.next()) {
    if (!e.is_list() || e.size() != 5 || e.head() != "foul") continue;
    int v[4];
    bool ok = true;
    for (int k = 0; k < 4; ++k) ok = ok && e.at(k + 1).is_atom() && AtomToInt(e.at(k + 1).atom(), &v[k]);
    // each foul once: the index only grows
    if (!ok || (!fouls_.empty() && v[0] <= fouls_.back().index)) continue;
    MonitorFoul f{v[0], v[1], v[2] == 1 ? Side::kLeft : v[2] == 2 ? Side::kRight : Side::kNone, v[3], t, false};
    // the same robot held up for the same foul: the newest earlier record of it
    for (auto it = fouls_.rbegin(); it != fouls_.rend(); ++it)
      if (it->side == f.side && it->unum == f.unum) {
        f.repeat = it->type == f.type && std::abs(t - it->time_s) <= kFoulRepeatS;
        break;
      }
    fouls_.push_back(f);
  }
}

void MonitorScene::ApplyHeader(SexpView header) {
  for (SexpView e = header.first(); e.valid(); e = e.next()) {
    if (!e.is_list() || e.size() != 2 || !e.at(1).is_atom()) continue;
    const std::string_view key = e.head();
    const std::string_view val = e.at(1).atom();
    double t = 0;
    int i = 0;
    if (key == "time" && AtomToDouble(val, &t)) time_s_ = t;
    else if (key == "play_mode" && AtomToInt(val, &i)) play_mode_ = i;
    else if (key == "team_left") team_left_.assign(val);
    else if (key == "team_right") team_right_.assign(val);
  }
}

Status MonitorScene::ApplyFull(SexpView scene) {
  std::vector<Node> nodes;
  std::int32_t ball = -1;
  std::vector<RobotRef> robots;
  nodes.push_back(Node{});  // the scene root
  nodes[0].has_matrix = false;

  // pre-order walk with an explicit stack of (node list cursor, parent)
  struct Frame {
    SexpView cursor;
    std::int32_t parent;
    std::int32_t last_child;
  };
  std::vector<Frame> stack;
  stack.push_back({scene.first(), 0, -1});
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (!f.cursor.valid()) {
      stack.pop_back();
      continue;
    }
    const SexpView nd = f.cursor;
    f.cursor = f.cursor.next();
    if (!IsNode(nd)) continue;  // attributes of the parent
    // link the node
    const auto idx = static_cast<std::int32_t>(nodes.size());
    Node n;
    n.parent = f.parent;
    nodes.push_back(n);
    if (f.last_child < 0) nodes[static_cast<std::size_t>(f.parent)].first_child = idx;
    else nodes[static_cast<std::size_t>(f.last_child)].next = idx;
    f.last_child = idx;
    // its transform and mesh
    const SexpView slt = nd.find("SLT");
    if (slt.valid()) {
      Node& me = nodes.back();
      if (!ReadNumbers(slt, me.m.data(), 16)) return Bad("SLT without 16 numbers");
      me.has_matrix = true;
    }
    const SexpView load = nd.find("load");
    if (load.valid() && load.at(1).is_atom()) {
      const std::string_view model = load.at(1).atom();
      if (model == "models/soccerball.obj") {
        ball = idx;
      } else if (model.substr(0, 14) == "models/naobody") {
        // the body mesh sits in a mesh-rotation transform inside the torso transform
        RobotRef r;
        const std::int32_t p = nodes[static_cast<std::size_t>(idx)].parent;
        r.torso = p > 0 ? nodes[static_cast<std::size_t>(p)].parent : -1;
        if (r.torso <= 0) r.torso = p;
        ReadMaterials(nd, &r.side, &r.unum);
        r.parts.emplace_back(MeshName(model), idx);
        robots.push_back(r);
      } else if (!robots.empty() && model.substr(0, 7) == "models/") {
        // a robot's limbs follow its body mesh in the scene: they belong to the latest robot
        robots.back().parts.emplace_back(MeshName(model), idx);
        // the head mesh sits in a mesh-rotation transform inside the head transform, as the body's
        const std::int32_t p = nodes[static_cast<std::size_t>(idx)].parent;
        if (model == "models/naohead.obj" && p > 0) robots.back().head = nodes[static_cast<std::size_t>(p)].parent;
      }
    }
    // descend into the node's own children
    stack.push_back({nd.at(1), idx, -1});
  }
  nodes_ = std::move(nodes);
  ball_ = ball;
  robots_ = std::move(robots);
  return Status::Ok();
}

Status MonitorScene::ApplyDelta(SexpView scene) {
  // walk the delta and the stored tree in step; collect the new matrices
  // first so that a mismatch leaves the scene untouched
  std::vector<std::pair<std::int32_t, Matrix4>> updates;
  struct Frame {
    SexpView cursor;
    std::int32_t node;  // next stored node to match
  };
  std::vector<Frame> stack;
  stack.push_back({scene.first(), nodes_[0].first_child});
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (!f.cursor.valid()) {
      stack.pop_back();
      continue;
    }
    const SexpView nd = f.cursor;
    f.cursor = f.cursor.next();
    if (!IsNode(nd)) continue;
    if (f.node < 0) return Bad("delta has more nodes than the full frame");
    const std::int32_t idx = f.node;
    f.node = nodes_[static_cast<std::size_t>(idx)].next;
    const SexpView slt = nd.find("SLT");
    if (slt.valid()) {
      Matrix4 m{};
      if (!ReadNumbers(slt, m.data(), 16)) return Bad("SLT without 16 numbers");
      updates.emplace_back(idx, m);
    }
    stack.push_back({nd.at(1), nodes_[static_cast<std::size_t>(idx)].first_child});
  }
  for (const auto& [idx, m] : updates) {
    Node& n = nodes_[static_cast<std::size_t>(idx)];
    n.m = m;
    n.has_matrix = true;
  }
  return Status::Ok();
}

Matrix4 MonitorScene::WorldMatrix(std::int32_t node) const {
  // product of the local matrices from the root down to the node
  Matrix4 w = IdentityMatrix();
  for (std::int32_t i = node; i > 0; i = nodes_[static_cast<std::size_t>(i)].parent) {
    const Node& n = nodes_[static_cast<std::size_t>(i)];
    if (n.has_matrix) w = Multiply(n.m, w);
  }
  return w;
}

std::optional<Vec3> MonitorScene::Ball() const {
  if (ball_ < 0) return std::nullopt;
  return Translation(WorldMatrix(ball_));
}

std::vector<RobotTruth> MonitorScene::Robots() const {
  std::vector<RobotTruth> out;
  for (const RobotRef& r : robots_) {
    if (r.torso < 0) continue;
    const Matrix4 w = WorldMatrix(r.torso);
    RobotTruth t;
    t.side = r.side;
    t.unum = r.unum;
    t.torso_m = Translation(w);
    // the Nao's forward axis is its local +Y: the matrix's second column
    t.pose = {{t.torso_m.x, t.torso_m.y}, Atan2(w[5], w[4])};
    t.up = {w[8], w[9], w[10]};
    t.forward = {w[4], w[5], w[6]};
    if (r.head > 0) {
      const Matrix4 h = WorldMatrix(r.head);
      t.has_head = true;
      t.head_forward = {h[4], h[5], h[6]};
      t.head_up = {h[8], h[9], h[10]};
      t.head_m = Translation(h);
    }
    out.push_back(t);
  }
  return out;
}

std::optional<RobotTruth> MonitorScene::Robot(Side side, int unum) const {
  for (const RobotTruth& r : Robots())
    if (r.side == side && r.unum == unum) return r;
  return std::nullopt;
}

std::vector<BodyPartTruth> MonitorScene::BodyParts(Side side, int unum) const {
  std::vector<BodyPartTruth> out;
  for (const RobotRef& r : robots_) {
    if (r.side != side || r.unum != unum) continue;
    for (const auto& [name, node] : r.parts) out.push_back({name, Translation(WorldMatrix(node))});
    break;
  }
  return out;
}

std::string TrainerKickOff(Side side) { return "(kickOff " + std::string(SideWord(side)) + ")"; }

Result<std::string> TrainerPlayMode(ServerPlayMode mode) {
  if (mode == ServerPlayMode::kUnknown) return Status::Error("unknown play mode");
  return "(playMode " + std::string(PlayModeName(mode)) + ")";
}

std::string TrainerDropBall() { return "(dropBall)"; }

std::string TrainerBall(Vec3 p, Vec3 v) {
  return "(ball (pos " + FormatNumber(p.x, 4) + " " + FormatNumber(p.y, 4) + " " + FormatNumber(p.z, 4) + ") (vel " +
         FormatNumber(v.x, 4) + " " + FormatNumber(v.y, 4) + " " + FormatNumber(v.z, 4) + "))";
}

Result<std::string> TrainerAgent(Side side, int unum, Vec3 p, double dir_deg) {
  if (side == Side::kNone) return Status::Error("agent placement needs a team side");
  if (unum < 1 || unum > 11) return Status::Error("agent placement needs a uniform number 1..11");
  return "(agent (team " + std::string(SideWord(side)) + ")(unum " + std::to_string(unum) + ")(move " +
         FormatNumber(p.x, 4) + " " + FormatNumber(p.y, 4) + " " + FormatNumber(p.z, 4) + " " +
         FormatNumber(dir_deg, 3) + "))";
}

Result<std::string> TrainerAgentHeading(Side side, int unum, Vec3 pos_m, double heading_rad) {
  return TrainerAgent(side, unum, pos_m, heading_rad * kRadToDeg - 90.0);
}

std::string TrainerRequestFullState() { return "(reqfullstate)"; }

}  // namespace ka::simspark
