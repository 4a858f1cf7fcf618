// `keepaway3d track`: Table I and Figures 1-2.
#include <cstdio>
#include <filesystem>

#include "apps/commands.h"
#include "core/io.h"
#include "exp/track_experiment.h"
#include "exp/track_output.h"

namespace ka::apps {

void RegisterTrack(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("track", "Table I: ball tracking errors of every tracker on one percept stream");
  static CommonOptions opts;
  static exp::TrackOptions to;
  static std::string log_path, replay_path;
  static MonitorLogOptions mlog;
  AddCommonOptions(cmd, &opts);
  AddMonitorLogOptions(cmd, &mlog, "--runs-to-log");
  cmd->add_option("--runs", to.runs, "number of runs (the paper: 15)")->capture_default_str()->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", to.seed, "root random seed")->capture_default_str();
  to.seeds = 5;
  cmd->add_option("--seeds", to.seeds, "root seeds seed..seed+K-1, each with --runs runs; Table I's spread is over them")
      ->capture_default_str()->check(CLI::Range(1, 10000));
  cmd->add_option("--threads", to.threads, "worker threads (results do not depend on it)")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--scenario", to.scenario, "soccer (the paper's) or standing (the real-server measurement)")
      ->capture_default_str()->check(CLI::IsMember({"soccer", "standing"}));
  cmd->add_option("--control", to.control_tracker, "tracker the agent's skills act on")->capture_default_str();
  cmd->add_option("--log", log_path, "write one CSV row per agent cycle to FILE");
  cmd->add_option("--replay", replay_path, "run the trackers on a --log FILE instead of simulating");
  cmd->callback([&ctx] {
    auto lc = LoadConfig(opts);
    if (!lc.ok()) {
      ctx.exit_code = BadInput(lc.status());
      return;
    }
    Result<exp::TrackResult> res = Status::Error("");
    auto selection = MonitorLogSelection(mlog, "--runs-to-log");
    if (!selection.ok() || (!replay_path.empty() && !mlog.path.empty())) {
      ctx.exit_code = BadInput(selection.ok() ? Status::Error("--monitor-log records simulated runs, not a --replay")
                                              : selection.status());
      return;
    }
    to.runs_to_log = *selection;
    if (!replay_path.empty()) {
      auto text = ReadFile(replay_path);
      if (!text.ok()) {
        ctx.exit_code = BadInput(text.status());
        return;
      }
      res = exp::ReplayTrackLog(lc->config, *text, std::filesystem::path(replay_path).filename().string());
    } else {
      to.keep_log = !log_path.empty();
      res = exp::RunTrackExperiment(lc->config, to);
    }
    if (!res.ok()) {
      ctx.exit_code = BadInput(res.status());
      return;
    }
    Status w = exp::WriteTrackOutputs(*res, lc->overrides, opts.out, log_path);
    if (!w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    if (Status s = mlog.path.empty() ? Status::Ok()
                                     : exp::WriteMonitorRecordings(mlog.path, lc->config, res->recordings, false);
        !s.ok()) {
      ctx.exit_code = BadInput(s);
      return;
    }
    std::printf("%s", exp::FormatTrackTable(*res).c_str());
    std::printf("outputs in %s\n", opts.out.c_str());
  });
}

}  // namespace ka::apps
