// `keepaway3d params`: every parameter with its default, unit and source.
#include <cstdio>

#include "apps/commands.h"

namespace ka::apps {

void RegisterParams(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("params", "print every parameter: key, default, unit, meaning, source");
  static CommonOptions opts;
  static bool markdown = false;
  cmd->add_option("--config", opts.config_file, "TOML file of overrides (printed values include them)");
  cmd->add_option("--set", opts.sets, "override one parameter, key=value (repeatable)");
  cmd->add_flag("--markdown", markdown, "print a Markdown table");
  cmd->callback([&ctx] {
    auto lc = LoadConfig(opts);
    if (!lc.ok()) {
      ctx.exit_code = BadInput(lc.status());
      return;
    }
    ParamRegistry reg;
    exp::Describe(lc->config, reg);
    if (markdown) std::printf("| key | default | unit | meaning | source |\n|---|---|---|---|---|\n");
    for (const auto& p : reg.entries()) {
      if (markdown)
        std::printf("| `%s` | %s | %s | %s | %s |\n", p.key.c_str(), reg.Get(p).c_str(), p.unit.c_str(),
                    p.help.c_str(), p.source.c_str());
      else
        std::printf("%-36s %-12s %-8s %s [%s]\n", p.key.c_str(), reg.Get(p).c_str(), p.unit.c_str(), p.help.c_str(),
                    p.source.c_str());
    }
  });
}

}  // namespace ka::apps
