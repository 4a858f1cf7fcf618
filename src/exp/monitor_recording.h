// `--monitor-log FILE`: embedded episodes recorded as the real server's
// monitor log (simspark/monitor_log.h), which RoboViz and `keepaway3d view`
// replay, and beside it a beliefs file with what the monitor format cannot
// carry: every agent's believed ball per tracker, its self-localization, its
// vision cone, its role and decisions (docs/viewer.md).
//
// Recording only reads: it draws no random number and changes nothing, so a
// run's results are the same with and without it. An experiment gives each
// recorded episode its own EpisodeRecording (episodes run in parallel) and
// the command writes them in order: one log whose clock runs on from
// episode to episode, each episode starting with a full frame.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "agent/world_model.h"
#include "core/status.h"
#include "exp/config.h"
#include "sim/simulator.h"
#include "simspark/monitor_log.h"

namespace ka::exp {

// What one player is and does at a cycle, as the experiment knows it.
struct RecordedAgent {
  const agent::WorldModel* wm = nullptr;
  std::string role;    // "hold", "pass", "goto-ball", "get-open", "search", "taker", "soccer", ...
  int target = -1;     // a pass's receiver (keeper index), -1 if none
};

class EpisodeRecording {
 public:
  // `label` names the episode in the beliefs file ("hand-coded ekf episode 3").
  EpisodeRecording(const Config& c, std::string label);
  // One cycle, after every agent acted and before the step: `agents[i]` is
  // robot i of `truth`. Every monitor step (2 cycles, 0.04 s) makes a frame.
  void Cycle(const sim::WorldTruth& truth, std::span<const RecordedAgent> agents);
  // A keeper's decision (action 0 hold, k >= 1 pass to the k-th nearest teammate); shown at the next frame.
  void Decision(int robot, int action);

  const std::string& label() const { return label_; }
  std::size_t frames() const { return frames_.size(); }
  // The true scene of every frame, as the log describes it.
  const std::vector<simspark::MonitorFrame>& monitor_frames() const { return frames_; }

 private:
  friend struct RecordingWriter;
  struct Belief {
    Pose2 self;
    double cone_yaw = 0;  // rad, field frame: where the camera looks (true)
    bool seen = false;    // the ball was in the latest camera frame
    std::string role, decision;
    int target = -1;
    std::vector<std::pair<std::string, std::optional<Vec2>>> estimates;  // tracker, global estimate
    std::string control;  // the tracker the skills act on
  };
  std::string label_;
  double torso_height_m_;
  double cycle_s_;
  std::vector<simspark::MonitorFrame> frames_;
  std::vector<std::vector<Belief>> beliefs_;  // per frame, per robot
  std::vector<std::string> pending_decision_; // per robot
};

// Writes the log (gzipped when it ends in .gz) and its beliefs file,
// atomically; `region` is the keepaway region, when there is one.
Status WriteMonitorRecordings(const std::string& log_path, const Config& c,
                              const std::vector<EpisodeRecording>& episodes, bool keepaway_region);

// "0,3,5-7" -> {0, 3, 5, 6, 7}: sorted, without repeats; bad text is an error.
Result<std::vector<int>> ParseEpisodeSelection(const std::string& text);

}  // namespace ka::exp
