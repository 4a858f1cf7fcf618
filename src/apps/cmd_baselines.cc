// `keepaway3d baselines`: Table II.
#include <cstdio>

#include "apps/commands.h"
#include "exp/baselines.h"

namespace ka::apps {

void RegisterBaselines(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("baselines", "Table II: keepaway episode lengths of random, always-hold and hand-coded "
                                              "keepers under naive and EKF ball localization");
  static CommonOptions opts;
  static exp::BaselinesOptions bo;
  static int keepers = 0, takers = 0;
  static MonitorLogOptions mlog;
  AddCommonOptions(cmd, &opts);
  AddMonitorLogOptions(cmd, &mlog, "--episodes-to-log");
  cmd->add_option("--episodes", bo.episodes, "episodes per behaviour and tracker")->capture_default_str();
  cmd->add_option("--seed", bo.seed, "root random seed")->capture_default_str();
  cmd->add_option("--threads", bo.threads, "worker threads (results do not depend on it)")->capture_default_str();
  cmd->add_option("--keepers", keepers, "number of keepers (default: keepaway.keepers, 3)");
  cmd->add_option("--takers", takers, "number of takers (default: keepaway.takers, 1)");
  cmd->add_option("--behaviors", bo.behaviors, "behaviours to run (default: random always-hold hand-coded)");
  cmd->add_option("--trackers", bo.trackers,
                  "keepers' ball trackers (default: naive ekf; others, e.g. rolling-kf, are compared with naive)");
  cmd->callback([&ctx] {
    auto lc = LoadConfig(opts);
    if (!lc.ok()) {
      ctx.exit_code = BadInput(lc.status());
      return;
    }
    // the team sizes: the options win over the configuration
    if (keepers != 0) {
      lc->config.keepaway.keepers = keepers;
      lc->overrides.push_back("keepaway.keepers=" + std::to_string(keepers));
    }
    if (takers != 0) {
      lc->config.keepaway.takers = takers;
      lc->overrides.push_back("keepaway.takers=" + std::to_string(takers));
    }
    auto selection = MonitorLogSelection(mlog, "--episodes-to-log");
    if (!selection.ok()) {
      ctx.exit_code = BadInput(selection.status());
      return;
    }
    bo.episodes_to_log = *selection;
    auto res = exp::RunBaselines(lc->config, bo);
    if (!res.ok()) {
      ctx.exit_code = BadInput(res.status());
      return;
    }
    Status w = exp::WriteBaselinesOutputs(*res, lc->overrides, opts.out);
    if (!w.ok()) {
      ctx.exit_code = BadInput(w);
      return;
    }
    if (Status s = mlog.path.empty() ? Status::Ok()
                                     : exp::WriteMonitorRecordings(mlog.path, lc->config, res->recordings, true);
        !s.ok()) {
      ctx.exit_code = BadInput(s);
      return;
    }
    std::printf("%s", exp::FormatBaselinesTable(*res).c_str());
    std::printf("outputs in %s\n", opts.out.c_str());
  });
}

}  // namespace ka::apps
