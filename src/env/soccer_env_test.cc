#include "env/soccer_env.h"
#include "env/test_setup_for_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace ka::env {
namespace {

SoccerGame TestGame(SoccerScenario scenario, std::uint64_t seed, const SoccerSetup& setup = testing::DefaultSoccerTestSetup()) {
  auto g = SoccerGame::Create(setup, scenario, seed);
  KA_CHECK(g.ok());
  return g.value();
}

// What one cycle showed, every number of it.
struct CycleView {
  std::int64_t cycle = 0;
  double time_s = 0;
  bool has_vision = false, in_view = false, scored = false;
  std::optional<Vec2> seen;
  double odo_dx = 0, odo_dy = 0, odo_dtheta = 0;
  Vec3 ball;
  Pose2 pose, self;
  std::vector<std::optional<Vec2>> estimates;
  bool operator==(const CycleView& o) const {
    auto same = [](const std::optional<Vec2>& a, const std::optional<Vec2>& b) {
      return a.has_value() == b.has_value() && (!a || (a->x == b->x && a->y == b->y));
    };
    if (estimates.size() != o.estimates.size()) return false;
    for (std::size_t k = 0; k < estimates.size(); ++k)
      if (!same(estimates[k], o.estimates[k])) return false;
    return cycle == o.cycle && time_s == o.time_s && has_vision == o.has_vision && in_view == o.in_view &&
           scored == o.scored && same(seen, o.seen) && odo_dx == o.odo_dx && odo_dy == o.odo_dy &&
           odo_dtheta == o.odo_dtheta && ball.x == o.ball.x && ball.y == o.ball.y && ball.z == o.ball.z &&
           pose.p.x == o.pose.p.x && pose.p.y == o.pose.p.y && pose.theta == o.pose.theta &&
           self.p.x == o.self.p.x && self.p.y == o.self.p.y && self.theta == o.self.theta;
  }
};

CycleView View(const SoccerEpisode& e) {
  CycleView v;
  const sim::Percepts& p = e.percepts();
  const agent::WorldModel& wm = e.world_model();
  v.cycle = p.cycle;
  v.time_s = p.time_s;
  v.has_vision = p.has_vision;
  v.in_view = e.in_view();
  v.scored = e.scored();
  if (wm.measurement() && !wm.measurement()->from_teammate) v.seen = wm.measurement()->pos_m;
  v.odo_dx = p.odometry.dx_m;
  v.odo_dy = p.odometry.dy_m;
  v.odo_dtheta = p.odometry.dtheta_rad;
  v.ball = e.true_ball();
  v.pose = e.true_pose();
  v.self = wm.self();
  for (int k = 0; k < wm.num_trackers(); ++k)
    v.estimates.push_back(wm.tracker(k).Estimate().valid ? std::optional<Vec2>(wm.ball_global(k)) : std::nullopt);
  return v;
}

// Steps `e` to its end (at most `max_cycles` more); every cycle it showed.
std::vector<CycleView> PlayOut(SoccerEpisode& e, long long max_cycles = 1LL << 40) {
  std::vector<CycleView> seen;
  for (long long i = 0; i < max_cycles && !e.done(); ++i) {
    EXPECT_TRUE(e.Step().ok());
    seen.push_back(View(e));
  }
  return seen;
}

void ExpectSameStream(const std::vector<CycleView>& a, const std::vector<CycleView>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(a[i] == b[i]) << "cycle " << i;
}

// A short soccer setup: 40 s runs, long enough to walk, kick and lose the ball.
SoccerSetup ShortSoccer() {
  SoccerSetup s = testing::DefaultSoccerTestSetup();
  s.soccer.max_time_s = 40;
  return s;
}

TEST(SoccerEnv, OneSeedGivesTheSameStreamBitForBit) {
  const SoccerGame g = TestGame(SoccerScenario::kSoccer, 3, ShortSoccer());
  auto a = SoccerEpisode::Create(g, 1), b = SoccerEpisode::Create(g, 1);
  ASSERT_TRUE(a.ok() && b.ok());
  const auto sa = PlayOut(a.value()), sb = PlayOut(b.value());
  ASSERT_GT(sa.size(), 100u);
  ExpectSameStream(sa, sb);
  EXPECT_EQ(a->end(), b->end());
  // the stream has what a tracker meets: camera frames with the ball, scored cycles, every tracker's estimate
  long long frames = 0, with_ball = 0, scored = 0;
  for (const auto& v : sa) {
    frames += v.has_vision;
    with_ball += v.has_vision && v.in_view;
    scored += v.scored;
    ASSERT_EQ(v.estimates.size(), g.trackers().size());
  }
  EXPECT_GT(frames, static_cast<long long>(sa.size()) / 5);
  EXPECT_GT(with_ball, 0);
  EXPECT_GT(scored, 0);
  // another run, or another root seed, is another run
  auto c = SoccerEpisode::Create(g, 2);
  auto d = SoccerEpisode::Create(TestGame(SoccerScenario::kSoccer, 4, ShortSoccer()), 1);
  ASSERT_TRUE(c.ok() && d.ok());
  ASSERT_TRUE(c->Step().ok() && d->Step().ok());
  EXPECT_NE(c->true_ball().x, sa[0].ball.x);
  EXPECT_NE(d->true_ball().x, sa[0].ball.x);
}

TEST(SoccerEnv, ACopyMidwayGoesOnAsTheOriginal) {
  for (SoccerScenario sc : {SoccerScenario::kSoccer, SoccerScenario::kStanding}) {
    SoccerSetup s = ShortSoccer();
    s.standing.duration_s = 20;
    const SoccerGame g = TestGame(sc, 5, s);
    auto made = SoccerEpisode::Create(g, 0);
    ASSERT_TRUE(made.ok());
    SoccerEpisode& e = made.value();
    // 10 s in (the standing trainer has rolled its balls, the soccer robot walked), then copy
    PlayOut(e, 500);
    ASSERT_FALSE(e.done());
    SoccerEpisode copy = e;
    SoccerEpisode assigned = SoccerEpisode::Create(g, 3).value();
    assigned = e;
    const auto s1 = PlayOut(e), s2 = PlayOut(copy), s3 = PlayOut(assigned);
    ASSERT_FALSE(s1.empty());
    ExpectSameStream(s1, s2);
    ExpectSameStream(s1, s3);
    EXPECT_EQ(e.end(), copy.end());
    EXPECT_EQ(e.cycles(), assigned.cycles());
    EXPECT_EQ(e.truth().ball.pos.x, copy.truth().ball.pos.x);
    // and a fresh episode of the same run plays the whole of it
    auto fresh = SoccerEpisode::Create(g, 0);
    ASSERT_TRUE(fresh.ok());
    const auto whole = PlayOut(fresh.value());
    ASSERT_EQ(whole.size(), 500 + s1.size());
    EXPECT_TRUE(whole[500] == s1[0]);
    EXPECT_TRUE(whole.back() == s1.back());
  }
}

TEST(SoccerEnv, ARunEndsAtAGoalOrAtItsMaximumTime) {
  // a short run ends by time, at exactly max_time_s
  const SoccerGame g = TestGame(SoccerScenario::kSoccer, 1, ShortSoccer());
  auto e = SoccerEpisode::Create(g, 0);
  ASSERT_TRUE(e.ok());
  PlayOut(e.value());
  const double dt = g.setup().sim.timing.cycle_s;
  if (e->end() == SoccerEnd::kTime) {
    EXPECT_EQ(e->cycles(), std::llround(40 / dt));
    EXPECT_NEAR(e->time_s(), 40, 1e-9);
  }
  // full-length runs: some end at a goal, the ball past the opponent's goal line between the posts
  const SoccerGame full = TestGame(SoccerScenario::kSoccer, 1);
  const auto& f = full.setup().sim.field;
  int goals = 0;
  for (int run = 0; run < 3; ++run) {
    auto r = SoccerEpisode::Create(full, run);
    ASSERT_TRUE(r.ok());
    while (!r->done()) ASSERT_TRUE(r->Step().ok());
    ASSERT_NE(r->end(), SoccerEnd::kNone);
    if (r->end() == SoccerEnd::kGoal) {
      ++goals;
      EXPECT_GT(r->truth().ball.pos.x, f.length_m / 2);
      EXPECT_LT(std::abs(r->truth().ball.pos.y), f.goal_width_m / 2);
      EXPECT_LT(r->time_s(), full.max_time_s());
    } else {
      EXPECT_NEAR(r->time_s(), full.max_time_s(), 1e-9);
    }
    // nothing follows the end
    const Status after = r->Step();
    EXPECT_FALSE(after.ok());
    EXPECT_NE(after.message().find("ended"), std::string::npos) << after.message();
  }
  EXPECT_GT(goals, 0);
}

TEST(SoccerEnv, TheStandingRobotWatchesTheTrainersBalls) {
  SoccerSetup s = testing::DefaultSoccerTestSetup();
  s.standing.duration_s = 12;
  const SoccerGame g = TestGame(SoccerScenario::kStanding, 2, s);
  auto a = SoccerEpisode::Create(g, 0), b = SoccerEpisode::Create(g, 0);
  ASSERT_TRUE(a.ok() && b.ok());
  const auto sa = PlayOut(a.value()), sb = PlayOut(b.value());
  ExpectSameStream(sa, sb);
  EXPECT_EQ(a->end(), SoccerEnd::kTime);
  EXPECT_EQ(static_cast<long long>(sa.size()), std::llround(12 / g.setup().sim.timing.cycle_s));
  const Pose2 at{{s.standing.robot_x_m, s.standing.robot_y_m}, 0};
  int placements = 0;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    // it stands at its beam and knows it
    EXPECT_NEAR(sa[i].pose.p.x, at.p.x, 1e-6);
    EXPECT_EQ(sa[i].self.p.x, at.p.x);
    EXPECT_EQ(sa[i].self.p.y, at.p.y);
    // every 3 s a new ball lies 1-5 m away; the cycles right after it are not scored
    if (i > 0 && Distance(XY(sa[i].ball), XY(sa[i - 1].ball)) > 0.3) {
      ++placements;
      const double d = Distance(XY(sa[i].ball), at.p);
      EXPECT_GE(d, s.standing.min_distance_m - 1e-9);
      EXPECT_LE(d, s.standing.max_distance_m + 1e-9);
      EXPECT_FALSE(sa[i].scored) << i;
    }
  }
  EXPECT_EQ(placements, 3);  // at 3, 6 and 9 s (the first one at 0 s is the start)
}

