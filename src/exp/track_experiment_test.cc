#include "exp/track_experiment.h"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io.h"
#include "exp/golden_for_test.h"
#include "exp/track_output.h"

namespace ka::exp {
namespace {

TrackOptions SmallTrack(int threads) {
  TrackOptions o;
  o.runs = 3;
  o.seed = 7;
  o.threads = threads;
  return o;
}

nlohmann::json Stable(const TrackResult& r) {
  nlohmann::json j = TrackSummaryJson(r, {});
  j.erase("wall_seconds");
  j.erase("speed_x_realtime");
  return j;
}

TEST(TrackExperiment, SameResultAtAnyThreadCount) {
  Config c;
  auto a = RunTrackExperiment(c, SmallTrack(1));
  auto b = RunTrackExperiment(c, SmallTrack(2));
  auto again = RunTrackExperiment(c, SmallTrack(2));
  ASSERT_TRUE(a.ok() && b.ok() && again.ok()) << (a.ok() ? std::string() : a.status().message());
  EXPECT_EQ(Stable(*a).dump(), Stable(*b).dump());
  EXPECT_EQ(Stable(*b).dump(), Stable(*again).dump());
}

TEST(TrackExperiment, ReplayOfTheLogGivesTheSameErrors) {
  Config c;
  TrackOptions o = SmallTrack(2);
  o.keep_log = true;
  auto live = RunTrackExperiment(c, o);
  ASSERT_TRUE(live.ok());
  std::string log = TrackLogHeader(live->trackers);
  for (const auto& run : live->runs) log += run.log_csv;
  auto replay = ReplayTrackLog(c, log, "log.csv");
  ASSERT_TRUE(replay.ok()) << replay.status().message();
  ASSERT_EQ(replay->summary.size(), live->summary.size());
  for (std::size_t k = 0; k < live->summary.size(); ++k) {
    const auto &l = live->summary[k], &r = replay->summary[k];
    EXPECT_EQ(l.name, r.name);
    EXPECT_EQ(l.mae_x_m, r.mae_x_m) << l.name;
    EXPECT_EQ(l.mae_y_m, r.mae_y_m) << l.name;
    EXPECT_EQ(l.rmse_m, r.rmse_m) << l.name;
    EXPECT_EQ(l.inview_mae_x_m, r.inview_mae_x_m) << l.name;
    EXPECT_EQ(l.inview_mae_y_m, r.inview_mae_y_m) << l.name;
  }
  // the log's body columns split the replay's errors as the live run's, and its self-localisation
  ASSERT_EQ(replay->runs.size(), live->runs.size());
  for (std::size_t i = 0; i < live->runs.size(); ++i) {
    EXPECT_EQ(replay->runs[i].self_loc_abs_x, live->runs[i].self_loc_abs_x) << i;
    for (int a = 0; a < kActivities; ++a) {
      EXPECT_EQ(replay->runs[i].by_activity[a].cycles, live->runs[i].by_activity[a].cycles) << i << " " << a;
      if (live->runs[i].by_activity[a].cycles > 0) {
        EXPECT_EQ(replay->runs[i].by_activity[a].errors[0].abs_x, live->runs[i].by_activity[a].errors[0].abs_x) << i;
      }
    }
  }
}

TEST(TrackExperiment, MalformedLogsAreRefusedWithAReason) {
  Config c;
  EXPECT_FALSE(ReplayTrackLog(c, "", "x").ok());
  EXPECT_FALSE(ReplayTrackLog(c, "a,b,c\n1,2,3\n", "x").ok());
  TrackOptions o = SmallTrack(1);
  o.runs = 1;
  o.keep_log = true;
  auto live = RunTrackExperiment(c, o);
  ASSERT_TRUE(live.ok());
  std::string log = TrackLogHeader(live->trackers) + live->runs[0].log_csv;
  // a damaged number in the middle
  const auto pos = log.find('\n', log.size() / 2) + 1;
  std::string bad = log.substr(0, pos) + "0,zz" + log.substr(log.find(',', pos + 2));
  auto r = ReplayTrackLog(c, bad, "bad.csv");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("bad.csv: row"), std::string::npos) << r.status().message();
  // a truncated last row
  auto t = ReplayTrackLog(c, log.substr(0, log.size() - 40), "cut.csv");
  EXPECT_FALSE(t.ok());
}

TEST(TrackExperiment, BadOptionsAreRefused) {
  Config c;
  TrackOptions o;
  o.runs = 0;
  EXPECT_FALSE(RunTrackExperiment(c, o).ok());
  o.runs = 1;
  o.scenario = "volleyball";
  EXPECT_FALSE(RunTrackExperiment(c, o).ok());
  o.scenario = "soccer";
  o.control_tracker = "psychic";
  EXPECT_FALSE(RunTrackExperiment(c, o).ok());
}

// The standing scenario leaves the cycles just after each placement out:
// 0.2 s (10 cycles) per ball, 4 balls in 12 s.
TEST(TrackExperiment, StandingCyclesJustAfterAPlacementAreNotScored) {
  Config c;
  c.standing.duration_s = 12;
  TrackOptions o = SmallTrack(1);
  o.runs = 1;
  o.scenario = "standing";
  auto cut = RunTrackExperiment(c, o);
  c.standing.exclude_after_placement_s = 0;
  auto all = RunTrackExperiment(c, o);
  ASSERT_TRUE(cut.ok() && all.ok());
  // the first ball's window may begin before the first sighting, when scoring starts
  EXPECT_GE(all->runs[0].cycles - cut->runs[0].cycles, 3 * 10);
  EXPECT_LE(all->runs[0].cycles - cut->runs[0].cycles, 4 * 10);
  c.standing.exclude_after_placement_s = 3.0;  // a window as long as the interval
  EXPECT_FALSE(RunTrackExperiment(c, o).ok());
}

TEST(TrackExperiment, TheEkfBeatsNaiveOnAWalkingRobot) {
  // the paper's effect on a small sample: odometry between camera frames, on a robot
  // that does not fall (a fall's turn, which odometry does not report, takes most of the
  // EKF's gain on 75 runs, docs/calibration.md; 4 runs would be a coin toss)
  Config c;
  c.sim.robot.walk_fall_rate_per_s = 0;
  c.sim.robot.kick_fall_probability = 0;
  c.sim.robot.fall_turn_sd_rad = 0;
  TrackOptions o = SmallTrack(2);
  o.runs = 4;
  auto r = RunTrackExperiment(c, o);
  ASSERT_TRUE(r.ok());
  const auto& s = r->summary;
  auto get = [&](const std::string& n) {
    for (const auto& t : s)
      if (t.name == n) return t;
    ADD_FAILURE() << n;
    return TrackerSummary{};
  };
  EXPECT_LT(get("ekf").mae_x_m, get("naive").mae_x_m);
  EXPECT_LT(get("ekf").mae_y_m, get("naive").mae_y_m);
  EXPECT_LT(get("rolling-kf").inview_mae_x_m, get("ekf").inview_mae_x_m);
  // centimetres, not millimetres
  EXPECT_GT(get("naive").mae_x_m, 0.01);
}

// RunTrackExperiment plays its runs on env::SoccerEpisode: run r of seed s,
// stepped by hand and scored with ScoreEstimate, gives the run's errors bit for bit.
TEST(TrackExperiment, AnEpisodeSteppedByHandGivesTheRunsErrors) {
  for (const char* scenario : {"soccer", "standing"}) {
    Config c;
    c.soccer.max_time_s = 60;
    c.standing.duration_s = 30;
    TrackOptions o = SmallTrack(2);
    o.runs = 2;
    o.seeds = 2;
    o.scenario = scenario;
    auto r = RunTrackExperiment(c, o);
    ASSERT_TRUE(r.ok()) << r.status().message();
    // the last run: run 1 of root seed 8
    auto game = env::SoccerGame::Create(MakeSoccerSetup(c), env::ParseSoccerScenario(scenario).value(), 8, "ekf");
    ASSERT_TRUE(game.ok()) << game.status().message();
    ASSERT_EQ(game->trackers(), r->trackers);
    auto e = env::SoccerEpisode::Create(*game, 1);
    ASSERT_TRUE(e.ok());
    std::vector<ErrorSums> errors(game->trackers().size());
    long long cycles = 0, frames = 0, by_activity[kActivities] = {};
    while (!e->done()) {
      ASSERT_TRUE(e->Step().ok());
      frames += e->percepts().has_vision;
      if (!e->scored()) continue;
      ++cycles;
      ++by_activity[static_cast<int>(ActivityOf(e->percepts().fallen, e->percepts().motion_busy))];
      const agent::WorldModel& wm = e->world_model();
      for (int k = 0; k < wm.num_trackers(); ++k) {
        const auto est = wm.tracker(k).Estimate();
        ScoreEstimate(errors[k], wm.self(), est.valid ? est.pos_m : Vec2{}, XY(e->true_ball()), e->true_pose(),
                      e->in_view());
      }
    }
    const RunOutcome& run = r->runs.back();
    EXPECT_EQ(run.cycles, cycles) << scenario;
    EXPECT_EQ(run.frames, frames) << scenario;
    EXPECT_EQ(run.goal, e->end() == env::SoccerEnd::kGoal) << scenario;
    EXPECT_EQ(run.sim_seconds, static_cast<double>(e->truth().cycle) * c.sim.timing.cycle_s) << scenario;
    for (std::size_t k = 0; k < errors.size(); ++k) {
      EXPECT_EQ(run.errors[k].abs_x, errors[k].abs_x) << scenario << " " << r->trackers[k];
      EXPECT_EQ(run.errors[k].abs_y, errors[k].abs_y) << scenario << " " << r->trackers[k];
      EXPECT_EQ(run.errors[k].sq, errors[k].sq) << scenario << " " << r->trackers[k];
      EXPECT_EQ(run.errors[k].in_n, errors[k].in_n) << scenario << " " << r->trackers[k];
      EXPECT_EQ(run.errors[k].ego_abs_x, errors[k].ego_abs_x) << scenario << " " << r->trackers[k];
      EXPECT_EQ(run.resets[k], e->world_model().tracker(static_cast<int>(k)).stats().divergence_resets);
    }
    EXPECT_GT(cycles, 0) << scenario;
    // the split by activity: its cycles are the body's, and its parts add up to the whole
    ErrorSums whole;
    for (int a = 0; a < kActivities; ++a) {
      EXPECT_EQ(run.by_activity[a].cycles, by_activity[a]) << scenario << " " << ActivityName(static_cast<Activity>(a));
      if (run.by_activity[a].cycles > 0) whole.Add(run.by_activity[a].errors[0]);
    }
    EXPECT_EQ(whole.n, run.errors[0].n) << scenario;
    EXPECT_NEAR(whole.abs_x, run.errors[0].abs_x, 1e-9 * run.errors[0].abs_x) << scenario;
    EXPECT_NEAR(whole.ego_abs_y, run.errors[0].ego_abs_y, 1e-9 * run.errors[0].ego_abs_y) << scenario;
  }
}

// A scored cycle goes to the overall sums and to its activity's; lying wins over a skill.
TEST(TrackExperiment, ErrorsAreSplitByWhatTheBodyDoes) {
  EXPECT_EQ(ActivityOf(false, false), Activity::kWalking);
  EXPECT_EQ(ActivityOf(false, true), Activity::kSkill);
  EXPECT_EQ(ActivityOf(true, true), Activity::kLying);
  RunOutcome out;
  const Pose2 truth{{1, 2}, 0.5};
  // walking: the belief 0.1 m off in x, the ball seen where it is from the belief
  ScoreCycle(out, Activity::kWalking, {{1.1, 2}, 0.5}, {{1, 0}, {2, 0}}, ToGlobal(truth, {1, 0}), truth, true);
  // lying: the belief 0.3 rad off in heading
  ScoreCycle(out, Activity::kLying, {{1, 2}, 0.8}, {{1, 0}, {1, 0}}, ToGlobal(truth, {1, 0}), truth, false);
  ASSERT_EQ(out.errors.size(), 2u);
  EXPECT_EQ(out.errors[0].n, 2);
  EXPECT_EQ(out.by_activity[0].cycles, 1);
  EXPECT_EQ(out.by_activity[1].cycles, 0);
  EXPECT_EQ(out.by_activity[2].cycles, 1);
  EXPECT_NEAR(out.by_activity[0].self_abs_x, 0.1, 1e-12);
  EXPECT_NEAR(out.by_activity[0].self_abs_theta, 0.0, 1e-12);
  EXPECT_NEAR(out.by_activity[2].self_abs_theta, 0.3, 1e-12);
  EXPECT_NEAR(out.self_loc_abs_x, 0.1, 1e-12);
  // the walking cycle's first estimate is off by the belief's 0.1 m in x
  EXPECT_NEAR(out.by_activity[0].errors[0].abs_x, 0.1, 1e-12);
  EXPECT_NEAR(out.by_activity[0].errors[0].abs_y, 0.0, 1e-12);
  EXPECT_EQ(out.by_activity[0].errors[0].in_n, 1);
  EXPECT_EQ(out.by_activity[2].errors[0].in_n, 0);
  // the lying cycle's estimate is 1 m ahead along a heading 0.3 rad off
  const Vec2 est = ToGlobal(Pose2{{1, 2}, 0.8}, {1, 0}), ball = ToGlobal(truth, {1, 0});
  EXPECT_NEAR(out.by_activity[2].errors[0].abs_y, std::abs(est.y - ball.y), 1e-12);
  EXPECT_NEAR(out.errors[0].abs_x, 0.1 + std::abs(est.x - ball.x), 1e-12);
}

// A landmark's error splits into along and across its true line of sight, binned by its true
// distance: seen 10 cm short and 20 cm to the left of where it lies 10 m ahead.
TEST(TrackExperiment, LandmarkErrorsSplitAlongAndAcrossTheLineOfSight) {
  LandmarkErrorSums s;
  s.Add({9.9, 0.2}, {10, 0});   // (5, 10] m
  s.Add({0.2, 3.1}, {0, 3});    // 3 m to the left, seen 0.1 m long and 0.2 m to its right
  s.Add({30, 0}, {30, 0});      // beyond the last edge: the last bin
  EXPECT_EQ(s.n[1], 1);
  EXPECT_NEAR(s.range[1], -0.1, 1e-12);
  EXPECT_NEAR(s.cross[1], 0.2, 1e-12);
  EXPECT_EQ(s.n[0], 1);
  EXPECT_NEAR(s.range[0], 0.1, 1e-12);
  EXPECT_NEAR(s.cross[0], -0.2, 1e-12);
  EXPECT_NEAR(s.abs_cross[0], 0.2, 1e-12);
  EXPECT_EQ(s.n[LandmarkErrorSums::kBins - 1], 1);
  EXPECT_DOUBLE_EQ(s.abs_range[LandmarkErrorSums::kBins - 1], 0.0);
}

// The walking IMU estimate's lean tilts the believed camera: landmarks placed along its ray are
// seen centimetres short, placed by their distance and the field's height they are not, and the
// ball's errors in view fall with them (docs/calibration.md, 0.6.3).
TEST(TrackExperiment, PlacingByDistanceTakesOutTheTilt) {
  Config ray;
  ray.localizer.landmarks_by_distance = false;
  ray.perception.ball_by_distance = false;
  TrackOptions o = SmallTrack(2);
  o.runs = 3;
  auto a = RunTrackExperiment(ray, o);
  auto b = RunTrackExperiment(Config{}, o);
  ASSERT_TRUE(a.ok() && b.ok());
  auto bias = [](const TrackResult& r) {
    LandmarkErrorSums all;
    for (const auto& run : r.runs) all.Add(run.landmarks);
    double range = 0;
    long long n = 0;
    for (int i = 0; i < LandmarkErrorSums::kBins; ++i) range += all.range[i], n += all.n[i];
    return range / static_cast<double>(std::max(1LL, n));
  };
  EXPECT_LT(bias(*a), -0.02);
  EXPECT_GT(bias(*b), 0.5 * bias(*a));
  auto naive_x = [](const TrackResult& r) {
    for (const auto& t : r.summary)
      if (t.name == "naive") return t.inview_mae_x_m;
    ADD_FAILURE() << "no naive tracker";
    return 0.0;
  };
  EXPECT_LT(naive_x(*b), naive_x(*a));
}

// A small golden run: the numbers every tracker gives on seed 7, bit for bit.
TEST(TrackExperiment, GoldenSmallRun) {
  Config c;
  TrackOptions o = SmallTrack(2);
  o.runs = 2;
  auto r = RunTrackExperiment(c, o);
  ASSERT_TRUE(r.ok());
  nlohmann::json got;
  for (const auto& s : r->summary)
    got[s.name] = {s.mae_x_m, s.mae_y_m, s.rmse_m, s.inview_mae_x_m, s.inview_mae_y_m};
  got["sim_seconds"] = r->sim_seconds;
  testing::ExpectGolden("track_small.json", got);
}

}  // namespace
}  // namespace ka::exp
