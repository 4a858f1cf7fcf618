// The `keepaway3d` command line: each command lives in its own cmd_*.cc and
// registers itself through one function declared here and called from
// main.cc. A command's callback sets ctx.exit_code; bad input is reported
// through BadInput (one line on stderr, exit status 2).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/status.h"
#include "exp/config.h"

namespace ka::apps {

struct Context {
  int exit_code = 0;
};

// Options every experiment command takes.
struct CommonOptions {
  std::string config_file;         // --config FILE (TOML)
  std::vector<std::string> sets;   // --set key=value, repeatable
  std::string out = "out";         // --out DIR
};
void AddCommonOptions(CLI::App* cmd, CommonOptions* o);

// --monitor-log FILE and the selection of what goes in it (--episodes-to-log
// or --runs-to-log, `flag`): a monitor log for RoboViz and `view`.
struct MonitorLogOptions {
  std::string path;       // --monitor-log FILE (.gz: gzipped)
  std::string selection;  // "0,3,5-7"; default 0
};
void AddMonitorLogOptions(CLI::App* cmd, MonitorLogOptions* o, const std::string& flag);
// The indices to record: none without --monitor-log; a selection without it is bad input.
Result<std::vector<int>> MonitorLogSelection(const MonitorLogOptions& o, const std::string& flag);

// The configuration: defaults, then --config, then each --set.
struct LoadedConfig {
  exp::Config config;
  std::vector<std::string> overrides;  // as applied, for the record
};
Result<LoadedConfig> LoadConfig(const CommonOptions& o);

// Prints "keepaway3d: <message>" on stderr and returns exit status 2.
int BadInput(const std::string& message);
inline int BadInput(const Status& s) { return BadInput(s.message()); }

void RegisterParams(CLI::App& app, Context& ctx);
void RegisterTrack(CLI::App& app, Context& ctx);
void RegisterSimspark(CLI::App& app, Context& ctx);
void RegisterBaselines(CLI::App& app, Context& ctx);
void RegisterLearn(CLI::App& app, Context& ctx);
void RegisterReproduce(CLI::App& app, Context& ctx);
void RegisterSweep(CLI::App& app, Context& ctx);
void RegisterView(CLI::App& app, Context& ctx);

}  // namespace ka::apps