TEST(SoccerEnv, BadGamesAndRunsAreRefusedWithAClearStatus) {
  const SoccerSetup s = testing::DefaultSoccerTestSetup();
  auto bad = SoccerGame::Create(s, SoccerScenario::kSoccer, 1, "psychic");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("psychic"), std::string::npos);
  EXPECT_FALSE(ParseSoccerScenario("volleyball").ok());
  EXPECT_EQ(ParseSoccerScenario("standing").value(), SoccerScenario::kStanding);
  SoccerSetup inverted = s;
  inverted.soccer.robot_x_min_m = 1;
  inverted.soccer.robot_x_max_m = 0;
  EXPECT_FALSE(SoccerGame::Create(inverted, SoccerScenario::kSoccer, 1).ok());
  EXPECT_FALSE(SoccerEpisode::Create(TestGame(SoccerScenario::kSoccer, 1), -1).ok());
  // the control tracker is the one the skills act on
  auto naive = SoccerGame::Create(s, SoccerScenario::kSoccer, 1, "naive");
  ASSERT_TRUE(naive.ok());
  EXPECT_EQ(naive->trackers()[static_cast<std::size_t>(naive->control())], "naive");
  auto e = SoccerEpisode::Create(*naive, 0);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e->world_model().control_index(), naive->control());
}

}  // namespace
}  // namespace ka::env
