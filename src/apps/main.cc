#include <cstdio>
#include <string>

#include "apps/commands.h"
#include "core/version.h"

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
