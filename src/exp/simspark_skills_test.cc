// The get-up and the kick on a real rcssserver3d (scripts/rcssserver3d.sh,
// a private server on free ports in sync mode); skipped when none is
// installed.
#include "exp/simspark_skills.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace ka::exp {
namespace {

// The script prints "pid agent_port monitor_port"; exit status 2: no server installed.
struct PrivateServer {
  int pid = -1, status = -1;
  live::ServerOptions options;
  std::string home;
  explicit PrivateServer(const std::string& name)
      : home((std::filesystem::temp_directory_path() / ("ka_skills_" + std::to_string(::getpid()) + "_" + name)).string()) {
    std::filesystem::create_directories(home);
    const std::string script = std::string(KA_SOURCE_DIR) + "/scripts/rcssserver3d.sh";
    FILE* f = ::popen(("bash '" + script + "' start --sync --home '" + home + "' 2>/dev/null").c_str(), "r");
    if (f == nullptr) return;
    char line[128] = {};
    const bool got = std::fgets(line, sizeof line, f) != nullptr;
    status = ::pclose(f);
    if (got) std::sscanf(line, "%d %d %d", &pid, &options.agent_port, &options.monitor_port);
    options.sync = true;
    options.timeout_s = 20;
  }
  ~PrivateServer() {
    if (pid > 0) (void)std::system(("bash '" + std::string(KA_SOURCE_DIR) + "/scripts/rcssserver3d.sh' stop " + std::to_string(pid)).c_str());
    std::filesystem::remove_all(home);
  }
  bool missing() const { return WIFEXITED(status) && WEXITSTATUS(status) == 2; }
};

// A motion written as JSON (the --motion files, scripts/getup-search.py) and read back keeps its
// frames, which frames balance, wait for a pitch, branch and end, and the balance's gains; a balance of the
// wrong form is refused.
TEST(SimsparkSkills, AKeyFrameMotionRoundTripsThroughJson) {
  motion::GetUpParams p;
  p.balance_hip_kp = 0.7;
  p.snap_wait_max_s = 0.2;  // a wait for a pitch; the sit-up catch (on) gives a branch and an end
  const motion::KeyframeMotion m = motion::GetUpBackMotion(p);
  auto back = KeyframeMotionFromJson(KeyframeMotionJson(m).dump());
  ASSERT_TRUE(back.ok()) << back.status().message();
  ASSERT_EQ(back->frames.size(), m.frames.size());
  int balanced = 0, branches = 0, ends = 0, waits = 0;
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    EXPECT_EQ(back->frames[i].balance, m.frames[i].balance) << i;
    EXPECT_DOUBLE_EQ(back->frames[i].move_s, m.frames[i].move_s) << i;
    EXPECT_DOUBLE_EQ(back->frames[i].pose.left_leg.knee, m.frames[i].pose.left_leg.knee) << i;
    EXPECT_DOUBLE_EQ(back->frames[i].wait_pitch_max_s, m.frames[i].wait_pitch_max_s) << i;
    EXPECT_NEAR(back->frames[i].wait_pitch_below_rad, m.frames[i].wait_pitch_below_rad, 1e-12) << i;
    EXPECT_EQ(back->frames[i].branch_to, m.frames[i].branch_to) << i;
    EXPECT_NEAR(back->frames[i].branch_pitch_above_rad, m.frames[i].branch_pitch_above_rad, 1e-12) << i;
    EXPECT_EQ(back->frames[i].ends, m.frames[i].ends) << i;
    balanced += m.frames[i].balance;
    branches += m.frames[i].branch_to >= 0;
    ends += m.frames[i].ends;
    waits += m.frames[i].wait_pitch_max_s > 0;
  }
  EXPECT_GT(balanced, 0);
  EXPECT_EQ(branches, 1);
  EXPECT_EQ(ends, 1);
  EXPECT_EQ(waits, 1);
  EXPECT_DOUBLE_EQ(back->balance.kp, p.balance_kp);
  EXPECT_DOUBLE_EQ(back->balance.hip_kp, 0.7);
  EXPECT_DOUBLE_EQ(back->balance.max_deg, p.balance_max_deg);
  auto bad = KeyframeMotionFromJson(R"({"frames": [{"pose": {}}], "balance": 3})");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("balance"), std::string::npos);
}

// A push jitter out of its range is refused before any connection is tried.
TEST(SimsparkSkills, AGetUpProbeRefusesAPushJitterOutOfRange) {
  GetUpProbeOptions o;
  o.server.agent_port = 1;  // nothing listens: the check must come first
  o.push_jitter_deg = 45;
  auto r = RunGetUpProbe(Config{}, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("--push-jitter"), std::string::npos) << r.status().message();
}

// One honest fall forwards: the detector notices and the robot stands again
// within the 4 s target (the server's rule: torso >= 0.25 m for 0.5 s;
// measured 20 of 20 in 3.2-3.3 s, docs/motion.md).
TEST(SimsparkSkills, RealServerGetsUpFromTheFront) {
  PrivateServer srv("getup");
  if (srv.missing()) GTEST_SKIP() << "no rcssserver3d installed";
  ASSERT_GT(srv.pid, 0);
  GetUpProbeOptions o;
  o.server = srv.options;
  o.from = motion::GetUpFrom::kFront;
  o.trials = 1;
  auto r = RunGetUpProbe(Config{}, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->trials.size(), 1u);
  const GetUpTrial& t = r->trials[0];
  EXPECT_TRUE(t.fell);
  EXPECT_EQ(t.detected, "front");
  EXPECT_TRUE(t.stood);
  EXPECT_LE(t.time_to_stand_s, 4.0);
}

// One kick from the zone's centre moves the ball at least 2 m without a fall
// (measured: 3.22 m median, no misses or falls in 10, docs/motion.md; the
// target is 3 m).
TEST(SimsparkSkills, RealServerKicksTheBall) {
  PrivateServer srv("kick");
  if (srv.missing()) GTEST_SKIP() << "no rcssserver3d installed";
  ASSERT_GT(srv.pid, 0);
  KickProbeOptions o;
  o.server = srv.options;
  o.trials = 1;
  auto r = RunKickProbe(Config{}, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->trials.size(), 1u);
  EXPECT_GE(r->trials[0].distance_m, 2.0);
  EXPECT_FALSE(r->trials[0].fell);
}

}  // namespace
}  // namespace ka::exp
