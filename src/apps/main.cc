#include <cstdio>
#include <string>

#include "apps/commands.h"
#include "core/version.h"
#include "exp/monitor_recording.h"

namespace ka::apps {

int BadInput(const std::string& message) {
  std::fprintf(stderr, "keepaway3d: %s\n", message.c_str());
  return 2;
}

void AddCommonOptions(CLI::App* cmd, CommonOptions* o) {
  cmd->add_option("--config", o->config_file, "TOML file of parameter overrides (keys as `keepaway3d params`)");
  cmd->add_option("--set", o->sets, "override one parameter, key=value (repeatable)");
  cmd->add_option("--out", o->out, "output directory")->capture_default_str();
}

void AddMonitorLogOptions(CLI::App* cmd, MonitorLogOptions* o, const std::string& flag) {
  cmd->add_option("--monitor-log", o->path,
                  "write the recorded episodes as a monitor log (RoboViz, `view`; gzipped if FILE ends in .gz) and "
                  "their beliefs beside it");
  cmd->add_option(flag, o->selection, "which to record in the --monitor-log, e.g. 0,3,5-7 (default 0)");
}

Result<std::vector<int>> MonitorLogSelection(const MonitorLogOptions& o, const std::string& flag) {
  if (o.path.empty()) {
    if (!o.selection.empty()) return Status::Error(flag + " needs --monitor-log FILE");
    return std::vector<int>{};
  }
  return exp::ParseEpisodeSelection(o.selection.empty() ? "0" : o.selection);
}

Result<LoadedConfig> LoadConfig(const CommonOptions& o) {
  LoadedConfig lc;
  auto applied = exp::ApplyOverrides(lc.config, o.config_file, o.sets);
  if (!applied.ok()) return applied.status();
  lc.overrides = std::move(applied).value();
  // every parameter checked before a command writes anything
  KA_RETURN_IF_ERROR(lc.config.Validate());
  return lc;
}

}  // namespace ka::apps

int main(int argc, char** argv) {
  CLI::App app{"keepaway3d: ball tracking and keepaway for RoboCup 3D simulation"};
  app.set_version_flag("--version", ka::kVersion);
  app.require_subcommand(1);
  ka::apps::Context ctx;
  ka::apps::RegisterParams(app, ctx);
  ka::apps::RegisterTrack(app, ctx);
  ka::apps::RegisterSimspark(app, ctx);
  ka::apps::RegisterBaselines(app, ctx);
  ka::apps::RegisterLearn(app, ctx);
  ka::apps::RegisterReproduce(app, ctx);
  ka::apps::RegisterSweep(app, ctx);
  ka::apps::RegisterView(app, ctx);
  // a first word that is no command gets a clear line of its own
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) return ka::apps::BadInput("unknown command '" + std::string(argv[1]) + "' (commands: " + names + ")");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // one clear line, exit status 2
    std::string what = e.what();
    if (what.empty()) what = e.get_name();
    return ka::apps::BadInput(what + " (see --help)");
  }
  return ctx.exit_code;
}
