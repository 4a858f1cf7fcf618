#include "simspark/monitor_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "simspark/fixtures_for_test.h"
#include "simspark/monitor.h"
#include "simspark/sexp.h"

namespace ka::simspark {
namespace {

using testing::ReadFixture;

// Frame i of a made-up 3 vs 1 game: everything moves, one robot falls.
MonitorFrame Frame(int i) {
  MonitorFrame f;
  const double t = 0.04 * i;
  f.time_s = t;
  f.ball_m = {2.5 * std::sin(0.7 * t), -1.7 * std::cos(0.3 * t), 0.042 + 0.3 * std::abs(std::sin(2 * t))};
  for (int k = 0; k < 4; ++k) {
    MonitorRobotState r;
    r.side = k < 3 ? Side::kLeft : Side::kRight;
    r.unum = k < 3 ? k + 1 : 1;
    r.pose = Pose2{Vec2{-2.0 + k + 0.4 * std::sin(t + k), 1.1 * std::cos(0.5 * t + k)}, NormalizeAngle(0.9 * t + 2.0 * k)};
    r.torso = {0.02 * std::sin(5 * t), 0.03 * std::cos(4 * t), 0.01 * k};
    r.neck_yaw_rad = 1.2 * std::sin(0.8 * t + k);
    r.neck_pitch_rad = -0.3 * std::cos(t);
    r.lying = k == 2 && i >= 40 && i < 60;
    f.robots.push_back(r);
  }
  return f;
}

// Agrees to the 6 significant digits the format prints.
void ExpectClose(double got, double want, const std::string& what) {
  EXPECT_LE(std::abs(got - want), 1e-5 * std::max(1.0, std::abs(want))) << what << ": " << got << " vs " << want;
}

TEST(MonitorLog, RoundTripThroughTheParser) {
  MonitorLogWriter w({});
  MonitorScene scene;
  for (int i = 0; i < 100; ++i) {
    const MonitorFrame f = Frame(i);
    const std::string msg = w.Message(f);
    ASSERT_TRUE(scene.Apply(msg).ok()) << "frame " << i;
    ExpectClose(scene.time_s(), f.time_s, "time");
    const auto ball = scene.Ball();
    ASSERT_TRUE(ball.has_value());
    ExpectClose(ball->x, f.ball_m.x, "ball x");
    ExpectClose(ball->y, f.ball_m.y, "ball y");
    ExpectClose(ball->z, f.ball_m.z, "ball z");
    const auto robots = scene.Robots();
    ASSERT_EQ(robots.size(), f.robots.size());
    for (std::size_t k = 0; k < robots.size(); ++k) {
      const MonitorRobotState& want = f.robots[k];
      EXPECT_EQ(robots[k].side, want.side);
      EXPECT_EQ(robots[k].unum, want.unum);
      ExpectClose(robots[k].pose.p.x, want.pose.p.x, "robot x");
      ExpectClose(robots[k].pose.p.y, want.pose.p.y, "robot y");
      // the heading of the forward axis: the walking frame's turned by the sway's yaw
      EXPECT_NEAR(NormalizeAngle(robots[k].pose.theta - want.pose.theta - want.torso.yaw_rad), 0, 1e-4) << "frame " << i;
      ExpectClose(robots[k].torso_m.z, want.lying ? 0.1 : want.torso_height_m, "torso z");
      ASSERT_TRUE(robots[k].has_head);
      if (!want.lying) {
        const double head_yaw = std::atan2(robots[k].head_forward.y, robots[k].head_forward.x);
        EXPECT_NEAR(NormalizeAngle(head_yaw - want.pose.theta - want.torso.yaw_rad - want.neck_yaw_rad), 0, 0.05);
      }
    }
  }
  EXPECT_EQ(scene.full_frames(), 1);
  EXPECT_EQ(scene.delta_frames(), 99);
}

TEST(MonitorLog, FullFrameWhenRobotsChangeOrOnRestart) {
  MonitorLogWriter w({});
  MonitorFrame f = Frame(0);
  EXPECT_NE(w.Message(f).find("(RSG 0 1)"), std::string::npos);
  EXPECT_NE(w.Message(f).find("(RDS 0 1)"), std::string::npos);
  f.robots.pop_back();
  EXPECT_NE(w.Message(f).find("(RSG 0 1)"), std::string::npos);
  w.Restart();
  EXPECT_NE(w.Message(f).find("(RSG 0 1)"), std::string::npos);
}

TEST(MonitorLog, DiffCarriesOnlyWhatChangedAndTimeAlways) {
  MonitorLogWriter w({});
  const MonitorFrame f = Frame(3);
  w.Message(f);
  const std::string same = w.Message(f);
  EXPECT_EQ(same.rfind("((time 0.12))(RDS 0 1)(", 0), 0u) << same.substr(0, 60);
  EXPECT_EQ(same.find("SLT"), std::string::npos);
  MonitorFrame g = f;
  g.play_mode = ServerPlayMode::kGameOver;
  g.ball_m.x += 1;
  const std::string d = w.Message(g);
  EXPECT_NE(d.find("(play_mode 12)"), std::string::npos);
  EXPECT_EQ(d.find("SLT"), d.rfind("SLT"));  // the ball's transform alone
}

// The keys of a message's game-state predicates, in order.
std::vector<std::string> HeaderKeys(const std::string& msg) {
  SexpDoc doc;
  EXPECT_TRUE(doc.Parse(msg).ok());
  std::vector<std::string> keys;
  for (SexpView e = doc.root().first(); e.valid(); e = e.next()) keys.emplace_back(e.head());
  return keys;
}

// One line per node of a subtree: depth, type, model and materials, with
// the side and number generalised; `bare` for a diff's nodes.
void Signature(SexpView nd, int depth, std::vector<std::string>* out) {
  std::ostringstream s;
  s << depth;
  const SexpView type = nd.at(1);
  if (type.is_atom()) s << " " << type.atom();
  const SexpView load = nd.find("load");
  if (load.valid()) s << " " << load.at(1).atom();
  for (const char* key : {"resetMaterials", "sMat"}) {
    const SexpView mats = nd.find(key);
    for (SexpView a = mats.at(1); a.valid(); a = a.next()) {
      std::string m(a.atom());
      if (m == "matLeft" || m == "matRight") m = "matSide";
      if (m.rfind("matNum", 0) == 0) m = "matNum";
      s << " " << m;
    }
  }
  for (const char* key : {"sSc", "setVisible"}) {
    const SexpView v = nd.find(key);
    if (v.valid()) {
      s << " " << key;
      for (SexpView a = v.at(1); a.valid(); a = a.next()) s << " " << a.atom();
    }
  }
  out->push_back(s.str());
  for (SexpView c = nd.first(); c.valid(); c = c.next())
    if (c.is_list() && c.head() == "nd") Signature(c, depth + 1, out);
}

// The scene's top-level nodes of a message.
std::vector<SexpView> TopNodes(const SexpDoc& doc) {
  std::vector<SexpView> out;
  const SexpView scene = doc.root().next().next();
  for (SexpView c = scene.first(); c.valid(); c = c.next()) out.push_back(c);
  return out;
}

bool Loads(SexpView nd, std::string_view prefix, std::string* model = nullptr) {
  if (nd.find("load").valid() && nd.find("load").at(1).atom().substr(0, prefix.size()) == prefix) {
    if (model) *model = std::string(nd.find("load").at(1).atom());
    return true;
  }
  for (SexpView c = nd.first(); c.valid(); c = c.next())
    if (c.is_list() && c.head() == "nd" && Loads(c, prefix, model)) return true;
  return false;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(MonitorLog, StructureMatchesTheRealServer) {
  const std::vector<std::string> fixture = Lines(ReadFixture("pair_monitor.txt"));
  ASSERT_FALSE(fixture.empty());
  // the latest full frame with both robots numbered, and the diff after it
  std::size_t full = fixture.size();
  for (std::size_t i = 0; i < fixture.size(); ++i)
    if (fixture[i].find("(RSG 0 1)") != std::string::npos && testing::CountOccurrences(fixture[i], "models/naobody") == 2 &&
        fixture[i].find("matRight") != std::string::npos)
      full = i;
  ASSERT_LT(full + 1, fixture.size());
  const std::string& real_full = fixture[full];
  const std::string& real_diff = fixture[full + 1];
  ASSERT_NE(real_diff.find("(RDS 0 1)"), std::string::npos);

  MonitorLogParams p;
  p.team_left = "Alpha";
  p.team_right = "Beta";
  MonitorLogWriter w(p);
  MonitorFrame f = Frame(1);
  f.robots = {f.robots[0], f.robots[3]};
  const std::string ours_full = w.Message(f);
  MonitorFrame g = Frame(2);
  g.robots = {g.robots[0], g.robots[3]};
  const std::string ours_diff = w.Message(g);

  // the game-state predicates: the same keys in the same order; a diff starts with the time
  EXPECT_EQ(HeaderKeys(ours_full), HeaderKeys(real_full));
  EXPECT_EQ(HeaderKeys(ours_diff).front(), "time");
  EXPECT_EQ(HeaderKeys(real_diff).front(), "time");

  SexpDoc real_doc, ours_doc;
  ASSERT_TRUE(real_doc.Parse(real_full).ok());
  ASSERT_TRUE(ours_doc.Parse(ours_full).ok());
  // the meshes of the scene in order: field, sky, goals, ball, robots
  const auto models = [](const SexpDoc& d) {
    std::vector<std::string> m;
    for (SexpView n : TopNodes(d)) {
      std::string model;
      if (Loads(n, "models/", &model)) m.push_back(model);
    }
    return m;
  };
  EXPECT_EQ(models(ours_doc), models(real_doc));
  // each robot's subtree node by node: types, meshes, materials, scales
  const auto robots = [](const SexpDoc& d) {
    std::vector<std::vector<std::string>> r;
    for (SexpView n : TopNodes(d))
      if (Loads(n, "models/naobody")) {
        r.emplace_back();
        Signature(n, 0, &r.back());
      }
    return r;
  };
  const auto real_robots = robots(real_doc), ours_robots = robots(ours_doc);
  ASSERT_EQ(real_robots.size(), 2u);
  ASSERT_EQ(ours_robots.size(), 2u);
  EXPECT_EQ(ours_robots[0], real_robots[0]);
  EXPECT_EQ(ours_robots[1], real_robots[1]);

  // a diff's robot: the same bare nodes, leaves named as the server names them
  const auto bare = [](const std::string& msg) {
    SexpDoc d;
    EXPECT_TRUE(d.Parse(msg).ok());
    const std::vector<SexpView> top = TopNodes(d);
    std::vector<std::string> sig;
    Signature(top.back(), 0, &sig);
    for (auto& s : sig) s = s.substr(0, s.find(" setVisible"));
    return sig;
  };
  EXPECT_EQ(bare(ours_diff), bare(real_diff));
}

TEST(MonitorLog, NumbersAsTheServerPrintsThem) {
  EXPECT_EQ(FormatMonitorNumber(1.4882345678), "1.48823");
  EXPECT_EQ(FormatMonitorNumber(-8.74228e-08), "-8.74228e-08");
  EXPECT_EQ(FormatMonitorNumber(1e-17), "0");
  EXPECT_EQ(FormatMonitorNumber(-0.0), "0");
  EXPECT_EQ(FormatMonitorNumber(30), "30");
}

}  // namespace
}  // namespace ka::simspark
