// `keepaway3d reproduce`: Table I, Table II, Figure 5 and REPORT.md.
#include <unistd.h>

#include <cstdio>

#include "apps/commands.h"
#include "exp/reproduce.h"

namespace ka::apps {

void RegisterReproduce(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("reproduce", "the paper's Table I, Table II and Figure 5 (and Figures 1-2) with "
                                              "REPORT.md beside the paper's numbers");
  static CommonOptions opts;
  static exp::ReproduceOptions ro;
  AddCommonOptions(cmd, &opts);
  cmd->add_flag("--quick", ro.quick, "the small version (under two minutes)");
  cmd->add_option("--seed", ro.seed, "root random seed")->capture_default_str();
  cmd->add_option("--threads", ro.threads, "worker threads (results do not depend on it)")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->callback([&ctx] {
    auto lc = LoadConfig(opts);
    if (!lc.ok()) {
      ctx.exit_code = BadInput(lc.status());
      return;
    }
    ro.out = opts.out;
    // progress lines on stderr for this long command
    ro.progress = [](const std::string& s) { std::fprintf(stderr, "reproduce: %s\n", s.c_str()); };
    Status s = exp::RunReproduce(lc->config, lc->overrides, ro);
    if (!s.ok()) {
      ctx.exit_code = BadInput(s);
      return;
    }
    std::printf("report in %s/REPORT.md\n", opts.out.c_str());
  });
}

}  // namespace ka::apps
